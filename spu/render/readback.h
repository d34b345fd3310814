// Reads a framebuffer's colour into an Image (RGBA8, top row first) without disturbing
// the app's GL state: the read binding, read buffer and pack state are saved and restored.
#pragma once
#include "backend.h"

namespace gls::render {

struct ReadbackGl {
  gls_pfn_glGetIntegerv glGetIntegerv;
  gls_pfn_glBindFramebuffer glBindFramebuffer;
  gls_pfn_glReadBuffer glReadBuffer;
  gls_pfn_glReadPixels glReadPixels;
  gls_pfn_glPixelStorei glPixelStorei;
  gls_pfn_glBindBuffer glBindBuffer;
};
ReadbackGl load_readback_gl(void* (*get_proc)(void* user, const char* name), void* user);

// `fbo` 0 is the window-system framebuffer; `buffer` the colour buffer to read
// (GL_BACK, GL_FRONT or GL_COLOR_ATTACHMENT0). `bgra`: read as GL_BGRA (the native order
// of GLX drawables and pbuffers, the fast path there) and swizzle on the CPU.
void read_color(const ReadbackGl& gl, GLuint fbo, GLenum buffer, int width, int height, bool bgra,
                Image& out);

}  // namespace gls::render
