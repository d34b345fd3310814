// Framebuffer and renderbuffer objects in the state oracles: glIsFramebuffer and
// glIsRenderbuffer of the pool names, every default parameter of the bound and the pool
// framebuffers, the draw and read buffers of the default and the pool framebuffers, the
// storage of the bound and the pool renderbuffers, compared between Mesa and the tracker (values, errors).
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

// The draw and read buffers of framebuffer `name` (0: the default one): Mesa's read with
// it bound in Mesa alone (the bindings restored), against the tracker's kept values.
void compare_buffers_of(const GlsDispatch& gl, const Context& t, GLuint name, std::string& out) {
  const FramebufferBuffers* mine = t.framebuffer_buffers(name);
  if (!mine) {
    out += "framebuffer " + std::to_string(name) + ": tracker keeps no draw/read buffers\n";
    return;
  }
  if (!mine->draw_known || !mine->read_known) return;  // after a glPopAttrib: GL's
  GLint draw_binding = 0, read_binding = 0;
  gl.glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_binding);
  gl.glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_binding);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, name);
  GLint real = 0;
  for (int i = 0; i < t.limits().max_draw_buffers; ++i) {
    gl.glGetIntegerv(GL_DRAW_BUFFER0 + i, &real);
    if (GLenum(real) != mine->draw[i])
      out += "framebuffer " + std::to_string(name) + " GL_DRAW_BUFFER" + std::to_string(i) + ": mesa " +
             name_of(GLenum(real)) + " tracker " + name_of(mine->draw[i]) + "\n";
  }
  gl.glGetIntegerv(GL_READ_BUFFER, &real);
  if (GLenum(real) != mine->read)
    out += "framebuffer " + std::to_string(name) + " GL_READ_BUFFER: mesa " + name_of(GLenum(real)) + " tracker " +
           name_of(mine->read) + "\n";
  gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_binding));
  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_binding));
}

}  // namespace

void reset_window_buffers(const GlsDispatch& gl) {
  gl.glDrawBuffer(GL_FRONT);  // OSMesa's single-buffered visual
  gl.glReadBuffer(GL_FRONT);
}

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
  // Draw and read buffers: the bound framebuffers' through every glGet*v form, then each
  // framebuffer's own. Not those a glPopAttrib restored (Mesa's pop goes through
  // glDrawBuffers/glReadBuffer: the tracker leaves them to GL until set again).
  for (size_t k = 0; k < kFramebufferBufferPnameCount; ++k) {
    const GLenum p = kFramebufferBufferPnames[k].pname;
    GLint probe = 0;
    if (!t.get_integerv(p, &probe)) continue;  // left to GL
    compare_answer<GLint>(gl, t, std::string("glGetIntegerv(") + kFramebufferBufferPnames[k].name + ")", 0x5a5a5a5a,
                          [&](GLint* v) { gl.glGetIntegerv(p, v); }, [&](GLint* v) { return t.get_integerv(p, v); }, out);
    compare_answer<GLfloat>(gl, t, std::string("glGetFloatv(") + kFramebufferBufferPnames[k].name + ")", -7.0f,
                            [&](GLfloat* v) { gl.glGetFloatv(p, v); }, [&](GLfloat* v) { return t.get_floatv(p, v); }, out);
    compare_answer<GLboolean>(gl, t, std::string("glGetBooleanv(") + kFramebufferBufferPnames[k].name + ")", 7,
                              [&](GLboolean* v) { gl.glGetBooleanv(p, v); },
                              [&](GLboolean* v) { return t.get_booleanv(p, v); }, out);
  }
  compare_buffers_of(gl, t, 0, out);
  for (GLuint name : pool_names(pools, "framebuffer")) {
    GLboolean object = GL_FALSE;
    if (name && t.is_framebuffer(name, &object) && object) compare_buffers_of(gl, t, name, out);
  }
  for (GLuint name : pool_names(pools, "renderbuffer")) {
    GLboolean mine = GL_FALSE;
    t.is_renderbuffer(name, &mine);
    if (gl.glIsRenderbuffer(name) != mine)
      out += "glIsRenderbuffer(" + std::to_string(name) + "): mesa " + std::to_string(!mine) + "\n";
    for (size_t k = 0; k < kRenderbufferParameterPnameCount; ++k) {
      const GLenum p = kRenderbufferParameterPnames[k].pname;
      compare_parameter(gl, t, "glGetNamedRenderbufferParameteriv(" + std::to_string(name) + ", " + name_of(p) + ")",
                        [&](GLint* v) { gl.glGetNamedRenderbufferParameteriv(name, p, v); },
                        [&](GLint* v) { return t.get_named_renderbuffer_parameteriv(name, p, v); }, out);
    }
  }
  for (GLenum target : {GLenum(GL_RENDERBUFFER), GLenum(GL_TEXTURE_2D)})
    for (size_t k = 0; k < kRenderbufferParameterPnameCount; ++k) {
      const GLenum p = kRenderbufferParameterPnames[k].pname;
      compare_parameter(gl, t, "glGetRenderbufferParameteriv(" + name_of(target) + ", " + name_of(p) + ")",
                        [&](GLint* v) { gl.glGetRenderbufferParameteriv(target, p, v); },
                        [&](GLint* v) { return t.get_renderbuffer_parameteriv(target, p, v); }, out);
    }
  for (GLenum target : {GLenum(GL_FRAMEBUFFER), GLenum(GL_DRAW_FRAMEBUFFER), GLenum(GL_READ_FRAMEBUFFER),
                        GLenum(GL_TEXTURE_2D)})
    for (size_t k = 0; k < kFramebufferParameterPnameCount; ++k) {
      const GLenum p = kFramebufferParameterPnames[k].pname;
      compare_parameter(gl, t, "glGetFramebufferParameteriv(" + name_of(target) + ", " + name_of(p) + ")",
                        [&](GLint* v) { gl.glGetFramebufferParameteriv(target, p, v); },
                        [&](GLint* v) { return t.get_framebuffer_parameteriv(target, p, v); }, out);
    }
  // The attachments: the object pnames of the points random calls attach to most
  // (StateAttachments.RandomAttachmentSequencesMatchMesa asks every point and pname).
  if (out.empty()) out = compare_framebuffer_attachments(gl, t, pools, false);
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
