// opengl_test_counter: a terminal test SPU that counts every call it receives and logs the
// window/context protocol, so the interposer's tests can check what an unmodified app's
// stream contained without a renderer. At teardown it writes
//   count <function> <n>             for every function called at least once
//   event <protocol call> <details>  for each gls* call, in order
// to its `output` file. With exit_after_swaps = N it ends the app (exit(0), so atexit
// teardown runs) at the N-th glsSwapBuffers: apps like glxgears never stop by themselves.
//
// Queries get just enough of an answer for apps to keep going (shaders compile, object
// names are non-zero, framebuffers are complete); nothing is drawn.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <map>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glstream/spu.h"

namespace {

std::atomic<uint64_t> counts[GLS_FUNCTION_COUNT];
std::mutex events_mutex;
std::vector<std::string> events;
std::string output_path;
int64_t exit_after_swaps = 0;
std::atomic<int64_t> swaps{0};
std::atomic<GLuint> next_name{1};

template <class T>
T zero() {
  if constexpr (!std::is_void_v<T>) return T{};
}

#define GLS_FUNCTION(ret, name, params, args)                   \
  ret count_##name params {                                     \
    counts[GLS_FN_##name].fetch_add(1, std::memory_order_relaxed); \
    return zero<ret>();                                         \
  }
#include "glstream/gl_functions.inc"
#undef GLS_FUNCTION

void add_event(std::string text) {
  std::lock_guard lock(events_mutex);
  events.push_back(std::move(text));
}

std::string attribs_text(const GLint* a) {
  std::string s;
  for (; a && a[0]; a += 2) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " 0x%x=%d", a[0], a[1]);
    s += buf;
  }
  return s;
}

#define COUNT(name) counts[GLS_FN_##name].fetch_add(1, std::memory_order_relaxed)

const GLubyte* get_string(GLenum name) {
  COUNT(glGetString);
  switch (name) {
    case GL_VENDOR: return reinterpret_cast<const GLubyte*>("glstream");
    case GL_RENDERER: return reinterpret_cast<const GLubyte*>("glstream test counter");
    case GL_VERSION: return reinterpret_cast<const GLubyte*>("2.1 glstream-counter");
    case GL_SHADING_LANGUAGE_VERSION: return reinterpret_cast<const GLubyte*>("1.20");
    default: return reinterpret_cast<const GLubyte*>("");
  }
}
void get_integerv(GLenum pname, GLint* data) {
  COUNT(glGetIntegerv);
  if (data) *data = 0;
}
// Shader sources, for the apps (glmark2) that read back what they uploaded.
std::mutex sources_mutex;
std::map<GLuint, std::string> sources;

void shader_source(GLuint shader, GLsizei count, const GLchar* const* strings, const GLint* lengths) {
  COUNT(glShaderSource);
  std::string text;
  for (GLsizei i = 0; i < count; ++i)
    text.append(strings[i], lengths && lengths[i] >= 0 ? size_t(lengths[i]) : std::strlen(strings[i]));
  std::lock_guard lock(sources_mutex);
  sources[shader] = std::move(text);
}
void get_shader_source(GLuint shader, GLsizei size, GLsizei* length, GLchar* out) {
  COUNT(glGetShaderSource);
  std::lock_guard lock(sources_mutex);
  const std::string& text = sources[shader];
  GLsizei n = size > 0 ? std::min<GLsizei>(size - 1, GLsizei(text.size())) : 0;
  if (out && size > 0) {
    std::memcpy(out, text.data(), n);
    out[n] = '\0';
  }
  if (length) *length = n;
}
void get_shaderiv(GLuint shader, GLenum pname, GLint* params) {
  COUNT(glGetShaderiv);
  if (pname == GL_SHADER_SOURCE_LENGTH) {
    std::lock_guard lock(sources_mutex);
    *params = GLint(sources[shader].size() + 1);
  } else {
    *params = pname == GL_INFO_LOG_LENGTH ? 0 : GL_TRUE;
  }
}
void get_programiv(GLuint, GLenum pname, GLint* params) {
  COUNT(glGetProgramiv);
  *params = pname == GL_INFO_LOG_LENGTH ? 0 : GL_TRUE;
}
void info_log(GLuint, GLsizei size, GLsizei* length, GLchar* log) {
  if (length) *length = 0;
  if (log && size > 0) log[0] = '\0';
}
void get_shader_info_log(GLuint s, GLsizei size, GLsizei* length, GLchar* log) {
  COUNT(glGetShaderInfoLog);
  info_log(s, size, length, log);
}
void get_program_info_log(GLuint p, GLsizei size, GLsizei* length, GLchar* log) {
  COUNT(glGetProgramInfoLog);
  info_log(p, size, length, log);
}
GLuint create_shader(GLenum) {
  COUNT(glCreateShader);
  return next_name++;
}
GLuint create_program() {
  COUNT(glCreateProgram);
  return next_name++;
}
void fill_names(GLsizei n, GLuint* names) {
  for (GLsizei i = 0; i < n; ++i) names[i] = next_name++;
}
#define GEN(fn)                    \
  void gen_##fn(GLsizei n, GLuint* names) { \
    COUNT(fn);                     \
    fill_names(n, names);          \
  }
