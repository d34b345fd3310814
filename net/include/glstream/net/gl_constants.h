// The server's constant GL state, sent once in its wire.HelloReply (docs/wire-protocol.md
// §4a): the glGetString strings, the extension list and the values of implementation
// limits (GL_MAX_* and the like), as the server's GL answered them for a context created
// without context attributes (the compatibility profile a plain glXCreateContext gets).
// Clients answer these queries locally instead of asking the server each time.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "glstream/result.h"

namespace gls::net {

// One component of a limit as each glGet form returns it natively, so the client never
// converts between types itself (GL's conversions have corner cases: rounding, clamping
// of 64-bit values into GLint, booleans of fractional floats).
struct GlConstantValue {
  int64_t integer64 = 0;  // glGetInteger64v
  double double_value = 0;  // glGetDoublev
  int32_t integer = 0;    // glGetIntegerv
  float float_value = 0;  // glGetFloatv
  uint8_t boolean = 0;    // glGetBooleanv
  bool operator==(const GlConstantValue&) const = default;
};

struct GlConstantLimit {
  uint32_t pname = 0;
  std::vector<GlConstantValue> values;  // 1..kMaxConstantComponents
  bool operator==(const GlConstantLimit&) const = default;
};

struct GlConstants {
  bool present = false;  // false: the server sent none (queries for them round-trip)
  std::string vendor, renderer, version, shading_language_version;
  std::string extensions_string;        // glGetString(GL_EXTENSIONS) verbatim
  std::vector<std::string> extensions;  // glGetStringi(GL_EXTENSIONS, i), in GL's order
  std::vector<GlConstantLimit> limits;  // only pnames the server's GL accepted
  // The limit for `pname`, or nullptr.
  const GlConstantLimit* find(uint32_t pname) const;
  bool operator==(const GlConstants&) const = default;
};

// Bounds a decoder enforces (untrusted input); encode refuses what exceeds them.
constexpr uint32_t kMaxConstantStrings = 8192;     // 5 strings + the extension list
constexpr uint32_t kMaxConstantStringBytes = 1u << 20;
constexpr uint32_t kMaxConstantLimits = 4096;
constexpr uint32_t kMaxConstantComponents = 1024;  // GL_COMPRESSED_TEXTURE_FORMATS is a list

// The section's encoding (8-aligned; appended to a wire.HelloReply record):
//   u32 string_count, u32 limit_count
//   string_count x { u32 bytes, bytes }   vendor, renderer, version, GLSL version,
//                                         extensions string, then the extension list
//   padding to 8
//   limit_count x { u32 pname, u32 count, count x { i64, f64, i32, f32, u32 boolean, u32 0 } }
// An absent section (present = false) encodes as nothing.
std::vector<uint8_t> encode_gl_constants(const GlConstants& c);
// Decodes exactly `bytes`; every count and length is checked before it is used.
Result<GlConstants> decode_gl_constants(std::span<const uint8_t> bytes);

}  // namespace gls::net
