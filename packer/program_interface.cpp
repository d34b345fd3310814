#include "glstream/program_interface.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include <fmt/format.h>

namespace gls::wire {
namespace {

constexpr uint32_t kProgramFlag = 1, kLinkedFlag = 2, kShaderFlag = 4, kResourcesFlag = 8;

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

// `n` u32s, their bytes checked before anything is allocated.
template <class T>
Result<std::vector<T>> words(ReplyReader& r, size_t n, const char* what) {
  if (uint64_t(n) * 4 > r.left())
    return Error{fmt::format("glsGetProgramInterface reply: {} {} cannot fit in the {} bytes left", n, what, r.left())};
  std::vector<T> out(n);
  for (T& v : out) {
    auto w = r.u32(what);
    if (!w) return w.error();
    v = static_cast<T>(*w);
  }
  return out;
}
template <class T>
Result<std::vector<T>> counted_words(ReplyReader& r, const char* what) {
  auto n = r.count(what, 4);
  if (!n) return n.error();
  return words<T>(r, *n, what);
}

// A count of (u32 pname, i32 value) pairs, then the pairs.
Result<std::vector<std::pair<uint32_t, int32_t>>> pairs(ReplyReader& r, const char* what) {
  auto n = r.count(what, 8);
  if (!n) return n.error();
  std::vector<std::pair<uint32_t, int32_t>> out;
  for (uint32_t k = 0; k < *n; ++k) {
    auto pname = r.u32(what), value = pname ? r.u32(what) : pname;
    if (!value) return value.error();
    out.emplace_back(*pname, static_cast<int32_t>(*value));
  }
  return out;
}

// The fields version 3 appends: attached shaders, uniform block values, resources.
Result<bool> read_version_3(ReplyReader& r, ProgramInterface& p) {
  auto attached = counted_words<uint32_t>(r, "attached shaders");
  if (!attached) return attached.error();
  p.attached_shaders = std::move(*attached);
  auto block_pnames = counted_words<uint32_t>(r, "uniform block pnames");
  if (!block_pnames) return block_pnames.error();
  p.block_pnames = std::move(*block_pnames);
  if (!p.block_pnames.empty()) {
    auto max_bindings = r.u32("GL_MAX_UNIFORM_BUFFER_BINDINGS");
    if (!max_bindings) return max_bindings.error();
    p.max_uniform_buffer_bindings = *max_bindings;
    // Each block's values and index count: checked whole before anything is allocated.
    if (uint64_t(p.block_pnames.size() + 1) * p.uniform_blocks.size() * 4 > r.left())
      return Error{fmt::format("glsGetProgramInterface reply: {} bytes left for the values of {} uniform blocks of {} "
                               "pnames",
                               r.left(), p.uniform_blocks.size(), p.block_pnames.size())};
    const auto active = std::find(p.block_pnames.begin(), p.block_pnames.end(), GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS);
    for (size_t b = 0; b < p.uniform_blocks.size(); ++b) {
      auto values = words<int32_t>(r, p.block_pnames.size(), "uniform block value");
      if (!values) return values.error();
      auto indices = counted_words<uint32_t>(r, "uniform block uniform indices");
      if (!indices) return indices.error();
      for (uint32_t i : *indices)
        if (i >= p.uniforms.size())
          return Error{fmt::format("glsGetProgramInterface reply: uniform block {} lists uniform {} of {}", b, i,
                                   p.uniforms.size())};
      if (active != p.block_pnames.end() &&
          uint64_t(uint32_t((*values)[size_t(active - p.block_pnames.begin())])) != indices->size())
        return Error{fmt::format("glsGetProgramInterface reply: uniform block {} has {} active uniforms but {} indices",
                                 b, (*values)[size_t(active - p.block_pnames.begin())], indices->size())};
      p.block_values.push_back(std::move(*values));
      p.block_uniform_indices.push_back(std::move(*indices));
    }
  }
  if (p.has_resources) {
    auto outputs = r.variables("program outputs");
    if (!outputs) return outputs.error();
    p.outputs = std::move(*outputs);
    auto indices = words<int32_t>(r, p.outputs.size(), "fragment data indices");
    if (!indices) return indices.error();
    p.output_indices = std::move(*indices);
    auto varyings = r.variables("transform feedback varyings");
    if (!varyings) return varyings.error();
    p.feedback_varyings = std::move(*varyings);
  }
  return true;
}

// The fields version 4 appends: linked stages, stage parameters, resource tables.
Result<bool> read_version_4(ReplyReader& r, ProgramInterface& p) {
  auto stages = r.u32("linked stages");
  if (!stages) return stages.error();
  if (*stages & ~kShaderStageBits)
    return Error{fmt::format("glsGetProgramInterface reply: unknown linked stages {:#x}", *stages)};
  p.linked_stages = *stages;
  auto parameters = r.count("stage parameters", 8);
  if (!parameters) return parameters.error();
  for (uint32_t k = 0; k < *parameters; ++k) {
    auto pname = r.u32("stage parameter name");
    if (!pname) return pname.error();
    auto values = counted_words<int32_t>(r, "stage parameter values");
    if (!values) return values.error();
    p.stage_parameters.emplace_back(*pname, std::move(*values));
  }
  if (!p.has_resources) return true;
  // An interface is at least its enum and three counts; a resource its name's length.
  auto interfaces = r.count("program interfaces", 16);
  if (!interfaces) return interfaces.error();
  for (uint32_t k = 0; k < *interfaces; ++k) {
    ProgramInterface::Interface in;
    auto which = r.u32("program interface");
    if (!which) return which.error();
    in.interface = *which;
    for (const ProgramInterface::Interface& seen : p.interfaces)
      if (seen.interface == in.interface)
        return Error{fmt::format("glsGetProgramInterface reply: program interface {:#x} listed twice", in.interface)};
    auto pnames = pairs(r, "program interface pnames");
    if (!pnames) return pnames.error();
    in.parameters = std::move(*pnames);
    auto properties = counted_words<uint32_t>(r, "resource properties");
    if (!properties) return properties.error();
    in.properties = std::move(*properties);
    // Each resource: a name length and one value count per property, at least.
    const uint64_t min_resource_bytes = 4 + uint64_t(in.properties.size()) * 4;
    auto resources = r.count("program resources", size_t(min_resource_bytes));
    if (!resources) return resources.error();
    in.resources.resize(*resources);
    for (ProgramInterface::Resource& res : in.resources) {
      auto name = r.string("program resource name");
      if (!name) return name.error();
      res.name = std::move(*name);
      for (size_t i = 0; i < in.properties.size(); ++i) {
        auto values = counted_words<int32_t>(r, "program resource values");
        if (!values) return values.error();
        res.values.push_back(std::move(*values));
      }
    }
    for (const auto& [pname, value] : in.parameters)
      if (pname == GL_ACTIVE_RESOURCES && uint64_t(uint32_t(value)) != in.resources.size())
        return Error{fmt::format("glsGetProgramInterface reply: program interface {:#x} counts {} resources but lists {}",
                                 in.interface, value, in.resources.size())};
    p.interfaces.push_back(std::move(in));
  }
  return true;
}

}  // namespace

uint32_t stage_of_program_pname(uint32_t pname) {
  switch (pname) {
    case GL_GEOMETRY_VERTICES_OUT: case GL_GEOMETRY_INPUT_TYPE: case GL_GEOMETRY_OUTPUT_TYPE:
    case GL_GEOMETRY_SHADER_INVOCATIONS:
      return GL_GEOMETRY_SHADER_BIT;
    case GL_TESS_CONTROL_OUTPUT_VERTICES:
      return GL_TESS_CONTROL_SHADER_BIT;
    case GL_TESS_GEN_MODE: case GL_TESS_GEN_SPACING: case GL_TESS_GEN_VERTEX_ORDER: case GL_TESS_GEN_POINT_MODE:
      return GL_TESS_EVALUATION_SHADER_BIT;
    case GL_COMPUTE_WORK_GROUP_SIZE:
      return GL_COMPUTE_SHADER_BIT;
    default:
      return 0;
  }
}

const std::vector<int32_t>* ProgramInterface::stage_parameter(uint32_t pname) const {
  for (const auto& [p, values] : stage_parameters)
    if (p == pname) return &values;
  return nullptr;
}
const ProgramInterface::Interface* ProgramInterface::resource_interface(uint32_t which) const {
  for (const Interface& in : interfaces)
    if (in.interface == which) return &in;
  return nullptr;
}

const int32_t* ProgramInterface::parameter(uint32_t pname) const {
  for (const auto& [p, v] : parameters)
    if (p == pname) return &v;
  return nullptr;
}
const int32_t* ProgramInterface::block_value(uint32_t block, uint32_t pname) const {
  const auto column = std::find(block_pnames.begin(), block_pnames.end(), pname);
  if (block >= block_values.size() || column == block_pnames.end()) return nullptr;
  return &block_values[block][size_t(column - block_pnames.begin())];
}
int32_t* ProgramInterface::block_value(uint32_t block, uint32_t pname) {
  return const_cast<int32_t*>(std::as_const(*this).block_value(block, pname));
}

std::vector<uint8_t> encode_program_interface(const ProgramInterface& p) {
  std::vector<uint8_t> out;
  put_u32(out, kProgramInterfaceVersion);
  put_u32(out, (p.is_program ? kProgramFlag : 0) | (p.linked ? kLinkedFlag : 0) | (p.is_shader ? kShaderFlag : 0) |
                   (p.has_resources ? kResourcesFlag : 0));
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
  put_u32(out, static_cast<uint32_t>(p.attached_shaders.size()));
  for (uint32_t s : p.attached_shaders) put_u32(out, s);
  put_u32(out, static_cast<uint32_t>(p.block_pnames.size()));
  for (uint32_t pname : p.block_pnames) put_u32(out, pname);
  if (!p.block_pnames.empty()) {
    put_u32(out, p.max_uniform_buffer_bindings);
    for (size_t b = 0; b < p.block_values.size(); ++b) {
      for (int32_t v : p.block_values[b]) put_u32(out, static_cast<uint32_t>(v));
      const std::vector<uint32_t> none;
      const std::vector<uint32_t>& indices = b < p.block_uniform_indices.size() ? p.block_uniform_indices[b] : none;
      put_u32(out, static_cast<uint32_t>(indices.size()));
      for (uint32_t i : indices) put_u32(out, i);
    }
  }
  if (p.has_resources) {
    put_variables(out, p.outputs);
    for (int32_t index : p.output_indices) put_u32(out, static_cast<uint32_t>(index));
    put_variables(out, p.feedback_varyings);
  }
  put_u32(out, p.linked_stages);
  put_u32(out, static_cast<uint32_t>(p.stage_parameters.size()));
  for (const auto& [pname, values] : p.stage_parameters) {
    put_u32(out, pname);
    put_u32(out, static_cast<uint32_t>(values.size()));
    for (int32_t v : values) put_u32(out, static_cast<uint32_t>(v));
  }
  if (p.has_resources) {
    put_u32(out, static_cast<uint32_t>(p.interfaces.size()));
    for (const ProgramInterface::Interface& in : p.interfaces) {
      put_u32(out, in.interface);
      put_u32(out, static_cast<uint32_t>(in.parameters.size()));
      for (const auto& [pname, value] : in.parameters) {
        put_u32(out, pname);
        put_u32(out, static_cast<uint32_t>(value));
      }
      put_u32(out, static_cast<uint32_t>(in.properties.size()));
      for (uint32_t prop : in.properties) put_u32(out, prop);
      put_u32(out, static_cast<uint32_t>(in.resources.size()));
      for (const ProgramInterface::Resource& res : in.resources) {
        put_string(out, res.name);
        for (size_t i = 0; i < in.properties.size(); ++i) {
          const std::vector<int32_t> none;
          const std::vector<int32_t>& values = i < res.values.size() ? res.values[i] : none;
          put_u32(out, static_cast<uint32_t>(values.size()));
          for (int32_t v : values) put_u32(out, static_cast<uint32_t>(v));
        }
      }
    }
  }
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
  if (*flags & ~(kProgramFlag | kLinkedFlag | kShaderFlag | kResourcesFlag))
    return Error{fmt::format("glsGetProgramInterface reply: unknown flags {:#x}", *flags)};
  p.is_program = *flags & kProgramFlag;
  p.linked = *flags & kLinkedFlag;
  p.is_shader = *flags & kShaderFlag;
  p.has_resources = *flags & kResourcesFlag;
  auto parameters = pairs(r, "parameters");
  if (!parameters) return parameters.error();
  p.parameters = std::move(*parameters);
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
      uint64_t(p.uniform_pnames.size()) * p.uniforms.size() * 4 > r.left())
    return Error{fmt::format("glsGetProgramInterface reply: {} bytes left for the uniform values of {} uniforms of {} "
                             "pnames (fewer than one value each)",
                             r.left(), p.uniforms.size(), p.uniform_pnames.size())};
  if (!p.uniform_pnames.empty()) p.uniform_values.assign(p.uniforms.size(), {});
  for (std::vector<int32_t>& values : p.uniform_values)
    for (size_t k = 0; k < p.uniform_pnames.size(); ++k) {
      auto v = r.u32("uniform value");
      if (!v) return v.error();
      values.push_back(static_cast<int32_t>(*v));
    }
  if (auto tail = read_version_3(r, p); !tail) return tail.error();
  if (auto tail = read_version_4(r, p); !tail) return tail.error();
  if (r.left() != 0)
    return Error{fmt::format("glsGetProgramInterface reply: {} bytes after the program resources", r.left())};
  if (p.is_program && p.is_shader)
    return Error{"glsGetProgramInterface reply: a name that is both a program and a shader"};
  const bool has_variables = !p.attributes.empty() || !p.uniforms.empty() || !p.uniform_blocks.empty();
  if (!p.is_program && (p.linked || has_variables || (!p.is_shader && (!p.parameters.empty() || !p.info_log.empty()))))
    return Error{"glsGetProgramInterface reply: an interface for a name that is not a program"};
  if (!p.is_shader && !p.source.empty())
    return Error{"glsGetProgramInterface reply: a shader source for a name that is not a shader"};
  if (!p.linked && !p.uniform_pnames.empty())
    return Error{"glsGetProgramInterface reply: uniform values for a program that is not linked"};
  if (!p.is_program && !p.attached_shaders.empty())
    return Error{"glsGetProgramInterface reply: attached shaders of a name that is not a program"};
  if (!p.linked && (!p.block_pnames.empty() || p.has_resources))
    return Error{"glsGetProgramInterface reply: uniform block values or resources of a program that is not linked"};
  if (!p.linked && (p.linked_stages || !p.stage_parameters.empty()))
    return Error{"glsGetProgramInterface reply: linked stages or their parameters of a program that is not linked"};
  return p;
}

}  // namespace gls::wire
