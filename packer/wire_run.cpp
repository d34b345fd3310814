// Which commands may form wire.Run records, and the size of one call's argument block,
// derived once from the API model (the same parameter sizes gen_wire.py lays records out
// with; tests/wire/run_test.cpp checks every such command against its packed record).
#include "glstream/wire_run.h"

#include <algorithm>
#include <array>

#include "glstream/gl_api_info.h"
#include "glstream/wire_model.h"

namespace gls::wire {

namespace {

// Bytes of a scalar of this kind on the wire (docs/wire-protocol.md §1); 0: not a scalar.
uint32_t scalar_bytes(GlsValueKind kind) {
  switch (kind) {
    case GLS_KIND_BOOLEAN:
    case GLS_KIND_INT8:
    case GLS_KIND_UINT8: return 1;
    case GLS_KIND_INT16:
    case GLS_KIND_UINT16: return 2;
    case GLS_KIND_INT32:
    case GLS_KIND_UINT32:
    case GLS_KIND_ENUM:
    case GLS_KIND_BITFIELD:
    case GLS_KIND_FLOAT: return 4;
    case GLS_KIND_INT64:
    case GLS_KIND_UINT64:
    case GLS_KIND_DOUBLE: return 8;
    default: return 0;
  }
}

uint32_t block_bytes_of_function(int32_t fn) {
  if (fn < 0) return 0;  // transport, retired or unassigned opcode
  const GlsWireFunctionInfo& wire = gls_wire_function_info[fn];
  if (!wire.packable || wire.wire_class != GLS_WIRE_CLASS_SINK) return 0;
  const GlsFunctionInfo& f = gls_function_table[fn];
  if (f.return_kind != GLS_KIND_VOID || f.param_count == 0) return 0;
  uint32_t end = 0, widest = 4;
  for (uint32_t i = 0; i < f.param_count; ++i) {
    const GlsParamInfo& p = gls_param_table[f.first_param + i];
    const uint32_t size = (p.flags & GLS_PARAM_POINTER) ? 0 : scalar_bytes(p.kind);
    if (!size) return 0;
    end = (end + size - 1) / size * size;  // natural alignment, as in a plain record
    end += size;
    widest = std::max(widest, size);
  }
  const uint32_t block = (end + widest - 1) / widest * widest;
  return block <= kMaxRunBlockBytes ? block : 0;
}

struct RunTable {
  std::array<uint32_t, GLS_WIRE_OPCODE_COUNT> bytes{};
  RunTable() {
    for (uint32_t op = 0; op < GLS_WIRE_OPCODE_COUNT; ++op) bytes[op] = block_bytes_of_function(gls_wire_opcode_function[op]);
  }
};

}  // namespace

uint32_t run_block_bytes(uint32_t opcode) {
  static const RunTable table;  // built on first use (thread-safe static)
  return opcode < GLS_WIRE_OPCODE_COUNT ? table.bytes[opcode] : 0;
}

}  // namespace gls::wire
