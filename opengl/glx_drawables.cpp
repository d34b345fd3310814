// Fake GLX drawables: the app's X windows (used directly or through glXCreateWindow)
// and pbuffers. Each becomes a chain window (glsWindowCreate) the first time it is made
// current; its size is followed through our own X connection (x_connection.h) and sent
// with glsWindowSize at make-current and swap when it changed.
#include <atomic>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "glx_state.h"
#include "x_connection.h"

namespace gls::interposer {
namespace {

struct DrawableInfo {
  uint32_t x_window = 0;  // 0 for pbuffers
  bool pbuffer = false;
  const FakeConfig* config = nullptr;  // glXCreateWindow / glXCreatePbuffer; else the context's
  std::string display;
  XWatcher* watcher = nullptr;
  GLuint id = 0;                  // chain window, once created
  int sent_width = 0, sent_height = 0;  // what the chain knows
  int width = 0, height = 0;      // latest seen
  bool gone = false;              // the X window was destroyed
  int swap_interval = -1;         // -1: never set
  unsigned long event_mask = 0;   // glXSelectEvent
};

std::mutex mutex;
// Never destroyed: app threads may still call GLX while the process exits.
// Built on first use (nothing runs at load time).
std::map<GLXDrawable, DrawableInfo>& drawables() {
  static auto* t = new std::map<GLXDrawable, DrawableInfo>;
  return *t;
}
std::atomic<GLuint> next_window_id{1};
std::atomic<uint32_t> fallback_xid{0x7f000000};

constexpr int kDefaultSwapInterval = 1;  // GLX_EXT_swap_control's initial value
constexpr int kMaxSwapInterval = 8;

std::string display_name(Display* dpy) {
  const char* s = DisplayString(dpy);
  return s ? s : "";
}

// Called with `mutex` held.
DrawableInfo& entry_for_window(Display* dpy, GLXDrawable drawable) {
  auto [it, inserted] = drawables().try_emplace(drawable);
  if (inserted) {
    it->second.x_window = static_cast<uint32_t>(drawable);
    it->second.display = display_name(dpy);
    it->second.watcher = XWatcher::for_display(it->second.display);
  }
  return it->second;
}

// Applies the size changes and destructions our connection has seen (mutex held).
void apply_window_events(XWatcher* watcher) {
  if (!watcher) return;
  for (const auto& e : watcher->poll()) {
    auto it = drawables().find(e.window);
    if (it == drawables().end() || it->second.pbuffer) continue;
    if (e.width < 0) {
      it->second.gone = true;
    } else {
      it->second.width = e.width;
      it->second.height = e.height;
    }
  }
}

void send_size_if_changed(DrawableInfo& d) {
  if (d.id && (d.width != d.sent_width || d.height != d.sent_height)) {
    gls_head->glsWindowSize(d.id, d.width, d.height);
    d.sent_width = d.width;
    d.sent_height = d.height;
  }
}

// Creates the chain window for `d` (mutex held). false if the X window doesn't exist.
bool create_in_chain(DrawableInfo& d, const FakeConfig* config) {
  if (!d.pbuffer) {
    if (!d.watcher || !d.watcher->watch(d.x_window, &d.width, &d.height)) {
      if (d.watcher) {
        std::fprintf(stderr, "glstream: glXMakeCurrent: window 0x%x does not exist on %s\n", d.x_window,
                     d.display.c_str());
        return false;
      }
      d.width = d.height = 0;  // no connection: the chain learns sizes from nowhere
    }
  }
  d.gone = false;
  d.id = next_window_id++;
  std::vector<GLint> attribs;
  if (config) append_visual_attribs(*config, attribs);
  attribs.insert(attribs.end(), {GLS_WINDOW_WIDTH, d.width, GLS_WINDOW_HEIGHT, d.height,
                                 GLS_WINDOW_IS_PBUFFER, d.pbuffer ? 1 : 0, 0});
  gls_head->glsWindowCreate(d.id, d.x_window, d.display.empty() ? nullptr : d.display.c_str(), attribs.data());
  d.sent_width = d.width;
  d.sent_height = d.height;
  if (d.swap_interval >= 0) gls_head->glsSwapInterval(d.id, d.swap_interval);
  return true;
}

void report_once(std::atomic<bool>& flag, const char* message) {
  if (!flag.exchange(true)) std::fprintf(stderr, "glstream: %s\n", message);
}

}  // namespace

GLuint prepare_drawable(Display* dpy, GLXDrawable drawable, const FakeConfig* context_config) {
  if (drawable == None) return 0;
  std::lock_guard lock(mutex);
  DrawableInfo& d = entry_for_window(dpy, drawable);
  if (!d.id && !d.pbuffer) {
    // The app's XCreateWindow may still sit in its output buffer, and the server orders
    // requests only per client: a round trip on the app's connection (its own thread,
    // inside its own call, as real GLX does) makes the window visible to ours.
    XSync(dpy, False);
  }
  apply_window_events(d.watcher);
  if (d.id && d.gone) {
    // The X window was destroyed and its XID now names a new window: start over.
    gls_head->glsWindowDestroy(d.id);
    d.id = 0;
  }
  if (!d.id) return create_in_chain(d, d.config ? d.config : context_config) ? d.id : 0;
  send_size_if_changed(d);
  return d.id;
}

}  // namespace gls::interposer

