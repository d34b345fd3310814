// Pixel transfers through client-side memory against real Mesa: an upload under a
// random unpack state must give the texture that Mesa itself makes from the same call,
// and a readback under a random pack state must write exactly the bytes Mesa writes
// (guard bytes around and between the pixels included).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "client_memory_fixture.h"
#include "glstream/pixel_layout.h"
#include "pixel_store_support.h"

namespace gls::client_memory::test {
namespace {

class ClientPixels : public ClientMemoryTest {
 protected:
  void SetUp() override {
    ClientMemoryTest::SetUp();
    if (!HasFatalFailure()) gl->glGenTextures(2, textures);
  }
  void TearDown() override {
    if (!gl) return;
    gl->glDeleteTextures(2, textures);
    // The next test starts a new client context on the same Mesa context.
    set_store(*gl, false, kNormalStore);
    set_store(*gl, true, kNormalStore);
    ClientMemoryTest::TearDown();
  }
  // The server's unpack/pack state is the default after every transfer from client memory.
  void expect_server_store_default() {
    GLint v[4] = {-1, -1, -1, -1};
    gl->glGetIntegerv(GL_UNPACK_ROW_LENGTH, &v[0]);
    gl->glGetIntegerv(GL_UNPACK_ALIGNMENT, &v[1]);
    gl->glGetIntegerv(GL_PACK_SKIP_ROWS, &v[2]);
    gl->glGetIntegerv(GL_PACK_ALIGNMENT, &v[3]);
    EXPECT_EQ(v[0], 0);
    EXPECT_EQ(v[1], 4);
    EXPECT_EQ(v[2], 0);
    EXPECT_EQ(v[3], 4);
  }
  GLuint textures[2] = {0, 0};
};

TEST_F(ClientPixels, TexImage2DUnderRandomUnpackStateEqualsMesa) {
  std::mt19937 rng(1234);
  const GlsDispatch& app = loop->app();
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Case& c = kCases[rng() % std::size(kCases)];
    int w = 1 + int(rng() % 13), h = 1 + int(rng() % 9);
    PixelStore store = random_store(rng, w);
    auto layout = pixel_layout(store, w, h, 1, c.format, c.type);
    ASSERT_TRUE(layout);
    auto source = random_bytes(rng, layout->extent + 16);
    SCOPED_TRACE(testing::Message() << "iteration " << iteration << " " << w << "x" << h << " alignment "
                                    << store.alignment << " row length " << store.row_length << " skips "
                                    << store.skip_pixels << "," << store.skip_rows << " swap " << store.swap_bytes
                                    << " format 0x" << std::hex << c.format << " type 0x" << c.type);
    // Native: Mesa applies the unpack state itself.
    gl->glBindTexture(GL_TEXTURE_2D, textures[0]);
    set_store(*gl, false, store);
    gl->glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.internal), w, h, 0, c.format, c.type, source.data());
    ASSERT_EQ(gl->glGetError(), GLenum(GL_NO_ERROR)) << "native upload, alignment " << store.alignment
        << " row length " << store.row_length << " skips " << store.skip_pixels << "," << store.skip_rows
        << " swap " << store.swap_bytes;
    set_store(*gl, false, kNormalStore);
    auto want = texture_image(*gl, GL_TEXTURE_2D, w, h, 1, c);
    // Through the wire: the client normalises, the server keeps the default state.
    app.glBindTexture(GL_TEXTURE_2D, textures[1]);
    set_store(app, false, store);
    app.glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.internal), w, h, 0, c.format, c.type, source.data());
    expect_server_store_default();
    auto got = texture_image(*gl, GL_TEXTURE_2D, w, h, 1, c);
    ASSERT_EQ(got, want);
    // A sub-image into the middle under another state.
    int sw = 1 + int(rng() % w), sh = 1 + int(rng() % h);
    PixelStore sub = random_store(rng, sw);
    auto sub_layout = pixel_layout(sub, sw, sh, 1, c.format, c.type);
    auto patch = random_bytes(rng, sub_layout->extent + 8);
    gl->glBindTexture(GL_TEXTURE_2D, textures[0]);
    set_store(*gl, false, sub);
    gl->glTexSubImage2D(GL_TEXTURE_2D, 0, w - sw, h - sh, sw, sh, c.format, c.type, patch.data());
    set_store(*gl, false, kNormalStore);
    auto native = texture_image(*gl, GL_TEXTURE_2D, w, h, 1, c);
    gl->glBindTexture(GL_TEXTURE_2D, textures[1]);  // what the application has bound
    set_store(app, false, sub);
    app.glTexSubImage2D(GL_TEXTURE_2D, 0, w - sw, h - sh, sw, sh, c.format, c.type, patch.data());
    ASSERT_EQ(texture_image(*gl, GL_TEXTURE_2D, w, h, 1, c), native) << "glTexSubImage2D";
  }
  set_store(app, false, kNormalStore);
}

