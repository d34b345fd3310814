#include "glstream/net/job_id.h"

#include <sys/random.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

namespace gls::net {

Result<JobId> new_job_id() {
  uint64_t words[2] = {0, 0};
  auto* bytes = reinterpret_cast<uint8_t*>(words);
  size_t got = 0;
  while (got < sizeof words) {
    // getrandom blocks only until the pool is initialised at boot; EINTR is retried.
    ssize_t n = getrandom(bytes + got, sizeof words - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Error{fmt::format("cannot draw a random job id: getrandom: {}", std::strerror(errno))};
    got += static_cast<size_t>(n);
  }
  JobId id{words[0], words[1]};
  if (id.empty()) id.low = 1;  // 2^-128, but the empty id means "none"
  return id;
}

std::string format_job_id(const JobId& id) { return fmt::format("{:016x}{:016x}", id.high, id.low); }

Result<JobId> parse_job_id(std::string_view text) {
  if (text.size() != 32) return Error{fmt::format("'{}' is not a job id (32 hex digits, as glstream run sets)", text)};
  JobId id;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
    if (digit < 0) return Error{fmt::format("'{}' is not a job id: '{}' is not a hex digit", text, c)};
    uint64_t& word = i < 16 ? id.high : id.low;
    word = (word << 4) | static_cast<uint64_t>(digit);
  }
  if (id.empty()) return Error{fmt::format("'{}' is not a job id: the all-zero id means none", text)};
  return id;
}

}  // namespace gls::net
