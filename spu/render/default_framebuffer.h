// The app's "default framebuffer" (window-system framebuffer, id 0) mapped onto an FBO,
// for backends that have no window-system drawables (egl surfaceless). The backend
// creates one FramebufferTarget per (context, window), makes it current per thread with
// set_current(), and install() wraps the GL slots through which an app can notice the
// difference: binding 0, GL_BACK/GL_FRONT draw/read buffers, glGet of bindings and
// buffers, DSA calls on framebuffer 0, attachment queries and invalidation.
#pragma once
#include "glstream/gl_api.h"

namespace gls::render {

struct FramebufferTarget {
  GLuint fbo = 0, color = 0, depth_stencil = 0;
  int width = 0, height = 0;
  bool doublebuffer = true;
  // What the app last set as draw/read buffer of "its" default framebuffer.
  GLenum app_draw_buffer = GL_BACK, app_read_buffer = GL_BACK;
};

namespace default_framebuffer {

// Wraps the slots in `self`; the wrappers call the original slot values.
void install(GlsDispatch* self);
// The targets standing for framebuffer 0 on the calling thread (nullptr: none).
void set_current(FramebufferTarget* draw, FramebufferTarget* read);
FramebufferTarget* current_draw();
// The real (unwrapped) functions, for the backend's own FBO management.
const GlsDispatch& real();

}  // namespace default_framebuffer
}  // namespace gls::render
