// OSMesa backend: dlopen("libOSMesa.so.8"), a context per glsContextCreate
// (OSMesaCreateContextAttribs with version/profile) and a client-memory RGBA buffer per
// window. OSMesa is single-buffered, but Mesa maps GL_BACK to that one buffer
// (glDrawBuffer/glReadBuffer(GL_BACK) draw into and read from it without error, checked on
// Mesa 22.3), so no FBO mapping is needed here. The buffer *is* the image: frames are
// read straight from it after a glFinish.
#include <dlfcn.h>

#include <cstring>
#include <map>
#include <mutex>

#include "backend.h"

namespace gls::render {
namespace {

typedef struct osmesa_context* OSMesaContext;
constexpr int OSMESA_FORMAT = 0x22, OSMESA_DEPTH_BITS = 0x30, OSMESA_STENCIL_BITS = 0x31,
              OSMESA_ACCUM_BITS = 0x32, OSMESA_PROFILE = 0x33, OSMESA_CORE_PROFILE = 0x34,
              OSMESA_COMPAT_PROFILE = 0x35, OSMESA_CONTEXT_MAJOR_VERSION = 0x36,
              OSMESA_CONTEXT_MINOR_VERSION = 0x37;

using CreateContextAttribsFn = OSMesaContext (*)(const int*, OSMesaContext);
using DestroyContextFn = void (*)(OSMesaContext);
using MakeCurrentFn = unsigned char (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using GetProcAddressFn = void* (*)(const char*);

struct Window {
  int width = 1, height = 1;
  std::vector<uint8_t> pixels;
  // Buffers replaced by a resize stay alive until the window goes: another thread may
  // still have its context bound to them.
  std::vector<std::vector<uint8_t>> retired;
  unsigned generation = 0;
};

struct Current {
  GLuint context = 0, draw = 0;
  unsigned generation = 0;
};
thread_local Current t_current;
thread_local uint8_t t_dummy_pixel[4];  // OSMesa needs a buffer even for no window

class OsmesaBackend final : public Backend {
 public:
  OsmesaBackend(LogFn log) : log_(log) {}
  ~OsmesaBackend() override {
    for (auto& [id, ctx] : contexts_) destroy_(ctx);
    // The library stays loaded: Mesa's atexit handlers may still run.
  }

  bool open(std::string& error) {
    lib_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib_) {
      error = std::string("osmesa backend: dlopen(libOSMesa.so.8) failed: ") + dlerror();
      return false;
    }
    create_ = reinterpret_cast<CreateContextAttribsFn>(dlsym(lib_, "OSMesaCreateContextAttribs"));
    destroy_ = reinterpret_cast<DestroyContextFn>(dlsym(lib_, "OSMesaDestroyContext"));
    make_current_ = reinterpret_cast<MakeCurrentFn>(dlsym(lib_, "OSMesaMakeCurrent"));
    get_proc_ = reinterpret_cast<GetProcAddressFn>(dlsym(lib_, "OSMesaGetProcAddress"));
    if (!create_ || !destroy_ || !make_current_ || !get_proc_) {
      error = "osmesa backend: libOSMesa.so.8 lacks OSMesaCreateContextAttribs/"
              "OSMesaDestroyContext/OSMesaMakeCurrent/OSMesaGetProcAddress";
      return false;
    }
    finish_ = reinterpret_cast<gls_pfn_glFinish>(get_proc_("glFinish"));
    return true;
  }

  const char* name() const override { return "osmesa"; }
  void* get_proc(const char* name) override { return get_proc_(name); }

  bool create_context(GLuint id, GLuint share, const ContextRequest& r,
                      std::string& error) override {
    std::lock_guard lock(mutex_);
    OSMesaContext share_ctx = nullptr;
    if (share) {
      auto it = contexts_.find(share);
      if (it == contexts_.end()) {
        error = "glsContextCreate(" + std::to_string(id) + "): unknown share context " +
                std::to_string(share);
        return false;
      }
      share_ctx = it->second;
    }
    std::vector<int> attribs = {OSMESA_FORMAT, GL_RGBA,
                                OSMESA_DEPTH_BITS, r.visual.depth,
                                OSMESA_STENCIL_BITS, r.visual.stencil,
                                OSMESA_ACCUM_BITS, r.visual.accum,
                                OSMESA_PROFILE, r.core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE};
    if (r.major > 0) {
      attribs.insert(attribs.end(), {OSMESA_CONTEXT_MAJOR_VERSION, r.major,
                                     OSMESA_CONTEXT_MINOR_VERSION, r.minor});
    }
    attribs.push_back(0);
    OSMesaContext ctx = create_(attribs.data(), share_ctx);
    if (!ctx) {
      error = "OSMesaCreateContextAttribs failed for context " + std::to_string(id) + " (GL " +
              std::to_string(r.major) + "." + std::to_string(r.minor) +
              (r.core ? " core" : " compatibility") + ")";
      return false;
    }
    contexts_[id] = ctx;
    return true;
  }

  void destroy_context(GLuint id) override {
    std::lock_guard lock(mutex_);
    auto it = contexts_.find(id);
    if (it == contexts_.end()) return;
    if (t_current.context == id) {
      make_current_(nullptr, nullptr, 0, 0, 0);
      t_current = {};
    }
    destroy_(it->second);
    contexts_.erase(it);
  }

  bool create_window(GLuint id, const WindowRequest& r, std::string& error) override {
    std::lock_guard lock(mutex_);
    Window& w = windows_[id];
    w.width = r.width > 0 ? r.width : 1;
    w.height = r.height > 0 ? r.height : 1;
    w.pixels.assign(size_t(w.width) * w.height * 4, 0);
    return true;
  }

  void destroy_window(GLuint id) override {
    std::lock_guard lock(mutex_);
    if (t_current.draw == id) {
      make_current_(nullptr, nullptr, 0, 0, 0);
      t_current = {};
    }
    windows_.erase(id);
  }

  void resize_window(GLuint id, int width, int height) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end() || width <= 0 || height <= 0) return;
    Window& w = it->second;
    if (w.width == width && w.height == height) return;
    w.retired.push_back(std::move(w.pixels));
    w.width = width;
    w.height = height;
    w.pixels.assign(size_t(width) * height * 4, 0);
    ++w.generation;
    if (t_current.draw == id) rebind_locked();
  }

