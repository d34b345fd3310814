// Framebuffer and renderbuffer objects: names and framebuffers' default parameters,
// validated and answered as Mesa 22.3's fbobject.c does for llvmpipe in the
// compatibility profile (ARB_framebuffer_no_attachments, MESA_framebuffer_flip_y; no
// ARB_sample_locations).
#include "glstream/state/context.h"

namespace gls::state {

const FramebufferParameterPname kFramebufferParameterPnames[] = {
#define GLS_PNAME(p) {p, #p}
    GLS_PNAME(GL_FRAMEBUFFER_DEFAULT_WIDTH),   GLS_PNAME(GL_FRAMEBUFFER_DEFAULT_HEIGHT),
    GLS_PNAME(GL_FRAMEBUFFER_DEFAULT_LAYERS),  GLS_PNAME(GL_FRAMEBUFFER_DEFAULT_SAMPLES),
    GLS_PNAME(GL_FRAMEBUFFER_DEFAULT_FIXED_SAMPLE_LOCATIONS), GLS_PNAME(GL_FRAMEBUFFER_FLIP_Y_MESA),
    GLS_PNAME(GL_FRAMEBUFFER_PROGRAMMABLE_SAMPLE_LOCATIONS_ARB), GLS_PNAME(GL_FRAMEBUFFER_SAMPLE_LOCATION_PIXEL_GRID_ARB),
#undef GLS_PNAME
};
const size_t kFramebufferParameterPnameCount = std::size(kFramebufferParameterPnames);

// --- names ---

// glBindFramebuffer/glBindRenderbuffer (the target valid): the compatibility profile
// takes any name, and its first binding makes the object.
void Context::bind_framebuffer_object(GLuint framebuffer) {
  if (framebuffer && !objects_left_to_gl_ && !framebuffer_objects_.framebuffer(framebuffer))
    framebuffer_objects_.create_framebuffer(framebuffer);
}

void Context::bind_renderbuffer_object(GLuint renderbuffer) {
  if (renderbuffer && !objects_left_to_gl_) framebuffer_objects_.create_renderbuffer(renderbuffer);
}

void Context::create_framebuffers(GLsizei n, const GLuint* framebuffers) {
  if (n < 0) return error(GL_INVALID_VALUE);
  if (!framebuffers || objects_left_to_gl_) return;
  for (GLsizei i = 0; i < n; ++i)
    if (framebuffers[i]) framebuffer_objects_.create_framebuffer(framebuffers[i]) = FramebufferObject{};
}

void Context::create_renderbuffers(GLsizei n, const GLuint* renderbuffers) {
  if (n < 0) return error(GL_INVALID_VALUE);
  if (!renderbuffers || objects_left_to_gl_) return;
  for (GLsizei i = 0; i < n; ++i)
    if (renderbuffers[i]) framebuffer_objects_.create_renderbuffer(renderbuffers[i]);
}

// Mesa's _mesa_DeleteFramebuffers: a bound object's binding reverts to the default
// framebuffer. (Names that are no objects yet are freed without any other effect.)
void Context::delete_framebuffers(GLsizei n, const GLuint* framebuffers) {
  if (n < 0) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = framebuffers[i];
    if (!name || (!objects_left_to_gl_ && !framebuffer_objects_.framebuffer(name))) continue;
    if (v.draw_framebuffer_binding[0] == name) set_draw_framebuffer_binding(0);
    if (v.read_framebuffer_binding[0] == name) set_read_framebuffer_binding(0);
    framebuffer_objects_.erase_framebuffer(name);
  }
}

void Context::delete_renderbuffers(GLsizei n, const GLuint* renderbuffers) {
  if (n < 0) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = renderbuffers[i];
    if (!name || (!objects_left_to_gl_ && !framebuffer_objects_.renderbuffer(name))) continue;
    if (v.renderbuffer_binding[0] == name) set_renderbuffer_binding(0);
    detach_deleted_object(GL_RENDERBUFFER, name);  // from the bound framebuffers (framebuffer_attachments.cpp)
    framebuffer_objects_.erase_renderbuffer(name);
  }
}

