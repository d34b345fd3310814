// The generated decoders' opcode table (wire_unpack.cpp), for the Decoder's record loop:
// one indirect call per record, as the one switch of cases once was a jump (a call to
// decode_record first would add a call and a return per record).
#pragma once
#include <cstdint>

#include "glstream/wire_unpack.h"

namespace gls::wire {

using RecordDecoder = DecodeStatus (*)(const uint8_t* r, uint32_t len, const GlsDispatch& d, RecordContext& rc);

// GLS_WIRE_OPCODE_COUNT entries, indexed by opcode; nullptr: transport, retired or not
// packable (decode_record answers not_decodable).
extern const RecordDecoder record_decoders[];

// The blob parameters (bit k: parameter k) of the record `opcode` at r (len bytes, its
// header checked) whose bytes neither the decoder nor GL interprets (wire.toml [opaque]):
// GL may read them from memory the client can still write. Generated (wire_unpack.cpp).
uint32_t opaque_blob_params(uint32_t opcode, const uint8_t* r, uint32_t len);

}  // namespace gls::wire
