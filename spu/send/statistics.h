// The send SPU's statistics: calls, bytes, messages and round trips per frame, per
// application thread and in total, as printed at exit and on SIGUSR1.
#pragma once
#include <string>
#include <vector>

#include "stream.h"

namespace gls::send {

std::string format_statistics(const std::vector<const Stream*>& streams, const std::string& server);

}  // namespace gls::send
