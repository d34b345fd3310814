// The record loop: header checks, then the generated per-opcode decoder.
#include <fmt/format.h>

#include "glstream/gl_api_info.h"
#include "glstream/wire_model.h"
#include "glstream/wire_unpack.h"
#include "unpack_helpers.h"

namespace gls::wire {

DecodeStatus not_decodable(uint32_t opcode) {
  if (opcode == 0 || opcode >= GLS_WIRE_OPCODE_COUNT) return {fmt::format("unknown opcode {}", opcode)};
  int32_t fn = gls_wire_opcode_function[opcode];
  if (fn < 0) return {fmt::format("opcode {} is a transport record, not valid inside a record buffer", opcode)};
  return {fmt::format("opcode {} ({}) is not decodable by this build ({})", opcode, gls_function_table[fn].name,
                      gls_wire_function_info[fn].reason)};
}

Result<size_t> decode_buffer(const uint8_t* data, size_t size, const GlsDispatch& d, const DecodeLimits& limits) {
  if (reinterpret_cast<uintptr_t>(data) % 8 != 0) return Error{"wire: record buffer is not 8-byte aligned"};
  size_t at = 0;
  size_t records = 0;
  while (at < size) {
    size_t left = size - at;
    if (left < kHeaderBytes)
      return Error{fmt::format("wire: protocol error at offset {}: {} trailing bytes, a record header needs 8", at, left)};
    const uint8_t* r = data + at;
    uint32_t opcode = get_u32(r);
    uint32_t len = get_u32(r + 4);
    if (len < kHeaderBytes || len % 8 != 0)
      return Error{fmt::format("wire: protocol error at offset {}: opcode {} has length {} (must be >= 8 and a multiple of 8)",
                               at, opcode, len)};
    if (len > left)
      return Error{fmt::format("wire: protocol error at offset {}: opcode {} has length {} but only {} bytes remain", at,
                               opcode, len, left)};
    if (len > limits.max_record_bytes)
      return Error{fmt::format("wire: protocol error at offset {}: opcode {} has length {}, over the limit of {}", at,
                               opcode, len, limits.max_record_bytes)};
    if (opcode != OP_wire_Nop) {
      DecodeStatus s = decode_record(opcode, r, len, d);
      if (!s.ok()) return Error{fmt::format("wire: protocol error at offset {}: {}", at, s.error)};
    }
    at += len;
    ++records;
  }
  return records;
}

}  // namespace gls::wire
