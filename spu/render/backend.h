// The interface every real-GL backend (glx, egl, osmesa) implements. The render SPU's
// gls* slots parse the protocol's attribute lists into these requests and call the
// backend; ids are the caller's (see glapi/glstream.xml). Each backend keeps its own
// id -> object maps behind its own mutex, because the protocol may arrive on any thread.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/spu.h"

namespace gls::render {

// Visual bits from GLS_RED_SIZE..GLS_SAMPLES; defaults are what a plain glXChooseVisual
// RGBA double-buffered request gives on Mesa.
struct VisualRequest {
  int red = 8, green = 8, blue = 8, alpha = 0;
  int depth = 24, stencil = 8, accum = 0, samples = 0;
  bool doublebuffer = true;
};

struct ContextRequest {
  int major = 0, minor = 0;  // 0.0: the backend's default (compatibility, newest)
  bool core = false;
  int flags = 0;             // GLX_CONTEXT_*_BIT_ARB values
  VisualRequest visual;
};

struct WindowRequest {
  uint64_t native_window = 0;  // the app's X Window, 0 for pbuffers / none
  std::string display_name;    // as the app opened it; empty: $DISPLAY
  VisualRequest visual;
  int width = 0, height = 0;
  bool pbuffer = false;
};

// A frame read back from a window: RGBA8, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual const char* name() const = 0;
  // Real GL entry point by name; never NULL for a name the library knows.
  virtual void* get_proc(const char* name) = 0;

  virtual bool create_context(GLuint id, GLuint share, const ContextRequest& request,
                              std::string& error) = 0;
  virtual void destroy_context(GLuint id) = 0;
  virtual bool create_window(GLuint id, const WindowRequest& request, std::string& error) = 0;
  virtual void destroy_window(GLuint id) = 0;
  virtual void resize_window(GLuint id, int width, int height) = 0;
  virtual void move_window(GLuint id, int x, int y) {}
  virtual void show_window(GLuint id, bool visible) {}
  // On the calling thread; (0, 0, 0) releases.
  virtual bool make_current(GLuint draw, GLuint read, GLuint context, std::string& error) = 0;
  // Presents the back buffer (no-op where nothing is shown).
  virtual void swap(GLuint id) = 0;
  virtual void set_swap_interval(GLuint id, int interval) {}
  // Reads the window's colour buffer (the one being presented). The window's context is
  // current on the calling thread. False with a reason when that is not the case.
  virtual bool read_frame(GLuint id, Image& out, std::string& error) = 0;
  // Lets a backend wrap GL slots (egl maps the default framebuffer to its FBOs).
  virtual void install_intercepts(GlsDispatch* self) {}
};

struct BackendOptions {
  std::string node_name;
  bool in_app_process = true;
  bool own_window = false;
  bool vsync = false;
  int geometry[4] = {0, 0, 0, 0};  // x, y, w, h; w/h 0: follow the app's size
  std::string title;
};

using LogFn = void (*)(int level, const std::string& message);  // GlsLogLevel values

std::unique_ptr<Backend> make_glx_backend(const BackendOptions& options, LogFn log,
                                          std::string& error);
std::unique_ptr<Backend> make_egl_backend(const BackendOptions& options, LogFn log,
                                          std::string& error);
std::unique_ptr<Backend> make_osmesa_backend(const BackendOptions& options, LogFn log,
                                             std::string& error);

// Mesa offers GL 4.5 at most; asks for more are clamped (with a warning by the caller).
inline bool clamp_gl_version(int& major, int& minor) {
  if (major > 4 || (major == 4 && minor > 5)) {
    major = 4;
    minor = 5;
    return true;
  }
  return false;
}

}  // namespace gls::render
