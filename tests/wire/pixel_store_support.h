// What the pixel-transfer tests share (client_pixels_test.cpp, client_dsa_test.cpp):
// format cases, random pixel stores Mesa can judge, setting a store on a table, random
// bytes, and a texture's level as Mesa returns it under the default pack store.
#pragma once
#include <random>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/pixel_layout.h"

namespace gls::client_memory::test {

struct Case {
  GLenum internal, format, type;
};

inline const Case kCases[] = {
    {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE},       {GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE},
    {GL_LUMINANCE8, GL_LUMINANCE, GL_UNSIGNED_BYTE}, {GL_RGBA16, GL_RGBA, GL_UNSIGNED_SHORT},
    {GL_RG16, GL_RG, GL_UNSIGNED_SHORT},         {GL_RGB8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5},
    {GL_RGBA8, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV}, {GL_RGBA32F, GL_RGBA, GL_FLOAT},
    {GL_R32F, GL_RED, GL_FLOAT},                 {GL_RGBA8, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4},
};

inline PixelStore random_store(std::mt19937& rng, int width) {
  PixelStore s;
  const int alignments[] = {1, 2, 4, 8};
  s.alignment = alignments[rng() % 4];
  s.row_length = rng() % 3 == 0 ? 0 : width + int(rng() % 6);
  s.skip_pixels = int(rng() % 4);
  s.skip_rows = int(rng() % 4);
  s.swap_bytes = rng() % 3 == 0;
  s.image_height = 0;
  s.skip_images = 0;
  // Mesa 22.3's byte-swapping upload path (texstore.c) copies the image into a buffer
  // sized without the skips and then writes it at the skipped offsets: with swapping and
  // skips it returns garbage (and overruns its buffer), so the oracle cannot judge that
  // combination; swapping is tested with row lengths and alignments.
  if (s.swap_bytes) s.skip_pixels = s.skip_rows = 0;
  return s;
}

inline PixelStore random_store_3d(std::mt19937& rng, int width, int height) {
  PixelStore s = random_store(rng, width);
  s.image_height = rng() % 2 ? 0 : height + int(rng() % 3);
  s.skip_images = s.swap_bytes ? 0 : int(rng() % 3);  // see random_store
  return s;
}

// glPixelStorei for every field of `s` (pack or unpack) on table `gl`.
inline void set_store(const GlsDispatch& gl, bool pack, const PixelStore& s) {
  gl.glPixelStorei(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, s.alignment);
  gl.glPixelStorei(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, s.row_length);
  gl.glPixelStorei(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, s.skip_pixels);
  gl.glPixelStorei(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, s.skip_rows);
  gl.glPixelStorei(pack ? GL_PACK_SWAP_BYTES : GL_UNPACK_SWAP_BYTES, s.swap_bytes);
  gl.glPixelStorei(pack ? GL_PACK_LSB_FIRST : GL_UNPACK_LSB_FIRST, s.lsb_first);
  gl.glPixelStorei(pack ? GL_PACK_IMAGE_HEIGHT : GL_UNPACK_IMAGE_HEIGHT, s.image_height);
  gl.glPixelStorei(pack ? GL_PACK_SKIP_IMAGES : GL_UNPACK_SKIP_IMAGES, s.skip_images);
}

inline std::vector<uint8_t> random_bytes(std::mt19937& rng, size_t n) {
  std::vector<uint8_t> v(n);
  for (auto& b : v) b = uint8_t(rng());
  return v;
}

// The texture's level 0 as Mesa returns it under the default pack state.
inline std::vector<uint8_t> texture_image(const GlsDispatch& gl, GLenum target, int w, int h, int d, const Case& c) {
  set_store(gl, true, kNormalStore);
  std::vector<uint8_t> out(size_t(normal_size(w, h, d, c.format, c.type)));
  gl.glGetTexImage(target, 0, c.format, c.type, out.data());
  return out;
}

}  // namespace gls::client_memory::test
