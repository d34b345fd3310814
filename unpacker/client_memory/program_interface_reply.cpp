#include "program_interface_reply.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace gls::client_memory {
namespace {

// GL_VERSION's major.minor ("4.5 (Compatibility Profile) Mesa ...", "OpenGL ES 3.2 ...").
bool has_uniform_blocks(const GlsDispatch& gl) {
  const char* v = reinterpret_cast<const char*>(gl.glGetString(GL_VERSION));
  if (!v) return false;
  const bool es = std::strncmp(v, "OpenGL ES ", 10) == 0;
  int major = 0, minor = 0;
  if (std::sscanf(es ? v + 10 : v, "%d.%d", &major, &minor) != 2) return false;
  return es ? major >= 3 : major > 3 || (major == 3 && minor >= 1);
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

}  // namespace

wire::ProgramInterface read_program_interface(const GlsDispatch& gl, GLuint program) {
  wire::ProgramInterface p;
  if (program == 0 || !gl.glIsProgram(program)) return p;
  p.is_program = true;
  for (uint32_t pname : wire::kProgramStatusPnames) program_int(gl, program, pname, p);
  p.linked = *p.parameter(GL_LINK_STATUS) == GL_TRUE;
  const GLint log_length = *p.parameter(GL_INFO_LOG_LENGTH);
  if (log_length > 0) {
    std::string log(size_t(log_length), '\0');
    GLsizei written = 0;
    gl.glGetProgramInfoLog(program, log_length, &written, log.data());
    log.resize(size_t(std::clamp<GLsizei>(written, 0, log_length)));
    p.info_log = std::move(log);
  }
  if (!p.linked) return p;  // the rest of an unlinked program's answers are left to GL
  for (uint32_t pname : wire::kLinkedProgramPnames) program_int(gl, program, pname, p);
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
  }
  return p;
}

void answer_program_interface(const GlsDispatch& gl, GLuint program, GLsizei buf_size, GLsizei* written, void* data) {
  if (!written) return;
  const std::vector<uint8_t> bytes = wire::encode_program_interface(read_program_interface(gl, program));
  // A serialization over the client's limit says so by its size: the client refuses it.
  *written = GLsizei(std::min<size_t>(bytes.size(), size_t(INT32_MAX)));
  if (data && buf_size >= 0 && bytes.size() <= size_t(buf_size)) std::memcpy(data, bytes.data(), bytes.size());
}

}  // namespace gls::client_memory
