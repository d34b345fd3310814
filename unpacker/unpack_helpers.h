// The protocol-error reasons the generated decoder returns (cold paths, one place).
#pragma once
#include <cstdint>
#include <cstring>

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
[[gnu::cold]] DecodeStatus not_decodable(uint32_t opcode);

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