TEST_F(ClientPixels, TexImage3DWithImageHeightAndSkipImagesEqualsMesa) {
  std::mt19937 rng(99);
  const GlsDispatch& app = loop->app();
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Case& c = kCases[rng() % std::size(kCases)];
    int w = 1 + int(rng() % 7), h = 1 + int(rng() % 5), d = 1 + int(rng() % 4);
    PixelStore store = random_store_3d(rng, w, h);
    auto layout = pixel_layout(store, w, h, d, c.format, c.type);
    ASSERT_TRUE(layout);
    auto source = random_bytes(rng, layout->extent + 16);
    SCOPED_TRACE(testing::Message() << "iteration " << iteration);
    gl->glBindTexture(GL_TEXTURE_3D, textures[0]);
    set_store(*gl, false, store);
    gl->glTexImage3D(GL_TEXTURE_3D, 0, GLint(c.internal), w, h, d, 0, c.format, c.type, source.data());
    set_store(*gl, false, kNormalStore);
    auto want = texture_image(*gl, GL_TEXTURE_3D, w, h, d, c);
    app.glBindTexture(GL_TEXTURE_3D, textures[1]);
    set_store(app, false, store);
    app.glTexImage3D(GL_TEXTURE_3D, 0, GLint(c.internal), w, h, d, 0, c.format, c.type, source.data());
    expect_server_store_default();
    ASSERT_EQ(texture_image(*gl, GL_TEXTURE_3D, w, h, d, c), want);
  }
  set_store(app, false, kNormalStore);
}

TEST_F(ClientPixels, PolygonStippleWithLsbFirstAndSkipsEqualsMesa) {
  std::mt19937 rng(7);
  const GlsDispatch& app = loop->app();
  for (int iteration = 0; iteration < 40; ++iteration) {
    PixelStore store = random_store(rng, 32);
    store.swap_bytes = false;
    store.lsb_first = rng() % 2;
    auto layout = pixel_layout(store, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP);
    auto source = random_bytes(rng, layout->extent + 8);
    GLubyte want[128], got[128];
    set_store(*gl, false, store);
    gl->glPolygonStipple(source.data());
    set_store(*gl, false, kNormalStore);
    set_store(*gl, true, kNormalStore);
    gl->glGetPolygonStipple(want);
    gl->glPolygonStipple(std::vector<GLubyte>(128, 0).data());
    set_store(app, false, store);
    app.glPolygonStipple(source.data());
    expect_server_store_default();
    gl->glGetPolygonStipple(got);
    ASSERT_EQ(std::vector<uint8_t>(got, got + 128), std::vector<uint8_t>(want, want + 128))
        << "iteration " << iteration;
  }
  set_store(app, false, kNormalStore);
}

// Readbacks: the same texture read natively under a random pack state and through the
// loop must leave identical buffers, guard bytes included.
TEST_F(ClientPixels, GetTexImageAndReadPixelsUnderRandomPackStateEqualMesa) {
  std::mt19937 rng(4321);
  const GlsDispatch& app = loop->app();
  const int w = 11, h = 7;
  auto texels = random_bytes(rng, size_t(w) * h * 4);
  gl->glBindTexture(GL_TEXTURE_2D, textures[0]);
  gl->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  // The framebuffer gets the same pixels for glReadPixels.
  gl->glWindowPos2i(0, 0);
  gl->glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  for (int iteration = 0; iteration < 120; ++iteration) {
    const Case& c = kCases[rng() % std::size(kCases)];
    if (c.type == GL_FLOAT) continue;  // float readbacks of 8-bit data: the same either way, but slow
    PixelStore store = random_store(rng, w);
    const bool read_pixels = rng() % 2;
    int rw = read_pixels ? 1 + int(rng() % w) : w, rh = read_pixels ? 1 + int(rng() % h) : h;
    auto layout = pixel_layout(store, rw, rh, 1, c.format, c.type);
    std::vector<uint8_t> want(layout->extent + 24, 0xA5), got(want.size(), 0xA5);
    set_store(*gl, true, store);
    if (read_pixels) gl->glReadPixels(0, 0, rw, rh, c.format, c.type, want.data());
    else gl->glGetTexImage(GL_TEXTURE_2D, 0, c.format, c.type, want.data());
    set_store(*gl, true, kNormalStore);
    set_store(app, true, store);
    if (read_pixels) app.glReadPixels(0, 0, rw, rh, c.format, c.type, got.data());
    else app.glGetTexImage(GL_TEXTURE_2D, 0, c.format, c.type, got.data());
    expect_server_store_default();
    ASSERT_EQ(got, want) << "iteration " << iteration << (read_pixels ? " glReadPixels" : " glGetTexImage")
                         << " format 0x" << std::hex << c.format << " type 0x" << c.type;
  }
  set_store(app, true, kNormalStore);
}