  bool make_current(GLuint draw, GLuint read, GLuint context, std::string& error) override {
    std::lock_guard lock(mutex_);
    if (context == 0) {
      make_current_(nullptr, nullptr, 0, 0, 0);
      t_current = {};
      return true;
    }
    if (!contexts_.count(context)) {
      error = "glsMakeCurrent: unknown context " + std::to_string(context);
      return false;
    }
    if (draw && !windows_.count(draw)) {
      error = "glsMakeCurrent: unknown window " + std::to_string(draw);
      return false;
    }
    if (read && read != draw && !warned_read_) {
      warned_read_ = true;
      log_(GLS_LOG_WARNING, "osmesa backend: a separate read window is not supported; "
                            "reads come from the draw window");
    }
    t_current = {context, draw, 0};
    return rebind_locked(&error);
  }

  void swap(GLuint id) override {
    std::lock_guard lock(mutex_);
    if (t_current.draw == id) refresh_locked();
  }

  bool read_frame(GLuint id, Image& out, std::string& error) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end() || t_current.draw != id) {
      error = "window " + std::to_string(id) + " is not current on this thread";
      return false;
    }
    finish_();
    const Window& w = it->second;
    out.width = w.width;
    out.height = w.height;
    out.rgba.resize(w.pixels.size());
    const size_t row = size_t(w.width) * 4;
    for (int y = 0; y < w.height; ++y)  // OSMesa's rows run bottom to top
      std::memcpy(&out.rgba[y * row], &w.pixels[(w.height - 1 - y) * row], row);
    return true;
  }

 private:
  // Binds the thread's context to its window's current buffer.
  bool rebind_locked(std::string* error = nullptr) {
    OSMesaContext ctx = contexts_.at(t_current.context);
    void* buffer = t_dummy_pixel;
    int width = 1, height = 1;
    if (t_current.draw) {
      Window& w = windows_.at(t_current.draw);
      buffer = w.pixels.data();
      width = w.width;
      height = w.height;
      t_current.generation = w.generation;
    }
    if (!make_current_(ctx, buffer, GL_UNSIGNED_BYTE, width, height)) {
      if (error) *error = "OSMesaMakeCurrent failed for context " + std::to_string(t_current.context);
      return false;
    }
    return true;
  }
  // After a resize from another thread, picks up the new buffer.
  void refresh_locked() {
    auto it = windows_.find(t_current.draw);
    if (it != windows_.end() && it->second.generation != t_current.generation) rebind_locked();
  }

  LogFn log_;
  void* lib_ = nullptr;
  CreateContextAttribsFn create_ = nullptr;
  DestroyContextFn destroy_ = nullptr;
  MakeCurrentFn make_current_ = nullptr;
  GetProcAddressFn get_proc_ = nullptr;
  gls_pfn_glFinish finish_ = nullptr;
  std::mutex mutex_;
  std::map<GLuint, OSMesaContext> contexts_;
  std::map<GLuint, Window> windows_;
  bool warned_read_ = false;
};

}  // namespace

std::unique_ptr<Backend> make_osmesa_backend(const BackendOptions&, LogFn log, std::string& error) {
  auto backend = std::make_unique<OsmesaBackend>(log);
  if (!backend->open(error)) return nullptr;
  return backend;
}

}  // namespace gls::render
