// The identity of a job: the application processes one `glstream run` started (all its
// ranks, or everything an mpirun/srun under it started), sent in every Hello so a server
// serving several jobs at once keeps their barriers, semaphores and rank accounting apart
// (docs/network.md §7, docs/decisions.md "Barriers and semaphores are per job").
//
// 128 random bits from the kernel's CSPRNG: another job on the same server cannot guess
// it and so cannot join (or stall) this job's barriers. The all-zero id is "no id": the
// Hello of a client whose ranks were set by hand without GLSTREAM_JOB (such clients form
// one job per rank count, as before protocol version 5).
#pragma once
#include <compare>
#include <cstdint>
#include <string>
#include <string_view>

#include "glstream/result.h"

namespace gls::net {

struct JobId {
  uint64_t high = 0, low = 0;
  bool empty() const { return high == 0 && low == 0; }
  auto operator<=>(const JobId&) const = default;
};

// The environment variable the launcher sets for every process of a job.
constexpr const char* kJobEnvironmentVariable = "GLSTREAM_JOB";

// A fresh random id (never empty); an error if the kernel has no randomness to give.
Result<JobId> new_job_id();
// 32 lowercase hex digits, the form GLSTREAM_JOB holds.
std::string format_job_id(const JobId& id);
// The inverse of format_job_id: exactly 32 hex digits, not all zero; the error says
// what is wrong with `text` (the caller names where it came from).
Result<JobId> parse_job_id(std::string_view text);

}  // namespace gls::net
