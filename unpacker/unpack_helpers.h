// The protocol-error reasons the generated decoder returns (cold paths, one place).
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "glstream/gl_api_info.h"
#include "glstream/wire_unpack.h"

namespace gls::wire {

[[gnu::cold]] inline DecodeStatus short_record(const char* fn, uint32_t len, uint32_t fixed) {
  return {fmt::format("{}: record of {} bytes, its fixed part needs {}", fn, len, fixed)};
}
[[gnu::cold]] inline DecodeStatus overrun(const char* fn, const char* param, uint64_t bytes, uint64_t left) {
  return {fmt::format("{}: {} claims {} bytes but only {} remain in the record", fn, param, bytes, left)};
}
[[gnu::cold]] inline DecodeStatus bad_size_enum(const char* fn, const char* param, const char* key, uint32_t value) {
  const char* name = gls_enum_name(value, "");
  return {fmt::format("{}: {}={} (0x{:X}) does not decide a size for {} (not in the size table)", fn, key,
                      name ? name : "?", value, param)};
}
[[gnu::cold]] inline DecodeStatus size_overflow(const char* fn, const char* param) {
  return {fmt::format("{}: size of {} overflows", fn, param)};
}
[[gnu::cold]] inline DecodeStatus size_mismatch(const char* fn, const char* param, uint64_t got, uint64_t want) {
  return {fmt::format("{}: {} carries {} bytes but its arguments need {}", fn, param, got, want)};
}
[[gnu::cold]] inline DecodeStatus bad_string(const char* fn, const char* param) {
  return {fmt::format("{}: {} is not a string of the declared length (NUL missing or early)", fn, param)};
}
[[gnu::cold]] inline DecodeStatus bad_attribs(const char* fn, const char* param) {
  return {fmt::format("{}: {} is not an attribute list of name/value pairs ending in 0", fn, param)};
}
[[gnu::cold]] inline DecodeStatus trailing(const char* fn, uint32_t len, uint64_t used) {
  return {fmt::format("{}: record of {} bytes, its arguments use {}", fn, len, used)};
}
[[gnu::cold]] inline DecodeStatus blob_size(const char* fn, const char* param, uint64_t blob, uint64_t bytes) {
  return {fmt::format("{}: the wire.Blob for {} has {} bytes but the record says {}", fn, param, blob, bytes)};
}
[[gnu::cold]] inline DecodeStatus stray_blob(const char* fn, uint32_t mask) {
  return {fmt::format("{}: a wire.Blob names parameter {}, which is not an array of this call that may be a blob", fn,
                      __builtin_ctz(mask))};
}
[[gnu::cold]] inline DecodeStatus reply_too_big(const char* fn, uint64_t bytes) {
  return {fmt::format("{}: its reply would need {} bytes, over the reply limit", fn, bytes)};
}
[[gnu::cold]] DecodeStatus not_decodable(uint32_t opcode);

[[gnu::cold]] inline DecodeStatus bad_strings(const char* fn, const char* param, uint32_t bytes) {
  return {fmt::format("{}: {} ({} bytes) is not its count of u32 lengths followed by that many bytes", fn, param,
                      bytes)};
}

// The wire form of an array of strings (wire_format.h put_strings): exactly `bytes`
// bytes of `count` lengths and the NUL-terminated strings; pointers and lengths for GL.
inline bool take_strings(const uint8_t* src, uint32_t bytes, int64_t count, std::vector<const char*>* strings,
                         std::vector<GLint>* lengths) {
  if (count < 0) count = 0;
  if (static_cast<uint64_t>(count) > bytes / 4) return false;
  uint64_t at = 4 * static_cast<uint64_t>(count);
  // One spare element each: GL gets real arrays even for count 0, as the client passed.
  strings->assign(static_cast<size_t>(count) + 1, nullptr);
  lengths->assign(static_cast<size_t>(count) + 1, 0);
  for (int64_t i = 0; i < count; ++i) {
    uint32_t n;
    std::memcpy(&n, src + 4 * i, 4);
    if (n > 0x7FFFFFFFu || n >= bytes - at || src[at + n] != 0) return false;
    (*strings)[i] = reinterpret_cast<const char*>(src + at);
    (*lengths)[i] = static_cast<GLint>(n);
    at += n + 1;
  }
  return at == bytes;
}

// A string of exactly `bytes` bytes: the only NUL is the last byte.
inline bool is_c_string(const uint8_t* p, uint32_t bytes) {
  return bytes >= 1 && std::memchr(p, 0, bytes) == p + bytes - 1;
}
// GLS_* name/value pairs whose first 0 name is the last of `bytes / 4` GLints.
inline bool is_attrib_list(const uint8_t* p, uint32_t bytes) {
  if (bytes % 4 != 0 || bytes / 4 % 2 != 1 || bytes / 4 > kMaxAttribInts) return false;
  uint32_t n = bytes / 4;
  for (uint32_t i = 0; i < n; i += 2) {
    GLint name;
    std::memcpy(&name, p + 4 * i, 4);
    if ((name == 0) != (i == n - 1)) return false;
  }
  return true;
}

}  // namespace gls::wire
