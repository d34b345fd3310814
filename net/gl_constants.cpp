#include "glstream/net/gl_constants.h"

#include <cstring>

#include <fmt/format.h>

namespace gls::net {
namespace {

constexpr size_t kComponentBytes = 32;

class Writer {
 public:
  template <class T>
  void put(T v) {
    size_t at = out.size();
    out.resize(at + sizeof v);
    std::memcpy(&out[at], &v, sizeof v);
  }
  void put_string(const std::string& s) {
    put<uint32_t>(static_cast<uint32_t>(s.size()));
    out.insert(out.end(), s.begin(), s.end());
  }
  void align8() { out.resize((out.size() + 7) & ~size_t{7}, 0); }
  std::vector<uint8_t> out;
};

class Reader {
 public:
  explicit Reader(std::span<const uint8_t> b) : bytes(b) {}
  template <class T>
  Result<T> get(const char* what) {
    if (bytes.size() - at < sizeof(T))
      return Error{fmt::format("HelloReply constants: truncated at byte {} ({})", at, what)};
    T v;
    std::memcpy(&v, &bytes[at], sizeof v);
    at += sizeof v;
    return v;
  }
  Result<std::string> get_string(uint32_t index) {
    auto n = get<uint32_t>("string length");
    if (!n) return n.error();
    if (*n > kMaxConstantStringBytes)
      return Error{fmt::format("HelloReply constants: string {} of {} bytes (at most {})", index, *n, kMaxConstantStringBytes)};
    if (bytes.size() - at < *n)
      return Error{fmt::format("HelloReply constants: string {} of {} bytes runs past the record's end", index, *n)};
    std::string s(reinterpret_cast<const char*>(&bytes[at]), *n);
    at += *n;
    return s;
  }
  std::span<const uint8_t> bytes;
  size_t at = 0;
};

}  // namespace

const GlConstantLimit* GlConstants::find(uint32_t pname) const {
  for (const auto& l : limits)
    if (l.pname == pname) return &l;
  return nullptr;
}

std::vector<uint8_t> encode_gl_constants(const GlConstants& c) {
  if (!c.present) return {};
  Writer w;
  std::vector<const std::string*> strings{&c.vendor, &c.renderer, &c.version, &c.shading_language_version,
                                          &c.extensions_string};
  for (const auto& e : c.extensions) strings.push_back(&e);
  // The server produces these from its own GL; bounds are asserted by truncating, so
  // an encoded section always decodes.
  if (strings.size() > kMaxConstantStrings) strings.resize(kMaxConstantStrings);
  size_t limits = std::min<size_t>(c.limits.size(), kMaxConstantLimits);
  w.put<uint32_t>(static_cast<uint32_t>(strings.size()));
  w.put<uint32_t>(static_cast<uint32_t>(limits));
  for (const std::string* s : strings) w.put_string(s->size() > kMaxConstantStringBytes ? s->substr(0, kMaxConstantStringBytes) : *s);
  w.align8();
  for (size_t i = 0; i < limits; ++i) {
    const auto& l = c.limits[i];
    size_t n = std::min<size_t>(l.values.size(), kMaxConstantComponents);
    w.put<uint32_t>(l.pname);
    w.put<uint32_t>(static_cast<uint32_t>(n));
    for (size_t k = 0; k < n; ++k) {
      const auto& v = l.values[k];
      w.put<int64_t>(v.integer64);
      w.put<double>(v.double_value);
      w.put<int32_t>(v.integer);
      w.put<float>(v.float_value);
      w.put<uint32_t>(v.boolean);
      w.put<uint32_t>(0);
    }
  }
  return std::move(w.out);
}

Result<GlConstants> decode_gl_constants(std::span<const uint8_t> bytes) {
  GlConstants c;
  if (bytes.empty()) return c;  // the server sent none
  Reader r(bytes);
  auto strings = r.get<uint32_t>("string count");
  if (!strings) return strings.error();
  auto limits = r.get<uint32_t>("limit count");
  if (!limits) return limits.error();
  if (*strings < 5 || *strings > kMaxConstantStrings)
    return Error{fmt::format("HelloReply constants: {} strings (5 to {} expected)", *strings, kMaxConstantStrings)};
  if (*limits > kMaxConstantLimits)
    return Error{fmt::format("HelloReply constants: {} limits (at most {})", *limits, kMaxConstantLimits)};
  std::string* fixed[] = {&c.vendor, &c.renderer, &c.version, &c.shading_language_version, &c.extensions_string};
  for (uint32_t i = 0; i < *strings; ++i) {
    auto s = r.get_string(i);
    if (!s) return s.error();
    if (i < 5) *fixed[i] = std::move(*s);
    else c.extensions.push_back(std::move(*s));
  }
  size_t padded = (r.at + 7) & ~size_t{7};
  if (padded > bytes.size()) return Error{"HelloReply constants: truncated after the strings"};
  r.at = padded;
  for (uint32_t i = 0; i < *limits; ++i) {
    GlConstantLimit l;
    auto pname = r.get<uint32_t>("limit pname");
    if (!pname) return pname.error();
    auto count = r.get<uint32_t>("limit component count");
    if (!count) return count.error();
    if (*count == 0 || *count > kMaxConstantComponents)
      return Error{fmt::format("HelloReply constants: limit {:#x} with {} components (1 to {})", *pname, *count,
                               kMaxConstantComponents)};
    if ((bytes.size() - r.at) / kComponentBytes < *count)
      return Error{fmt::format("HelloReply constants: limit {:#x} runs past the record's end", *pname)};
    l.pname = *pname;
    for (uint32_t k = 0; k < *count; ++k) {
      GlConstantValue v;
      v.integer64 = *r.get<int64_t>("i64");
      v.double_value = *r.get<double>("f64");
      v.integer = *r.get<int32_t>("i32");
      v.float_value = *r.get<float>("f32");
      uint32_t boolean = *r.get<uint32_t>("boolean");
      uint32_t zero = *r.get<uint32_t>("padding");
      if (boolean > 1 || zero != 0)
        return Error{fmt::format("HelloReply constants: limit {:#x}: boolean {} / padding {} (0 or 1 / 0 expected)", *pname,
                                 boolean, zero)};
      v.boolean = static_cast<uint8_t>(boolean);
      l.values.push_back(v);
    }
    c.limits.push_back(std::move(l));
  }
  if (r.at != bytes.size())
    return Error{fmt::format("HelloReply constants: {} bytes left over after the last limit", bytes.size() - r.at)};
  c.present = true;
  return c;
}

}  // namespace gls::net