bool Context::is_framebuffer(GLuint framebuffer, GLboolean* out) const {
  if (objects_left_to_gl_) return false;
  *out = framebuffer && framebuffer_objects_.framebuffer(framebuffer) ? GL_TRUE : GL_FALSE;
  return true;
}

bool Context::is_renderbuffer(GLuint renderbuffer, GLboolean* out) const {
  if (objects_left_to_gl_) return false;
  *out = renderbuffer && framebuffer_objects_.renderbuffer(renderbuffer) ? GL_TRUE : GL_FALSE;
  return true;
}

// --- default parameters ---

// The framebuffer bound to `target` (nullptr: the default framebuffer); false with
// GL_INVALID_ENUM recorded for a target that is none.
bool Context::framebuffer_of_target(GLenum target, FramebufferObject** fb) {
  GLuint name;
  switch (target) {
    case GL_FRAMEBUFFER:
    case GL_DRAW_FRAMEBUFFER: name = v.draw_framebuffer_binding[0]; break;
    case GL_READ_FRAMEBUFFER: name = v.read_framebuffer_binding[0]; break;
    default: error(GL_INVALID_ENUM); return false;
  }
  *fb = name ? framebuffer_objects_.framebuffer(name) : nullptr;
  return true;
}

// Mesa's _mesa_lookup_framebuffer_err for the DSA forms (0: the default framebuffer):
// false with GL_INVALID_OPERATION for a name that is no framebuffer object.
bool Context::framebuffer_of_name(GLuint framebuffer, FramebufferObject** fb) const {
  *fb = nullptr;
  if (!framebuffer) return true;
  *fb = const_cast<FramebufferObject*>(framebuffer_objects_.framebuffer(framebuffer));
  if (!*fb) error(GL_INVALID_OPERATION);
  return *fb != nullptr;
}

// Mesa's framebuffer_parameteri; `fb` nullptr: the default framebuffer.
void Context::framebuffer_parameteri(FramebufferObject* fb, GLenum pname, GLint param) {
  switch (pname) {
    case GL_FRAMEBUFFER_DEFAULT_WIDTH:
    case GL_FRAMEBUFFER_DEFAULT_HEIGHT:
    case GL_FRAMEBUFFER_DEFAULT_LAYERS:
    case GL_FRAMEBUFFER_DEFAULT_SAMPLES:
    case GL_FRAMEBUFFER_DEFAULT_FIXED_SAMPLE_LOCATIONS:
    case GL_FRAMEBUFFER_FLIP_Y_MESA:
      if (!fb) return error(GL_INVALID_OPERATION);  // not for the default framebuffer
      break;
    default: return error(GL_INVALID_ENUM);  // the sample location pnames too (no ARB_sample_locations)
  }
  const auto bounded = [&](GLint max, GLint* field) {
    if (param < 0 || param > max) return error(GL_INVALID_VALUE);
    *field = param;
  };
  switch (pname) {
    case GL_FRAMEBUFFER_DEFAULT_WIDTH: return bounded(limits_.max_framebuffer_width, &fb->default_width);
    case GL_FRAMEBUFFER_DEFAULT_HEIGHT: return bounded(limits_.max_framebuffer_height, &fb->default_height);
    case GL_FRAMEBUFFER_DEFAULT_LAYERS: return bounded(limits_.max_framebuffer_layers, &fb->default_layers);
    case GL_FRAMEBUFFER_DEFAULT_SAMPLES: return bounded(limits_.max_framebuffer_samples, &fb->default_samples);
    case GL_FRAMEBUFFER_DEFAULT_FIXED_SAMPLE_LOCATIONS:  // Mesa keeps a GLboolean: the low 8 bits
      fb->default_fixed_sample_locations = GLubyte(param);
      return;
    default: fb->flip_y = param != 0; return;  // Mesa keeps a bool
  }
}

