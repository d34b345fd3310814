// EGL backend: dlopen("libEGL.so.1"), EGL_PLATFORM_SURFACELESS_MESA, config-less contexts
// of the requested version/profile, and an FBO per (context, window) standing in for the
// window's default framebuffer (see default_framebuffer.h). FBOs are not shared between
// contexts, so each context that draws to a window gets its own colour and depth
// renderbuffers; two contexts drawing into one window therefore do not see each other's
// pixels (rare; documented in README.md).
#define EGL_NO_X11
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <map>
#include <mutex>

#include "backend.h"
#include "default_framebuffer.h"
#include "readback.h"

namespace gls::render {
namespace {

struct Egl {
  PFNEGLGETPROCADDRESSPROC GetProcAddress;
  PFNEGLGETPLATFORMDISPLAYPROC GetPlatformDisplay;
  PFNEGLINITIALIZEPROC Initialize;
  PFNEGLBINDAPIPROC BindAPI;
  PFNEGLCREATECONTEXTPROC CreateContext;
  PFNEGLDESTROYCONTEXTPROC DestroyContext;
  PFNEGLMAKECURRENTPROC MakeCurrent;
  PFNEGLGETERRORPROC GetError;
};

struct Window {
  int width = 1, height = 1;
  bool doublebuffer = true;
  bool alpha = false;  // no alpha bits: RGB8, so GL reads alpha 1 and DST_ALPHA is 1, as natively
};

struct Context {
  EGLContext handle = EGL_NO_CONTEXT;
  std::map<GLuint, FramebufferTarget> targets;  // per window
  bool viewport_set = false;
};

struct Current {
  GLuint context = 0, draw = 0, read = 0;
};
thread_local Current t_current;

std::string hex(unsigned value) {
  char text[16];
  snprintf(text, sizeof text, "0x%04X", value);
  return text;
}

class EglBackend final : public Backend {
 public:
  explicit EglBackend(LogFn log) : log_(log) {}

  bool open(std::string& error) {
    lib_ = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!lib_) {
      error = std::string("egl backend: dlopen(libEGL.so.1) failed: ") + dlerror();
      return false;
    }
#define LOAD(name)                                                              \
  egl_.name = reinterpret_cast<decltype(egl_.name)>(dlsym(lib_, "egl" #name)); \
  if (!egl_.name) {                                                             \
    error = "egl backend: libEGL.so.1 lacks egl" #name;                          \
    return false;                                                               \
  }
    LOAD(GetProcAddress) LOAD(GetPlatformDisplay) LOAD(Initialize) LOAD(BindAPI)
    LOAD(CreateContext) LOAD(DestroyContext) LOAD(MakeCurrent) LOAD(GetError)
#undef LOAD
    display_ = egl_.GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !egl_.Initialize(display_, &major, &minor)) {
      error = "egl backend: no surfaceless EGL display (eglGetPlatformDisplay/eglInitialize: " +
              hex(egl_.GetError()) + ")";
      return false;
    }
    rb_ = load_readback_gl([](void* self, const char* n) { return static_cast<EglBackend*>(self)->get_proc(n); },
                           this);
    return true;
  }

  const char* name() const override { return "egl"; }
  void* get_proc(const char* name) override {
    return reinterpret_cast<void*>(egl_.GetProcAddress(name));
  }
  void install_intercepts(GlsDispatch* self) override { default_framebuffer::install(self); }

