// The DSA pixel transfers (glTextureSubImage*, glCompressedTextureSubImage*,
// glGetTexture(Sub)Image, glGetCompressedTexture(Sub)Image), the robust readbacks
// (glReadnPixels, glGetnTexImage) and readbacks into a GL_PIXEL_PACK_BUFFER, against real
// Mesa: natively and through the client-memory loop, every texture, every byte written
// (guard bytes GL leaves alone included) and every GL error must be equal.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "client_memory_fixture.h"
#include "glstream/pixel_layout.h"
#include "pixel_store_support.h"

namespace gls::client_memory::test {
namespace {

class ClientDsa : public ClientMemoryTest {
 protected:
  void TearDown() override {
    if (!gl) return;
    set_store(*gl, false, kNormalStore);  // the next test starts a new client context on this Mesa context
    set_store(*gl, true, kNormalStore);
    ClientMemoryTest::TearDown();
  }
};

// Level 0 of `target` (1D, 2D, 3D, 1D/2D array) from `data` under the default unpack store.
void tex_image(const GlsDispatch& t, GLenum target, const Case& c, int w, int h, int d, const void* data) {
  set_store(t, false, kNormalStore);
  if (target == GL_TEXTURE_1D) t.glTexImage1D(target, 0, GLint(c.internal), w, 0, c.format, c.type, data);
  else if (target == GL_TEXTURE_2D || target == GL_TEXTURE_1D_ARRAY)
    t.glTexImage2D(target, 0, GLint(c.internal), w, h, 0, c.format, c.type, data);
  else t.glTexImage3D(target, 0, GLint(c.internal), w, h, d, 0, c.format, c.type, data);
}

int dimensions_of(GLenum target) {
  return target == GL_TEXTURE_1D ? 1 : target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY ? 3 : 2;
}

TEST_F(ClientDsa, TextureSubImageUnderRandomUnpackStateEqualsMesa) {
  std::mt19937 rng(2024);
  const GlsDispatch& app = loop->app();
  const GLenum targets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D};
  for (int iteration = 0; iteration < 90; ++iteration) {
    const GLenum target = targets[iteration % 3];
    const int dims = dimensions_of(target);
    const Case& c = kCases[rng() % std::size(kCases)];
    const int w = 1 + int(rng() % 9), h = dims >= 2 ? 1 + int(rng() % 6) : 1, d = dims == 3 ? 1 + int(rng() % 4) : 1;
    const int sw = 1 + int(rng() % w), sh = 1 + int(rng() % h), sd = 1 + int(rng() % d);
    PixelStore store = dims == 3 ? random_store_3d(rng, sw, sh) : random_store(rng, sw);
    auto layout = pixel_layout(store, sw, sh, sd, c.format, c.type);
    ASSERT_TRUE(layout);
    const auto base = random_bytes(rng, size_t(normal_size(w, h, d, c.format, c.type)));
    const auto patch = random_bytes(rng, layout->extent + 8);
    SCOPED_TRACE(testing::Message() << "iteration " << iteration << " " << dims << "D " << sw << "x" << sh << "x"
                                    << sd << " in " << w << "x" << h << "x" << d << " format 0x" << std::hex
                                    << c.format << " type 0x" << c.type);
    auto upload = [&](const GlsDispatch& t) {
      GLuint tex = 0;
      t.glGenTextures(1, &tex);
      t.glBindTexture(target, tex);
      tex_image(t, target, c, w, h, d, base.data());
      set_store(t, false, store);
      if (dims == 1) t.glTextureSubImage1D(tex, 0, w - sw, sw, c.format, c.type, patch.data());
      else if (dims == 2) t.glTextureSubImage2D(tex, 0, w - sw, h - sh, sw, sh, c.format, c.type, patch.data());
      else t.glTextureSubImage3D(tex, 0, w - sw, h - sh, d - sd, sw, sh, sd, c.format, c.type, patch.data());
      set_store(t, false, kNormalStore);
      // Read natively (the texture is bound on the Mesa context either way).
      auto image = texture_image(*gl, target, w, h, d, c);
      t.glBindTexture(target, 0);
      t.glDeleteTextures(1, &tex);
      return image;
    };
    auto want = upload(*gl);
    ASSERT_EQ(gl->glGetError(), GLenum(GL_NO_ERROR));
    ASSERT_EQ(upload(app), want);
  }
}

// A texture of `target` with deterministic texels, created on `t`; cube maps get six faces.
GLuint make_texture(const GlsDispatch& t, GLenum target, const Case& c, int w, int h, int d) {
  std::mt19937 rng(w * 131 + h * 17 + d);
  GLuint tex = 0;
  t.glGenTextures(1, &tex);
  t.glBindTexture(target, tex);
  if (target == GL_TEXTURE_CUBE_MAP) {
    for (int face = 0; face < 6; ++face) {
      auto texels = random_bytes(rng, size_t(normal_size(w, w, 1, c.format, c.type)));
      set_store(t, false, kNormalStore);
      t.glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GLint(c.internal), w, w, 0, c.format, c.type,
                     texels.data());
    }
  } else {
    auto texels = random_bytes(rng, size_t(normal_size(w, h, d, c.format, c.type)));
    tex_image(t, target, c, w, h, d, texels.data());
  }
  t.glBindTexture(target, 0);
  return tex;
}

