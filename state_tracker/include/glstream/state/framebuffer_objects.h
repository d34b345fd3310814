// Framebuffer and renderbuffer objects as the tracker keeps them: which names are
// objects (glIsFramebuffer, glIsRenderbuffer) and each framebuffer's default parameters
// (glFramebufferParameteri: ARB_framebuffer_no_attachments, MESA_framebuffer_flip_y).
// Attachments, draw/read buffers and renderbuffer storage are not kept: their queries
// go to GL. Validation is Mesa 22.3's fbobject.c (framebuffer_objects.cpp).
#pragma once
#include <cstddef>
#include <map>
#include <set>

#include "glstream/gl_api.h"

namespace gls::state {

struct FramebufferObject {
  GLint default_width = 0, default_height = 0, default_layers = 0, default_samples = 0;
  GLint default_fixed_sample_locations = 0;  // the low 8 bits of the value given (Mesa's GLboolean)
  GLint flip_y = 0;
  bool operator==(const FramebufferObject&) const = default;
};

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
  void create_renderbuffer(GLuint name) { renderbuffers_.insert(name); }
  void erase_renderbuffer(GLuint name) { renderbuffers_.erase(name); }

 private:
  std::map<GLuint, FramebufferObject> framebuffers_;
  std::set<GLuint> renderbuffers_;
};

// The glGet{,Named}FramebufferParameteriv pnames answered (the oracles and the coverage
// list); the others (GL_SAMPLES, GL_DOUBLEBUFFER... of the attachments or the visual) go
// to GL.
struct FramebufferParameterPname {
  GLenum pname;
  const char* name;
};
extern const FramebufferParameterPname kFramebufferParameterPnames[];
extern const size_t kFramebufferParameterPnameCount;

}  // namespace gls::state