  bool create_context(GLuint id, GLuint share, const ContextRequest& r, std::string& error) override {
    std::lock_guard lock(mutex_);
    EGLContext share_ctx = EGL_NO_CONTEXT;
    if (share) {
      auto it = contexts_.find(share);
      if (it == contexts_.end()) {
        error = "glsContextCreate(" + std::to_string(id) + "): unknown share context " + std::to_string(share);
        return false;
      }
      share_ctx = it->second.handle;
    }
    int major = r.major, minor = r.minor;
    if (r.core && major == 0) major = 3, minor = 2;  // core starts at 3.2
    std::vector<EGLint> attribs;
    if (major > 0) attribs.insert(attribs.end(), {EGL_CONTEXT_MAJOR_VERSION, major, EGL_CONTEXT_MINOR_VERSION, minor});
    attribs.insert(attribs.end(), {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   r.core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                          : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT});
    if (r.flags & 0x1) attribs.insert(attribs.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
    if (r.flags & 0x2) attribs.insert(attribs.end(), {EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE, EGL_TRUE});
    attribs.push_back(EGL_NONE);
    egl_.BindAPI(EGL_OPENGL_API);  // per thread
    EGLContext ctx = egl_.CreateContext(display_, EGL_NO_CONFIG_KHR, share_ctx, attribs.data());
    if (ctx == EGL_NO_CONTEXT) {
      error = "eglCreateContext failed for context " + std::to_string(id) + " (GL " + std::to_string(major) +
              "." + std::to_string(minor) + (r.core ? " core" : " compatibility") + "): " + hex(egl_.GetError());
      return false;
    }
    contexts_[id].handle = ctx;
    return true;
  }

  void destroy_context(GLuint id) override {
    std::lock_guard lock(mutex_);
    auto it = contexts_.find(id);
    if (it == contexts_.end()) return;
    if (t_current.context == id) release_locked();
    egl_.DestroyContext(display_, it->second.handle);  // frees its FBOs too
    contexts_.erase(it);
  }

  bool create_window(GLuint id, const WindowRequest& r, std::string& error) override {
    std::lock_guard lock(mutex_);
    Window& w = windows_[id];
    w.width = r.width > 0 ? r.width : 1;
    w.height = r.height > 0 ? r.height : 1;
    w.doublebuffer = r.pbuffer ? false : r.visual.doublebuffer;
    w.alpha = r.visual.alpha > 0;
    return true;
  }

  void destroy_window(GLuint id) override {
    std::lock_guard lock(mutex_);
    if (t_current.draw == id || t_current.read == id) {
      // Free this context's FBO for the window while it is current; other contexts'
      // FBOs go with their context.
      auto& ctx = contexts_.at(t_current.context);
      delete_target_locked(ctx, id);
      release_locked();
    }
    for (auto& [cid, ctx] : contexts_) ctx.targets.erase(id);
    windows_.erase(id);
  }

  void resize_window(GLuint id, int width, int height) override {
    std::lock_guard lock(mutex_);
    auto it = windows_.find(id);
    if (it == windows_.end() || width <= 0 || height <= 0) return;
    it->second.width = width;
    it->second.height = height;
    if (t_current.context && (t_current.draw == id || t_current.read == id)) refresh_locked();
  }

  bool make_current(GLuint draw, GLuint read, GLuint context, std::string& error) override {
    std::lock_guard lock(mutex_);
    if (context == 0) {
      release_locked();
      return true;
    }
    auto cit = contexts_.find(context);
    if (cit == contexts_.end()) {
      error = "glsMakeCurrent: unknown context " + std::to_string(context);
      return false;
    }
    if ((draw && !windows_.count(draw)) || (read && !windows_.count(read))) {
      error = "glsMakeCurrent: unknown window " + std::to_string(windows_.count(draw) ? read : draw);
      return false;
    }
    egl_.BindAPI(EGL_OPENGL_API);
    if (!egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, cit->second.handle)) {
      error = "eglMakeCurrent failed for context " + std::to_string(context) + ": " + hex(egl_.GetError());
      return false;
    }
    Context& ctx = cit->second;
    const auto& gl = default_framebuffer::real();
    // The app's framebuffer binding survives MakeCurrent: only where it is (still) "the
    // default framebuffer" - 0 in a fresh context, or one of our FBOs - does it move to
    // the new window's FBO.
    GLint bound_draw = 0, bound_read = 0;
    gl.glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound_draw);
    gl.glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &bound_read);
    const bool draw_is_default = bound_draw == 0 || is_ours(ctx, bound_draw);
    const bool read_is_default = bound_read == 0 || is_ours(ctx, bound_read);