// glGetTextureImage of every kind of texture, glGetTextureSubImage of a region,
// glGetnTexImage and glReadnPixels, under random pack stores (image height and image
// skips included: GL applies them to the 3D-like textures only), with bufSize exact and
// a pixel too small (GL_INVALID_OPERATION, nothing written) by the whole store or by the
// store without image skips (Mesa's bound for a 2D array). 576 iterations: 288 were the
// fewest that caught the client refusing 2D array reads Mesa accepts.
TEST_F(ClientDsa, TextureReadbacksUnderRandomPackStateEqualMesa) {
  std::mt19937 rng(77);
  const GLenum targets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_1D_ARRAY, GL_TEXTURE_2D_ARRAY,
                            GL_TEXTURE_CUBE_MAP};
  for (int iteration = 0; iteration < 576; ++iteration) {
    const GLenum target = targets[iteration % std::size(targets)];
    const Case& c = kCases[rng() % std::size(kCases)];
    const int w = 1 + int(rng() % 7);
    const int h = target == GL_TEXTURE_1D ? 1 : target == GL_TEXTURE_CUBE_MAP ? w : 1 + int(rng() % 5);
    const int d = target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY ? 1 + int(rng() % 3) : 1;
    const int faces = target == GL_TEXTURE_CUBE_MAP ? 6 : d;
    const int mode = int(rng() % 4);  // 0: whole level, 1: region, 2: glGetnTexImage, 3: glReadnPixels
    // Image height and image skips in every case: GL applies them where it reads the
    // texture as three-dimensional, and must ignore them elsewhere the same way.
    const PixelStore store = random_store_3d(rng, w, h);
    // A region inside the level: x, y, z and its size.
    const int rx = int(rng() % w), ry = int(rng() % h), rz = int(rng() % faces);
    const int rw = 1 + int(rng() % (w - rx)), rh = 1 + int(rng() % (h - ry)), rd = 1 + int(rng() % (faces - rz));
    const bool too_small = rng() % 4 == 0;
    // A 3D-like read's size too small by the whole store, or (bound_without_skips) by the
    // store less its image skips: Mesa leaves them out of a 2D array's bound (it counts
    // them for 3D textures only), so it takes the first and refuses the second.
    const bool bound_without_skips = rng() % 2 == 0;
    // glReadnPixels reads the level's first image drawn into the framebuffer.
    const auto frame_texels = random_bytes(rng, size_t(normal_size(w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE)));
    SCOPED_TRACE(testing::Message() << "iteration " << iteration << " target 0x" << std::hex << target << " format 0x"
                                    << c.format << " type 0x" << c.type << std::dec << " mode " << mode << " "
                                    << w << "x" << h << "x" << faces << (too_small ? " too small" : ""));
    expect_same([&](const GlsDispatch& t) {
      const GLuint tex = make_texture(t, target, c, w, h, d);
      // The largest the application's layout can be: the whole level under the store.
      auto whole = pixel_layout(store, w, h, faces, c.format, c.type);
      std::vector<uint8_t> out(whole->extent + 64, 0xA5);
      set_store(t, true, store);
      // The data's extent under the store, or (too_small) a pixel less: too small both by
      // GL's rule and by Mesa's check (the last pixel's first byte + 1).
      const auto exact = [&](int ew, int eh, int ed, int dims) {
        PixelStore s = store;
        if (dims < 3) s.image_height = 0, s.skip_images = 0;
        if (bound_without_skips) s.skip_images = 0;
        auto l = pixel_layout(s, ew, eh, ed, c.format, c.type);
        const GLsizei b = GLsizei(l->extent) - (too_small ? GLsizei(std::max<uint64_t>(l->group_bytes, 1)) : 0);
        // The buffer holds the region under the whole store (image height and skip images
        // too) however GL reads it, a 1D array's layers as rows or as images: a region's
        // layout can reach past the whole level's, and Mesa 22.3 writes a 1D array region's
        // layers image_height rows apart, past a robust call's bufSize.
        const auto as_rows = pixel_layout(store, ew, eh, ed, c.format, c.type);
        const auto as_images = pixel_layout(store, ew, 1, eh * ed, c.format, c.type);
        const size_t need = std::max({size_t(b), size_t(as_rows->extent), size_t(as_images->extent)}) + 64;
        if (out.size() < need) out.resize(need, 0xA5);
        return b;
      };
      if (mode == 0) {
        GLsizei b = exact(w, h, faces, target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY ? 3 : 2);
        t.glGetTextureImage(tex, 0, c.format, c.type, too_small ? b : GLsizei(out.size()), out.data());
      } else if (mode == 1) {
        GLsizei b = exact(rw, rh, rd, target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY ? 3 : 2);
        t.glGetTextureSubImage(tex, 0, rx, ry, rz, rw, rh, rd, c.format, c.type, b, out.data());
      } else if (mode == 2) {
        const GLenum bind = target == GL_TEXTURE_CUBE_MAP ? GL_TEXTURE_CUBE_MAP_POSITIVE_Z : target;
        t.glBindTexture(target, tex);
        GLsizei b = exact(w, h, d, target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY ? 3 : 2);
        t.glGetnTexImage(bind, 0, c.format, c.type, b, out.data());
        t.glBindTexture(target, 0);
      } else {
        set_store(t, false, kNormalStore);
        t.glWindowPos2i(0, 0);
        t.glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, frame_texels.data());
        GLsizei b = exact(rw, rh, 1, 2);
        t.glReadnPixels(rx, ry, rw, rh, c.format, c.type, b, out.data());
      }
      set_store(t, true, kNormalStore);
      t.glDeleteTextures(1, &tex);
      return out;
    });
  }
}

