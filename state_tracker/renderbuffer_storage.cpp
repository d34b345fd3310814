// Renderbuffer storage (glRenderbufferStorage, glRenderbufferStorageMultisample and the
// glNamedRenderbufferStorage* forms) and glGet{,Named}RenderbufferParameteriv, as Mesa
// 22.3's fbobject.c validates them and st_cb_fbo.c stores them for llvmpipe. Followed
// exactly only where the answer does not depend on the driver's format tables: a format
// of kRenderbufferFormats, no multisampling (a sample count of 1 or more is rounded to
// one the driver has for the format, or refused per format: the object becomes opaque),
// and a size that fits in memory. The *_SIZE pnames depend on the format Mesa chose: GL's.
#include "glstream/state/context.h"

namespace gls::state {

const GLenum kRenderbufferFormats[] = {
    GL_RGBA, GL_RGB, GL_RGBA8, GL_RGB8, GL_RGBA4, GL_RGB5_A1, GL_RGB565, GL_RGB10_A2, GL_RGBA16F, GL_RGBA32F,
    GL_R8, GL_RG8, GL_R16F, GL_R32F, GL_R11F_G11F_B10F, GL_SRGB8_ALPHA8, GL_RGBA8UI, GL_RGBA16I, GL_R32UI,
    GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT32F,
    GL_DEPTH_STENCIL, GL_DEPTH24_STENCIL8, GL_DEPTH32F_STENCIL8, GL_STENCIL_INDEX8,
};
const size_t kRenderbufferFormatCount = std::size(kRenderbufferFormats);

const FramebufferParameterPname kRenderbufferParameterPnames[] = {
#define GLS_PNAME(p) {p, #p}
    GLS_PNAME(GL_RENDERBUFFER_WIDTH), GLS_PNAME(GL_RENDERBUFFER_HEIGHT), GLS_PNAME(GL_RENDERBUFFER_INTERNAL_FORMAT),
    GLS_PNAME(GL_RENDERBUFFER_SAMPLES),
#undef GLS_PNAME
};
const size_t kRenderbufferParameterPnameCount = std::size(kRenderbufferParameterPnames);

namespace {

constexpr GLsizei kNoSamples = -1000;  // glRenderbufferStorage (Mesa's NO_SAMPLES)
// Storage over this many bytes may raise GL_OUT_OF_MEMORY (Mesa then clears the fields).
constexpr uint64_t kLargestFollowedStorage = 256ull << 20;

bool followed_format(GLenum format) {
  for (GLenum f : kRenderbufferFormats)
    if (f == format) return true;
  return false;
}

}  // namespace

// Mesa's renderbuffer_storage (the object found).
void Context::renderbuffer_storage(RenderbufferObject* rb, GLenum internalformat, GLsizei samples, GLsizei width,
                                   GLsizei height) {
  if (!followed_format(internalformat)) {  // GL_INVALID_ENUM or not: GL's tables
    rb->opaque = true;
    rb->format = RenderbufferObject::Format::unknown;
    return;
  }
  if (width < 0 || width > limits_.max_renderbuffer_size) return error(GL_INVALID_VALUE);
  if (height < 0 || height > limits_.max_renderbuffer_size) return error(GL_INVALID_VALUE);
  if (samples == kNoSamples) samples = 0;
  if (samples < 0) return error(GL_INVALID_VALUE);
  if (samples > 0 || uint64_t(width) * uint64_t(height) * 16u > kLargestFollowedStorage) {
    rb->opaque = true;  // the driver's sample counts per format; memory
    rb->format = RenderbufferObject::Format::unknown;
    return;
  }
  // Mesa returns early when nothing changes: a new object's GL_RGBA 0 x 0 keeps no format.
  if (!rb->opaque && rb->internal_format == internalformat && rb->width == width && rb->height == height &&
      rb->samples == 0)
    return;
  if (!rb->opaque) rb->format = RenderbufferObject::Format::chosen;  // (after opaque storage: Mesa's may be the same)
  rb->width = width, rb->height = height, rb->samples = 0, rb->internal_format = internalformat, rb->opaque = false;
}

// glRenderbufferStorage(Multisample): the bound renderbuffer's.
void Context::renderbuffer_storage_target(GLenum target, GLenum internalformat, GLsizei samples, GLsizei width,
                                          GLsizei height) {
  if (objects_left_to_gl_) return;
  if (target != GL_RENDERBUFFER) return error(GL_INVALID_ENUM);
  RenderbufferObject* rb = framebuffer_objects_.renderbuffer_object(v.renderbuffer_binding[0]);
  if (!rb) return error(GL_INVALID_OPERATION);  // none bound
  renderbuffer_storage(rb, internalformat, samples, width, height);
}

// glNamedRenderbufferStorage(Multisample): Mesa's _mesa_lookup_renderbuffer_err first.
void Context::renderbuffer_storage_named(GLuint renderbuffer, GLenum internalformat, GLsizei samples, GLsizei width,
                                         GLsizei height) {
  if (objects_left_to_gl_) return;
  RenderbufferObject* rb = renderbuffer ? framebuffer_objects_.renderbuffer_object(renderbuffer) : nullptr;
  if (!rb) return error(GL_INVALID_OPERATION);
  renderbuffer_storage(rb, internalformat, samples, width, height);
}

void Context::renderbuffer_storage_plain(GLenum target, GLenum internalformat, GLsizei width, GLsizei height) {
  renderbuffer_storage_target(target, internalformat, kNoSamples, width, height);
}

void Context::named_renderbuffer_storage_plain(GLuint renderbuffer, GLenum internalformat, GLsizei width,
                                               GLsizei height) {
  renderbuffer_storage_named(renderbuffer, internalformat, kNoSamples, width, height);
}

// Mesa's get_render_buffer_parameteriv for the answered pnames (false: GL's).
bool Context::read_renderbuffer_parameter(const RenderbufferObject& rb, GLenum pname, GLint* out) const {
  if (rb.opaque) return false;
  switch (pname) {
    case GL_RENDERBUFFER_WIDTH: *out = rb.width; return true;
    case GL_RENDERBUFFER_HEIGHT: *out = rb.height; return true;
    case GL_RENDERBUFFER_INTERNAL_FORMAT: *out = GLint(rb.internal_format); return true;
    case GL_RENDERBUFFER_SAMPLES: *out = rb.samples; return true;
    default: return false;
  }
}

bool Context::get_renderbuffer_parameteriv(GLenum target, GLenum pname, GLint* out) const {
  if (objects_left_to_gl_) return false;
  if (target != GL_RENDERBUFFER) {
    error(GL_INVALID_ENUM);
    return true;
  }
  const GLuint bound = v.renderbuffer_binding[0];
  const RenderbufferObject* rb = const_cast<FramebufferObjects&>(framebuffer_objects_).renderbuffer_object(bound);
  if (!bound) {
    error(GL_INVALID_OPERATION);
    return true;
  }
  return rb && read_renderbuffer_parameter(*rb, pname, out);
}

bool Context::get_named_renderbuffer_parameteriv(GLuint renderbuffer, GLenum pname, GLint* out) const {
  if (objects_left_to_gl_) return false;
  const RenderbufferObject* rb =
      renderbuffer ? const_cast<FramebufferObjects&>(framebuffer_objects_).renderbuffer_object(renderbuffer) : nullptr;
  if (!rb) {
    error(GL_INVALID_OPERATION);  // Mesa's _mesa_lookup_renderbuffer_err
    return true;
  }
  return read_renderbuffer_parameter(*rb, pname, out);
}

// The lookups of the two queries above, without their errors.
const RenderbufferObject* Context::queried_renderbuffer(GLenum target, GLuint renderbuffer) const {
  if (objects_left_to_gl_ || (!renderbuffer && target != GL_RENDERBUFFER)) return nullptr;
  const GLuint name = renderbuffer ? renderbuffer : v.renderbuffer_binding[0];
  const RenderbufferObject* rb =
      name ? const_cast<FramebufferObjects&>(framebuffer_objects_).renderbuffer_object(name) : nullptr;
  return rb && !rb->opaque ? rb : nullptr;
}

}  // namespace gls::state
