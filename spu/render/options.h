// The render SPU's options as data (one-line help each); README.md documents them.
#pragma once
#include "glstream/spu.h"

namespace gls::render {
extern const GlsOptionDecl k_options[];
extern const size_t k_option_count;
}  // namespace gls::render