// Compressed DSA uploads and readbacks: DXT1 (8-byte 4x4 blocks) into a 2D texture and a
// 2D array, and a compressed 1D upload (no 1D format is
// compressed: the same GL error either way); whole levels and regions read back, and a
// robust read one byte too small.
TEST_F(ClientDsa, CompressedTextureSubImageEqualsMesa) {
  std::vector<uint8_t> blocks(256);
  for (size_t i = 0; i < blocks.size(); ++i) blocks[i] = uint8_t(i * 53 + 7);
  expect_same([&](const GlsDispatch& t) {
    std::vector<uint8_t> out;
    GLuint tex[3] = {0, 0, 0};
    t.glGenTextures(3, tex);
    // 16x8 DXT1: 4x2 blocks, 64 bytes; the sub-image is the 2x1 blocks at (4, 4).
    t.glBindTexture(GL_TEXTURE_2D, tex[0]);
    const std::vector<uint8_t> zero(64, 0);
    t.glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 16, 8, 0, 64, zero.data());
    t.glCompressedTextureSubImage2D(tex[0], 0, 4, 4, 8, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 16, blocks.data());
    std::vector<uint8_t> img(96, 0x77);
    t.glGetCompressedTextureImage(tex[0], 0, GLsizei(img.size()), img.data());
    out.insert(out.end(), img.begin(), img.end());
    img.assign(96, 0x77);
    t.glGetCompressedTextureSubImage(tex[0], 0, 4, 0, 0, 8, 8, 1, 32, img.data());
    out.insert(out.end(), img.begin(), img.end());
    img.assign(96, 0x77);
    t.glGetCompressedTextureSubImage(tex[0], 0, 4, 0, 0, 8, 8, 1, 31, img.data());  // too small
    EXPECT_EQ(gl->glGetError(), GLenum(GL_INVALID_OPERATION));
    out.insert(out.end(), img.begin(), img.end());
    // 8x8x3 DXT1 2D array (2x2 blocks a layer, 32 bytes): glCompressedTextureSubImage3D
    // of the 1x2 blocks at (4, 0) of layers 1 and 2, read back whole and as a region.
    t.glBindTexture(GL_TEXTURE_2D_ARRAY, tex[1]);
    const std::vector<uint8_t> zeros(96, 0);
    t.glCompressedTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 3, 0, 96, zeros.data());
    t.glCompressedTextureSubImage3D(tex[1], 0, 4, 0, 1, 4, 8, 2, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 32, blocks.data());
    img.assign(128, 0x77);
    t.glGetCompressedTextureImage(tex[1], 0, GLsizei(img.size()), img.data());
    out.insert(out.end(), img.begin(), img.end());
    img.assign(128, 0x77);
    t.glGetCompressedTextureSubImage(tex[1], 0, 0, 4, 1, 8, 4, 2, 32, img.data());
    out.insert(out.end(), img.begin(), img.end());
    t.glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    // 1D: an error, the same natively and through the wire (expect_same compares it).
    t.glBindTexture(GL_TEXTURE_1D, tex[2]);
    t.glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    t.glCompressedTextureSubImage1D(tex[2], 0, 0, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, blocks.data());
    t.glBindTexture(GL_TEXTURE_1D, 0);
    t.glBindTexture(GL_TEXTURE_2D, 0);
    t.glDeleteTextures(3, tex);
    return out;
  });
}

