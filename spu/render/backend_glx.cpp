// GLX backend: the real libGL.so.1 opened privately (RTLD_LOCAL) and reached only through
// its glXGetProcAddressARB, on our own X connection. Windows are the app's own X window
// (in the app's process, own_window=false: we draw straight into it with an FBConfig of
// its visual), a window of ours (own_window=true, in a server, or no native window), or a
// real pbuffer (GLS_WINDOW_IS_PBUFFER).
#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

#include "backend.h"
#include "glx_defs.h"
#include "readback.h"

namespace gls::render {
namespace {

struct Window {
  glx::GLXDrawable drawable = 0;
  glx::GLXFBConfig config = nullptr;
  enum Kind { AppWindow, OwnWindow, Pbuffer } kind = OwnWindow;
  ::Window own = 0;    // our X window (OwnWindow)
  Colormap colormap = 0;
  int width = 1, height = 1;
  bool doublebuffer = true;
  bool follow_app_size = true;  // own windows: resized with glsWindowSize
  bool interval_set = false;
};

struct Context {
  glx::GLXContext handle = nullptr;  // made at the first MakeCurrent
  ContextRequest request;
  GLuint share = 0;
};

struct Current {
  GLuint context = 0, draw = 0, read = 0;
};
thread_local Current t_current;

// X errors from our own requests on the app's window (BadWindow, BadMatch) must not end
// the process through Xlib's default handler.
int g_x_error = 0;
int record_x_error(Display*, XErrorEvent* event) {
  g_x_error = event->error_code;
  return 0;
}

bool same_display(const std::string& a, const std::string& b) {
  auto strip = [](std::string s) {  // ":99.0" and ":99" name the same server
    auto colon = s.rfind(':');
    auto dot = s.find('.', colon == std::string::npos ? 0 : colon);
    if (dot != std::string::npos) s.resize(dot);
    return s;
  };
  return strip(a) == strip(b);
}

class GlxBackend final : public Backend {
 public:
  GlxBackend(const BackendOptions& options, LogFn log) : options_(options), log_(log) {}
  ~GlxBackend() override {
    if (!display_) return;
    for (auto& [id, w] : windows_) destroy_drawable(w);
    if (t_current.context) release_locked();
    for (auto& [id, c] : contexts_)
      if (c.handle) x_.DestroyContext(display_, c.handle);
    XSync(display_, False);
    // The connection stays open: Mesa's GLX keeps per-display state that its own exit
    // handlers still use.
  }

  bool open(std::string& error) {
    const char* path = getenv("GLSTREAM_REAL_LIBGL");  // when libGL.so.1 resolves to us
    if (!path || !*path) path = "libGL.so.1";
    lib_ = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib_) {
      error = std::string("glx backend: dlopen(") + path + ") failed: " + dlerror();
      return false;
    }
    gpa_ = reinterpret_cast<glx::GetProcAddressFn>(dlsym(lib_, "glXGetProcAddressARB"));
    if (!gpa_) {
      error = std::string("glx backend: ") + path + " lacks glXGetProcAddressARB";
      return false;
    }
    display_ = XOpenDisplay(nullptr);
    if (!display_) {
      const char* name = getenv("DISPLAY");
      error = std::string("glx backend: cannot open X display '") + (name ? name : "") + "'";
      return false;
    }
    display_name_ = DisplayString(display_);
    screen_ = DefaultScreen(display_);
#define LOAD(member, name) x_.member = reinterpret_cast<decltype(x_.member)>(get_proc(name));
    LOAD(ChooseFBConfig, "glXChooseFBConfig") LOAD(GetFBConfigs, "glXGetFBConfigs")
    LOAD(GetFBConfigAttrib, "glXGetFBConfigAttrib") LOAD(GetVisualFromFBConfig, "glXGetVisualFromFBConfig")
    LOAD(CreateContextAttribs, "glXCreateContextAttribsARB") LOAD(DestroyContext, "glXDestroyContext")
    LOAD(MakeContextCurrent, "glXMakeContextCurrent") LOAD(SwapBuffers, "glXSwapBuffers")
    LOAD(CreatePbuffer, "glXCreatePbuffer") LOAD(DestroyPbuffer, "glXDestroyPbuffer")
    LOAD(QueryExtensionsString, "glXQueryExtensionsString") LOAD(SwapIntervalEXT, "glXSwapIntervalEXT")
    LOAD(SwapIntervalMESA, "glXSwapIntervalMESA")
#undef LOAD
    const char* ext = x_.QueryExtensionsString(display_, screen_);
    if (!ext || !strstr(ext, "GLX_ARB_create_context")) {
      error = "glx backend: display " + display_name_ + " lacks GLX_ARB_create_context";
      return false;
    }
    has_swap_ext_ = strstr(ext, "GLX_EXT_swap_control") != nullptr;
    has_swap_mesa_ = strstr(ext, "GLX_MESA_swap_control") != nullptr;
    rb_ = load_readback_gl([](void* self, const char* n) { return static_cast<GlxBackend*>(self)->get_proc(n); },
                           this);
    return true;
  }

