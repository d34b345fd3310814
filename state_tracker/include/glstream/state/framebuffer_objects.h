// Framebuffer and renderbuffer objects as the tracker keeps them: which names are
// objects (glIsFramebuffer, glIsRenderbuffer) and each framebuffer's default parameters
// (glFramebufferParameteri: ARB_framebuffer_no_attachments, MESA_framebuffer_flip_y).
// and each framebuffer's draw and read buffers (glDrawBuffer(s), glReadBuffer and the
// glNamedFramebuffer* forms: framebuffer_buffers.cpp, as Mesa 22.3's buffers.c).
// Attachments and renderbuffer storage are not kept: their queries go to GL.
// Validation is Mesa 22.3's fbobject.c (framebuffer_objects.cpp).
#pragma once
#include <cstddef>
#include <map>

#include "glstream/gl_api.h"

namespace gls::state {

// A pname with its name (the oracles and the coverage lists).
struct FramebufferParameterPname {
  GLenum pname;
  const char* name;
};

// Storage for a framebuffer's draw buffers: at least llvmpipe's GL_MAX_DRAW_BUFFERS
// (kMaxDrawBuffers; Limits::max_draw_buffers holds the run-time count).
constexpr int kFramebufferDrawBuffers = 8;

// Mesa's ColorDrawBuffer[] and ColorReadBuffer of one framebuffer: the enums as given
// (glDrawBuffer(GL_FRONT_AND_BACK) keeps GL_FRONT_AND_BACK); a framebuffer object's start
// as GL_COLOR_ATTACHMENT0 (the default framebuffer's: Context::window_buffers_).
struct FramebufferBuffers {
  GLenum draw[kFramebufferDrawBuffers] = {GL_COLOR_ATTACHMENT0};  // the others GL_NONE
  GLenum read = GL_COLOR_ATTACHMENT0;
  // False after a glPopAttrib restored them (Mesa's pop goes through glDrawBuffers/
  // glReadBuffer with the pushed values): left to GL until set again.
  bool draw_known = true, read_known = true;
  bool operator==(const FramebufferBuffers&) const = default;
};

struct FramebufferObject {
  FramebufferBuffers buffers;
  GLint default_width = 0, default_height = 0, default_layers = 0, default_samples = 0;
  GLint default_fixed_sample_locations = 0;  // the low 8 bits of the value given (Mesa's GLboolean)
  GLint flip_y = 0;
  bool operator==(const FramebufferObject&) const = default;
};

// A renderbuffer's storage as Mesa 22.3 keeps it (fbobject.c, st_cb_fbo.c): the size and
// internal format as given, the sample count; a new object's is 0 x 0, GL_RGBA, 0.
// Opaque: storage the tracker cannot follow (a format outside kRenderbufferFormats, a
// multisample count llvmpipe may round, a size that may not fit in memory): its
// queries go to GL until a storage call the tracker follows.
struct RenderbufferObject {
  GLint width = 0, height = 0, samples = 0;
  GLenum internal_format = GL_RGBA;
  bool opaque = false;
  bool operator==(const RenderbufferObject&) const = default;
};

// The internal formats whose renderbuffer storage the tracker follows (Mesa's
// _mesa_base_fbo_format accepts each in the compatibility profile on llvmpipe; the random
// oracle checks); glGet{,Named}RenderbufferParameteriv's answered pnames.
extern const GLenum kRenderbufferFormats[];
extern const size_t kRenderbufferFormatCount;
extern const FramebufferParameterPname kRenderbufferParameterPnames[];
extern const size_t kRenderbufferParameterPnameCount;

// Mesa keeps both kinds per share group; a name glGen* returned is no object until its
// first binding (Mesa's dummy objects), glCreate* makes objects at once.
class FramebufferObjects {
 public:
  FramebufferObject* framebuffer(GLuint name) {
    auto it = framebuffers_.find(name);
    return it == framebuffers_.end() ? nullptr : &it->second;
  }
  const FramebufferObject* framebuffer(GLuint name) const {
    return const_cast<FramebufferObjects*>(this)->framebuffer(name);
  }
  FramebufferObject& create_framebuffer(GLuint name) { return framebuffers_[name]; }
  void erase_framebuffer(GLuint name) { framebuffers_.erase(name); }
  bool renderbuffer(GLuint name) const { return renderbuffers_.count(name) != 0; }
  RenderbufferObject* renderbuffer_object(GLuint name) {
    auto it = renderbuffers_.find(name);
    return it == renderbuffers_.end() ? nullptr : &it->second;
  }
  void create_renderbuffer(GLuint name) { renderbuffers_.try_emplace(name); }
  void erase_renderbuffer(GLuint name) { renderbuffers_.erase(name); }

 private:
  std::map<GLuint, FramebufferObject> framebuffers_;
  std::map<GLuint, RenderbufferObject> renderbuffers_;
};

// The glGet{,Named}FramebufferParameteriv pnames answered (the oracles and the coverage
// list); the others (GL_SAMPLES, GL_DOUBLEBUFFER... of the attachments or the visual) go
// to GL.
extern const FramebufferParameterPname kFramebufferParameterPnames[];
extern const size_t kFramebufferParameterPnameCount;
// The glGet*v pnames of the bound framebuffers' draw and read buffers (GL_DRAW_BUFFER,
// GL_DRAW_BUFFER0-7, GL_READ_BUFFER), answered locally (framebuffer_buffers.cpp).
extern const FramebufferParameterPname kFramebufferBufferPnames[];
extern const size_t kFramebufferBufferPnameCount;

}  // namespace gls::state