    t_current = {context, draw, read ? read : draw};
    FramebufferTarget* draw_target = draw ? &target_locked(ctx, draw) : nullptr;
    FramebufferTarget* read_target = t_current.read ? &target_locked(ctx, t_current.read) : nullptr;
    default_framebuffer::set_current(draw_target, read_target);
    if (draw_is_default) gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_target ? draw_target->fbo : 0);
    if (read_is_default) gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, read_target ? read_target->fbo : 0);
    if (draw_target && !ctx.viewport_set) {
      // As with a window-system drawable: the first binding sets viewport and scissor.
      gl.glViewport(0, 0, draw_target->width, draw_target->height);
      gl.glScissor(0, 0, draw_target->width, draw_target->height);
      ctx.viewport_set = true;
    }
    return true;
  }

  void swap(GLuint id) override {
    std::lock_guard lock(mutex_);
    if (t_current.context && t_current.draw == id) refresh_locked();
  }

  bool read_frame(GLuint id, Image& out, std::string& error) override {
    std::lock_guard lock(mutex_);
    if (!t_current.context || t_current.draw != id) {
      error = "window " + std::to_string(id) + " is not current on this thread";
      return false;
    }
    FramebufferTarget& t = contexts_.at(t_current.context).targets.at(id);
    read_color(rb_, t.fbo, GL_COLOR_ATTACHMENT0, t.width, t.height, false, out);
    return true;
  }

 private:
  bool is_ours(const Context& ctx, GLint fbo) const {
    for (const auto& [win, t] : ctx.targets)
      if (GLint(t.fbo) == fbo) return true;
    return false;
  }

  // The FBO for `win` in the current context, created or resized as needed.
  FramebufferTarget& target_locked(Context& ctx, GLuint win) {
    const Window& w = windows_.at(win);
    FramebufferTarget& t = ctx.targets[win];
    const auto& gl = default_framebuffer::real();
    if (t.fbo == 0) {
      gl.glGenFramebuffers(1, &t.fbo);
      gl.glGenRenderbuffers(1, &t.color);
      gl.glGenRenderbuffers(1, &t.depth_stencil);
      t.doublebuffer = w.doublebuffer;
      t.app_draw_buffer = t.app_read_buffer = w.doublebuffer ? GL_BACK : GL_FRONT;
    }
    if (t.width != w.width || t.height != w.height) {
      GLint saved_rb = 0, saved_draw = 0;
      gl.glGetIntegerv(GL_RENDERBUFFER_BINDING, &saved_rb);
      gl.glBindRenderbuffer(GL_RENDERBUFFER, t.color);
      gl.glRenderbufferStorage(GL_RENDERBUFFER, w.alpha ? GL_RGBA8 : GL_RGB8, w.width, w.height);
      gl.glBindRenderbuffer(GL_RENDERBUFFER, t.depth_stencil);
      gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w.width, w.height);
      gl.glBindRenderbuffer(GL_RENDERBUFFER, saved_rb);
      if (t.width == 0) {  // first storage: attach
        gl.glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &saved_draw);
        gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.fbo);
        gl.glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
        gl.glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                     t.depth_stencil);
        const GLenum status = gl.glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
        gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, saved_draw);
        if (status != GL_FRAMEBUFFER_COMPLETE)
          log_(GLS_LOG_ERROR, "egl backend: window " + std::to_string(win) + " FBO incomplete: " + hex(status));
      }
      t.width = w.width;
      t.height = w.height;
    }
    return t;
  }

  void delete_target_locked(Context& ctx, GLuint win) {
    auto it = ctx.targets.find(win);
    if (it == ctx.targets.end()) return;
    const auto& gl = default_framebuffer::real();
    gl.glDeleteFramebuffers(1, &it->second.fbo);
    gl.glDeleteRenderbuffers(1, &it->second.color);
    gl.glDeleteRenderbuffers(1, &it->second.depth_stencil);
    ctx.targets.erase(it);
  }

  // Applies window sizes changed since the thread's MakeCurrent.
  void refresh_locked() {
    Context& ctx = contexts_.at(t_current.context);
    if (t_current.draw) target_locked(ctx, t_current.draw);
    if (t_current.read) target_locked(ctx, t_current.read);
  }

  void release_locked() {
    egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    default_framebuffer::set_current(nullptr, nullptr);
    t_current = {};
  }

  LogFn log_;
  void* lib_ = nullptr;
  Egl egl_{};
  EGLDisplay display_ = EGL_NO_DISPLAY;
  ReadbackGl rb_{};
  std::mutex mutex_;
  std::map<GLuint, Context> contexts_;
  std::map<GLuint, Window> windows_;
};

}  // namespace

std::unique_ptr<Backend> make_egl_backend(const BackendOptions&, LogFn log, std::string& error) {
  auto backend = std::make_unique<EglBackend>(log);
  if (!backend->open(error)) return nullptr;
  return backend;
}

}  // namespace gls::render
