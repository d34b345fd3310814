// The render SPU on each real backend, driven directly through its descriptor and
// dispatch table (no loader, no interposer). The glx case runs on a private Xvfb and is
// the native oracle: the egl FBO mapping must pass the very same assertions.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include "test_host.h"

using namespace render_test;

namespace {

const GLint k_window_attribs[] = {GLS_WINDOW_WIDTH, 64, GLS_WINDOW_HEIGHT, 64, GLS_DOUBLEBUFFER, 1,
                                  GLS_DEPTH_SIZE, 24, GLS_STENCIL_SIZE, 8, 0};
const GLint k_context_attribs[] = {GLS_DOUBLEBUFFER, 1, GLS_DEPTH_SIZE, 24, 0};

class RenderBackend : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "glx" || GetParam() == "own_window" || GetParam() == "other_visual") {
      std::string error;
      display_ = start_xvfb(xvfb_pid_, error);
      ASSERT_FALSE(display_.empty()) << error;
      setenv("DISPLAY", display_.c_str(), 1);
    } else {
      unsetenv("DISPLAY");
    }
    dir_ = std::filesystem::temp_directory_path() /
           ("glstream-render-test-" + std::to_string(getpid()));
    options_ = default_options();
    options_.strings["backend"] = GetParam() == "own_window" || GetParam() == "other_visual" ? "glx" : GetParam();
  }
  void TearDown() override {
    if (spu_.descriptor && created_) spu_.descriptor->destroy();
    stop_xvfb(xvfb_pid_);
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  void create() {
    ASSERT_TRUE(create_spu(options_, spu_)) << spu_.error;
    created_ = true;
  }
  const GlsDispatch& gl() const { return spu_.table; }
  std::string frame_path(int n) const {
    char name[64];
    snprintf(name, sizeof name, "frame-%03d.png", n);
    return (dir_ / "sub" / name).string();
  }
  // Blue background, a red triangle over the centre.
  void draw_scene() {
    gl().glViewport(0, 0, 64, 64);
    gl().glClearColor(0, 0, 1, 1);
    gl().glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl().glColor3f(1, 0, 0);
    gl().glBegin(GL_TRIANGLES);
    gl().glVertex2f(-0.8f, -0.8f);
    gl().glVertex2f(0.8f, -0.8f);
    gl().glVertex2f(0.0f, 0.8f);
    gl().glEnd();
  }
  void pixel(int x, int y, uint8_t* rgba) {
    gl().glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  }

  std::string display_;
  int xvfb_pid_ = -1;
  std::filesystem::path dir_;
  GlsOptions options_;
  LoadedSpu spu_;
  bool created_ = false;
};

#define EXPECT_RGBA(p, r, g, b) \
  EXPECT_TRUE((p)[0] == (r) && (p)[1] == (g) && (p)[2] == (b)) \
      << int((p)[0]) << "," << int((p)[1]) << "," << int((p)[2])

TEST_P(RenderBackend, DrawsTriangleAndSavesChosenFrames) {
  options_.strings["save_frames"] = (dir_ / "sub" / "frame-%03d.png").string();
  options_.strings["save_which"] = "1,3-4";
  create();
  gl().glsContextCreate(1, 0, k_context_attribs);
  gl().glsWindowCreate(1, 0, nullptr, k_window_attribs);
  gl().glsMakeCurrent(1, 1, 1);
  EXPECT_TRUE(strstr(reinterpret_cast<const char*>(gl().glGetString(GL_RENDERER)), "llvmpipe"));
  for (int frame = 0; frame < 5; ++frame) {
    draw_scene();
    uint8_t p[4];
    pixel(32, 30, p);
    EXPECT_RGBA(p, 255, 0, 0);
    pixel(1, 62, p);
    EXPECT_RGBA(p, 0, 0, 255);
    gl().glsSwapBuffers(1);
  }
  EXPECT_EQ(gl().glGetError(), GLenum(GL_NO_ERROR));
  for (int n : {0, 2}) EXPECT_FALSE(std::filesystem::exists(frame_path(n))) << frame_path(n);
  for (int n : {1, 3, 4}) {
    Png png;
    ASSERT_TRUE(read_png(frame_path(n), png)) << frame_path(n);
    ASSERT_EQ(png.width, 64);
    ASSERT_EQ(png.height, 64);
    const uint8_t* centre = &png.rgba[(33 * 64 + 32) * 4];  // row 33 from the top = GL row 30
    EXPECT_RGBA(centre, 255, 0, 0);
    const uint8_t* top_left = &png.rgba[(1 * 64 + 1) * 4];
    EXPECT_RGBA(top_left, 0, 0, 255);
    const uint8_t* bottom_row = &png.rgba[(63 * 64 + 32) * 4];  // below the triangle's base
    EXPECT_RGBA(bottom_row, 0, 0, 255);
  }
  gl().glsMakeCurrent(0, 0, 0);
  gl().glsWindowDestroy(1);
  gl().glsContextDestroy(1);
}

