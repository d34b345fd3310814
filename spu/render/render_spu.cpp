// The render SPU: the end of every chain. Every GL slot is a real GL entry point from the
// chosen backend's GetProcAddress on a privately dlopen()ed library; never a linked gl*
// symbol (in the app process those are the interposer's). Our own gls* slots manage real
// contexts and windows; frames end at glsSwapBuffers (and at glFinish/glFlush on
// single-buffered windows), where they are optionally saved, counted and presented.
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <vector>
#include <map>
#include <mutex>

#include "backend.h"
#include "frame_saver.h"
#include "glstream/gl_api_info.h"
#include "glstream/spu.h"
#include "options.h"

namespace gls::render {
namespace {

using Clock = std::chrono::steady_clock;

struct State {
  const GlsHost* host = nullptr;
  std::unique_ptr<Backend> backend;
  GlsDispatch real{};  // the backend's slots before our frame wrappers
  FrameSaver saver;
  int64_t exit_after_frames = 0;
  std::mutex mutex;                      // everything below
  std::map<GLuint, bool> doublebuffered;  // per window
  std::map<GLuint, bool> has_alpha;       // per window: false saves alpha as 255, as natively
  uint64_t frames = 0;
  Clock::time_point first_frame, last_frame;
  bool finished = false;
  bool warned_read = false;
};
State g;

struct Current {
  GLuint draw = 0;
  bool single_buffered = false;
};
thread_local Current t_current;

void log(int level, const std::string& message) {
  if (g.host) g.host->log(GlsLogLevel(level), "render", message.c_str());
}

VisualRequest parse_visual(const GLint* attribs, ContextRequest* context, WindowRequest* window) {
  VisualRequest v;
  for (const GLint* a = attribs; a && a[0] != 0; a += 2) {
    const GLint value = a[1];
    switch (GLenum(a[0])) {
      case GLS_RED_SIZE: v.red = value; break;
      case GLS_GREEN_SIZE: v.green = value; break;
      case GLS_BLUE_SIZE: v.blue = value; break;
      case GLS_ALPHA_SIZE: v.alpha = value; break;
      case GLS_DEPTH_SIZE: v.depth = value; break;
      case GLS_STENCIL_SIZE: v.stencil = value; break;
      case GLS_ACCUM_SIZE: v.accum = value; break;
      case GLS_SAMPLES: v.samples = value; break;
      case GLS_DOUBLEBUFFER: v.doublebuffer = value != 0; break;
      case GLS_CONTEXT_MAJOR_VERSION: if (context) context->major = value; break;
      case GLS_CONTEXT_MINOR_VERSION: if (context) context->minor = value; break;
      case GLS_CONTEXT_PROFILE_CORE: if (context) context->core = value != 0; break;
      case GLS_CONTEXT_FLAGS: if (context) context->flags = value; break;
      case GLS_WINDOW_WIDTH: if (window) window->width = value; break;
      case GLS_WINDOW_HEIGHT: if (window) window->height = value; break;
      case GLS_WINDOW_IS_PBUFFER: if (window) window->pbuffer = value != 0; break;
      default: break;  // GLS_STEREO and future attributes: not supported, ignored
    }
  }
  return v;
}

void log_statistics() {
  std::string text = "rendered " + std::to_string(g.frames) + " frames with the " + g.backend->name() + " backend";
  const double seconds = std::chrono::duration<double>(g.last_frame - g.first_frame).count();
  if (g.frames > 1 && seconds > 0) text += ", " + std::to_string(double(g.frames - 1) / seconds) + " fps average";
  log(GLS_LOG_INFO, text);
}

// Writes what is pending and logs the totals, once.
void finish_locked() {
  if (g.finished) return;
  g.finished = true;
  std::string error;
  if (!g.saver.flush(error)) log(GLS_LOG_ERROR, error);
  if (g.backend) log_statistics();
}

// A frame of `window` is complete: save it (before the swap: the back buffer is what is
// about to be shown), count it, and stop the process when asked to.
void end_frame(GLuint window, bool present) {
  std::unique_lock lock(g.mutex);
  const uint64_t frame = g.frames;
  if (g.saver.wants(frame)) {
    Image image;
    std::string error;
    if (!g.backend->read_frame(window, image, error)) {
      if (!g.warned_read) log(GLS_LOG_WARNING, "cannot save frame " + std::to_string(frame) + ": " + error);
      g.warned_read = true;
    } else {
      // OSMesa's buffer always stores alpha; a window without alpha bits reads as opaque.
      if (!g.has_alpha[window])
        for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
      if (!g.saver.save(frame, std::move(image), error)) log(GLS_LOG_ERROR, error);
    }
  }
  lock.unlock();
  if (present) g.backend->swap(window);
  lock.lock();
  g.last_frame = Clock::now();
  if (g.frames++ == 0) g.first_frame = g.last_frame;
  if (g.exit_after_frames > 0 && g.frames == uint64_t(g.exit_after_frames)) {
    finish_locked();
    lock.unlock();
    log(GLS_LOG_INFO, "exit_after_frames=" + std::to_string(g.exit_after_frames) + " reached: exiting");
    exit(0);
  }
}

// ---- our own slots ----
void GLAPIENTRY context_create(GLuint id, GLuint share, const GLint* attribs) {
  ContextRequest r;
  r.visual = parse_visual(attribs, &r, nullptr);
  const int asked_major = r.major, asked_minor = r.minor;
  if (clamp_gl_version(r.major, r.minor))
    log(GLS_LOG_WARNING, "context " + std::to_string(id) + " asks for GL " + std::to_string(asked_major) + "." +
                             std::to_string(asked_minor) + "; Mesa offers 4.5 at most: creating 4.5");
  std::string error;
  if (!g.backend->create_context(id, share, r, error)) log(GLS_LOG_ERROR, error);
}
void GLAPIENTRY context_destroy(GLuint id) { g.backend->destroy_context(id); }

void GLAPIENTRY window_create(GLuint id, GLuint64 native, const GLchar* display, const GLint* attribs) {
  WindowRequest r;
  r.native_window = native;
  r.display_name = display ? display : "";
  r.visual = parse_visual(attribs, nullptr, &r);
  std::string error;
  if (!g.backend->create_window(id, r, error)) return log(GLS_LOG_ERROR, error);
  std::lock_guard lock(g.mutex);
  g.doublebuffered[id] = r.visual.doublebuffer && !r.pbuffer;
  g.has_alpha[id] = r.visual.alpha > 0;
}
void GLAPIENTRY window_destroy(GLuint id) {
  if (t_current.draw == id) t_current = {};
  g.backend->destroy_window(id);
  std::lock_guard lock(g.mutex);
  g.doublebuffered.erase(id);
  g.has_alpha.erase(id);
}
void GLAPIENTRY window_size(GLuint id, GLint w, GLint h) { g.backend->resize_window(id, w, h); }
void GLAPIENTRY window_position(GLuint id, GLint x, GLint y) { g.backend->move_window(id, x, y); }
void GLAPIENTRY window_show(GLuint id, GLboolean visible) { g.backend->show_window(id, visible != 0); }

void GLAPIENTRY make_current(GLuint draw, GLuint read, GLuint context) {
  std::string error;
  if (!g.backend->make_current(draw, read, context, error)) {
    t_current = {};
    return log(GLS_LOG_ERROR, error);
  }
  std::lock_guard lock(g.mutex);
  auto it = g.doublebuffered.find(draw);
  t_current = {context ? draw : 0, it != g.doublebuffered.end() && !it->second};
}
void GLAPIENTRY swap_buffers(GLuint id) { end_frame(id, true); }
void GLAPIENTRY swap_interval(GLuint id, GLint interval) { g.backend->set_swap_interval(id, interval); }

// Single-buffered windows end frames with glFlush/glFinish.
void GLAPIENTRY flush() {
  g.real.glFlush();
  if (t_current.single_buffered) end_frame(t_current.draw, false);
}
void GLAPIENTRY finish() {
  g.real.glFinish();
  if (t_current.single_buffered) end_frame(t_current.draw, false);
}

// The parallel API: one stream ends here, so there is nothing to wait for.
void GLAPIENTRY barrier_create(GLuint, GLuint) {}
void GLAPIENTRY barrier_destroy(GLuint) {}
void GLAPIENTRY barrier_exec(GLuint) {}
void GLAPIENTRY semaphore_create(GLuint, GLuint) {}
void GLAPIENTRY semaphore_destroy(GLuint) {}
void GLAPIENTRY semaphore_p(GLuint) {}
void GLAPIENTRY semaphore_v(GLuint) {}

// Slots the backend has no entry point for (OSMesaGetProcAddress returns NULL for names
// it lacks, e.g. glGetnCompressedTexImage): report the first call of each by name through
// the host's generic interception; without it, a silent stub that returns 0.
uintptr_t GLAPIENTRY missing_function() { return 0; }
void report_missing(void*, const GlsCall* call) {
  static std::mutex mutex;
  static std::vector<bool> reported(GLS_FUNCTION_COUNT);
  std::lock_guard lock(mutex);
  if (reported[call->function]) return;
  reported[call->function] = true;
  log(GLS_LOG_WARNING, std::string(gls_function_table[call->function].name) + " is not available with the " +
                           g.backend->name() + " backend: call ignored");
  if (call->result) memset(call->result, 0, sizeof(uint64_t));
}
void fill_missing(GlsDispatch* self) {
  void** slots = reinterpret_cast<void**>(self);
  std::vector<const char*> names;
  for (size_t i = 0; i < GLS_FUNCTION_COUNT; ++i)
    if (!slots[i]) names.push_back(gls_function_table[i].name);
  if (names.empty()) return;
  log(GLS_LOG_DEBUG, std::to_string(names.size()) + " GL functions are not available with the " +
                         g.backend->name() + " backend");
  for (size_t i = 0; i < GLS_FUNCTION_COUNT; ++i)
    if (!slots[i]) slots[i] = reinterpret_cast<void*>(missing_function);
  if (!g.host->intercept) return;
  names.push_back(nullptr);
  static GlsDispatch unused_forward;
  if (g.host->intercept(self, names.data(), report_missing, nullptr, &unused_forward) < 0)
    log(GLS_LOG_WARNING, "could not install reporting for the missing GL functions");
}

std::unique_ptr<Backend> open_backend(const std::string& choice, const BackendOptions& options, std::string& error) {
  if (choice == "glx") return make_glx_backend(options, log, error);
  if (choice == "egl") return make_egl_backend(options, log, error);
  if (choice == "osmesa") return make_osmesa_backend(options, log, error);
  // auto: the first that opens; the reasons the others failed go to the debug log.
  for (auto make : {make_glx_backend, make_egl_backend, make_osmesa_backend}) {
    std::string reason;
    if (auto backend = make(options, log, reason)) return backend;
    log(GLS_LOG_DEBUG, "backend=auto: " + reason);
    error += (error.empty() ? "" : "; ") + reason;
  }
  error = "backend=auto: no backend opens: " + error;
  return nullptr;
}

int create(const GlsSpuCreateArgs* args, char* error_out, size_t error_size) {
  auto fail = [&](const std::string& message) {
    snprintf(error_out, error_size, "%s", message.c_str());
    return 1;
  };
  // A fresh chain after an earlier one's destroy() starts from zero.
  g.saver = FrameSaver();
  g.frames = 0;
  g.finished = false;
  g.warned_read = false;
  g.doublebuffered.clear();
  g.has_alpha.clear();
  g.host = args->host;
  const GlsHost* h = args->host;
  const GlsOptions* o = args->options;
  BackendOptions options;
  options.node_name = args->node_name ? args->node_name : "";
  options.in_app_process = args->in_app_process != 0;
  options.own_window = h->option_bool(o, "own_window");
  options.vsync = h->option_bool(o, "vsync");
  int64_t geometry[4] = {0, 0, 0, 0};
  h->option_ints(o, "window_geometry", geometry, 4);
  for (int i = 0; i < 4; ++i) options.geometry[i] = int(geometry[i]);
  options.title = h->option_string(o, "window_title");
  if (options.title.empty()) options.title = "glstream: " + options.node_name;

  std::string error;
  if (!g.saver.configure(h->option_string(o, "save_frames"), h->option_string(o, "save_which"), error))
    return fail("render: " + error);
  g.exit_after_frames = h->option_int(o, "exit_after_frames");

  const std::string choice = h->option_string(o, "backend");
  g.backend = open_backend(choice, options, error);
  if (!g.backend) return fail("render: " + error);
  log(GLS_LOG_INFO, std::string("using the ") + g.backend->name() + " backend" +
                        (choice == "auto" ? " (backend=auto)" : ""));

  GlsDispatch* self = args->self;
  void** slots = reinterpret_cast<void**>(self);
  for (size_t i = 0; i < GLS_FUNCTION_COUNT; ++i) {
    const GlsFunctionInfo& f = gls_function_table[i];
    if (f.origin == GLS_ORIGIN_CORE || f.origin == GLS_ORIGIN_EXTENSION) slots[i] = g.backend->get_proc(f.name);
  }
  self->glsContextCreate = context_create;
  self->glsContextDestroy = context_destroy;
  self->glsWindowCreate = window_create;
  self->glsWindowDestroy = window_destroy;
  self->glsWindowSize = window_size;
  self->glsWindowPosition = window_position;
  self->glsWindowShow = window_show;
  self->glsMakeCurrent = make_current;
  self->glsSwapBuffers = swap_buffers;
  self->glsSwapInterval = swap_interval;
  self->glBarrierCreateCR = barrier_create;
  self->glBarrierDestroyCR = barrier_destroy;
  self->glBarrierExecCR = barrier_exec;
  self->glSemaphoreCreateCR = semaphore_create;
  self->glSemaphoreDestroyCR = semaphore_destroy;
  self->glSemaphorePCR = semaphore_p;
  self->glSemaphoreVCR = semaphore_v;
  fill_missing(self);
  g.backend->install_intercepts(self);
  g.real = *self;
  self->glFlush = flush;
  self->glFinish = finish;
  for (size_t i = 0; i < GLS_FUNCTION_COUNT; ++i)
    if (!slots[i]) return fail(std::string("render: slot ") + gls_function_table[i].name + " left empty");
  return 0;
}

void destroy() {
  {
    std::lock_guard lock(g.mutex);
    finish_locked();
  }
  g.backend.reset();
}

const GlsSpuDescriptor k_descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .api_hash = GLS_API_HASH,
    .name = "render",
    .super_name = nullptr,
    .summary = "executes the stream on real GL (glx, egl or osmesa); saves frames as PNG",
    .options = k_options,
    .option_count = k_option_count,
    .create = create,
    .destroy = destroy,
    .flags = 0,  // one instance: GL state is process-wide anyway
};

}  // namespace
}  // namespace gls::render

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &gls::render::k_descriptor; }