void Context::framebuffer_parameteri_target(GLenum target, GLenum pname, GLint param) {
  FramebufferObject* fb = nullptr;
  if (objects_left_to_gl_ || !framebuffer_of_target(target, &fb)) return;
  const bool bound_object = (target == GL_READ_FRAMEBUFFER ? v.read_framebuffer_binding[0]
                                                           : v.draw_framebuffer_binding[0]) != 0;
  if (bound_object && !fb) return;  // (a bound name is an object)
  framebuffer_parameteri(fb, pname, param);
}

void Context::framebuffer_parameteri_named(GLuint framebuffer, GLenum pname, GLint param) {
  FramebufferObject* fb = nullptr;
  if (objects_left_to_gl_ || !framebuffer_of_name(framebuffer, &fb)) return;
  framebuffer_parameteri(fb, pname, param);
}

// Mesa's get_framebuffer_parameteriv for the pnames the tracker keeps: false (asked of
// GL) for the others, whose answers come from the attachments or the visual.
bool Context::read_framebuffer_parameter(const FramebufferObject* fb, GLenum pname, GLint* out) const {
  switch (pname) {
    case GL_FRAMEBUFFER_PROGRAMMABLE_SAMPLE_LOCATIONS_ARB:
    case GL_FRAMEBUFFER_SAMPLE_LOCATION_PIXEL_GRID_ARB: error(GL_INVALID_ENUM); return true;
    case GL_FRAMEBUFFER_DEFAULT_WIDTH:
    case GL_FRAMEBUFFER_DEFAULT_HEIGHT:
    case GL_FRAMEBUFFER_DEFAULT_LAYERS:
    case GL_FRAMEBUFFER_DEFAULT_SAMPLES:
    case GL_FRAMEBUFFER_DEFAULT_FIXED_SAMPLE_LOCATIONS:
    case GL_FRAMEBUFFER_FLIP_Y_MESA: break;
    default: return false;
  }
  if (!fb) {
    error(GL_INVALID_OPERATION);  // not of the default framebuffer
    return true;
  }
  switch (pname) {
    case GL_FRAMEBUFFER_DEFAULT_WIDTH: *out = fb->default_width; break;
    case GL_FRAMEBUFFER_DEFAULT_HEIGHT: *out = fb->default_height; break;
    case GL_FRAMEBUFFER_DEFAULT_LAYERS: *out = fb->default_layers; break;
    case GL_FRAMEBUFFER_DEFAULT_SAMPLES: *out = fb->default_samples; break;
    case GL_FRAMEBUFFER_DEFAULT_FIXED_SAMPLE_LOCATIONS: *out = fb->default_fixed_sample_locations; break;
    default: *out = fb->flip_y; break;
  }
  return true;
}

static bool answered_framebuffer_pname(GLenum pname) {
  for (const FramebufferParameterPname& p : kFramebufferParameterPnames)
    if (p.pname == pname) return true;
  return false;
}

bool Context::get_framebuffer_parameteriv(GLenum target, GLenum pname, GLint* out) const {
  if (objects_left_to_gl_ || !answered_framebuffer_pname(pname)) return false;
  FramebufferObject* fb = nullptr;
  if (!const_cast<Context*>(this)->framebuffer_of_target(target, &fb)) return true;
  const GLuint bound = target == GL_READ_FRAMEBUFFER ? v.read_framebuffer_binding[0] : v.draw_framebuffer_binding[0];
  if (bound && !fb) return false;  // (a bound name is an object)
  return read_framebuffer_parameter(fb, pname, out);
}

bool Context::get_named_framebuffer_parameteriv(GLuint framebuffer, GLenum pname, GLint* out) const {
  if (objects_left_to_gl_ || !answered_framebuffer_pname(pname)) return false;
  FramebufferObject* fb = nullptr;
  if (!framebuffer_of_name(framebuffer, &fb)) return true;
  return read_framebuffer_parameter(fb, pname, out);
}

}  // namespace gls::state