// With a pixel unpack buffer bound the pointer is an offset: the server reads the buffer
// itself, so it gets the application's unpack state just for that call. A pack buffer
// likewise. glPush/PopClientAttrib restore the client's and the server's stores.
TEST_F(ClientPixels, PixelBuffersAndClientAttribStackEqualMesa) {
  std::mt19937 rng(55);
  const GlsDispatch& app = loop->app();
  const Case c{GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE};
  const int w = 9, h = 5;
  PixelStore store = random_store(rng, w);
  store.row_length = w + 3, store.skip_rows = 1, store.skip_pixels = 2, store.alignment = 8;
  auto layout = pixel_layout(store, w, h, 1, c.format, c.type);
  auto source = random_bytes(rng, layout->extent + 5);
  GLuint buffers[2];
  gl->glGenBuffers(2, buffers);
  // Native.
  gl->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[0]);
  gl->glBufferData(GL_PIXEL_UNPACK_BUFFER, GLsizeiptr(source.size() + 3), nullptr, GL_STREAM_DRAW);
  gl->glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 3, GLsizeiptr(source.size()), source.data());
  gl->glBindTexture(GL_TEXTURE_2D, textures[0]);
  set_store(*gl, false, store);
  gl->glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.internal), w, h, 0, c.format, c.type, reinterpret_cast<void*>(3));
  set_store(*gl, false, kNormalStore);
  gl->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  auto want = texture_image(*gl, GL_TEXTURE_2D, w, h, 1, c);
  // Through the loop.
  app.glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers[1]);
  app.glBufferData(GL_PIXEL_UNPACK_BUFFER, GLsizeiptr(source.size() + 3), nullptr, GL_STREAM_DRAW);
  app.glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 3, GLsizeiptr(source.size()), source.data());
  app.glBindTexture(GL_TEXTURE_2D, textures[1]);
  app.glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  set_store(app, false, store);
  app.glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.internal), w, h, 0, c.format, c.type, reinterpret_cast<void*>(3));
  app.glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  // Client memory next, under the same application state: the server's goes back to the defaults.
  app.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, c.format, c.type, source.data());
  expect_server_store_default();
  app.glPopClientAttrib();
  GLint alignment = 0;
  app.glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  EXPECT_EQ(alignment, 4) << "glPopClientAttrib restores the client's store";
  expect_server_store_default();
  ASSERT_EQ(texture_image(*gl, GL_TEXTURE_2D, w, h, 1, c), want);

  // Readback into a pack buffer under the application's pack state.
  std::vector<uint8_t> native(layout->extent + 8, 0x5A), through(native.size(), 0x5A);
  gl->glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers[0]);
  gl->glBufferData(GL_PIXEL_PACK_BUFFER, GLsizeiptr(native.size()), native.data(), GL_STREAM_READ);
  gl->glBindTexture(GL_TEXTURE_2D, textures[0]);
  set_store(*gl, true, store);
  gl->glGetTexImage(GL_TEXTURE_2D, 0, c.format, c.type, nullptr);
  set_store(*gl, true, kNormalStore);
  gl->glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(native.size()), native.data());
  gl->glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  app.glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers[1]);
  app.glBufferData(GL_PIXEL_PACK_BUFFER, GLsizeiptr(through.size()), through.data(), GL_STREAM_READ);
  app.glBindTexture(GL_TEXTURE_2D, textures[0]);
  set_store(app, true, store);
  app.glGetTexImage(GL_TEXTURE_2D, 0, c.format, c.type, nullptr);
  set_store(app, true, kNormalStore);
  app.glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 0, GLsizeiptr(through.size()), through.data());
  app.glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  EXPECT_EQ(through, native);
  gl->glDeleteBuffers(2, buffers);
}

// The normal layout is what Mesa reads under the default state: its size is the
// default-state extent, rows padded to 4 bytes.
TEST(PixelLayout, NormalSizesAndRefusals) {
  EXPECT_EQ(normal_size(37, 21, 1, GL_RGB, GL_UNSIGNED_BYTE), 112 * 20 + 111);
  EXPECT_EQ(normal_size(32, 32, 1, GL_COLOR_INDEX, GL_BITMAP), 128);
  EXPECT_EQ(normal_size(3, 2, 2, GL_RGBA, GL_FLOAT), 2 * 2 * 3 * 16);
  EXPECT_EQ(normal_size(0, 5, 1, GL_RGBA, GL_UNSIGNED_BYTE), 0);
  EXPECT_EQ(normal_size(4, 4, 1, GL_RGBA, 0x1234), -1);
  EXPECT_EQ(normal_size(-1, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE), -1);
  PixelStore huge;
  huge.row_length = 0x7fffffff;
  huge.skip_rows = 0x7fffffff;
  EXPECT_FALSE(pixel_layout(huge, 0x7fffffff, 0x7fffffff, 0x7fffffff, GL_RGBA, GL_FLOAT));
}

}  // namespace
}  // namespace gls::client_memory::test
