#include "readback.h"

#include <cstring>

namespace gls::render {

ReadbackGl load_readback_gl(void* (*get_proc)(void*, const char*), void* user) {
  ReadbackGl gl;
  gl.glGetIntegerv = reinterpret_cast<gls_pfn_glGetIntegerv>(get_proc(user, "glGetIntegerv"));
  gl.glBindFramebuffer = reinterpret_cast<gls_pfn_glBindFramebuffer>(get_proc(user, "glBindFramebuffer"));
  gl.glReadBuffer = reinterpret_cast<gls_pfn_glReadBuffer>(get_proc(user, "glReadBuffer"));
  gl.glReadPixels = reinterpret_cast<gls_pfn_glReadPixels>(get_proc(user, "glReadPixels"));
  gl.glPixelStorei = reinterpret_cast<gls_pfn_glPixelStorei>(get_proc(user, "glPixelStorei"));
  gl.glBindBuffer = reinterpret_cast<gls_pfn_glBindBuffer>(get_proc(user, "glBindBuffer"));
  return gl;
}

void read_color(const ReadbackGl& gl, GLuint fbo, GLenum buffer, int width, int height, bool bgra,
                Image& out) {
  static const GLenum pack_state[] = {GL_PACK_ALIGNMENT,   GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS,
                                      GL_PACK_SKIP_ROWS,   GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST};
  GLint saved_pack[6], saved_fbo = 0, saved_read = 0, saved_pbo = 0;
  for (int i = 0; i < 6; ++i) gl.glGetIntegerv(pack_state[i], &saved_pack[i]);
  gl.glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &saved_fbo);
  gl.glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &saved_pbo);

  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  gl.glGetIntegerv(GL_READ_BUFFER, &saved_read);
  gl.glReadBuffer(buffer);
  if (saved_pbo) gl.glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  const GLint plain[6] = {4, 0, 0, 0, 0, 0};
  for (int i = 0; i < 6; ++i) gl.glPixelStorei(pack_state[i], plain[i]);

  std::vector<uint8_t> raw(size_t(width) * height * 4);
  gl.glReadPixels(0, 0, width, height, bgra ? GL_BGRA : GL_RGBA, GL_UNSIGNED_BYTE, raw.data());

  for (int i = 0; i < 6; ++i) gl.glPixelStorei(pack_state[i], saved_pack[i]);
  if (saved_pbo) gl.glBindBuffer(GL_PIXEL_PACK_BUFFER, saved_pbo);
  gl.glReadBuffer(saved_read);
  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, saved_fbo);

  // GL's rows run bottom to top; images top to bottom.
  out.width = width;
  out.height = height;
  out.rgba.resize(raw.size());
  const size_t row = size_t(width) * 4;
  for (int y = 0; y < height; ++y) {
    uint8_t* dst = &out.rgba[y * row];
    const uint8_t* src = &raw[(height - 1 - y) * row];
    if (!bgra) {
      std::memcpy(dst, src, row);
      continue;
    }
    for (size_t x = 0; x < row; x += 4) {
      dst[x] = src[x + 2];
      dst[x + 1] = src[x + 1];
      dst[x + 2] = src[x];
      dst[x + 3] = src[x + 3];
    }
  }
}

}  // namespace gls::render
