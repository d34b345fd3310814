// Which output bytes a query's GL call wrote (docs/wire-protocol.md §3a, "written map").
// GL writes nothing into an output when it refuses a query (an unknown pname, a bad
// name, an index out of range), and sometimes only part of one; the application's memory
// must then keep what it held. The server runs a probed query into outputs pre-filled
// with one pattern and, only when some unit of an output still holds it, once more into
// the other pattern: a unit was written when it differs from the first run's pattern or
// from the second's. The reply carries one bit per unit, and the client copies exactly
// the units whose bit is set. Shared by the server (unpacker/decoder.cpp) and the
// client's generated reply functions, so both size the map the same way.
#pragma once
#include <cstdint>
#include <span>

namespace gls::wire {

constexpr uint8_t kProbeFirstPattern = 0xAA;
constexpr uint8_t kProbeSecondPattern = 0x55;

// A probed output whose size table lacks the enum that decides it (a pname unknown to
// glapi/annotations/wire.toml) travels with this byte count instead of being refused; the
// server gives GL kUnsizedOutputBytes (pre-filled, the reply's slack behind them) and the
// reply carries that many bytes with their written map: nothing when GL refuses the
// pname, what it wrote when it knows it.
constexpr uint32_t kUnsizedMark = 0xFFFFFFFEu;
constexpr uint32_t kUnsizedOutputBytes = 4096;

// Units of an output of `bytes` bytes: `unit` bytes each (the last may be shorter), or,
// with unit 0, the whole array as one unit (commands that write all of it or nothing).
uint64_t written_units(uint64_t bytes, uint32_t unit);
// Bytes of an output's part of the map: one bit per unit, least significant bit first.
inline uint64_t written_map_bytes(uint64_t bytes, uint32_t unit) { return (written_units(bytes, unit) + 7) / 8; }

// One non-NULL output of a probed query: where it lies in the reply and how it is cut
// into units. `bytes` == kNullMark (wire_format.h) stands for a NULL output.
struct ProbedOutput {
  uint64_t offset = 0;
  uint64_t bytes = 0;
  uint32_t unit = 0;
};

// Client side: false when the map has a bit set past the output's units (a bad reply).
bool written_map_valid(const uint8_t* map, uint64_t bytes, uint32_t unit);
// Copies the units of `src` whose bit is set in `map` to `dst`.
void copy_written(void* dst, const uint8_t* src, uint64_t bytes, uint32_t unit, const uint8_t* map);

// Server side: true when some unit of `out` (an output's bytes after the first run)
// still holds only the first pattern, so the second run must decide it.
bool needs_second_run(const uint8_t* out, uint64_t bytes, uint32_t unit);
// Writes the output's map from both runs (`second` nullptr: there was none) and zeroes
// the units GL did not write (the reply never carries a pattern).
void mark_written(uint8_t* out, const uint8_t* second, uint64_t bytes, uint32_t unit, uint8_t* map);

}  // namespace gls::wire