  const char* name() const override { return "glx"; }
  void* get_proc(const char* name) override {
    return reinterpret_cast<void*>(gpa_(reinterpret_cast<const unsigned char*>(name)));
  }

  // The real context is made at its first MakeCurrent, with the FBConfig of the drawable
  // it is bound to: Mesa binds a context to a drawable of another config without an
  // error, but then draws nothing (seen with glxgears' visual). Until then it has no
  // state to lose.
  bool create_context(GLuint id, GLuint share, const ContextRequest& r, std::string& error) override {
    std::lock_guard lock(mutex_);
    if (share && !contexts_.count(share)) {
      error = "glsContextCreate(" + std::to_string(id) + "): unknown share context " + std::to_string(share);
      return false;
    }
    Context& c = contexts_[id];
    c.request = r;
    c.share = share;
    return true;
  }

  bool realize_locked(GLuint id, glx::GLXFBConfig config, std::string& error) {
    Context& c = contexts_.at(id);
    if (c.handle) return true;
    glx::GLXContext share_ctx = nullptr;
    if (c.share) {
      if (!contexts_.count(c.share)) {
        error = "context " + std::to_string(id) + ": its share context " + std::to_string(c.share) + " is gone";
        return false;
      }
      if (!realize_locked(c.share, config, error)) return false;
      share_ctx = contexts_.at(c.share).handle;
    }
    const ContextRequest& r = c.request;
    if (!config) config = choose_config(r.visual, glx::WINDOW_BIT | glx::PBUFFER_BIT, true);
    if (!config) config = choose_config(r.visual, glx::WINDOW_BIT, true);
    if (!config) {
      error = "context " + std::to_string(id) + ": no GLXFBConfig matches the requested visual";
      return false;
    }
    std::vector<int> attribs;
    int major = r.major, minor = r.minor;
    if (r.core && major == 0) major = 3, minor = 2;
    if (major > 0) attribs.insert(attribs.end(), {glx::CONTEXT_MAJOR_VERSION, major, glx::CONTEXT_MINOR_VERSION, minor});
    attribs.insert(attribs.end(), {glx::CONTEXT_PROFILE_MASK,
                                   r.core ? glx::CONTEXT_CORE_PROFILE_BIT : glx::CONTEXT_COMPATIBILITY_PROFILE_BIT});
    if (r.flags) attribs.insert(attribs.end(), {glx::CONTEXT_FLAGS, r.flags});
    attribs.push_back(0);
    XSync(display_, False);
    auto old_handler = XSetErrorHandler(record_x_error);
    g_x_error = 0;
    glx::GLXContext ctx = x_.CreateContextAttribs(display_, config, share_ctx, True, attribs.data());
    XSync(display_, False);
    XSetErrorHandler(old_handler);
    if (!ctx || g_x_error) {
      error = "glXCreateContextAttribsARB failed for context " + std::to_string(id) + " (GL " +
              std::to_string(major) + "." + std::to_string(minor) + (r.core ? " core" : " compatibility") +
              ") on " + display_name_;
      return false;
    }
    c.handle = ctx;
    return true;
  }

  void destroy_context(GLuint id) override {
    std::lock_guard lock(mutex_);
    auto it = contexts_.find(id);
    if (it == contexts_.end()) return;
    if (t_current.context == id) release_locked();
    if (it->second.handle) x_.DestroyContext(display_, it->second.handle);
    contexts_.erase(it);
  }

  bool create_window(GLuint id, const WindowRequest& r, std::string& error) override {
    std::lock_guard lock(mutex_);
    Window w;
    w.width = r.width > 0 ? r.width : 1;
    w.height = r.height > 0 ? r.height : 1;
    if (r.pbuffer) return create_pbuffer_locked(id, r, w, error);
    bool use_app_window = options_.in_app_process && !options_.own_window && r.native_window;
    if (use_app_window && !r.display_name.empty() && !same_display(r.display_name, display_name_)) {
      log_(GLS_LOG_WARNING, "glx backend: window " + std::to_string(id) + " lives on display '" +
                                r.display_name + "' but we render on '" + display_name_ + "': using our own window");
      use_app_window = false;
    }
    if (use_app_window && adopt_app_window_locked(r, w)) {
      windows_[id] = w;
      return true;
    }
    return create_own_window_locked(id, r, w, error);
  }

