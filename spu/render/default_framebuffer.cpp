// See default_framebuffer.h. Every wrapper first asks the real GL what is bound, so the
// mapping stays right however the app got there (glBindFramebuffer, MakeCurrent, DSA).
// Not covered: attaching images to framebuffer 0 (glFramebufferTexture* with our FBO
// bound succeeds instead of failing), glIsFramebuffer on our ids, stereo and multisampled
// default framebuffers.
#include "default_framebuffer.h"

namespace gls::render::default_framebuffer {
namespace {

GlsDispatch g_real;
thread_local FramebufferTarget* t_draw = nullptr;
thread_local FramebufferTarget* t_read = nullptr;

GLuint bound(GLenum pname) {
  GLint value = 0;
  g_real.glGetIntegerv(pname, &value);
  return GLuint(value);
}
bool default_draw_bound() { return t_draw && bound(GL_DRAW_FRAMEBUFFER_BINDING) == t_draw->fbo; }
bool default_read_bound() { return t_read && bound(GL_READ_FRAMEBUFFER_BINDING) == t_read->fbo; }
bool default_bound(GLenum target) {
  return target == GL_READ_FRAMEBUFFER ? default_read_bound() : default_draw_bound();
}
bool ours(GLuint fbo) {
  return fbo && ((t_draw && fbo == t_draw->fbo) || (t_read && fbo == t_read->fbo));
}

// Window-system colour buffer names -> our single colour attachment.
GLenum map_buffer(GLenum mode) {
  switch (mode) {
    case GL_BACK:
    case GL_FRONT:
    case GL_LEFT:
    case GL_FRONT_AND_BACK:
    case GL_BACK_LEFT:
    case GL_FRONT_LEFT: return GL_COLOR_ATTACHMENT0;
    default: return mode;  // GL_NONE passes; stereo names fail as on a mono window
  }
}
// GL_COLOR/GL_DEPTH/GL_STENCIL (invalidate) and buffer names (attachment queries).
GLenum map_attachment(GLenum attachment) {
  switch (attachment) {
    case GL_COLOR: return GL_COLOR_ATTACHMENT0;
    case GL_DEPTH: return GL_DEPTH_ATTACHMENT;
    case GL_STENCIL: return GL_STENCIL_ATTACHMENT;
    default: return map_buffer(attachment);
  }
}
GLuint map_fbo(GLuint fbo, FramebufferTarget* target) { return fbo == 0 && target ? target->fbo : fbo; }

void GLAPIENTRY bind_framebuffer_with(gls_pfn_glBindFramebuffer bind, GLenum target, GLuint fbo) {
  if (fbo != 0 || !t_draw) return bind(target, fbo);
  if (target == GL_FRAMEBUFFER && t_read && t_read != t_draw) {
    bind(GL_DRAW_FRAMEBUFFER, t_draw->fbo);
    bind(GL_READ_FRAMEBUFFER, t_read->fbo);
  } else {
    bind(target, target == GL_READ_FRAMEBUFFER && t_read ? t_read->fbo : t_draw->fbo);
  }
}
void GLAPIENTRY bind_framebuffer(GLenum target, GLuint fbo) {
  bind_framebuffer_with(g_real.glBindFramebuffer, target, fbo);
}
void GLAPIENTRY bind_framebuffer_ext(GLenum target, GLuint fbo) {
  bind_framebuffer_with(g_real.glBindFramebufferEXT, target, fbo);
}
void GLAPIENTRY delete_framebuffers(GLsizei n, const GLuint* ids) {
  GLuint kept[64];
  GLsizei count = 0;
  for (GLsizei i = 0; i < n; ++i) {
    if (ours(ids[i])) continue;  // the app cannot delete the window
    if (count == 64) {
      g_real.glDeleteFramebuffers(count, kept);
      count = 0;
    }
    kept[count++] = ids[i];
  }
  if (count) g_real.glDeleteFramebuffers(count, kept);
}

void GLAPIENTRY draw_buffer(GLenum mode) {
  if (!default_draw_bound()) return g_real.glDrawBuffer(mode);
  t_draw->app_draw_buffer = mode;
  g_real.glDrawBuffer(map_buffer(mode));
}
void draw_buffers_on(GLuint fbo, bool named, GLsizei n, const GLenum* bufs) {
  GLenum mapped[16];
  if (n < 0 || n > 16) {  // let GL raise the error
    return named ? g_real.glNamedFramebufferDrawBuffers(fbo, n, bufs) : g_real.glDrawBuffers(n, bufs);
  }
  for (GLsizei i = 0; i < n; ++i) mapped[i] = map_buffer(bufs[i]);
  if (n > 0) t_draw->app_draw_buffer = bufs[0];
  named ? g_real.glNamedFramebufferDrawBuffers(fbo, n, mapped) : g_real.glDrawBuffers(n, mapped);
}
void GLAPIENTRY draw_buffers(GLsizei n, const GLenum* bufs) {
  if (!default_draw_bound()) return g_real.glDrawBuffers(n, bufs);
  draw_buffers_on(0, false, n, bufs);
}
void GLAPIENTRY read_buffer(GLenum mode) {
  if (!default_read_bound()) return g_real.glReadBuffer(mode);
  t_read->app_read_buffer = mode;
  g_real.glReadBuffer(map_buffer(mode));
}
void GLAPIENTRY named_draw_buffer(GLuint fbo, GLenum mode) {
  if (fbo != 0 || !t_draw) return g_real.glNamedFramebufferDrawBuffer(fbo, mode);
  t_draw->app_draw_buffer = mode;
  g_real.glNamedFramebufferDrawBuffer(t_draw->fbo, map_buffer(mode));
}
void GLAPIENTRY named_draw_buffers(GLuint fbo, GLsizei n, const GLenum* bufs) {
  if (fbo != 0 || !t_draw) return g_real.glNamedFramebufferDrawBuffers(fbo, n, bufs);
  draw_buffers_on(t_draw->fbo, true, n, bufs);
}
void GLAPIENTRY named_read_buffer(GLuint fbo, GLenum mode) {
  if (fbo != 0 || !t_read) return g_real.glNamedFramebufferReadBuffer(fbo, mode);
  t_read->app_read_buffer = mode;
  g_real.glNamedFramebufferReadBuffer(t_read->fbo, map_buffer(mode));
}

// glGet*: translate our ids back to 0 and report the app's own buffer choices.
template <typename T>
void fix_get(GLenum pname, T* data) {
  if (!data || !t_draw) return;
  switch (pname) {
    case GL_DRAW_FRAMEBUFFER_BINDING:
    case GL_READ_FRAMEBUFFER_BINDING:
      if (ours(GLuint(data[0]))) data[0] = T(0);
      break;
    case GL_DRAW_BUFFER:
    case GL_DRAW_BUFFER0:
      if (default_draw_bound()) data[0] = T(t_draw->app_draw_buffer);
      break;
    case GL_READ_BUFFER:
      if (default_read_bound()) data[0] = T(t_read->app_read_buffer);
      break;
    case GL_DOUBLEBUFFER:
      data[0] = T(t_draw->doublebuffer ? 1 : 0);
      break;
  }
}
// Booleans: the real value of a binding is "non-zero", so compute from the integer.
void GLAPIENTRY get_booleanv(GLenum pname, GLboolean* data) {
  g_real.glGetBooleanv(pname, data);
  if (!data || !t_draw) return;
  switch (pname) {
    case GL_DRAW_FRAMEBUFFER_BINDING:
    case GL_READ_FRAMEBUFFER_BINDING:
    case GL_DRAW_BUFFER:
    case GL_DRAW_BUFFER0:
    case GL_READ_BUFFER:
    case GL_DOUBLEBUFFER: {
      GLint value = 0;
      g_real.glGetIntegerv(pname, &value);
      fix_get(pname, &value);
      data[0] = value ? GL_TRUE : GL_FALSE;
    }
  }
}
void GLAPIENTRY get_integerv(GLenum p, GLint* d) { g_real.glGetIntegerv(p, d); fix_get(p, d); }
void GLAPIENTRY get_integer64v(GLenum p, GLint64* d) { g_real.glGetInteger64v(p, d); fix_get(p, d); }
void GLAPIENTRY get_floatv(GLenum p, GLfloat* d) { g_real.glGetFloatv(p, d); fix_get(p, d); }
void GLAPIENTRY get_doublev(GLenum p, GLdouble* d) { g_real.glGetDoublev(p, d); fix_get(p, d); }

void GLAPIENTRY get_attachment_parameteriv(GLenum target, GLenum attachment, GLenum pname, GLint* params) {
  if (!default_bound(target))
    return g_real.glGetFramebufferAttachmentParameteriv(target, attachment, pname, params);
  g_real.glGetFramebufferAttachmentParameteriv(target, map_attachment(attachment), pname, params);
  if (!params) return;
  if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE && params[0] == GLint(GL_RENDERBUFFER))
    params[0] = GL_FRAMEBUFFER_DEFAULT;
  if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) params[0] = 0;
}

