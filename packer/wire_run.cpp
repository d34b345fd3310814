// Which commands may form wire.Run records, and the size of one call's argument block:
// the table glapi/gen_wire.py (run_block) derives from the same layout it packs records
// with, so the Writer's runs, the generated fast path and the Decoder agree by
// construction (tests/wire/run_test.cpp checks every such command against its packed
// record and its decoded calls).
#include "glstream/wire_run.h"

#include "glstream/wire_model.h"

namespace gls::wire {

uint32_t run_block_bytes(uint32_t opcode) {
  return opcode < GLS_WIRE_OPCODE_COUNT ? gls_wire_run_block_bytes[opcode] : 0;
}

}  // namespace gls::wire