  void destroy_window(GLuint id) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end()) return;
    if (t_current.draw == id || t_current.read == id) release_locked();
    destroy_drawable(it->second);
    windows_.erase(it);
  }

  void resize_window(GLuint id, int width, int height) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end() || width <= 0 || height <= 0) return;
    Window& w = it->second;
    if (w.kind == Window::OwnWindow && !w.follow_app_size) return;
    if (w.width == width && w.height == height) return;
    w.width = width;
    w.height = height;
    if (w.kind == Window::OwnWindow) {
      XResizeWindow(display_, w.own, width, height);
      XFlush(display_);
    } else if (w.kind == Window::Pbuffer) {
      // Pbuffers have a fixed size: make a new one (contents are lost, as on resize).
      const int attribs[] = {glx::PBUFFER_WIDTH, width, glx::PBUFFER_HEIGHT, height,
                             glx::PRESERVED_CONTENTS, True, 0};
      glx::GLXPbuffer old = w.drawable;
      w.drawable = x_.CreatePbuffer(display_, w.config, attribs);
      if (t_current.draw == id || t_current.read == id) rebind_locked();
      x_.DestroyPbuffer(display_, old);
    }
  }

  void move_window(GLuint id, int x, int y) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end() || it->second.kind != Window::OwnWindow || options_.geometry[2] > 0) return;
    XMoveWindow(display_, it->second.own, x, y);
    XFlush(display_);
  }

  void show_window(GLuint id, bool visible) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end() || it->second.kind != Window::OwnWindow) return;
    visible ? XMapWindow(display_, it->second.own) : XUnmapWindow(display_, it->second.own);
    XFlush(display_);
  }

  bool make_current(GLuint draw, GLuint read, GLuint context, std::string& error) override {
    std::lock_guard lock(mutex_);
    if (context == 0) {
      release_locked();
      return true;
    }
    if (!contexts_.count(context)) {
      error = "glsMakeCurrent: unknown context " + std::to_string(context);
      return false;
    }
    if ((draw && !windows_.count(draw)) || (read && !windows_.count(read))) {
      error = "glsMakeCurrent: unknown window " + std::to_string(windows_.count(draw) ? read : draw);
      return false;
    }
    const GLuint config_window = draw ? draw : read;
    if (!realize_locked(context, config_window ? windows_.at(config_window).config : nullptr, error)) return false;
    t_current = {context, draw, read ? read : draw};
    if (!rebind_locked()) {
      error = "glXMakeContextCurrent failed for context " + std::to_string(context) + ", window " +
              std::to_string(draw) + " on " + display_name_;
      t_current = {};
      return false;
    }
    if (draw) {
      Window& w = windows_.at(draw);
      if (!w.interval_set && w.kind != Window::Pbuffer) {
        w.interval_set = true;
        apply_interval_locked(w, options_.vsync ? 1 : 0);
      }
    }
    return true;
  }

  void swap(GLuint id) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end() || it->second.kind == Window::Pbuffer) return;
    x_.SwapBuffers(display_, it->second.drawable);
  }

  void set_swap_interval(GLuint id, int interval) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end() || !options_.vsync) return;  // vsync=false keeps 0
    apply_interval_locked(it->second, interval);
  }

  bool read_frame(GLuint id, Image& out, std::string& error) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end() || !t_current.context || t_current.draw != id) {
      error = "window " + std::to_string(id) + " is not current on this thread";
      return false;
    }
    const Window& w = it->second;
    read_color(rb_, 0, w.doublebuffer ? GL_BACK : GL_FRONT, w.width, w.height, true, out);
    return true;
  }

 private:
  int attrib(glx::GLXFBConfig c, int name) {
    int value = 0;
    x_.GetFBConfigAttrib(display_, c, name, &value);
    return value;
  }

  glx::GLXFBConfig choose_config(const VisualRequest& v, int drawable_bits, bool doublebuffer_matters) {
    std::vector<int> a = {glx::DRAWABLE_TYPE, drawable_bits, glx::RENDER_TYPE, glx::RGBA_BIT,
                          glx::RED_SIZE, v.red, glx::GREEN_SIZE, v.green, glx::BLUE_SIZE, v.blue,
                          glx::ALPHA_SIZE, v.alpha, glx::DEPTH_SIZE, v.depth, glx::STENCIL_SIZE, v.stencil};
    if (drawable_bits & glx::WINDOW_BIT) a.insert(a.end(), {glx::X_RENDERABLE, True});
    if (doublebuffer_matters) a.insert(a.end(), {glx::DOUBLEBUFFER, v.doublebuffer ? True : False});
    if (v.samples > 0) a.insert(a.end(), {glx::SAMPLES, v.samples});
    a.push_back(0);
    int count = 0;
    glx::GLXFBConfig* configs = x_.ChooseFBConfig(display_, screen_, a.data(), &count);
    glx::GLXFBConfig chosen = count > 0 ? configs[0] : nullptr;
    if (configs) XFree(configs);
    return chosen;
  }

  // Draws straight into the app's window: the FBConfig whose visual is the window's,
  // closest to the requested depth/stencil/doublebuffer.
  bool adopt_app_window_locked(const WindowRequest& r, Window& w) {
    XWindowAttributes wa;
    XSync(display_, False);
    auto old_handler = XSetErrorHandler(record_x_error);
    g_x_error = 0;
    Status ok = XGetWindowAttributes(display_, ::Window(r.native_window), &wa);
    XSync(display_, False);
    XSetErrorHandler(old_handler);
    if (!ok || g_x_error) {
      log_(GLS_LOG_WARNING, "glx backend: app window 0x" + to_hex(r.native_window) + " not found on " +
                                display_name_ + ": using our own window");
      return false;
    }
    const VisualID visual = XVisualIDFromVisual(wa.visual);
    int count = 0;
    glx::GLXFBConfig* configs = x_.GetFBConfigs(display_, screen_, &count);
    glx::GLXFBConfig best = nullptr;
    int best_score = 1 << 30;
    for (int i = 0; i < count; ++i) {
      if (VisualID(attrib(configs[i], glx::VISUAL_ID)) != visual) continue;
      if (!(attrib(configs[i], glx::DRAWABLE_TYPE) & glx::WINDOW_BIT)) continue;
      const int score = 100 * (bool(attrib(configs[i], glx::DOUBLEBUFFER)) != r.visual.doublebuffer) +
                        abs(attrib(configs[i], glx::DEPTH_SIZE) - r.visual.depth) +
                        abs(attrib(configs[i], glx::STENCIL_SIZE) - r.visual.stencil) +
                        10 * (attrib(configs[i], glx::CONFIG_CAVEAT) != glx::NONE);
      if (score < best_score) best = configs[i], best_score = score;
    }
    if (configs) XFree(configs);
    if (!best) {
      log_(GLS_LOG_WARNING, "glx backend: no GLXFBConfig for visual 0x" + to_hex(visual) +
                                " of app window 0x" + to_hex(r.native_window) + ": using our own window");
      return false;
    }
    w.kind = Window::AppWindow;
    w.drawable = r.native_window;
    w.config = best;
    w.width = wa.width;
    w.height = wa.height;
    w.doublebuffer = attrib(best, glx::DOUBLEBUFFER);
    return true;
  }

  bool create_own_window_locked(GLuint id, const WindowRequest& r, Window& w, std::string& error) {
    w.config = choose_config(r.visual, glx::WINDOW_BIT, true);
    if (!w.config) {
      error = "glsWindowCreate(" + std::to_string(id) + "): no GLXFBConfig for a window with the requested visual";
      return false;
    }
    XVisualInfo* vi = x_.GetVisualFromFBConfig(display_, w.config);
    if (!vi) {
      error = "glsWindowCreate(" + std::to_string(id) + "): the chosen GLXFBConfig has no X visual";
      return false;
    }
    const int* g = options_.geometry;
    w.follow_app_size = g[2] <= 0 || g[3] <= 0;
    if (!w.follow_app_size) w.width = g[2], w.height = g[3];
    ::Window root = RootWindow(display_, screen_);
    w.colormap = XCreateColormap(display_, root, vi->visual, AllocNone);
    XSetWindowAttributes swa{};
    swa.colormap = w.colormap;
    swa.border_pixel = 0;
    swa.event_mask = StructureNotifyMask;
    w.own = XCreateWindow(display_, root, g[0], g[1], w.width, w.height, 0, vi->depth, InputOutput, vi->visual,
                          CWColormap | CWBorderPixel | CWEventMask, &swa);
    XFree(vi);
    XStoreName(display_, w.own, options_.title.c_str());
    XMapWindow(display_, w.own);
    XFlush(display_);
    w.kind = Window::OwnWindow;
    w.drawable = w.own;
    w.doublebuffer = attrib(w.config, glx::DOUBLEBUFFER);
    windows_[id] = w;
    return true;
  }

  bool create_pbuffer_locked(GLuint id, const WindowRequest& r, Window& w, std::string& error) {
    // The same choice as for contexts (window+pbuffer capable, double-buffered when
    // asked): Mesa makes a context current on a pbuffer of a different config without
    // complaint, but then draws nowhere.
    w.config = choose_config(r.visual, glx::WINDOW_BIT | glx::PBUFFER_BIT, true);
    if (!w.config) w.config = choose_config(r.visual, glx::PBUFFER_BIT, true);
    if (!w.config) w.config = choose_config(r.visual, glx::PBUFFER_BIT, false);
    if (!w.config) {
      error = "glsWindowCreate(" + std::to_string(id) + "): no GLXFBConfig for a pbuffer with the requested visual";
      return false;
    }
    const int attribs[] = {glx::PBUFFER_WIDTH, w.width, glx::PBUFFER_HEIGHT, w.height,
                           glx::PRESERVED_CONTENTS, True, 0};
    w.drawable = x_.CreatePbuffer(display_, w.config, attribs);
    if (!w.drawable) {
      error = "glXCreatePbuffer failed for window " + std::to_string(id);
      return false;
    }
    w.kind = Window::Pbuffer;
    w.doublebuffer = attrib(w.config, glx::DOUBLEBUFFER);
    windows_[id] = w;
    return true;
  }

  void destroy_drawable(Window& w) {
    if (w.kind == Window::Pbuffer) x_.DestroyPbuffer(display_, w.drawable);
    if (w.kind == Window::OwnWindow) {
      XDestroyWindow(display_, w.own);
      XFreeColormap(display_, w.colormap);
    }
    XFlush(display_);
  }

  bool rebind_locked() {
    const Window* draw = t_current.draw ? &windows_.at(t_current.draw) : nullptr;
    const Window* read = t_current.read ? &windows_.at(t_current.read) : nullptr;
    return x_.MakeContextCurrent(display_, draw ? draw->drawable : 0, read ? read->drawable : 0,
                                 contexts_.at(t_current.context).handle);
  }

  void release_locked() {
    x_.MakeContextCurrent(display_, 0, 0, nullptr);
    t_current = {};
  }

  void apply_interval_locked(Window& w, int interval) {
    if (has_swap_ext_) x_.SwapIntervalEXT(display_, w.drawable, interval);
    else if (has_swap_mesa_ && t_current.draw) x_.SwapIntervalMESA(unsigned(interval));
  }

  static std::string to_hex(uint64_t v) {
    char text[24];
    snprintf(text, sizeof text, "%lx", (unsigned long)v);
    return text;
  }

  struct Fns {
    glx::ChooseFBConfigFn ChooseFBConfig;
    glx::GetFBConfigsFn GetFBConfigs;
    glx::GetFBConfigAttribFn GetFBConfigAttrib;
    glx::GetVisualFromFBConfigFn GetVisualFromFBConfig;
    glx::CreateContextAttribsFn CreateContextAttribs;
    glx::DestroyContextFn DestroyContext;
    glx::MakeContextCurrentFn MakeContextCurrent;
    glx::SwapBuffersFn SwapBuffers;
    glx::CreatePbufferFn CreatePbuffer;
    glx::DestroyPbufferFn DestroyPbuffer;
    glx::QueryExtensionsStringFn QueryExtensionsString;
    glx::SwapIntervalEXTFn SwapIntervalEXT;
    glx::SwapIntervalMESAFn SwapIntervalMESA;
  };

  BackendOptions options_;
  LogFn log_;
  void* lib_ = nullptr;
  glx::GetProcAddressFn gpa_ = nullptr;
  Fns x_{};
  Display* display_ = nullptr;
  std::string display_name_;
  int screen_ = 0;
  bool has_swap_ext_ = false, has_swap_mesa_ = false;
  ReadbackGl rb_{};
  std::mutex mutex_;
  std::map<GLuint, Context> contexts_;
  std::map<GLuint, Window> windows_;
};

}  // namespace

std::unique_ptr<Backend> make_glx_backend(const BackendOptions& options, LogFn log, std::string& error) {
  auto backend = std::make_unique<GlxBackend>(options, log);
  if (!backend->open(error)) return nullptr;
  return backend;
}

}  // namespace gls::render