TEST_P(RenderBackend, SaveWhichLastWritesAtDestroy) {
  options_.strings["save_frames"] = (dir_ / "sub" / "frame-%03d.png").string();
  options_.strings["save_which"] = "last";
  create();
  gl().glsContextCreate(1, 0, k_context_attribs);
  gl().glsWindowCreate(1, 0, nullptr, k_window_attribs);
  gl().glsMakeCurrent(1, 1, 1);
  for (int frame = 0; frame < 3; ++frame) {
    draw_scene();
    gl().glsSwapBuffers(1);
  }
  EXPECT_FALSE(std::filesystem::exists(frame_path(2)));
  spu_.descriptor->destroy();
  created_ = false;
  EXPECT_TRUE(std::filesystem::exists(frame_path(2)));
  EXPECT_FALSE(std::filesystem::exists(frame_path(1)));
  bool logged = false;
  for (const auto& line : log_lines()) logged |= line.find("rendered 3 frames") != std::string::npos;
  EXPECT_TRUE(logged);
}

// What an app sees of the default framebuffer; on glx this is native GLX behaviour.
// osmesa has no mapping (Mesa maps GL_BACK to its single buffer), so egl and glx only.
class RenderMapping : public RenderBackend {};
TEST_P(RenderMapping, DefaultFramebufferLooksNative) {
  create();
  gl().glsContextCreate(1, 0, k_context_attribs);
  gl().glsWindowCreate(1, 0, nullptr, k_window_attribs);
  gl().glsMakeCurrent(1, 1, 1);
  GLint value = -1;
  gl().glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &value);
  EXPECT_EQ(value, 0);
  gl().glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &value);
  EXPECT_EQ(value, 0);
  gl().glGetIntegerv(GL_DRAW_BUFFER, &value);
  EXPECT_EQ(value, GL_BACK);
  gl().glGetIntegerv(GL_READ_BUFFER, &value);
  EXPECT_EQ(value, GL_BACK);
  GLboolean doublebuffer = GL_FALSE;
  gl().glGetBooleanv(GL_DOUBLEBUFFER, &doublebuffer);
  EXPECT_EQ(doublebuffer, GL_TRUE);
  GLint viewport[4] = {};
  gl().glGetIntegerv(GL_VIEWPORT, viewport);  // set by the first MakeCurrent
  EXPECT_EQ(viewport[2], 64);
  EXPECT_EQ(viewport[3], 64);

  // An app FBO, then back to 0: drawing reaches the window again.
  GLuint fbo = 0, rb = 0;
  gl().glGenFramebuffers(1, &fbo);
  gl().glGenRenderbuffers(1, &rb);
  gl().glBindRenderbuffer(GL_RENDERBUFFER, rb);
  gl().glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 8, 8);
  gl().glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl().glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  gl().glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &value);
  EXPECT_EQ(GLuint(value), fbo);
  gl().glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl().glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &value);
  EXPECT_EQ(value, 0);
  gl().glDrawBuffer(GL_FRONT);
  gl().glGetIntegerv(GL_DRAW_BUFFER, &value);
  EXPECT_EQ(value, GL_FRONT);
  gl().glDrawBuffer(GL_BACK);
  gl().glReadBuffer(GL_BACK);
  GLint object_type = 0;
  gl().glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_BACK_LEFT,
                                             GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &object_type);
  EXPECT_EQ(object_type, GL_FRAMEBUFFER_DEFAULT);
  EXPECT_EQ(gl().glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  const GLfloat green[4] = {0, 1, 0, 1};
  gl().glClearNamedFramebufferfv(0, GL_COLOR, 0, green);
  uint8_t p[4];
  pixel(10, 10, p);
  EXPECT_RGBA(p, 0, 255, 0);
  gl().glClearColor(1, 0, 1, 1);
  gl().glClear(GL_COLOR_BUFFER_BIT);
  pixel(10, 10, p);
  EXPECT_RGBA(p, 255, 0, 255);
  EXPECT_EQ(gl().glGetError(), GLenum(GL_NO_ERROR));
  gl().glDeleteFramebuffers(1, &fbo);
  gl().glDeleteRenderbuffers(1, &rb);
  gl().glsMakeCurrent(0, 0, 0);
}