using namespace gls::interposer;

GLS_EXPORT void glXSwapBuffers(Display* dpy, GLXDrawable drawable) {
  // Real GLX sends a request here, flushing the app's queued X requests (a resize, say);
  // so do we, so our connection sees their effects soon.
  XFlush(dpy);
  GLuint id = 0;
  {
    std::lock_guard lock(mutex);
    auto it = drawables().find(drawable);
    if (it != drawables().end() && it->second.id) {
      apply_window_events(it->second.watcher);
      send_size_if_changed(it->second);
      id = it->second.id;
    }
  }
  if (!id) {
    static std::atomic<bool> reported{false};
    report_once(reported, "glXSwapBuffers on a drawable that was never made current; call ignored");
    return;
  }
  gls_head->glsSwapBuffers(id);
}

GLS_EXPORT GLXWindow glXCreateWindow(Display* dpy, GLXFBConfig fbconfig, Window win, const int* attribs) {
  const FakeConfig* config = config_from_handle(fbconfig);
  if (!config) {
    std::fprintf(stderr, "glstream: glXCreateWindow: %p is not a glstream GLXFBConfig\n",
                 static_cast<void*>(fbconfig));
    return None;
  }
  std::lock_guard lock(mutex);
  // The GLXWindow is the X window's own XID: apps may mix the two names.
  entry_for_window(dpy, win).config = config;
  return win;
}

GLS_EXPORT void glXDestroyWindow(Display* dpy, GLXWindow win) {
  std::lock_guard lock(mutex);
  auto it = drawables().find(win);
  if (it == drawables().end()) return;
  if (it->second.id) gls_head->glsWindowDestroy(it->second.id);
  if (it->second.watcher) it->second.watcher->unwatch(it->second.x_window);
  drawables().erase(it);
}

GLS_EXPORT GLXPbuffer glXCreatePbuffer(Display* dpy, GLXFBConfig fbconfig, const int* attribs) {
  const FakeConfig* config = config_from_handle(fbconfig);
  if (!config) {
    std::fprintf(stderr, "glstream: glXCreatePbuffer: %p is not a glstream GLXFBConfig\n",
                 static_cast<void*>(fbconfig));
    return None;
  }
  DrawableInfo d;
  d.pbuffer = true;
  d.config = config;
  d.display = display_name(dpy);
  for (const int* a = attribs; a && a[0] != None; a += 2) {
    if (a[0] == GLX_PBUFFER_WIDTH) d.width = a[1];
    else if (a[0] == GLX_PBUFFER_HEIGHT) d.height = a[1];
  }
  // An XID from our own connection's range cannot collide with any of the app's.
  XWatcher* watcher = XWatcher::for_display(d.display);
  GLXPbuffer xid = watcher ? watcher->new_xid() : fallback_xid++;
  std::lock_guard lock(mutex);
  drawables()[xid] = d;
  return xid;
}

GLS_EXPORT void glXDestroyPbuffer(Display* dpy, GLXPbuffer pbuf) {
  std::lock_guard lock(mutex);
  auto it = drawables().find(pbuf);
  if (it == drawables().end() || !it->second.pbuffer) return;
  if (it->second.id) gls_head->glsWindowDestroy(it->second.id);
  drawables().erase(it);
}