// With a GL_PIXEL_PACK_BUFFER bound every readback's pointer is an offset: the server's GL
// writes into the buffer under the application's pack store. Each readback writes at its
// own offset of one buffer, read back with glGetBufferSubData.
TEST_F(ClientDsa, PackBufferReadbacksEqualMesa) {
  const Case c{GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
  const int w = 5, h = 3;
  std::mt19937 rng(31);
  const auto texels = random_bytes(rng, size_t(w) * h * 4);
  std::vector<uint8_t> blocks(32);
  for (size_t i = 0; i < blocks.size(); ++i) blocks[i] = uint8_t(i * 91 + 3);
  PixelStore store;
  store.alignment = 8, store.row_length = w + 2, store.skip_pixels = 1, store.skip_rows = 1;
  static constexpr GLsizeiptr kSlot = 512, kSlots = 10;
  expect_same([&](const GlsDispatch& t) {
    GLuint tex[2] = {0, 0}, buffer = 0;
    t.glGenTextures(2, tex);
    t.glBindTexture(GL_TEXTURE_2D, tex[0]);
    t.glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.internal), w, h, 0, c.format, c.type, texels.data());
    t.glBindTexture(GL_TEXTURE_2D, tex[1]);
    t.glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 0, 32, blocks.data());
    t.glBindTexture(GL_TEXTURE_2D, tex[0]);
    t.glWindowPos2i(0, 0);
    t.glDrawPixels(w, h, c.format, c.type, texels.data());
    t.glGenBuffers(1, &buffer);
    t.glBindBuffer(GL_PIXEL_PACK_BUFFER, buffer);
    const std::vector<uint8_t> guard(size_t(kSlot * kSlots), 0x5A);
    t.glBufferData(GL_PIXEL_PACK_BUFFER, kSlot * kSlots, guard.data(), GL_STREAM_READ);
    set_store(t, true, store);
    auto at = [](int slot) { return reinterpret_cast<void*>(uintptr_t(slot * kSlot + 3 * (slot % 2))); };
    t.glReadPixels(1, 0, 3, 2, c.format, c.type, at(0));
    t.glReadnPixels(0, 1, 4, 2, c.format, c.type, GLsizei(kSlot), at(1));
    t.glGetTexImage(GL_TEXTURE_2D, 0, c.format, c.type, at(2));
    t.glGetnTexImage(GL_TEXTURE_2D, 0, GL_BGRA, c.type, GLsizei(kSlot), at(3));
    t.glGetTextureImage(tex[0], 0, GL_RGB, c.type, GLsizei(kSlot), at(4));
    t.glGetTextureSubImage(tex[0], 0, 1, 1, 0, 3, 2, 1, c.format, c.type, GLsizei(kSlot), at(5));
    t.glGetCompressedTextureImage(tex[1], 0, GLsizei(kSlot), at(6));
    t.glGetCompressedTextureSubImage(tex[1], 0, 4, 0, 0, 4, 8, 1, GLsizei(kSlot), at(7));
    t.glGetnPolygonStipple(GLsizei(kSlot), static_cast<GLubyte*>(at(8)));
    // A bufSize below the image: whether GL refuses it with a buffer bound is GL's (Mesa
    // checks the buffer's size); expect_same compares the errors.
    t.glGetnTexImage(GL_TEXTURE_2D, 0, c.format, c.type, 4, at(9));
    set_store(t, true, kNormalStore);
    std::vector<uint8_t> out(size_t(kSlot * kSlots));
    t.glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 0, kSlot * kSlots, out.data());
    t.glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    t.glDeleteBuffers(1, &buffer);
    t.glBindTexture(GL_TEXTURE_2D, 0);
    t.glDeleteTextures(2, tex);
    return out;
  });
}

