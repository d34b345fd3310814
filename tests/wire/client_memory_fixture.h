// The fixture every client-memory test derives from: the process's Mesa context and
// layer (MesaTarget), a loop that starts a fresh client context per test, the checks
// every test ends with, and the native-vs-loop image comparison.
#pragma once
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "client_memory_gl.h"
#include "client_memory_loop.h"

namespace gls::client_memory::test {

// Appends the bytes of n values at p.
template <class T>
void append(std::vector<uint8_t>& out, const T* p, size_t n) {
  const auto* b = reinterpret_cast<const uint8_t*>(p);
  out.insert(out.end(), b, b + n * sizeof(T));
}

// A program of one vertex and one fragment shader, linked on table `t`.
inline GLuint link_program(const GlsDispatch& t, const char* vertex, const char* fragment) {
  GLuint vs = t.glCreateShader(GL_VERTEX_SHADER), fs = t.glCreateShader(GL_FRAGMENT_SHADER);
  t.glShaderSource(vs, 1, &vertex, nullptr);
  t.glShaderSource(fs, 1, &fragment, nullptr);
  t.glCompileShader(vs);
  t.glCompileShader(fs);
  GLuint p = t.glCreateProgram();
  t.glAttachShader(p, vs);
  t.glAttachShader(p, fs);
  t.glLinkProgram(p);
  t.glDeleteShader(vs);
  t.glDeleteShader(fs);
  return p;
}

class ClientMemoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    attach();
    if (!HasFatalFailure()) open_loop(layer->dispatch());
  }
  void TearDown() override {
    if (!gl || !loop) return;
    EXPECT_TRUE(loop->errors.empty()) << loop->errors.front();
    EXPECT_TRUE(loop->unpackable.empty()) << loop->unpackable.front() << " was not packed";
    EXPECT_EQ(layer->take_error(), "");
    EXPECT_EQ(gl->glGetError(), GLenum(GL_NO_ERROR));
  }
  void attach() {
    MesaTarget& t = MesaTarget::get();
    ASSERT_TRUE(t.mesa && t.layer) << t.error;
    gl = &t.gl;
    layer = t.layer.get();
  }
  // `decode_into`: the layer's table, or a spy in front of it. Each test gets a client
  // context id no earlier test of the process used, so it starts from default state.
  void open_loop(const GlsDispatch& decode_into) {
    static GLuint next_context = 100;
    loop = std::make_unique<ClientLoop>(*gl, decode_into, /*round_trips=*/true);
    loop->app().glsMakeCurrent(0, 0, ++next_context);
  }
  std::vector<uint8_t> frame() {
    std::vector<uint8_t> pixels(size_t(state::test::OsMesa::kWidth) * state::test::OsMesa::kHeight * 4);
    gl->glFinish();
    gl->glReadPixels(0, 0, state::test::OsMesa::kWidth, state::test::OsMesa::kHeight, GL_RGBA, GL_UNSIGNED_BYTE,
                     pixels.data());
    return pixels;
  }
  // Draws `scene` natively, then through the loop; both images must be equal and not blank.
  template <class Scene>
  void expect_same_image(Scene scene) {
    auto clear = [](const GlsDispatch& t) {
      t.glClearColor(0.05f, 0.05f, 0.1f, 1);
      t.glClear(GL_COLOR_BUFFER_BIT);
    };
    clear(*gl);
    scene(*gl);
    auto native = frame();
    clear(loop->app());
    scene(loop->app());
    auto through = frame();
    ASSERT_EQ(native.size(), through.size());
    size_t lit = 0, differ = 0;
    for (size_t i = 0; i < native.size(); i += 4) {
      lit += native[i] > 20 || native[i + 1] > 20;
      differ += std::memcmp(&native[i], &through[i], 4) != 0;
    }
    EXPECT_GT(lit, 50u) << "the scene drew nothing: the comparison would prove nothing";
    EXPECT_EQ(differ, 0u) << "pixels differ from the native drawing";
  }

  // Runs `f` natively and through the loop; the byte vectors it returns must be equal,
  // and so must the GL errors each run left.
  template <class F>
  void expect_same(F f) {
    auto want = f(*gl);
    const GLenum native_error = gl->glGetError();
    auto got = f(loop->app());
    EXPECT_EQ(gl->glGetError(), native_error) << "another GL error through the wire than natively";
    ASSERT_FALSE(want.empty());
    ASSERT_EQ(want.size(), got.size());
    for (size_t i = 0; i < want.size(); ++i)
      ASSERT_EQ(int(want[i]), int(got[i])) << "byte " << i << " of " << want.size() << " differs";
  }

  const GlsDispatch* gl = nullptr;
  ClientMemoryLayer* layer = nullptr;
  std::unique_ptr<ClientLoop> loop;
};

}  // namespace gls::client_memory::test