GLS_EXPORT void glXQueryDrawable(Display* dpy, GLXDrawable drawable, int attribute, unsigned int* value) {
  std::unique_lock lock(mutex);
  DrawableInfo* d = nullptr;
  if (auto it = drawables().find(drawable); it != drawables().end()) d = &it->second;
  switch (attribute) {
    case GLX_WIDTH:
    case GLX_HEIGHT: {
      int w = 0, h = 0;
      if (d && d->pbuffer) {
        w = d->width, h = d->height;
      } else {
        lock.unlock();
        if (XWatcher* watcher = XWatcher::for_display(display_name(dpy))) watcher->geometry(drawable, &w, &h);
      }
      *value = attribute == GLX_WIDTH ? w : h;
      return;
    }
    case GLX_PRESERVED_CONTENTS: *value = d && d->pbuffer; return;
    case GLX_LARGEST_PBUFFER: *value = False; return;
    case GLX_FBCONFIG_ID: *value = d && d->config ? d->config->id : 0; return;
    case GLX_EVENT_MASK: *value = d ? d->event_mask : 0; return;
    case GLX_SWAP_INTERVAL_EXT:
      *value = d && d->swap_interval >= 0 ? d->swap_interval : kDefaultSwapInterval;
      return;
    case GLX_MAX_SWAP_INTERVAL_EXT: *value = kMaxSwapInterval; return;
    default:
      std::fprintf(stderr, "glstream: glXQueryDrawable: attribute 0x%x unknown\n", attribute);
      return;
  }
}

GLS_EXPORT void glXSelectEvent(Display* dpy, GLXDrawable drawable, unsigned long mask) {
  std::lock_guard lock(mutex);
  entry_for_window(dpy, drawable).event_mask = mask;
}

GLS_EXPORT void glXGetSelectedEvent(Display* dpy, GLXDrawable drawable, unsigned long* mask) {
  std::lock_guard lock(mutex);
  auto it = drawables().find(drawable);
  *mask = it == drawables().end() ? 0 : it->second.event_mask;
}

// Swap control: GLX_EXT_swap_control (per drawable), GLX_MESA_swap_control and
// GLX_SGI_swap_control (the current drawable).
static void set_swap_interval(Display* dpy, GLXDrawable drawable, int interval) {
  std::lock_guard lock(mutex);
  DrawableInfo& d = entry_for_window(dpy, drawable);
  d.swap_interval = interval;
  if (d.id) gls_head->glsSwapInterval(d.id, interval);
}

GLS_EXPORT void glXSwapIntervalEXT(Display* dpy, GLXDrawable drawable, int interval) {
  if (interval < 0 || drawable == None) return;
  set_swap_interval(dpy, drawable, interval);
}

GLS_EXPORT int glXSwapIntervalMESA(unsigned int interval) {
  CurrentState& cur = current();
  if (!cur.context || cur.draw == None) return GLX_BAD_CONTEXT;
  set_swap_interval(cur.display, cur.draw, static_cast<int>(interval));
  return 0;
}

GLS_EXPORT int glXGetSwapIntervalMESA(void) {
  CurrentState& cur = current();
  if (!cur.context || cur.draw == None) return 0;
  std::lock_guard lock(mutex);
  auto it = drawables().find(cur.draw);
  return it != drawables().end() && it->second.swap_interval >= 0 ? it->second.swap_interval
                                                                : kDefaultSwapInterval;
}

GLS_EXPORT int glXSwapIntervalSGI(int interval) {
  if (interval <= 0) return GLX_BAD_VALUE;
  CurrentState& cur = current();
  if (!cur.context || cur.draw == None) return GLX_BAD_CONTEXT;
  set_swap_interval(cur.display, cur.draw, interval);
  return 0;
}

// Pixmaps need a real GLX drawable the render SPU could draw into; not supported.
GLS_EXPORT GLXPixmap glXCreateGLXPixmap(Display* dpy, XVisualInfo* vis, Pixmap pixmap) {
  static std::atomic<bool> reported{false};
  report_once(reported, "glXCreateGLXPixmap is not supported by glstream's GLX (no pixmap rendering)");
  return None;
}
GLS_EXPORT void glXDestroyGLXPixmap(Display* dpy, GLXPixmap pix) {}
GLS_EXPORT GLXPixmap glXCreatePixmap(Display* dpy, GLXFBConfig config, Pixmap pixmap, const int* attribs) {
  static std::atomic<bool> reported{false};
  report_once(reported, "glXCreatePixmap is not supported by glstream's GLX (no pixmap rendering)");
  return None;
}
GLS_EXPORT void glXDestroyPixmap(Display* dpy, GLXPixmap pix) {}
