#include "format_call.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdlib>
#include <cstring>

#include "glstream/gl_api_info.h"

namespace gls::print {
namespace {

void append_enum(std::string& out, uint64_t value, const char* group) {
  if (const char* name = gls_enum_name(value, group))
    out += name;
  else
    out += fmt::format("0x{:x}", value);
}

void append_bitfield(std::string& out, uint32_t value, const char* group) {
  if (value == 0) {
    out += "0";
    return;
  }
  bool first = true;
  uint32_t unnamed = 0;
  for (int bit = 0; bit < 32; ++bit) {
    uint32_t mask = 1u << bit;
    if (!(value & mask)) continue;
    const char* name = group && *group ? gls_enum_name(mask, group) : nullptr;
    if (!name) {
      unnamed |= mask;
      continue;
    }
    out += first ? "" : "|";
    out += name;
    first = false;
  }
  if (unnamed) out += fmt::format("{}0x{:x}", first ? "" : "|", unnamed);
}

// One scalar of `kind` stored at p.
void append_scalar(std::string& out, GlsValueKind kind, const void* p, const char* group) {
  switch (kind) {
    case GLS_KIND_BOOLEAN: {
      uint8_t b = *static_cast<const uint8_t*>(p);
      out += b == 0 ? "GL_FALSE" : b == 1 ? "GL_TRUE" : fmt::format("{}", b);
      break;
    }
    case GLS_KIND_INT8: out += fmt::format("{}", *static_cast<const int8_t*>(p)); break;
    case GLS_KIND_UINT8: out += fmt::format("{}", *static_cast<const uint8_t*>(p)); break;
    case GLS_KIND_INT16: out += fmt::format("{}", *static_cast<const int16_t*>(p)); break;
    case GLS_KIND_UINT16: out += fmt::format("{}", *static_cast<const uint16_t*>(p)); break;
    case GLS_KIND_INT32: out += fmt::format("{}", *static_cast<const int32_t*>(p)); break;
    case GLS_KIND_UINT32: out += fmt::format("{}", *static_cast<const uint32_t*>(p)); break;
    case GLS_KIND_ENUM: append_enum(out, *static_cast<const uint32_t*>(p), group); break;
    case GLS_KIND_BITFIELD: append_bitfield(out, *static_cast<const uint32_t*>(p), group); break;
    case GLS_KIND_INT64: out += fmt::format("{}", *static_cast<const int64_t*>(p)); break;
    case GLS_KIND_UINT64: out += fmt::format("{}", *static_cast<const uint64_t*>(p)); break;
    case GLS_KIND_FLOAT: out += fmt::format("{}", *static_cast<const float*>(p)); break;
    case GLS_KIND_DOUBLE: out += fmt::format("{}", *static_cast<const double*>(p)); break;
    case GLS_KIND_POINTER: {
      const void* v = *static_cast<const void* const*>(p);
      out += v ? fmt::format("{}", v) : "NULL";
      break;
    }
    case GLS_KIND_VOID: break;
  }
}

size_t kind_size(GlsValueKind kind) {
  switch (kind) {
    case GLS_KIND_BOOLEAN: case GLS_KIND_INT8: case GLS_KIND_UINT8: return 1;
    case GLS_KIND_INT16: case GLS_KIND_UINT16: return 2;
    case GLS_KIND_INT32: case GLS_KIND_UINT32: case GLS_KIND_ENUM: case GLS_KIND_BITFIELD: case GLS_KIND_FLOAT: return 4;
    case GLS_KIND_INT64: case GLS_KIND_UINT64: case GLS_KIND_DOUBLE: case GLS_KIND_POINTER: return 8;
    case GLS_KIND_VOID: return 0;
  }
  return 0;
}

// A constant element count from gl.xml's len ("4", "16"), or 0 when it is not constant.
long constant_length(const char* length) {
  if (!length || !*length) return 0;
  for (const char* c = length; *c; ++c)
    if (!std::isdigit(static_cast<unsigned char>(*c))) return 0;
  return std::strtol(length, nullptr, 10);
}

void append_string(std::string& out, const char* s) {
  constexpr size_t kMax = 120;
  out += '"';
  size_t n = 0;
  for (; s[n] && n < kMax; ++n) {
    char c = s[n];
    if (c == '\n') out += "\\n";
    else if (c == '"' || c == '\\') { out += '\\'; out += c; }
    else if (std::isprint(static_cast<unsigned char>(c))) out += c;
    else out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
  }
  out += '"';
  if (s[n]) out += "...";
}

void append_param(std::string& out, const GlsParamInfo& p, const void* arg, int max_elements) {
  if (!(p.flags & GLS_PARAM_POINTER)) {
    append_scalar(out, p.kind, arg, p.group);
    return;
  }
  const void* ptr = *static_cast<const void* const*>(arg);
  if (!ptr) {
    out += "NULL";
    return;
  }
  if (p.flags & GLS_PARAM_STRING) {
    append_string(out, static_cast<const char*>(ptr));
    return;
  }
  // glstream's attribute lists: GLS_* name/value pairs ending in 0.
  if (std::strcmp(p.group, "GlsAttribute") == 0 && p.pointee == GLS_KIND_INT32) {
    constexpr int kMaxPairs = 64;
    const GLint* pairs = static_cast<const GLint*>(ptr);
    out += '[';
    for (int i = 0; i < kMaxPairs && pairs[2 * i] != 0; ++i) {
      if (i) out += ", ";
      append_enum(out, static_cast<uint32_t>(pairs[2 * i]), p.group);
      out += fmt::format("={}", pairs[2 * i + 1]);
    }
    out += ']';
    return;
  }
  // Inputs of a constant length are shown as arrays; outputs and unknown sizes as addresses.
  long n = constant_length(p.length);
  if ((p.flags & GLS_PARAM_CONST) && n > 0 && p.pointee != GLS_KIND_POINTER && p.pointee != GLS_KIND_VOID) {
    out += '[';
    size_t step = kind_size(p.pointee);
    for (long i = 0; i < n && i < max_elements; ++i) {
      if (i) out += ", ";
      append_scalar(out, p.pointee, static_cast<const char*>(ptr) + i * step, p.group);
    }
    if (n > max_elements) out += ", ...";
    out += ']';
    return;
  }
  out += fmt::format("{}", ptr);
}

}  // namespace

std::string format_call(const GlsCall& call, int max_array_elements) {
  const GlsFunctionInfo& f = gls_function_table[call.function];
  std::string line = f.name;
  line += '(';
  for (uint32_t i = 0; i < f.param_count; ++i) {
    const GlsParamInfo& p = gls_param_table[f.first_param + i];
    if (i) line += ", ";
    line += p.name;
    line += '=';
    append_param(line, p, call.args[i], max_array_elements);
  }
  line += ')';
  return line;
}

void append_result(std::string& line, const GlsCall& call) {
  const GlsFunctionInfo& f = gls_function_table[call.function];
  if (f.return_kind == GLS_KIND_VOID || !call.result) return;
  line += " = ";
  if (f.return_kind == GLS_KIND_POINTER && std::strstr(f.return_type, "GLubyte")) {
    // glGetString and friends return text.
    const char* s = *static_cast<const char* const*>(call.result);
    if (s) {
      append_string(line, s);
      return;
    }
  }
  append_scalar(line, f.return_kind, call.result, f.return_group);
}

}  // namespace gls::print