// Two contexts sharing objects, current on two threads, each with its own window.
TEST_P(RenderBackend, ThreadsAndSharedContexts) {
  create();
  gl().glsContextCreate(1, 0, k_context_attribs);
  gl().glsContextCreate(2, 1, k_context_attribs);
  gl().glsWindowCreate(1, 0, nullptr, k_window_attribs);
  gl().glsWindowCreate(2, 0, nullptr, k_window_attribs);
  gl().glsMakeCurrent(1, 1, 1);
  GLuint buffer = 0;
  gl().glGenBuffers(1, &buffer);
  gl().glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const float data[4] = {1, 2, 3, 4};
  gl().glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
  gl().glFinish();
  gl().glClearColor(1, 0, 0, 1);
  gl().glClear(GL_COLOR_BUFFER_BIT);

  bool shared = false;
  uint8_t other[4] = {};
  std::thread worker([&] {
    gl().glsMakeCurrent(2, 2, 2);
    shared = gl().glIsBuffer(buffer) == GL_TRUE;
    gl().glClearColor(0, 1, 0, 1);
    gl().glClear(GL_COLOR_BUFFER_BIT);
    pixel(5, 5, other);
    gl().glsMakeCurrent(0, 0, 0);
  });
  worker.join();
  EXPECT_TRUE(shared);
  EXPECT_RGBA(other, 0, 255, 0);
  uint8_t mine[4];
  pixel(5, 5, mine);
  EXPECT_RGBA(mine, 255, 0, 0);
  gl().glsMakeCurrent(0, 0, 0);
  gl().glsWindowDestroy(2);
  gl().glsWindowDestroy(1);
  gl().glsContextDestroy(2);
  gl().glsContextDestroy(1);
}

TEST_P(RenderBackend, ResizeChangesTheSavedFrame) {
  options_.strings["save_frames"] = (dir_ / "sub" / "frame-%03d.png").string();
  create();
  gl().glsContextCreate(1, 0, k_context_attribs);
  gl().glsWindowCreate(1, 0, nullptr, k_window_attribs);
  gl().glsMakeCurrent(1, 1, 1);
  gl().glsWindowSize(1, 40, 24);
  gl().glViewport(0, 0, 40, 24);
  gl().glClearColor(0, 1, 0, 1);
  gl().glClear(GL_COLOR_BUFFER_BIT);
  gl().glsSwapBuffers(1);
  Png png;
  ASSERT_TRUE(read_png(frame_path(0), png));
  EXPECT_EQ(png.width, 40);
  EXPECT_EQ(png.height, 24);
  EXPECT_RGBA(&png.rgba[(23 * 40 + 39) * 4], 0, 255, 0);
  gl().glsMakeCurrent(0, 0, 0);
}

TEST_P(RenderBackend, SingleBufferedFramesEndAtFlush) {
  options_.strings["save_frames"] = (dir_ / "sub" / "frame-%03d.png").string();
  create();
  const GLint attribs[] = {GLS_WINDOW_WIDTH, 16, GLS_WINDOW_HEIGHT, 16, GLS_DOUBLEBUFFER, 0, 0};
  const GLint ctx_attribs[] = {GLS_DOUBLEBUFFER, 0, 0};
  gl().glsContextCreate(1, 0, ctx_attribs);
  gl().glsWindowCreate(1, 0, nullptr, attribs);
  gl().glsMakeCurrent(1, 1, 1);
  gl().glClearColor(1, 1, 0, 1);
  gl().glClear(GL_COLOR_BUFFER_BIT);
  gl().glFlush();
  Png png;
  ASSERT_TRUE(read_png(frame_path(0), png));
  EXPECT_RGBA(&png.rgba[0], 255, 255, 0);
  gl().glsMakeCurrent(0, 0, 0);
}

