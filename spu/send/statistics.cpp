#include "statistics.h"

#include <fmt/format.h>

namespace gls::send {
namespace {

struct Totals {
  uint64_t calls = 0, frames = 0, round_trips = 0, max_rt = 0, messages = 0, bytes = 0, waits = 0;
  uint64_t borrowed = 0, borrowed_bytes = 0, shared = 0, shared_bytes = 0, shared_waits = 0;
  void add(const Stream& s) {
    calls += s.stats().calls;
    frames += s.stats().frames;
    round_trips += s.stats().round_trips;
    max_rt = std::max({max_rt, s.stats().max_round_trips_per_frame, s.stats().round_trips_this_frame});
    if (const auto* c = s.connection()) {
      messages += c->stats().messages;
      bytes += c->stats().bytes;
      waits += c->stats().flow_control_waits;
      borrowed += c->stats().borrowed_parts;
      borrowed_bytes += c->stats().borrowed_bytes;
      shared += c->stats().shared_parts;
      shared_bytes += c->stats().shared_bytes;
      shared_waits += c->stats().shared_waits;
    }
  }
  std::string line() const {
    return fmt::format("{} calls, {} frames, {} messages, {} bytes ({:.1f} MiB), {} round trips ({:.2f} per frame, at most {}), "
                       "{} flow-control waits, {} arrays ({:.1f} MiB) sent without a copy, {} ({:.1f} MiB) through shared memory "
                       "({} waits for room)",
                       calls, frames, messages, bytes, bytes / 1048576.0, round_trips,
                       frames ? double(round_trips) / double(frames) : double(round_trips), max_rt, waits, borrowed,
                       borrowed_bytes / 1048576.0, shared, shared_bytes / 1048576.0, shared_waits);
  }
};

}  // namespace

std::string format_statistics(const std::vector<const Stream*>& streams, const std::string& server) {
  Totals all;
  for (const Stream* s : streams) all.add(*s);
  std::string out = fmt::format("statistics for {}: {} thread(s): {}", server, streams.size(), all.line());
  if (streams.size() > 1)
    for (const Stream* s : streams) {
      Totals one;
      one.add(*s);
      out += fmt::format("\n  thread {}: {}", s->number(), one.line());
    }
  return out;
}

}  // namespace gls::send
