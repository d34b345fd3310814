// The record layout shared by packer and unpacker (docs/wire-protocol.md §2).
// Every record: u32 opcode, u32 length in bytes (header included, a multiple of 8),
// then the scalars in parameter order at their natural alignment, one u32 byte count
// per pointer parameter (kNullMark for NULL), then each array at the next 8-byte
// boundary. Little-endian; records start 8-aligned.
#pragma once
#include <cstdint>
#include <cstring>

#include "glstream/gl_api.h"
#include "glstream/wire_model.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the wire is little-endian; a big-endian host needs byte swaps");

namespace gls::wire {

constexpr uint32_t kHeaderBytes = 8;
constexpr uint32_t kNullMark = 0xFFFFFFFFu;  // a pointer parameter that was NULL
// The largest record either side accepts by default (bigger data will travel as blobs).
constexpr uint64_t kDefaultMaxRecordBytes = 256ull << 20;

constexpr uint64_t align8(uint64_t n) { return (n + 7) & ~uint64_t{7}; }

inline void put_u32(uint8_t* p, uint32_t v) { std::memcpy(p, &v, 4); }
inline uint32_t get_u32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline void put_header(uint8_t* r, uint32_t opcode, uint32_t length) {
  put_u32(r, opcode);
  put_u32(r + 4, length);
}

// elements * element_size as a byte count; false on a negative count or overflow.
inline bool checked_bytes(int64_t elements, uint64_t element_size, uint64_t* bytes) {
  if (elements < 0) return false;
  return !__builtin_mul_overflow(static_cast<uint64_t>(elements), element_size, bytes);
}

// glstream's attribute lists (GLS_* name/value pairs ending in a 0 name): the number of
// GLints including the terminating 0, or -1 when no terminator comes within the cap.
constexpr int64_t kMaxAttribInts = 2 * 256 + 1;
inline int64_t attrib_list_count(const GLint* list) {
  for (int64_t i = 0; i < kMaxAttribInts; i += 2)
    if (list[i] == 0) return i + 1;
  return -1;
}

}  // namespace gls::wire