// DSA uploads from a GL_PIXEL_UNPACK_BUFFER: the offset travels, with the application's
// unpack store for that call.
TEST_F(ClientDsa, UnpackBufferDsaUploadsEqualMesa) {
  const Case c{GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE};
  std::mt19937 rng(8);
  const auto source = random_bytes(rng, 400);
  PixelStore store;
  store.alignment = 2, store.row_length = 9, store.skip_pixels = 2, store.skip_rows = 1;
  expect_same([&](const GlsDispatch& t) {
    GLuint tex[2] = {0, 0}, buffer = 0;
    t.glGenTextures(2, tex);
    t.glBindTexture(GL_TEXTURE_2D, tex[0]);
    t.glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.internal), 7, 5, 0, c.format, c.type, nullptr);
    t.glBindTexture(GL_TEXTURE_2D, tex[1]);
    const std::vector<uint8_t> zero(32, 0);
    t.glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 0, 32, zero.data());
    t.glGenBuffers(1, &buffer);
    t.glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
    t.glBufferData(GL_PIXEL_UNPACK_BUFFER, GLsizeiptr(source.size()), source.data(), GL_STATIC_DRAW);
    set_store(t, false, store);
    t.glTextureSubImage2D(tex[0], 0, 1, 1, 6, 4, c.format, c.type, reinterpret_cast<void*>(5));
    set_store(t, false, kNormalStore);
    t.glCompressedTextureSubImage2D(tex[1], 0, 4, 0, 4, 8, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 16,
                                    reinterpret_cast<void*>(64));
    t.glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    std::vector<uint8_t> out(size_t(normal_size(7, 5, 1, c.format, c.type)));
    t.glBindTexture(GL_TEXTURE_2D, 0);
    t.glGetTextureImage(tex[0], 0, c.format, c.type, GLsizei(out.size()), out.data());
    std::vector<uint8_t> compressed(32);
    t.glGetCompressedTextureImage(tex[1], 0, GLsizei(compressed.size()), compressed.data());
    out.insert(out.end(), compressed.begin(), compressed.end());
    t.glDeleteBuffers(1, &buffer);
    t.glDeleteTextures(2, tex);
    return out;
  });
}

}  // namespace
}  // namespace gls::client_memory::test
