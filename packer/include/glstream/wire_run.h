// wire.Run (docs/wire-protocol.md §2a): consecutive calls of one fixed-size command
// share one header. Shared by the Writer (which forms runs) and the Decoder (which
// expands them), so both sides agree on which commands may form runs and on the size of
// one call's argument block.
//
//   offset 0  u32 opcode      kOpRun (9)
//          4  u32 length      bytes in the record, header included: align8(16 + count * E)
//          8  u32 inner       the opcode of every call in the run
//         12  u32 count       calls in the run, >= 2
//         16  count argument blocks of E bytes each, back to back, then zero padding to 8
//
// A block holds the call's arguments exactly as a plain record holds them from offset 8
// (same order, same natural alignment from the block's start). E is the end of the last
// argument rounded up to 4, or to 8 when an argument is 8 bytes wide: the run's blocks
// start 8-aligned (offset 16 of an 8-aligned record) and every block is a multiple of
// its widest argument, so every argument of every block stays naturally aligned.
#pragma once
#include <cstdint>

namespace gls::wire {

// Transport opcode 9 (wire.Run in opcodes.txt).
constexpr uint32_t kOpRun = 9;
constexpr uint32_t kRunHeaderBytes = 16;
// The widest argument block a run may hold (a plain record of the command is at most
// 8 + this many bytes, padded to 8). glapi/gen_wire.py's MAX_RUN_BLOCK is the same.
constexpr uint32_t kMaxRunBlockBytes = 120;

// E for `opcode`, or 0 when its calls never form runs: only packable sink commands whose
// parameters are all scalars (no pointers, no GLsync, no return value) and at least one
// of them, since anything else has arrays, a reply, a created name or nothing to carry.
// The generated table gen_wire.py's run_block() makes (wire_model.h).
uint32_t run_block_bytes(uint32_t opcode);

}  // namespace gls::wire
