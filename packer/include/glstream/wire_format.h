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

// wire.Blob (docs/wire-protocol.md §3): {u32 part, u32 param, u64 offset, u64 size}. The
// array of parameter `param` (0-based, in declaration order) of the NEXT record is not
// inline: it is bytes [offset, offset + size) of message part `part` (1..n). The record
// still carries the array's byte count (= size), and the receiver checks it against the
// parameter's size function as for an inline array. Only `void*` arrays (texture images,
// buffer data) travel as blobs, so the receiver needs no alignment for them.
constexpr uint32_t kBlobRecordBytes = 32;
// Arrays at least this large become blobs (copied once into their own message part).
constexpr uint64_t kDefaultBlobThreshold = 64u << 10;
// Blobs may stand for parameters 0..31 (a bit mask per record tracks them).
constexpr uint32_t kMaxBlobParams = 32;

inline void put_u32(uint8_t* p, uint32_t v) { std::memcpy(p, &v, 4); }
inline uint32_t get_u32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline void put_u64(uint8_t* p, uint64_t v) { std::memcpy(p, &v, 8); }
inline uint64_t get_u64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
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

// Arrays of strings (glShaderSource, glTransformFeedbackVaryings): on the wire, `count`
// u32 byte lengths, then each string's bytes followed by a NUL (GL reads some of these
// commands' strings up to their NUL, others by length). A string's
// length is lengths[i] when lengths is given and lengths[i] >= 0, else strlen (GL's rule).
inline uint64_t string_length(const char* const* strings, int64_t i, const GLint* lengths) {
  if (lengths && lengths[i] >= 0) return static_cast<uint64_t>(lengths[i]);
  return strings[i] ? std::strlen(strings[i]) : 0;
}
// The byte count of the wire form, or kNullMark-or-more when it cannot travel.
inline uint64_t strings_bytes(const char* const* strings, int64_t count, const GLint* lengths) {
  if (count < 0) count = 0;
  uint64_t total = 4 * static_cast<uint64_t>(count);
  for (int64_t i = 0; i < count && total < 0xFFFFFFFFull; ++i) total += string_length(strings, i, lengths) + 1;
  return total;
}
inline void put_strings(uint8_t* dst, const char* const* strings, int64_t count, const GLint* lengths) {
  if (count < 0) count = 0;
  uint8_t* bytes = dst + 4 * count;
  for (int64_t i = 0; i < count; ++i) {
    const uint64_t n = string_length(strings, i, lengths);
    const uint32_t n32 = static_cast<uint32_t>(n);
    std::memcpy(dst + 4 * i, &n32, 4);
    if (n) std::memcpy(bytes, strings[i], n);
    bytes[n] = 0;
    bytes += n + 1;
  }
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