TEST_P(RenderBackend, Gl46IsClampedTo45) {
  create();
  const GLint attribs[] = {GLS_CONTEXT_MAJOR_VERSION, 4, GLS_CONTEXT_MINOR_VERSION, 6,
                           GLS_CONTEXT_PROFILE_CORE, 1, 0};
  gl().glsContextCreate(1, 0, attribs);
  gl().glsWindowCreate(1, 0, nullptr, k_window_attribs);
  gl().glsMakeCurrent(1, 1, 1);
  const char* version = reinterpret_cast<const char*>(gl().glGetString(GL_VERSION));
  ASSERT_NE(version, nullptr);
  EXPECT_EQ(std::string(version).substr(0, 3), "4.5") << version;
  GLint mask = 0;
  gl().glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_EQ(mask, GL_CONTEXT_CORE_PROFILE_BIT);
  gl().glsMakeCurrent(0, 0, 0);
}

TEST_P(RenderBackend, PbufferDrawsAndSaves) {
  options_.strings["save_frames"] = (dir_ / "sub" / "frame-%03d.png").string();
  create();
  const GLint attribs[] = {GLS_WINDOW_WIDTH, 20, GLS_WINDOW_HEIGHT, 10, GLS_WINDOW_IS_PBUFFER, 1, 0};
  gl().glsContextCreate(1, 0, k_context_attribs);
  gl().glsWindowCreate(1, 0, nullptr, attribs);
  gl().glsMakeCurrent(1, 1, 1);
  gl().glClearColor(0, 1, 1, 1);
  gl().glClear(GL_COLOR_BUFFER_BIT);
  uint8_t p[4];
  pixel(19, 0, p);
  EXPECT_RGBA(p, 0, 255, 255);
  gl().glsSwapBuffers(1);
  Png png;
  ASSERT_TRUE(read_png(frame_path(0), png));
  EXPECT_EQ(png.width, 20);
  EXPECT_EQ(png.height, 10);
  EXPECT_RGBA(&png.rgba[(9 * 20 + 19) * 4], 0, 255, 255);
  gl().glsMakeCurrent(0, 0, 0);
}

INSTANTIATE_TEST_SUITE_P(Backends, RenderBackend, ::testing::Values("egl", "osmesa", "glx"),
                         [](const auto& info) { return info.param; });

INSTANTIATE_TEST_SUITE_P(Backends, RenderMapping, ::testing::Values("egl", "glx"),
                         [](const auto& info) { return info.param; });

