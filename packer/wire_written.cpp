// The written map of probed query replies (glstream/wire_written.h).
#include "glstream/wire_written.h"

#include <algorithm>
#include <cstring>

namespace gls::wire {

namespace {

// The unit `u` of an output: its first byte and its length.
struct Unit {
  uint64_t at, bytes;
};
Unit unit_at(uint64_t u, uint64_t bytes, uint32_t unit) {
  if (unit == 0) return {0, bytes};
  const uint64_t at = u * unit;
  return {at, std::min<uint64_t>(unit, bytes - at)};
}

bool all_bytes(const uint8_t* p, uint64_t n, uint8_t value) {
  for (uint64_t i = 0; i < n; ++i)
    if (p[i] != value) return false;
  return true;
}

bool bit(const uint8_t* map, uint64_t u) { return (map[u / 8] >> (u % 8)) & 1u; }

}  // namespace

uint64_t written_units(uint64_t bytes, uint32_t unit) {
  if (unit == 0) return bytes ? 1 : 0;
  return bytes / unit + (bytes % unit ? 1 : 0);
}

bool written_map_valid(const uint8_t* map, uint64_t bytes, uint32_t unit) {
  const uint64_t units = written_units(bytes, unit);
  if (units % 8 == 0) return true;
  return (map[units / 8] >> (units % 8)) == 0;
}

void copy_written(void* dst, const uint8_t* src, uint64_t bytes, uint32_t unit, const uint8_t* map) {
  auto* out = static_cast<uint8_t*>(dst);
  const uint64_t units = written_units(bytes, unit);
  // Runs of set bits become one copy each (a query GL answered whole is one memcpy).
  for (uint64_t u = 0; u < units;) {
    if (!bit(map, u)) {
      ++u;
      continue;
    }
    uint64_t end = u + 1;
    while (end < units && bit(map, end)) ++end;
    const Unit first = unit_at(u, bytes, unit);
    const Unit last = unit_at(end - 1, bytes, unit);
    std::memcpy(out + first.at, src + first.at, last.at + last.bytes - first.at);
    u = end;
  }
}

bool needs_second_run(const uint8_t* out, uint64_t bytes, uint32_t unit) {
  const uint64_t units = written_units(bytes, unit);
  for (uint64_t u = 0; u < units; ++u) {
    const Unit x = unit_at(u, bytes, unit);
    if (all_bytes(out + x.at, x.bytes, kProbeFirstPattern)) return true;
  }
  return false;
}

void mark_written(uint8_t* out, const uint8_t* second, uint64_t bytes, uint32_t unit, uint8_t* map) {
  const uint64_t units = written_units(bytes, unit);
  std::memset(map, 0, size_t(written_map_bytes(bytes, unit)));
  for (uint64_t u = 0; u < units; ++u) {
    const Unit x = unit_at(u, bytes, unit);
    // Unwritten, a unit holds the pattern of each run: a write differs from one of them
    // (a value equal to both patterns at once does not exist).
    const bool written = !all_bytes(out + x.at, x.bytes, kProbeFirstPattern) ||
                         (second && !all_bytes(second + x.at, x.bytes, kProbeSecondPattern));
    if (written) map[u / 8] |= uint8_t(1u << (u % 8));
    else std::memset(out + x.at, 0, size_t(x.bytes));
  }
}

}  // namespace gls::wire
