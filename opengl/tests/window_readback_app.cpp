// A native GLX app that clears its window, swaps, and reads the window's pixels back
// through X (XGetImage), then resizes and does it again. Run natively it checks Mesa;
// run under the interposer with the render SPU it checks that the stream really drew
// into the app's window, at the right size. Prints the pixels; exit 0 if they match.
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstdio>
#include <cstdlib>

namespace {
bool pixel_is(Display* dpy, Window win, int x, int y, int r, int g, int b, const char* what) {
  XImage* image = XGetImage(dpy, win, x, y, 1, 1, AllPlanes, ZPixmap);
  if (!image) {
    std::printf("%s: XGetImage failed\n", what);
    return false;
  }
  unsigned long p = XGetPixel(image, 0, 0);
  XDestroyImage(image);
  int pr = (p >> 16) & 0xff, pg = (p >> 8) & 0xff, pb = p & 0xff;
  bool ok = std::abs(pr - r) <= 2 && std::abs(pg - g) <= 2 && std::abs(pb - b) <= 2;
  std::printf("%s: pixel (%d,%d) = %d,%d,%d, want %d,%d,%d: %s\n", what, x, y, pr, pg, pb, r, g, b,
              ok ? "ok" : "WRONG");
  return ok;
}

void frame(Display* dpy, Window win, float r, float g, float b, int w, int h) {
  glViewport(0, 0, w, h);
  glClearColor(r, g, b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glXSwapBuffers(dpy, win);
  glFinish();
  XSync(dpy, False);
}
}  // namespace

int main() {
  Display* dpy = XOpenDisplay(nullptr);
  if (!dpy) return 2;
  int attribs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DOUBLEBUFFER, None};
  XVisualInfo* vis = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
  if (!vis) return 3;
  XSetWindowAttributes wa{};
  wa.colormap = XCreateColormap(dpy, RootWindow(dpy, vis->screen), vis->visual, AllocNone);
  Window win = XCreateWindow(dpy, RootWindow(dpy, vis->screen), 0, 0, 64, 64, 0, vis->depth, InputOutput,
                             vis->visual, CWColormap, &wa);
  XMapWindow(dpy, win);
  XSync(dpy, False);
  GLXContext ctx = glXCreateContext(dpy, vis, nullptr, True);
  if (!ctx || !glXMakeCurrent(dpy, win, ctx)) return 4;
  bool ok = true;
  frame(dpy, win, 1.0f, 0.0f, 0.0f, 64, 64);
  ok &= pixel_is(dpy, win, 32, 32, 255, 0, 0, "64x64 red");
  XResizeWindow(dpy, win, 160, 48);
  XSync(dpy, False);
  // Two frames: the first may still be the old size if the resize reaches the chain late.
  frame(dpy, win, 0.0f, 0.0f, 1.0f, 160, 48);
  frame(dpy, win, 0.0f, 1.0f, 0.0f, 160, 48);
  ok &= pixel_is(dpy, win, 150, 40, 0, 255, 0, "160x48 green, far corner");
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyContext(dpy, ctx);
  XDestroyWindow(dpy, win);
  XCloseDisplay(dpy);
  return ok ? 0 : 1;
}