// glx in the app's process: drawing goes straight into the app's own X window; the
// oracle is the X server's copy of the window (XGetImage), not our readback.
class RenderAppWindow : public RenderBackend {};
TEST_P(RenderAppWindow, DrawsIntoTheAppsOwnWindow) {
  options_.ints["own_window"] = GetParam() == "own_window";
  options_.strings["save_frames"] = (dir_ / "sub" / "frame-%03d.png").string();
  create();
  Display* x = XOpenDisplay(display_.c_str());
  ASSERT_NE(x, nullptr);
  // "other_visual": a 24-bit TrueColor visual that is not the root's, as glxgears' GLX
  // visual is; its FBConfig differs from the one a context would pick by itself.
  Visual* visual = DefaultVisual(x, DefaultScreen(x));
  if (GetParam() == "other_visual") {
    XVisualInfo wanted{};
    wanted.depth = 24;
    wanted.c_class = TrueColor;
    int count = 0;
    XVisualInfo* infos = XGetVisualInfo(x, VisualDepthMask | VisualClassMask, &wanted, &count);
    ASSERT_GT(count, 1);
    visual = infos[count - 1].visual;
    ASSERT_NE(XVisualIDFromVisual(visual), XVisualIDFromVisual(DefaultVisual(x, DefaultScreen(x))));
    XFree(infos);
  }
  XSetWindowAttributes swa{};
  swa.background_pixel = 0;
  swa.border_pixel = 0;
  swa.colormap = XCreateColormap(x, DefaultRootWindow(x), visual, AllocNone);
  const ::Window app = XCreateWindow(x, DefaultRootWindow(x), 0, 0, 64, 64, 0, 24, InputOutput, visual,
                                     CWBackPixel | CWBorderPixel | CWColormap, &swa);
  XMapWindow(x, app);
  XSync(x, False);
  // The context asks for other visual bits than the window has (alpha, as an app's
  // GLXFBConfig may): it must still draw into the window.
  const GLint alpha_context[] = {GLS_ALPHA_SIZE, 8, GLS_DOUBLEBUFFER, 1, GLS_DEPTH_SIZE, 24, 0};
  gl().glsContextCreate(1, 0, GetParam() == "other_visual" ? alpha_context : k_context_attribs);
  gl().glsWindowCreate(1, app, display_.c_str(), k_window_attribs);
  gl().glsMakeCurrent(1, 1, 1);
  gl().glClearColor(0, 1, 0, 1);
  gl().glClear(GL_COLOR_BUFFER_BIT);
  gl().glsSwapBuffers(1);
  gl().glFinish();
  XImage* image = XGetImage(x, app, 32, 32, 1, 1, AllPlanes, ZPixmap);
  ASSERT_NE(image, nullptr);
  const unsigned long value = XGetPixel(image, 0, 0);
  XDestroyImage(image);
  if (GetParam() == "own_window")
    EXPECT_EQ(value, 0ul) << "own_window=true must leave the app's window alone";
  else
    EXPECT_EQ(value, 0x00ff00ul) << std::hex << value;
  Png png;  // what save_frames read back is what the window shows
  ASSERT_TRUE(read_png(frame_path(0), png));
  EXPECT_EQ(png.width, 64);
  EXPECT_RGBA(&png.rgba[(32 * 64 + 32) * 4], 0, 255, 0);
  EXPECT_EQ(png.rgba[(32 * 64 + 32) * 4 + 3], 255);
  gl().glsMakeCurrent(0, 0, 0);
  gl().glsWindowDestroy(1);
  XDestroyWindow(x, app);
  XCloseDisplay(x);
}
// The parameter selects own_window or the window's visual; all run on glx.
INSTANTIATE_TEST_SUITE_P(Glx, RenderAppWindow, ::testing::Values("glx", "other_visual", "own_window"),
                         [](const auto& info) { return info.param; });

TEST(RenderAuto, PicksEglWithoutDisplay) {
  unsetenv("DISPLAY");
  LoadedSpu spu;
  ASSERT_TRUE(create_spu(default_options(), spu)) << spu.error;
  bool logged = false;
  for (const auto& line : log_lines()) logged |= line.find("using the egl backend") != std::string::npos;
  EXPECT_TRUE(logged);
  spu.descriptor->destroy();
}

// exit_after_frames ends the process with exit(0) at the Nth swap, after writing what
// save_which=last kept.
TEST(RenderExit, ExitAfterFramesFlushesAndExitsCleanly) {
  const auto dir = std::filesystem::temp_directory_path() / ("glstream-render-exit-" + std::to_string(getpid()));
  GlsOptions options = default_options();
  options.strings["backend"] = "osmesa";
  options.strings["save_frames"] = (dir / "f-%d.png").string();
  options.strings["save_which"] = "last";
  options.ints["exit_after_frames"] = 2;
  EXPECT_EXIT(
      {
        LoadedSpu spu;
        if (!create_spu(options, spu)) _exit(3);
        spu.table.glsContextCreate(1, 0, k_context_attribs);
        spu.table.glsWindowCreate(1, 0, nullptr, k_window_attribs);
        spu.table.glsMakeCurrent(1, 1, 1);
        for (int frame = 0; frame < 5; ++frame) {
          spu.table.glClearColor(0, 0, frame / 4.0f, 1);
          spu.table.glClear(GL_COLOR_BUFFER_BIT);
          spu.table.glsSwapBuffers(1);
        }
        _exit(4);  // not reached when exit_after_frames works
      },
      ::testing::ExitedWithCode(0), "exit_after_frames=2 reached");
  EXPECT_TRUE(std::filesystem::exists(dir / "f-1.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "f-2.png"));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

TEST(RenderOptions, BadSavePatternIsRefusedNamingTheOption) {
  GlsOptions options = default_options();
  options.strings["backend"] = "osmesa";
  options.strings["save_frames"] = "out/frame.png";
  LoadedSpu spu;
  EXPECT_FALSE(create_spu(options, spu));
  EXPECT_NE(spu.error.find("save_frames"), std::string::npos) << spu.error;
}

}  // namespace
