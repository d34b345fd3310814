// A native GLX app (links -lGL -lX11, like any app) run under the interposer with the
// counter SPU: exercises the fake GLX and checks its answers in-process; the test then
// checks what reached the chain (opengl/tests/CMakeLists.txt). Also valid against real
// Mesa GLX without the interposer (except the glstream-specific string checks).
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>

#include <cstdio>
#include <cstring>

#include "probe_check.h"
#include <thread>

namespace {
using probe::check;

Window make_window(Display* dpy, XVisualInfo* vis, int w, int h) {
  XSetWindowAttributes attrs{};
  attrs.colormap = XCreateColormap(dpy, RootWindow(dpy, vis->screen), vis->visual, AllocNone);
  attrs.border_pixel = 0;
  return XCreateWindow(dpy, RootWindow(dpy, vis->screen), 0, 0, w, h, 0, vis->depth, InputOutput, vis->visual,
                       CWColormap | CWBorderPixel, &attrs);
}
}  // namespace

int main() {
  Display* dpy = XOpenDisplay(nullptr);
  if (!dpy) return 2;
  int screen = DefaultScreen(dpy);
  int major = 0, minor = 0;
  check(glXQueryVersion(dpy, &major, &minor) && major == 1 && minor == 4, "GLX 1.4");
  const char* extensions = glXQueryExtensionsString(dpy, screen);
  check(extensions && std::strstr(extensions, "GLX_ARB_create_context_profile"), "create_context_profile");

  // glxgears' request.
  int gears[] = {GLX_RGBA, GLX_RED_SIZE, 1, GLX_GREEN_SIZE, 1, GLX_BLUE_SIZE, 1, GLX_DEPTH_SIZE, 1,
                 GLX_DOUBLEBUFFER, None};
  XVisualInfo* vis = glXChooseVisual(dpy, screen, gears);
  check(vis != nullptr, "glXChooseVisual(glxgears' attributes)");
  if (!vis) return 1;
  int value = 0;
  check(glXGetConfig(dpy, vis, GLX_DOUBLEBUFFER, &value) == 0 && value == 1, "chosen visual is double-buffered");
  check(glXGetConfig(dpy, vis, GLX_DEPTH_SIZE, &value) == 0 && value >= 1, "chosen visual has depth");
  check(glXGetConfig(dpy, vis, GLX_RGBA, &value) == 0 && value == 1, "chosen visual is RGBA");
  int single[] = {GLX_RGBA, None};
  XVisualInfo* sb = glXChooseVisual(dpy, screen, single);
  check(sb && glXGetConfig(dpy, sb, GLX_DOUBLEBUFFER, &value) == 0 && value == 0,
        "without GLX_DOUBLEBUFFER the visual is single-buffered");
  check(sb && glXGetConfig(dpy, sb, GLX_DEPTH_SIZE, &value) == 0 && value == 0,
        "without GLX_DEPTH_SIZE no depth buffer is preferred");
  int color_index[] = {GLX_DOUBLEBUFFER, None};
  check(glXChooseVisual(dpy, screen, color_index) == nullptr, "no color-index visuals");

  // A real window with that visual; the legacy context; draw and swap.
  Window win = make_window(dpy, vis, 123, 77);
  XMapWindow(dpy, win);
  GLXContext ctx = glXCreateContext(dpy, vis, nullptr, True);
  check(ctx != nullptr, "glXCreateContext");
  check(glXMakeCurrent(dpy, win, ctx), "glXMakeCurrent");
  check(glXGetCurrentContext() == ctx && glXGetCurrentDrawable() == win && glXGetCurrentDisplay() == dpy,
        "current context/drawable/display");
  glClear(GL_COLOR_BUFFER_BIT);
  glXSwapBuffers(dpy, win);
  XResizeWindow(dpy, win, 200, 150);
  XSync(dpy, False);
  unsigned width = 0, height = 0;
  // A round trip on the interposer's own connection, after the resize: the
  // ConfigureNotify is then queued there before the next swap looks.
  glXQueryDrawable(dpy, win, GLX_WIDTH, &width);
  glXQueryDrawable(dpy, win, GLX_HEIGHT, &height);
  check(width == 200 && height == 150, "glXQueryDrawable sees the resized window");
  glClear(GL_COLOR_BUFFER_BIT);
  glXSwapBuffers(dpy, win);

  // FBConfigs: sort order and a 3.3 core context on a GLXWindow.
  int fb_attribs[] = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DOUBLEBUFFER, True,
                      GLX_DEPTH_SIZE, 16, GLX_RED_SIZE, 8, None};
  int count = 0;
  GLXFBConfig* configs = glXChooseFBConfig(dpy, screen, fb_attribs, &count);
  check(configs && count > 0, "glXChooseFBConfig");
  if (!configs) return 1;
  int samples = -1, depth = 0, db = 0;
  glXGetFBConfigAttrib(dpy, configs[0], GLX_SAMPLES, &samples);
  glXGetFBConfigAttrib(dpy, configs[0], GLX_DEPTH_SIZE, &depth);
  glXGetFBConfigAttrib(dpy, configs[0], GLX_DOUBLEBUFFER, &db);
  check(samples == 0 && depth >= 16 && db == 1, "best config: no multisampling, depth >= 16, double-buffered");
  for (int i = 1; i < count; ++i) {
    int s = 0;
    glXGetFBConfigAttrib(dpy, configs[i], GLX_SAMPLES, &s);
    int prev = 0;
    glXGetFBConfigAttrib(dpy, configs[i - 1], GLX_SAMPLES, &prev);
    check(s >= prev, "configs sorted by GLX_SAMPLES ascending");
  }
  int none_match[] = {GLX_ACCUM_RED_SIZE, 64, None};
  int zero_count = -1;
  glXChooseFBConfig(dpy, screen, none_match, &zero_count);
  check(zero_count == 0, "an impossible request matches nothing");

  XVisualInfo* fb_vis = glXGetVisualFromFBConfig(dpy, configs[0]);
  check(fb_vis != nullptr, "glXGetVisualFromFBConfig");
  Window win2 = make_window(dpy, fb_vis, 64, 48);
  GLXWindow glx_win = glXCreateWindow(dpy, configs[0], win2, nullptr);
  using CreateAttribs = GLXContext (*)(Display*, GLXFBConfig, GLXContext, Bool, const int*);
  auto create_attribs = reinterpret_cast<CreateAttribs>(
      glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glXCreateContextAttribsARB")));
  int core33[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 3,
                  GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None};
  GLXContext core = create_attribs(dpy, configs[0], ctx, True, core33);
  check(core != nullptr, "glXCreateContextAttribsARB 3.3 core, sharing with the first");
  check(glXMakeContextCurrent(dpy, glx_win, glx_win, core), "glXMakeContextCurrent on a GLXWindow");
  glClear(GL_COLOR_BUFFER_BIT);
  glXSwapBuffers(dpy, glx_win);

  // A pbuffer, current on another thread while this thread keeps its context.
  int pb_attribs[] = {GLX_PBUFFER_WIDTH, 64, GLX_PBUFFER_HEIGHT, 32, None};
  GLXPbuffer pbuffer = glXCreatePbuffer(dpy, configs[0], pb_attribs);
  check(pbuffer != None, "glXCreatePbuffer");
  GLXContext third = glXCreateNewContext(dpy, configs[0], GLX_RGBA_TYPE, nullptr, True);
  std::thread other([&] {
    check(glXGetCurrentContext() == nullptr, "a new thread has no current context");
    check(!glXMakeContextCurrent(dpy, pbuffer, pbuffer, core), "a context current elsewhere is refused");
    check(glXMakeContextCurrent(dpy, pbuffer, pbuffer, third), "make current on another thread");
    check(glXGetCurrentContext() == third, "the other thread's current context");
    glClear(GL_COLOR_BUFFER_BIT);
    glXMakeContextCurrent(dpy, None, None, nullptr);
  });
  other.join();
  check(glXGetCurrentContext() == core, "this thread's context is unchanged");
  glXQueryDrawable(dpy, pbuffer, GLX_WIDTH, &width);
  check(width == 64, "pbuffer width");
  glXDestroyPbuffer(dpy, pbuffer);

  check(glXCreateGLXPixmap(dpy, vis, 0) == None, "pixmaps are reported unsupported");
  glXDestroyContext(dpy, third);
  glXDestroyContext(dpy, core);  // current: destroyed once released
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyContext(dpy, ctx);
  glXDestroyWindow(dpy, glx_win);
  XFree(configs);
  XFree(fb_vis);
  XFree(vis);
  XFree(sb);
  XCloseDisplay(dpy);
  return probe::finish("glx_probe");
}