GEN(glGenBuffers)
GEN(glGenTextures)
GEN(glGenFramebuffers)
GEN(glGenRenderbuffers)
GEN(glGenVertexArrays)
GEN(glGenQueries)
GLuint gen_lists(GLsizei range) {
  COUNT(glGenLists);
  GLuint first = next_name;
  next_name += range;
  return first;
}
GLenum check_framebuffer_status(GLenum) {
  COUNT(glCheckFramebufferStatus);
  return GL_FRAMEBUFFER_COMPLETE;
}

void context_create(GLuint ctx, GLuint share, const GLint* attribs) {
  COUNT(glsContextCreate);
  add_event("glsContextCreate ctx=" + std::to_string(ctx) + " share=" + std::to_string(share) + attribs_text(attribs));
}
void context_destroy(GLuint ctx) {
  COUNT(glsContextDestroy);
  add_event("glsContextDestroy ctx=" + std::to_string(ctx));
}
void window_create(GLuint win, GLuint64 native, const GLchar* display, const GLint* attribs) {
  COUNT(glsWindowCreate);
  char buf[128];
  std::snprintf(buf, sizeof buf, "glsWindowCreate win=%u native=0x%llx display=%s", win,
                static_cast<unsigned long long>(native), display ? display : "(null)");
  add_event(buf + attribs_text(attribs));
}
void window_destroy(GLuint win) {
  COUNT(glsWindowDestroy);
  add_event("glsWindowDestroy win=" + std::to_string(win));
}
void window_size(GLuint win, GLint w, GLint h) {
  COUNT(glsWindowSize);
  add_event("glsWindowSize win=" + std::to_string(win) + " " + std::to_string(w) + "x" + std::to_string(h));
}
void make_current(GLuint draw, GLuint read, GLuint ctx) {
  // Not logged as an event: freeglut makes current several times per frame.
  COUNT(glsMakeCurrent);
}
void swap_interval(GLuint win, GLint interval) {
  COUNT(glsSwapInterval);
  add_event("glsSwapInterval win=" + std::to_string(win) + " " + std::to_string(interval));
}
void swap_buffers(GLuint win) {
  COUNT(glsSwapBuffers);
  if (exit_after_swaps > 0 && ++swaps == exit_after_swaps) std::exit(0);
}

void write_report() {
  FILE* out = output_path.empty() ? stderr : std::fopen(output_path.c_str(), "w");
  if (!out) {
    std::fprintf(stderr, "opengl_test_counter: cannot write %s\n", output_path.c_str());
    return;
  }
  for (int id = 0; id < GLS_FUNCTION_COUNT; ++id)
    if (uint64_t n = counts[id].load())
      std::fprintf(out, "count %s %llu\n", gls_function_table[id].name, static_cast<unsigned long long>(n));
  std::lock_guard lock(events_mutex);
  for (const auto& e : events) std::fprintf(out, "event %s\n", e.c_str());
  if (out != stderr) std::fclose(out);
}

int create(const GlsSpuCreateArgs* args, char* error, size_t error_size) {
  const char* path = args->host->option_string(args->options, "output");
  output_path = path ? path : "";
  exit_after_swaps = args->host->option_int(args->options, "exit_after_swaps");
  GlsDispatch* t = args->self;
#define GLS_FUNCTION(ret, name, params, args) t->name = count_##name;
#include "glstream/gl_functions.inc"
#undef GLS_FUNCTION
  t->glGetString = get_string;
  t->glGetIntegerv = get_integerv;
  t->glGetShaderiv = get_shaderiv;
  t->glShaderSource = shader_source;
  t->glGetShaderSource = get_shader_source;
  t->glGetProgramiv = get_programiv;
  t->glGetShaderInfoLog = get_shader_info_log;
  t->glGetProgramInfoLog = get_program_info_log;
  t->glCreateShader = create_shader;
  t->glCreateProgram = create_program;
  t->glGenBuffers = gen_glGenBuffers;
  t->glGenTextures = gen_glGenTextures;
  t->glGenFramebuffers = gen_glGenFramebuffers;
  t->glGenRenderbuffers = gen_glGenRenderbuffers;
  t->glGenVertexArrays = gen_glGenVertexArrays;
  t->glGenQueries = gen_glGenQueries;
  t->glGenLists = gen_lists;
  t->glCheckFramebufferStatus = check_framebuffer_status;
  t->glsContextCreate = context_create;
  t->glsContextDestroy = context_destroy;
  t->glsWindowCreate = window_create;
  t->glsWindowDestroy = window_destroy;
  t->glsWindowSize = window_size;
  t->glsMakeCurrent = make_current;
  t->glsSwapInterval = swap_interval;
  t->glsSwapBuffers = swap_buffers;
  return 0;
}

const GlsOptionDecl kOptions[] = {
    {"output", GLS_OPTION_STRING, "\"\"", "file for the report (empty: stderr)", nullptr, 0, 0, 0},
    {"exit_after_swaps", GLS_OPTION_INT, "0", "exit(0) at this many glsSwapBuffers (0: never)", nullptr, 0, 0, 1e9},
};

const GlsSpuDescriptor kDescriptor = {
    GLS_SPU_ABI_VERSION, GLS_API_HASH, "opengl_test_counter", nullptr,
    "test SPU: counts calls and logs the window/context protocol",
    kOptions, sizeof(kOptions) / sizeof(kOptions[0]), create, write_report, 0};

}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &kDescriptor; }
