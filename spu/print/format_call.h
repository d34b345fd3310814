// Formats one call as a line of text, apitrace-style: name(arg=value, ...) = result,
// with enums and bitfields decoded by their gl.xml group.
#pragma once
#include <string>

#include "glstream/spu.h"

namespace gls::print {

// Arguments only ("glClear(mask=GL_COLOR_BUFFER_BIT)"); `result` appended when non-NULL.
std::string format_call(const GlsCall& call, int max_array_elements);
void append_result(std::string& line, const GlsCall& call);

}  // namespace gls::print
