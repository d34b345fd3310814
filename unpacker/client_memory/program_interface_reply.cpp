#include "program_interface_reply.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <span>
#include <string>
#include <vector>

namespace gls::client_memory {
namespace {

// Whether GL_VERSION's major.minor ("4.5 (Compatibility Profile) Mesa ...", "OpenGL ES
// 3.2 ...") is at least the given desktop or ES version: the queries of a later version
// would raise an error in the application's context.
bool has_version(const GlsDispatch& gl, int desktop_major, int desktop_minor, int es_major, int es_minor) {
  const char* v = reinterpret_cast<const char*>(gl.glGetString(GL_VERSION));
  if (!v) return false;
  const bool es = std::strncmp(v, "OpenGL ES ", 10) == 0;
  int major = 0, minor = 0;
  if (std::sscanf(es ? v + 10 : v, "%d.%d", &major, &minor) != 2) return false;
  const int want_major = es ? es_major : desktop_major, want_minor = es ? es_minor : desktop_minor;
  return major > want_major || (major == want_major && minor >= want_minor);
}
bool has_uniform_blocks(const GlsDispatch& gl) { return has_version(gl, 3, 1, 3, 0); }
bool has_separate_shader_objects(const GlsDispatch& gl) { return has_version(gl, 4, 1, 3, 1); }
bool has_atomic_counters(const GlsDispatch& gl) { return has_version(gl, 4, 2, 3, 1); }
bool has_transform_feedback(const GlsDispatch& gl) { return has_version(gl, 3, 0, 3, 0); }
bool has_binary_hint(const GlsDispatch& gl) { return has_version(gl, 4, 1, 3, 0); }
// Program interface queries with glGetFragDataIndex: desktop 4.3 (ES 3.1 has the first,
// not the second: EXT_blend_func_extended).
bool has_resource_queries(const GlsDispatch& gl) { return has_version(gl, 4, 3, 99, 0); }

// glGetActiveUniformsiv of every uniform, one call per pname.
void uniform_values(const GlsDispatch& gl, GLuint program, wire::ProgramInterface& p) {
  p.uniform_pnames.assign(std::begin(wire::kUniformPnames), std::end(wire::kUniformPnames));
  if (has_atomic_counters(gl))
    p.uniform_pnames.insert(p.uniform_pnames.end(), std::begin(wire::kAtomicUniformPnames),
                            std::end(wire::kAtomicUniformPnames));
  const GLsizei count = GLsizei(p.uniforms.size());
  std::vector<GLuint> indices(p.uniforms.size());
  for (GLsizei i = 0; i < count; ++i) indices[size_t(i)] = GLuint(i);
  std::vector<GLint> values(p.uniforms.size());
  p.uniform_values.assign(p.uniforms.size(), {});
  for (uint32_t pname : p.uniform_pnames) {
    if (count) gl.glGetActiveUniformsiv(program, count, indices.data(), pname, values.data());
    for (size_t i = 0; i < values.size(); ++i) p.uniform_values[i].push_back(values[i]);
  }
}

// A string query's answer of `length` bytes (NUL included), as GL wrote it.
template <class Get>
std::string string_of(GLint length, Get get) {
  if (length <= 0) return {};
  std::string s(size_t(length), '\0');
  GLsizei written = 0;
  get(length, &written, s.data());
  s.resize(size_t(std::clamp<GLsizei>(written, 0, length)));
  return s;
}

// A shader's glGetShaderiv answers, info log and source.
wire::ProgramInterface read_shader_interface(const GlsDispatch& gl, GLuint shader) {
  wire::ProgramInterface s;
  s.is_shader = true;
  for (uint32_t pname : wire::kShaderPnames) {
    GLint v = 0;
    gl.glGetShaderiv(shader, pname, &v);
    s.parameters.emplace_back(pname, v);
  }
  s.info_log = string_of(*s.parameter(GL_INFO_LOG_LENGTH), [&](GLsizei n, GLsizei* l, GLchar* out) {
    gl.glGetShaderInfoLog(shader, n, l, out);
  });
  s.source = string_of(*s.parameter(GL_SHADER_SOURCE_LENGTH), [&](GLsizei n, GLsizei* l, GLchar* out) {
    gl.glGetShaderSource(shader, n, l, out);
  });
  return s;
}

void program_int(const GlsDispatch& gl, GLuint program, GLenum pname, wire::ProgramInterface& out) {
  GLint v = 0;
  gl.glGetProgramiv(program, pname, &v);
  out.parameters.emplace_back(pname, v);
}

// glGetActiveUniform / glGetActiveAttrib for every index, and the location of each name.
template <class GetActive, class GetLocation>
std::vector<wire::ProgramVariable> variables(GLint count, GLint max_length, GetActive get_active,
                                             GetLocation get_location) {
  std::vector<wire::ProgramVariable> out;
  std::string name(size_t(std::max(max_length, 1)) + 1, '\0');
  for (GLint i = 0; i < count; ++i) {
    wire::ProgramVariable v;
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    get_active(GLuint(i), GLsizei(name.size()), &length, &size, &type, name.data());
    v.size = size, v.type = type;
    v.name.assign(name.data(), size_t(std::clamp<GLsizei>(length, 0, GLsizei(name.size()))));
    v.location = get_location(v.name.c_str());
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<uint32_t> attached_shaders(const GlsDispatch& gl, GLuint program, GLint count) {
  std::vector<GLuint> shaders(size_t(std::max(count, 0)));
  GLsizei written = 0;
  if (count > 0) gl.glGetAttachedShaders(program, count, &written, shaders.data());
  shaders.resize(size_t(std::clamp<GLsizei>(written, 0, count)));
  return {shaders.begin(), shaders.end()};
}

// glGetActiveUniformBlockiv of every block: the scalar pnames the GL has, and each
// block's active uniform indices (as many as its GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS).
void block_values(const GlsDispatch& gl, GLuint program, wire::ProgramInterface& p) {
  p.block_pnames.assign(std::begin(wire::kBlockPnames), std::end(wire::kBlockPnames));
  auto add = [&](const auto& pnames) { p.block_pnames.insert(p.block_pnames.end(), std::begin(pnames), std::end(pnames)); };
  if (has_version(gl, 3, 2, 3, 2)) add(wire::kGeometryBlockPnames);
  if (has_version(gl, 4, 0, 3, 2)) add(wire::kTessellationBlockPnames);
  if (has_version(gl, 4, 3, 3, 1)) add(wire::kComputeBlockPnames);
  GLint max_bindings = 0;
  gl.glGetIntegerv(GL_MAX_UNIFORM_BUFFER_BINDINGS, &max_bindings);
  p.max_uniform_buffer_bindings = uint32_t(std::max(max_bindings, 0));
  for (GLuint b = 0; b < p.uniform_blocks.size(); ++b) {
    std::vector<int32_t> values;
    for (uint32_t pname : p.block_pnames) {
      GLint v = 0;
      gl.glGetActiveUniformBlockiv(program, b, pname, &v);
      values.push_back(v);
    }
    GLint active = 0;
    gl.glGetActiveUniformBlockiv(program, b, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &active);
    std::vector<GLint> indices(size_t(std::max(active, 0)));
    if (active > 0) gl.glGetActiveUniformBlockiv(program, b, GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES, indices.data());
    p.block_values.push_back(std::move(values));
    p.block_uniform_indices.emplace_back(indices.begin(), indices.end());
  }
}

// The active resources of `interface` (glGetProgramInterfaceiv, glGetProgramResourceName)
// with their array size and type (glGetProgramResourceiv).
std::vector<wire::ProgramVariable> resources_of(const GlsDispatch& gl, GLuint program, GLenum interface) {
  GLint count = 0, max_length = 0;
  gl.glGetProgramInterfaceiv(program, interface, GL_ACTIVE_RESOURCES, &count);
  gl.glGetProgramInterfaceiv(program, interface, GL_MAX_NAME_LENGTH, &max_length);
  std::vector<wire::ProgramVariable> out;
  std::string name(size_t(std::max(max_length, 1)) + 1, '\0');
  for (GLint i = 0; i < count; ++i) {
    const GLenum props[] = {GL_ARRAY_SIZE, GL_TYPE};
    GLint values[2] = {0, 0};
    gl.glGetProgramResourceiv(program, interface, GLuint(i), 2, props, 2, nullptr, values);
    GLsizei length = 0;
    gl.glGetProgramResourceName(program, interface, GLuint(i), GLsizei(name.size()), &length, name.data());
    wire::ProgramVariable v;
    v.size = values[0], v.type = uint32_t(values[1]);
    v.name.assign(name.data(), size_t(std::clamp<GLsizei>(length, 0, GLsizei(name.size()))));
    out.push_back(std::move(v));
  }
  return out;
}

// The program outputs with glGetFragDataLocation/Index of each name, and the transform
// feedback varyings as glGetTransformFeedbackVarying writes them (the resources GL has:
// GL_TRANSFORM_FEEDBACK_VARYINGS may count varyings given since the link).
void resources(const GlsDispatch& gl, GLuint program, wire::ProgramInterface& p) {
  p.has_resources = true;
  p.outputs = resources_of(gl, program, GL_PROGRAM_OUTPUT);
  for (wire::ProgramVariable& o : p.outputs) {
    o.location = gl.glGetFragDataLocation(program, o.name.c_str());
    p.output_indices.push_back(gl.glGetFragDataIndex(program, o.name.c_str()));
  }
  p.feedback_varyings = resources_of(gl, program, GL_TRANSFORM_FEEDBACK_VARYING);
  for (GLuint i = 0; i < p.feedback_varyings.size(); ++i) {
    wire::ProgramVariable& v = p.feedback_varyings[i];
    std::string name(v.name.size() + 1, '\0');
    GLsizei length = 0;
    GLsizei size = 0;
    GLenum type = 0;
    gl.glGetTransformFeedbackVarying(program, i, GLsizei(name.size()), &length, &size, &type, name.data());
    v.size = size, v.type = type, v.location = -1;
    v.name.assign(name.data(), size_t(std::clamp<GLsizei>(length, 0, GLsizei(name.size()))));
  }
}

// glGetProgramiv of the stages `stages` names that the GL has (GL_COMPUTE_WORK_GROUP_SIZE
// is three values): GL refuses each for a program without its stage.
void stage_parameters(const GlsDispatch& gl, GLuint program, GLbitfield stages, wire::ProgramInterface& p) {
  p.linked_stages = stages & wire::kShaderStageBits;
  auto add = [&](const auto& pnames, size_t count) {
    for (uint32_t pname : pnames) {
      std::vector<GLint> values(count, 0);
      gl.glGetProgramiv(program, pname, values.data());
      p.stage_parameters.emplace_back(pname, std::vector<int32_t>(values.begin(), values.end()));
    }
  };
  if ((stages & GL_GEOMETRY_SHADER_BIT) && has_version(gl, 3, 2, 3, 2)) {
    add(wire::kGeometryPnames, 1);
    if (has_version(gl, 4, 0, 3, 2)) add(wire::kGeometryInvocationsPnames, 1);
  }
  if ((stages & GL_TESS_CONTROL_SHADER_BIT) && has_version(gl, 4, 0, 3, 2)) add(wire::kTessControlPnames, 1);
  if ((stages & GL_TESS_EVALUATION_SHADER_BIT) && has_version(gl, 4, 0, 3, 2)) add(wire::kTessEvaluationPnames, 1);
  if ((stages & GL_COMPUTE_SHADER_BIT) && has_version(gl, 4, 3, 3, 1)) add(wire::kComputePnames, 3);
}

}  // namespace

wire::ProgramInterface read_program_interface(const GlsDispatch& gl, GLuint program, GLbitfield stages) {
  wire::ProgramInterface p;
  if (program == 0) return p;
  if (gl.glIsShader(program)) return read_shader_interface(gl, program);
  if (!gl.glIsProgram(program)) return p;
  p.is_program = true;
  for (uint32_t pname : wire::kProgramStatusPnames) program_int(gl, program, pname, p);
  if (has_separate_shader_objects(gl))
    for (uint32_t pname : wire::kSeparablePnames) program_int(gl, program, pname, p);
  p.linked = *p.parameter(GL_LINK_STATUS) == GL_TRUE;
  p.info_log = string_of(*p.parameter(GL_INFO_LOG_LENGTH), [&](GLsizei n, GLsizei* l, GLchar* out) {
    gl.glGetProgramInfoLog(program, n, l, out);
  });
  p.attached_shaders = attached_shaders(gl, program, *p.parameter(GL_ATTACHED_SHADERS));
  if (!p.linked) return p;  // the rest of an unlinked program's answers are left to GL
  for (uint32_t pname : wire::kLinkedProgramPnames) program_int(gl, program, pname, p);
  if (has_transform_feedback(gl))
    for (uint32_t pname : wire::kFeedbackPnames) program_int(gl, program, pname, p);
  if (has_binary_hint(gl))
    for (const auto& pnames : {std::span<const uint32_t>(wire::kBinaryHintPnames), std::span<const uint32_t>(wire::kBinaryLengthPnames)})
      for (uint32_t pname : pnames) program_int(gl, program, pname, p);
  stage_parameters(gl, program, stages, p);
  if (has_atomic_counters(gl))
    for (uint32_t pname : wire::kAtomicProgramPnames) program_int(gl, program, pname, p);
  p.attributes = variables(
      *p.parameter(GL_ACTIVE_ATTRIBUTES), *p.parameter(GL_ACTIVE_ATTRIBUTE_MAX_LENGTH),
      [&](GLuint i, GLsizei n, GLsizei* l, GLint* s, GLenum* t, GLchar* name) { gl.glGetActiveAttrib(program, i, n, l, s, t, name); },
      [&](const GLchar* name) { return gl.glGetAttribLocation(program, name); });
  p.uniforms = variables(
      *p.parameter(GL_ACTIVE_UNIFORMS), *p.parameter(GL_ACTIVE_UNIFORM_MAX_LENGTH),
      [&](GLuint i, GLsizei n, GLsizei* l, GLint* s, GLenum* t, GLchar* name) { gl.glGetActiveUniform(program, i, n, l, s, t, name); },
      [&](const GLchar* name) { return gl.glGetUniformLocation(program, name); });
  if (has_uniform_blocks(gl)) {
    for (uint32_t pname : wire::kUniformBlockPnames) program_int(gl, program, pname, p);
    const GLint blocks = *p.parameter(GL_ACTIVE_UNIFORM_BLOCKS);
    std::string name(size_t(std::max(*p.parameter(GL_ACTIVE_UNIFORM_BLOCK_MAX_NAME_LENGTH), 1)) + 1, '\0');
    for (GLint i = 0; i < blocks; ++i) {
      GLsizei length = 0;
      gl.glGetActiveUniformBlockName(program, GLuint(i), GLsizei(name.size()), &length, name.data());
      p.uniform_blocks.emplace_back(name.data(), size_t(std::clamp<GLsizei>(length, 0, GLsizei(name.size()))));
    }
    uniform_values(gl, program, p);
    block_values(gl, program, p);
  }
  if (has_resource_queries(gl)) {
    resources(gl, program, p);
    read_program_resources(gl, program, p);
  }
  return p;
}

void answer_program_interface(const GlsDispatch& gl, GLuint program, GLbitfield stages, GLsizei buf_size,
                              GLsizei* written, void* data) {
  if (!written) return;
  const std::vector<uint8_t> bytes = wire::encode_program_interface(read_program_interface(gl, program, stages));
  // A serialization over the client's limit says so by its size: the client refuses it.
  *written = GLsizei(std::min<size_t>(bytes.size(), size_t(INT32_MAX)));
  if (data && buf_size >= 0 && bytes.size() <= size_t(buf_size)) std::memcpy(data, bytes.data(), bytes.size());
}

}  // namespace gls::client_memory
