// The unpacker: decodes a buffer of wire records into any GlsDispatch.
//
// Untrusted input: every record's header and length, every array's byte count (recomputed
// with the size functions the packer used, overflow-checked), every enum that decides a
// size and every string's terminator are checked before the table is called. A protocol
// error comes back as a value naming the record's offset, opcode and what was wrong; the
// decoder never reads outside [data, data + size) and never aborts. Protocol errors are
// sticky for a connection: the caller drops it (docs/wire-protocol.md §6).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "glstream/gl_api.h"
#include "glstream/result.h"
#include "glstream/wire_format.h"

namespace gls::wire {

struct DecodeStatus {
  std::string error;  // empty: fine
  bool ok() const { return error.empty(); }
};

struct DecodeLimits {
  uint64_t max_record_bytes = kDefaultMaxRecordBytes;
};

// Decodes one record's payload (header already checked: len >= 8, len % 8 == 0, the
// whole record inside the buffer, r 8-aligned). Generated (wire_unpack.cpp).
DecodeStatus decode_record(uint32_t opcode, const uint8_t* r, uint32_t len, const GlsDispatch& d);

// Decodes every record in [data, data + size) into d, in order. data must be 8-aligned.
// On error, calls before the bad record have been made; none after it.
Result<size_t> decode_buffer(const uint8_t* data, size_t size, const GlsDispatch& d,
                             const DecodeLimits& limits = {});

}  // namespace gls::wire