void map_attachments(GLsizei n, const GLenum* in, GLenum* out) {
  for (GLsizei i = 0; i < n; ++i) out[i] = map_attachment(in[i]);
}
void GLAPIENTRY invalidate_framebuffer(GLenum target, GLsizei n, const GLenum* attachments) {
  if (n < 0 || n > 16 || !default_bound(target))
    return g_real.glInvalidateFramebuffer(target, n, attachments);
  GLenum mapped[16];
  map_attachments(n, attachments, mapped);
  g_real.glInvalidateFramebuffer(target, n, mapped);
}
void GLAPIENTRY invalidate_sub_framebuffer(GLenum target, GLsizei n, const GLenum* attachments,
                                           GLint x, GLint y, GLsizei w, GLsizei h) {
  if (n < 0 || n > 16 || !default_bound(target))
    return g_real.glInvalidateSubFramebuffer(target, n, attachments, x, y, w, h);
  GLenum mapped[16];
  map_attachments(n, attachments, mapped);
  g_real.glInvalidateSubFramebuffer(target, n, mapped, x, y, w, h);
}
void GLAPIENTRY invalidate_named_data(GLuint fbo, GLsizei n, const GLenum* attachments) {
  if (n < 0 || n > 16 || fbo != 0 || !t_draw)
    return g_real.glInvalidateNamedFramebufferData(fbo, n, attachments);
  GLenum mapped[16];
  map_attachments(n, attachments, mapped);
  g_real.glInvalidateNamedFramebufferData(t_draw->fbo, n, mapped);
}
void GLAPIENTRY invalidate_named_sub_data(GLuint fbo, GLsizei n, const GLenum* attachments,
                                          GLint x, GLint y, GLsizei w, GLsizei h) {
  if (n < 0 || n > 16 || fbo != 0 || !t_draw)
    return g_real.glInvalidateNamedFramebufferSubData(fbo, n, attachments, x, y, w, h);
  GLenum mapped[16];
  map_attachments(n, attachments, mapped);
  g_real.glInvalidateNamedFramebufferSubData(t_draw->fbo, n, mapped, x, y, w, h);
}

