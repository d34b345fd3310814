#include "glstream/program_interface.h"

#include <cstring>

#include <fmt/format.h>

namespace gls::wire {
namespace {

constexpr uint32_t kProgramFlag = 1, kLinkedFlag = 2, kShaderFlag = 4;

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  const size_t at = out.size();
  out.resize(at + 4);
  std::memcpy(&out[at], &v, 4);
}
void put_string(std::vector<uint8_t>& out, const std::string& s) {
  put_u32(out, static_cast<uint32_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}
void put_variables(std::vector<uint8_t>& out, const std::vector<ProgramVariable>& vars) {
  put_u32(out, static_cast<uint32_t>(vars.size()));
  for (const ProgramVariable& v : vars) {
    put_u32(out, static_cast<uint32_t>(v.size));
    put_u32(out, v.type);
    put_u32(out, static_cast<uint32_t>(v.location));
    put_string(out, v.name);
  }
}

// Reads the reply front to back; every read checks the bytes left first, so no count
// or length the server sent can make it read past the reply.
class ReplyReader {
 public:
  explicit ReplyReader(std::span<const uint8_t> b) : bytes_(b) {}
  Result<uint32_t> u32(const char* what) {
    if (bytes_.size() - at_ < 4)
      return Error{fmt::format("glsGetProgramInterface reply: truncated at byte {} of {} ({})", at_, bytes_.size(), what)};
    uint32_t v;
    std::memcpy(&v, &bytes_[at_], 4);
    at_ += 4;
    return v;
  }
  Result<std::string> string(const char* what) {
    auto n = u32(what);
    if (!n) return n.error();
    if (*n > bytes_.size() - at_)
      return Error{fmt::format("glsGetProgramInterface reply: {} of {} bytes at byte {} runs past the reply's {} bytes",
                               what, *n, at_, bytes_.size())};
    std::string s(reinterpret_cast<const char*>(&bytes_[at_]), *n);
    at_ += *n;
    return s;
  }
  // A count of items of at least `min_item_bytes` each: one the bytes left cannot hold
  // is refused before anything is allocated for it.
  Result<uint32_t> count(const char* what, size_t min_item_bytes) {
    auto n = u32(what);
    if (!n) return n;
    if (uint64_t(*n) * min_item_bytes > bytes_.size() - at_)
      return Error{fmt::format("glsGetProgramInterface reply: {} {} cannot fit in the {} bytes left", *n, what,
                               bytes_.size() - at_)};
    return n;
  }
  Result<std::vector<ProgramVariable>> variables(const char* what) {
    auto n = count(what, 16);
    if (!n) return n.error();
    std::vector<ProgramVariable> vars(*n);
    for (ProgramVariable& v : vars) {
      auto size = u32("variable size"), type = size ? u32("variable type") : size,
           location = type ? u32("variable location") : type;
      if (!location) return location.error();
      auto name = string("variable name");
      if (!name) return name.error();
      v.size = static_cast<int32_t>(*size), v.type = *type, v.location = static_cast<int32_t>(*location);
      v.name = std::move(*name);
    }
    return vars;
  }
  size_t left() const { return bytes_.size() - at_; }

 private:
  std::span<const uint8_t> bytes_;
  size_t at_ = 0;
};

}  // namespace

const int32_t* ProgramInterface::parameter(uint32_t pname) const {
  for (const auto& [p, v] : parameters)
    if (p == pname) return &v;
  return nullptr;
}

std::vector<uint8_t> encode_program_interface(const ProgramInterface& p) {
  std::vector<uint8_t> out;
  put_u32(out, kProgramInterfaceVersion);
  put_u32(out, (p.is_program ? kProgramFlag : 0) | (p.linked ? kLinkedFlag : 0) | (p.is_shader ? kShaderFlag : 0));
  put_u32(out, static_cast<uint32_t>(p.parameters.size()));
  for (const auto& [pname, value] : p.parameters) {
    put_u32(out, pname);
    put_u32(out, static_cast<uint32_t>(value));
  }
  put_string(out, p.info_log);
  put_variables(out, p.attributes);
  put_variables(out, p.uniforms);
  put_u32(out, static_cast<uint32_t>(p.uniform_blocks.size()));
  for (const std::string& b : p.uniform_blocks) put_string(out, b);
  put_string(out, p.source);
  put_u32(out, static_cast<uint32_t>(p.uniform_pnames.size()));
  for (uint32_t pname : p.uniform_pnames) put_u32(out, pname);
  for (const std::vector<int32_t>& values : p.uniform_values)
    for (int32_t v : values) put_u32(out, static_cast<uint32_t>(v));
  return out;
}

Result<ProgramInterface> decode_program_interface(std::span<const uint8_t> bytes) {
  if (bytes.size() > kMaxProgramInterfaceBytes)
    return Error{fmt::format("glsGetProgramInterface reply: {} bytes (at most {})", bytes.size(), kMaxProgramInterfaceBytes)};
  ReplyReader r(bytes);
  ProgramInterface p;
  auto version = r.u32("version");
  if (!version) return version.error();
  if (*version != kProgramInterfaceVersion)
    return Error{fmt::format("glsGetProgramInterface reply: version {} (this client reads {})", *version,
                             kProgramInterfaceVersion)};
  auto flags = r.u32("flags");
  if (!flags) return flags.error();
  if (*flags & ~(kProgramFlag | kLinkedFlag | kShaderFlag))
    return Error{fmt::format("glsGetProgramInterface reply: unknown flags {:#x}", *flags)};
  p.is_program = *flags & kProgramFlag;
  p.linked = *flags & kLinkedFlag;
  p.is_shader = *flags & kShaderFlag;
  auto parameters = r.count("parameters", 8);
  if (!parameters) return parameters.error();
  for (uint32_t k = 0; k < *parameters; ++k) {
    auto pname = r.u32("parameter name"), value = pname ? r.u32("parameter value") : pname;
    if (!value) return value.error();
    p.parameters.emplace_back(*pname, static_cast<int32_t>(*value));
  }
  auto log = r.string("info log");
  if (!log) return log.error();
  p.info_log = std::move(*log);
  auto attributes = r.variables("attributes");
  if (!attributes) return attributes.error();
  p.attributes = std::move(*attributes);
  auto uniforms = r.variables("uniforms");
  if (!uniforms) return uniforms.error();
  p.uniforms = std::move(*uniforms);
  auto blocks = r.count("uniform blocks", 4);
  if (!blocks) return blocks.error();
  for (uint32_t k = 0; k < *blocks; ++k) {
    auto name = r.string("uniform block name");
    if (!name) return name.error();
    p.uniform_blocks.push_back(std::move(*name));
  }
  auto source = r.string("shader source");
  if (!source) return source.error();
  p.source = std::move(*source);
  auto uniform_pnames = r.count("uniform pnames", 4);
  if (!uniform_pnames) return uniform_pnames.error();
  for (uint32_t k = 0; k < *uniform_pnames; ++k) {
    auto pname = r.u32("uniform pname");
    if (!pname) return pname.error();
    p.uniform_pnames.push_back(*pname);
  }
  // One value per pname and uniform: checked whole before anything is allocated.
  if (!p.uniform_pnames.empty() &&
      uint64_t(p.uniform_pnames.size()) * p.uniforms.size() * 4 != r.left())
    return Error{fmt::format("glsGetProgramInterface reply: {} bytes of uniform values for {} uniforms of {} pnames "
                             "(not one value each)",
                             r.left(), p.uniforms.size(), p.uniform_pnames.size())};
  if (!p.uniform_pnames.empty()) p.uniform_values.assign(p.uniforms.size(), {});
  for (std::vector<int32_t>& values : p.uniform_values)
    for (size_t k = 0; k < p.uniform_pnames.size(); ++k) {
      auto v = r.u32("uniform value");
      if (!v) return v.error();
      values.push_back(static_cast<int32_t>(*v));
    }
  if (r.left() != 0)
    return Error{fmt::format("glsGetProgramInterface reply: {} bytes after the uniform values", r.left())};
  if (p.is_program && p.is_shader)
    return Error{"glsGetProgramInterface reply: a name that is both a program and a shader"};
  const bool has_variables = !p.attributes.empty() || !p.uniforms.empty() || !p.uniform_blocks.empty();
  if (!p.is_program && (p.linked || has_variables || (!p.is_shader && (!p.parameters.empty() || !p.info_log.empty()))))
    return Error{"glsGetProgramInterface reply: an interface for a name that is not a program"};
  if (!p.is_shader && !p.source.empty())
    return Error{"glsGetProgramInterface reply: a shader source for a name that is not a shader"};
  if (!p.linked && !p.uniform_pnames.empty())
    return Error{"glsGetProgramInterface reply: uniform values for a program that is not linked"};
  return p;
}

}  // namespace gls::wire
