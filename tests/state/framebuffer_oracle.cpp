// Framebuffer and renderbuffer objects in the state oracles: glIsFramebuffer and
// glIsRenderbuffer of the pool names, every default parameter of the bound and the pool
// framebuffers, compared between Mesa and the tracker (values, errors).
#include <string>
#include <vector>

#include "state_oracle.h"

namespace gls::state::test {
namespace {

std::string name_of(GLenum e) {
  const char* n = gls_enum_name(e, nullptr);
  return n ? n : std::to_string(e);
}

template <typename Real, typename Mine>
void compare_parameter(const GlsDispatch& gl, const Context& t, const std::string& what, Real real, Mine mine,
                       std::string& out) {
  compare_answer<GLint>(gl, t, what, 0x5a5a5a5a, real, mine, out);
}

std::vector<GLuint> pool_names(const NamePools& pools, const char* pool) {
  std::vector<GLuint> names = {0};
  for (const auto& [key, list] : pools.at(pool)) names.insert(names.end(), list.begin(), list.end());
  return names;
}

}  // namespace

std::string compare_framebuffer_objects(const GlsDispatch& gl, const Context& t, const NamePools& pools) {
  std::string out;
  for (GLuint name : pool_names(pools, "framebuffer")) {
    GLboolean mine = GL_FALSE;
    t.is_framebuffer(name, &mine);
    if (gl.glIsFramebuffer(name) != mine)
      out += "glIsFramebuffer(" + std::to_string(name) + "): mesa " + std::to_string(!mine) + "\n";
    for (size_t k = 0; k < kFramebufferParameterPnameCount; ++k) {
      const GLenum p = kFramebufferParameterPnames[k].pname;
      compare_parameter(gl, t, "glGetNamedFramebufferParameteriv(" + std::to_string(name) + ", " + name_of(p) + ")",
                        [&](GLint* v) { gl.glGetNamedFramebufferParameteriv(name, p, v); },
                        [&](GLint* v) { return t.get_named_framebuffer_parameteriv(name, p, v); }, out);
    }
  }
  for (GLuint name : pool_names(pools, "renderbuffer")) {
    GLboolean mine = GL_FALSE;
    t.is_renderbuffer(name, &mine);
    if (gl.glIsRenderbuffer(name) != mine)
      out += "glIsRenderbuffer(" + std::to_string(name) + "): mesa " + std::to_string(!mine) + "\n";
  }
  for (GLenum target : {GLenum(GL_FRAMEBUFFER), GLenum(GL_DRAW_FRAMEBUFFER), GLenum(GL_READ_FRAMEBUFFER),
                        GLenum(GL_TEXTURE_2D)})
    for (size_t k = 0; k < kFramebufferParameterPnameCount; ++k) {
      const GLenum p = kFramebufferParameterPnames[k].pname;
      compare_parameter(gl, t, "glGetFramebufferParameteriv(" + name_of(target) + ", " + name_of(p) + ")",
                        [&](GLint* v) { gl.glGetFramebufferParameteriv(target, p, v); },
                        [&](GLint* v) { return t.get_framebuffer_parameteriv(target, p, v); }, out);
    }
  return out;
}

bool remake_pool_framebuffers(const GlsDispatch& gl, const GlsDispatch* table, NamePools& pools, std::string& error) {
  std::vector<GLuint>& framebuffers = pools.at("framebuffer").begin()->second;
  std::vector<GLuint>& renderbuffers = pools.at("renderbuffer").begin()->second;
  table->glDeleteFramebuffers(GLsizei(framebuffers.size()), framebuffers.data());
  table->glDeleteRenderbuffers(GLsizei(renderbuffers.size()), renderbuffers.data());
  // New names: no objects until bound, which the tracker need not see.
  gl.glGenFramebuffers(GLsizei(framebuffers.size()), framebuffers.data());
  gl.glGenRenderbuffers(GLsizei(renderbuffers.size()), renderbuffers.data());
  for (GLuint name : framebuffers)
    if (name == 0) error = "glGenFramebuffers made no names";
  for (GLuint name : renderbuffers)
    if (name == 0) error = "glGenRenderbuffers made no names";
  return error.empty();
}

}  // namespace gls::state::test