GLenum GLAPIENTRY check_named_status(GLuint fbo, GLenum target) {
  return g_real.glCheckNamedFramebufferStatus(map_fbo(fbo, target == GL_READ_FRAMEBUFFER ? t_read : t_draw), target);
}
void GLAPIENTRY blit_named(GLuint read, GLuint draw, GLint sx0, GLint sy0, GLint sx1, GLint sy1,
                           GLint dx0, GLint dy0, GLint dx1, GLint dy1, GLbitfield mask, GLenum filter) {
  g_real.glBlitNamedFramebuffer(map_fbo(read, t_read), map_fbo(draw, t_draw), sx0, sy0, sx1, sy1,
                                dx0, dy0, dx1, dy1, mask, filter);
}
void GLAPIENTRY clear_named_iv(GLuint fbo, GLenum buffer, GLint i, const GLint* v) {
  g_real.glClearNamedFramebufferiv(map_fbo(fbo, t_draw), buffer, i, v);
}
void GLAPIENTRY clear_named_uiv(GLuint fbo, GLenum buffer, GLint i, const GLuint* v) {
  g_real.glClearNamedFramebufferuiv(map_fbo(fbo, t_draw), buffer, i, v);
}
void GLAPIENTRY clear_named_fv(GLuint fbo, GLenum buffer, GLint i, const GLfloat* v) {
  g_real.glClearNamedFramebufferfv(map_fbo(fbo, t_draw), buffer, i, v);
}
void GLAPIENTRY clear_named_fi(GLuint fbo, GLenum buffer, GLint i, GLfloat depth, GLint stencil) {
  g_real.glClearNamedFramebufferfi(map_fbo(fbo, t_draw), buffer, i, depth, stencil);
}

}  // namespace

void install(GlsDispatch* self) {
  g_real = *self;
  self->glBindFramebuffer = bind_framebuffer;
  self->glBindFramebufferEXT = bind_framebuffer_ext;
  self->glDeleteFramebuffers = delete_framebuffers;
  self->glDrawBuffer = draw_buffer;
  self->glDrawBuffers = draw_buffers;
  self->glDrawBuffersARB = draw_buffers;
  self->glReadBuffer = read_buffer;
  self->glNamedFramebufferDrawBuffer = named_draw_buffer;
  self->glNamedFramebufferDrawBuffers = named_draw_buffers;
  self->glNamedFramebufferReadBuffer = named_read_buffer;
  self->glGetBooleanv = get_booleanv;
  self->glGetIntegerv = get_integerv;
  self->glGetInteger64v = get_integer64v;
  self->glGetFloatv = get_floatv;
  self->glGetDoublev = get_doublev;
  self->glGetFramebufferAttachmentParameteriv = get_attachment_parameteriv;
  self->glInvalidateFramebuffer = invalidate_framebuffer;
  self->glInvalidateSubFramebuffer = invalidate_sub_framebuffer;
  self->glInvalidateNamedFramebufferData = invalidate_named_data;
  self->glInvalidateNamedFramebufferSubData = invalidate_named_sub_data;
  self->glCheckNamedFramebufferStatus = check_named_status;
  self->glBlitNamedFramebuffer = blit_named;
  self->glClearNamedFramebufferiv = clear_named_iv;
  self->glClearNamedFramebufferuiv = clear_named_uiv;
  self->glClearNamedFramebufferfv = clear_named_fv;
  self->glClearNamedFramebufferfi = clear_named_fi;
}

void set_current(FramebufferTarget* draw, FramebufferTarget* read) {
  t_draw = draw;
  t_read = read;
}
FramebufferTarget* current_draw() { return t_draw; }
const GlsDispatch& real() { return g_real; }

}  // namespace gls::render::default_framebuffer
