#include "local_state.h"

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glstream/state/context.h"
#include "format_cache.h"
#include "program_cache.h"

namespace gls::send {
namespace {

struct AppContext {
  bool attributes_ok = true;  // created without version/profile/flags attributes
  int stencil_bits = -1;      // GLS_STENCIL_SIZE of its visual; -1: not given
  int doublebuffer = -1;      // GLS_DOUBLEBUFFER of its visual; -1: not given
  GLuint draw = 0, read = 0;  // the drawables it was last made current with
  bool started = false;       // made current once
  std::unique_ptr<state::Context> state;      // null: state queries go to the server
  const net::GlConstants* constants = nullptr;  // null: limits go to the server
  bool in_sync = true;        // false once a call the tracker cannot follow passed
  GLenum query_error = GL_NO_ERROR;  // raised by a query answered locally
  // In a share group: its objects change where its tracker cannot see. Set by the thread
  // creating a sharing context; the owning thread then leaves the objects to GL.
  std::atomic<bool> shares_objects{false};
  ProgramCache programs;  // its programs' interfaces (program_cache.h), unless it shares objects
  FormatCache formats;    // driver-chosen format facts (format_cache.h)
};

const GlsHost* host = nullptr;
GlsDispatch forward{};         // the sending table, as it was before local answers
GlsDispatch server_queries{};  // forward, with the server's constant limits answered (the tracker's child)
GlsDispatch local_entries{};   // the tracker's query entries
GlsDispatch follow_lost{};     // original slots of the calls the tracker cannot follow
std::function<const net::GlConstants&()> constants_of_thread;
std::function<uint64_t()> round_trips_of_thread;

std::mutex mutex;  // contexts and window_sizes (contexts are used by one thread at a time)
std::map<GLuint, std::unique_ptr<AppContext>> contexts;
std::map<GLuint, std::pair<GLint, GLint>> window_sizes;
std::map<GLuint, DrawableVisual> window_visuals;  // (format_cache.h; under `mutex` too)
std::atomic<uint64_t> local_answers{0}, untracked{0}, lost_sync{0};
std::atomic<const char*> first_lost_sync{nullptr};
thread_local AppContext* current = nullptr;

void point_tracking() {
  AppContext* a = current;
  state::current_tracking() = {a && a->state && a->in_sync ? a->state.get() : nullptr, &server_queries};
}

// The attribute list's value for `name`, if present (GLS_* pairs ending in 0).
template <class F>
void each_attribute(const GLint* attribs, F f) {
  for (int i = 0; attribs && attribs[i] != GLS_NONE && i < 256; i += 2) f(attribs[i], attribs[i + 1]);
}

int limit_int(const net::GlConstants& c, GLenum pname, int fallback, int component = 0) {
  const net::GlConstantLimit* l = c.find(pname);
  return l && int(l->values.size()) > component ? l->values[component].integer : fallback;
}
float limit_float(const net::GlConstants& c, GLenum pname, float fallback, int component) {
  const net::GlConstantLimit* l = c.find(pname);
  return l && int(l->values.size()) > component ? l->values[component].float_value : fallback;
}

// The tracker's limits as the server's GL has them (defaults: llvmpipe's, for a limit
// the server did not report).
state::Limits limits_from(const net::GlConstants& c, int stencil_bits, int doublebuffer) {
  state::Limits l;
  l.max_combined_texture_image_units = limit_int(c, GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, l.max_combined_texture_image_units);
  l.max_texture_units = limit_int(c, GL_MAX_TEXTURE_UNITS, l.max_texture_units);
  l.max_texture_coords = limit_int(c, GL_MAX_TEXTURE_COORDS, l.max_texture_coords);
  l.max_program_matrices = limit_int(c, GL_MAX_PROGRAM_MATRICES_ARB, l.max_program_matrices);
  l.max_lights = limit_int(c, GL_MAX_LIGHTS, l.max_lights);
  l.max_draw_buffers = limit_int(c, GL_MAX_DRAW_BUFFERS, l.max_draw_buffers);
  l.max_viewports = limit_int(c, GL_MAX_VIEWPORTS, l.max_viewports);
  l.max_uniform_buffer_bindings = limit_int(c, GL_MAX_UNIFORM_BUFFER_BINDINGS, l.max_uniform_buffer_bindings);
  l.max_shader_storage_buffer_bindings = limit_int(c, GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, l.max_shader_storage_buffer_bindings);
  l.max_atomic_counter_buffer_bindings = limit_int(c, GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS, l.max_atomic_counter_buffer_bindings);
  l.max_transform_feedback_buffers = limit_int(c, GL_MAX_TRANSFORM_FEEDBACK_BUFFERS, l.max_transform_feedback_buffers);
  l.max_image_units = limit_int(c, GL_MAX_IMAGE_UNITS, l.max_image_units);
  l.max_sample_mask_words = limit_int(c, GL_MAX_SAMPLE_MASK_WORDS, l.max_sample_mask_words);
  l.uniform_buffer_offset_alignment = limit_int(c, GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, l.uniform_buffer_offset_alignment);
  l.shader_storage_buffer_offset_alignment =
      limit_int(c, GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, l.shader_storage_buffer_offset_alignment);
  l.viewport_bounds[0] = limit_float(c, GL_VIEWPORT_BOUNDS_RANGE, l.viewport_bounds[0], 0);
  l.viewport_bounds[1] = limit_float(c, GL_VIEWPORT_BOUNDS_RANGE, l.viewport_bounds[1], 1);
  l.max_patch_vertices = limit_int(c, GL_MAX_PATCH_VERTICES, l.max_patch_vertices);
  l.max_viewport_dims[0] = limit_int(c, GL_MAX_VIEWPORT_DIMS, l.max_viewport_dims[0], 0);
  l.max_viewport_dims[1] = limit_int(c, GL_MAX_VIEWPORT_DIMS, l.max_viewport_dims[1], 1);
  // Mesa starts GL_POINT_SIZE_MAX at the larger of the aliased and smooth maximum.
  l.max_point_size = std::max(limit_float(c, GL_ALIASED_POINT_SIZE_RANGE, l.max_point_size, 1),
                              limit_float(c, GL_POINT_SIZE_RANGE, 0.0f, 1));
  l.max_vertex_attribs = std::min<int>(limit_int(c, GL_MAX_VERTEX_ATTRIBS, l.max_vertex_attribs), state::kVertexAttribArrays);
  l.max_vertex_attrib_bindings = std::min<int>(limit_int(c, GL_MAX_VERTEX_ATTRIB_BINDINGS, l.max_vertex_attrib_bindings),
                                               state::kVertexAttribArrays);
  l.max_vertex_attrib_stride = limit_int(c, GL_MAX_VERTEX_ATTRIB_STRIDE, l.max_vertex_attrib_stride);
  l.max_vertex_attrib_relative_offset =
      limit_int(c, GL_MAX_VERTEX_ATTRIB_RELATIVE_OFFSET, l.max_vertex_attrib_relative_offset);
  l.max_framebuffer_width = limit_int(c, GL_MAX_FRAMEBUFFER_WIDTH, l.max_framebuffer_width);
  l.max_framebuffer_height = limit_int(c, GL_MAX_FRAMEBUFFER_HEIGHT, l.max_framebuffer_height);
  l.max_framebuffer_layers = limit_int(c, GL_MAX_FRAMEBUFFER_LAYERS, l.max_framebuffer_layers);
  l.max_framebuffer_samples = limit_int(c, GL_MAX_FRAMEBUFFER_SAMPLES, l.max_framebuffer_samples);
  l.max_color_attachments = limit_int(c, GL_MAX_COLOR_ATTACHMENTS, l.max_color_attachments);
  l.max_renderbuffer_size = limit_int(c, GL_MAX_RENDERBUFFER_SIZE, l.max_renderbuffer_size);
  // Mesa's level counts: ffs(util_next_power_of_two(size)).
  const auto levels = [&](GLenum pname, int fallback) {
    const int size = limit_int(c, pname, 1 << (fallback - 1));
    int n = 1;
    while (n < 31 && (1 << (n - 1)) < size) ++n;
    return n;
  };
  l.max_texture_levels = levels(GL_MAX_TEXTURE_SIZE, l.max_texture_levels);
  l.max_3d_texture_levels = levels(GL_MAX_3D_TEXTURE_SIZE, l.max_3d_texture_levels);
  l.max_cube_texture_levels = levels(GL_MAX_CUBE_MAP_TEXTURE_SIZE, l.max_cube_texture_levels);
  l.max_array_texture_layers = limit_int(c, GL_MAX_ARRAY_TEXTURE_LAYERS, l.max_array_texture_layers);
  l.max_name_stack_depth = limit_int(c, GL_MAX_NAME_STACK_DEPTH, l.max_name_stack_depth);
  l.max_pixel_map_table = std::min(limit_int(c, GL_MAX_PIXEL_MAP_TABLE, l.max_pixel_map_table), state::kMaxPixelMapTable);
  l.max_eval_order = limit_int(c, GL_MAX_EVAL_ORDER, l.max_eval_order);
  if (stencil_bits >= 0) l.stencil_bits = stencil_bits;
  if (doublebuffer >= 0) l.doublebuffer = doublebuffer != 0;
  return l;
}

state::ServerStrings strings_from(const net::GlConstants& c) {
  state::ServerStrings s;
  s.vendor = c.vendor;
  s.renderer = c.renderer;
  s.version = c.version;
  s.shading_language_version = c.shading_language_version;
  s.extensions_string = c.extensions_string;
  s.extensions = c.extensions;
  return s;
}

// The first make-current: decide whether this context is answered locally.
void start(AppContext* a, GLuint draw) {
  a->started = true;
  if (!a->attributes_ok) {
    untracked++;
    return;
  }
  const net::GlConstants& c = constants_of_thread();
  if (!c.present) {
    untracked++;
    return;
  }
  std::pair<GLint, GLint> size{-1, -1};
  {
    std::lock_guard lock(mutex);
    if (auto it = window_sizes.find(draw); it != window_sizes.end()) size = it->second;
  }
  a->constants = &c;
  if (size.first < 0 || size.second < 0) {
    untracked++;  // the initial viewport would be a guess
    return;
  }
  a->state = std::make_unique<state::Context>(1u, limits_from(c, a->stencil_bits, a->doublebuffer));
  a->state->set_server_strings(strings_from(c));
  a->state->set_initial_drawable(size.first, size.second);
  if (a->shares_objects) a->state->leave_objects_to_gl();
}

// --- the window-system commands ---
void GLAPIENTRY context_create(GLuint id, GLuint share, const GLint* attribs) {
  auto a = std::make_unique<AppContext>();
  each_attribute(attribs, [&](GLint name, GLint value) {
    if (name == GLS_CONTEXT_MAJOR_VERSION || name == GLS_CONTEXT_MINOR_VERSION || name == GLS_CONTEXT_PROFILE_CORE ||
        (name == GLS_CONTEXT_FLAGS && value != 0))
      a->attributes_ok = false;
    if (name == GLS_STENCIL_SIZE) a->stencil_bits = value;
    if (name == GLS_DOUBLEBUFFER) a->doublebuffer = value;
  });
  {
    std::lock_guard lock(mutex);
    // Each tracker sees one context's calls: object queries of shared contexts go to GL.
    if (auto s = contexts.find(share); share != 0 && s != contexts.end()) {
      a->shares_objects = true;
      s->second->shares_objects = true;
    }
    contexts[id] = std::move(a);
  }
  forward.glsContextCreate(id, share, attribs);
}

void GLAPIENTRY context_destroy(GLuint id) {
  forward.glsContextDestroy(id);
  std::lock_guard lock(mutex);
  auto it = contexts.find(id);
  if (it == contexts.end()) return;
  if (current == it->second.get()) {
    current = nullptr;
    point_tracking();
  }
  contexts.erase(it);
}

void GLAPIENTRY make_current(GLuint draw, GLuint read, GLuint context) {
  forward.glsMakeCurrent(draw, read, context);
  AppContext* a = nullptr;
  if (context) {
    std::lock_guard lock(mutex);
    if (auto it = contexts.find(context); it != contexts.end()) a = it->second.get();
  }
  // Mesa skips a MakeCurrent of the context and drawables already current; any other
  // gives the window its draw buffers anew (the tracker leaves them to GL until set).
  if (a && a->started && a->state && !(a == current && a->draw == draw && a->read == read))
    a->state->made_current_again();
  if (a && !a->started) start(a, draw);
  if (a) {  // its default framebuffer's facts: the drawable's visual, the rest fetched again when asked
    DrawableVisual visual;
    std::lock_guard lock(mutex);
    if (auto it = window_visuals.find(draw); it != window_visuals.end()) visual = it->second;
    a->formats.drawable_changed(visual);
  }
  if (a) a->draw = draw, a->read = read;
  current = a;
  point_tracking();
}

void GLAPIENTRY window_create(GLuint id, GLuint64 native, const GLchar* display, const GLint* attribs) {
  std::pair<GLint, GLint> size{-1, -1};
  each_attribute(attribs, [&](GLint name, GLint value) {
    if (name == GLS_WINDOW_WIDTH) size.first = value;
    if (name == GLS_WINDOW_HEIGHT) size.second = value;
  });
  {
    std::lock_guard lock(mutex);
    window_sizes[id] = size;
    window_visuals[id] = drawable_visual(attribs);
  }
  forward.glsWindowCreate(id, native, display, attribs);
}

void GLAPIENTRY window_size(GLuint id, GLint width, GLint height) {
  {
    std::lock_guard lock(mutex);
    window_sizes[id] = {width, height};
  }
  forward.glsWindowSize(id, width, height);
}

void GLAPIENTRY window_destroy(GLuint id) {
  {
    std::lock_guard lock(mutex);
    window_sizes.erase(id);
    window_visuals.erase(id);
  }
  forward.glsWindowDestroy(id);
}

// --- the server's constants (the tracker's child for the pnames it does not cover) ---
const net::GlConstantLimit* constant(GLenum pname) {
  AppContext* a = current;
  return a && a->constants ? a->constants->find(pname) : nullptr;
}

#define GLS_CONSTANT_ENTRY(Name, Type, field)                          \
  void GLAPIENTRY constant_##Name(GLenum pname, Type* out) {          \
    if (const net::GlConstantLimit* l = constant(pname)) {            \
      for (size_t k = 0; k < l->values.size(); ++k) out[k] = static_cast<Type>(l->values[k].field); \
      return;                                                         \
    }                                                                 \
    forward.gl##Name(pname, out);                                     \
  }
GLS_CONSTANT_ENTRY(GetBooleanv, GLboolean, boolean)
GLS_CONSTANT_ENTRY(GetIntegerv, GLint, integer)
GLS_CONSTANT_ENTRY(GetInteger64v, GLint64, integer64)
GLS_CONSTANT_ENTRY(GetFloatv, GLfloat, float_value)
GLS_CONSTANT_ENTRY(GetDoublev, GLdouble, double_value)
#undef GLS_CONSTANT_ENTRY

// --- the app's queries: the tracker, then the constants, then the server ---
// Errors: a tracked setter's error is raised by the server's GL too (it executes every
// call), so the tracker's copy is dropped; an error a locally answered query raised
// (an index out of range) exists only here and is kept for glGetError.
template <class F>
void answer(F ask) {
  AppContext* a = current;
  if (!a) return ask();
  if (a->state) a->state->get_error();
  if (a->state && a->shares_objects.load()) a->state->leave_objects_to_gl();
  uint64_t before = round_trips_of_thread();
  ask();
  if (a->state)
    if (GLenum e = a->state->get_error(); e != GL_NO_ERROR && a->query_error == GL_NO_ERROR) a->query_error = e;
  if (round_trips_of_thread() == before) local_answers++;
}

GlsDispatch direct_entries{};  // the tracker's query entries answer_directly() calls
void answer_directly(void*, const GlsCall* call) {
  answer([&] { host->forward(&direct_entries, call); });
}

#define GLS_QUERY(Name, Params, Args) \
  void GLAPIENTRY query_##Name Params { answer([&] { local_entries.gl##Name Args; }); }
#define GLS_QUERY_RETURNING(Type, Name, Params, Args)      \
  Type GLAPIENTRY query_##Name Params {                    \
    Type r{};                                              \
    answer([&] { r = local_entries.gl##Name Args; });      \
    return r;                                              \
  }
GLS_QUERY(GetBooleanv, (GLenum p, GLboolean* o), (p, o))
GLS_QUERY(GetIntegerv, (GLenum p, GLint* o), (p, o))
GLS_QUERY(GetInteger64v, (GLenum p, GLint64* o), (p, o))
GLS_QUERY(GetFloatv, (GLenum p, GLfloat* o), (p, o))
GLS_QUERY(GetDoublev, (GLenum p, GLdouble* o), (p, o))
GLS_QUERY(GetBooleani_v, (GLenum p, GLuint i, GLboolean* o), (p, i, o))
GLS_QUERY(GetIntegeri_v, (GLenum p, GLuint i, GLint* o), (p, i, o))
GLS_QUERY(GetInteger64i_v, (GLenum p, GLuint i, GLint64* o), (p, i, o))
GLS_QUERY(GetFloati_v, (GLenum p, GLuint i, GLfloat* o), (p, i, o))
GLS_QUERY(GetDoublei_v, (GLenum p, GLuint i, GLdouble* o), (p, i, o))
GLS_QUERY(GetLightfv, (GLenum l, GLenum p, GLfloat* o), (l, p, o))
GLS_QUERY(GetLightiv, (GLenum l, GLenum p, GLint* o), (l, p, o))
GLS_QUERY(GetTexParameterfv, (GLenum t, GLenum p, GLfloat* o), (t, p, o))
GLS_QUERY(GetTexParameteriv, (GLenum t, GLenum p, GLint* o), (t, p, o))
GLS_QUERY(GetTexParameterIiv, (GLenum t, GLenum p, GLint* o), (t, p, o))
GLS_QUERY(GetTexParameterIuiv, (GLenum t, GLenum p, GLuint* o), (t, p, o))
GLS_QUERY(GetTextureParameterfv, (GLuint t, GLenum p, GLfloat* o), (t, p, o))
GLS_QUERY(GetTextureParameteriv, (GLuint t, GLenum p, GLint* o), (t, p, o))
GLS_QUERY(GetTextureParameterIiv, (GLuint t, GLenum p, GLint* o), (t, p, o))
GLS_QUERY(GetTextureParameterIuiv, (GLuint t, GLenum p, GLuint* o), (t, p, o))
GLS_QUERY(GetTexLevelParameteriv, (GLenum t, GLint l, GLenum p, GLint* o), (t, l, p, o))
GLS_QUERY(GetTexLevelParameterfv, (GLenum t, GLint l, GLenum p, GLfloat* o), (t, l, p, o))
GLS_QUERY(GetTextureLevelParameteriv, (GLuint t, GLint l, GLenum p, GLint* o), (t, l, p, o))
GLS_QUERY(GetTextureLevelParameterfv, (GLuint t, GLint l, GLenum p, GLfloat* o), (t, l, p, o))
GLS_QUERY(GetBufferParameteriv, (GLenum t, GLenum p, GLint* o), (t, p, o))
GLS_QUERY(GetBufferParameteri64v, (GLenum t, GLenum p, GLint64* o), (t, p, o))
GLS_QUERY(GetNamedBufferParameteriv, (GLuint b, GLenum p, GLint* o), (b, p, o))
GLS_QUERY(GetNamedBufferParameteri64v, (GLuint b, GLenum p, GLint64* o), (b, p, o))
GLS_QUERY_RETURNING(GLboolean, IsBuffer, (GLuint b), (b))
GLS_QUERY(GetVertexAttribfv, (GLuint i, GLenum p, GLfloat* o), (i, p, o))
GLS_QUERY(GetVertexAttribiv, (GLuint i, GLenum p, GLint* o), (i, p, o))
GLS_QUERY(GetVertexAttribdv, (GLuint i, GLenum p, GLdouble* o), (i, p, o))
GLS_QUERY(GetVertexAttribIiv, (GLuint i, GLenum p, GLint* o), (i, p, o))
GLS_QUERY(GetVertexAttribIuiv, (GLuint i, GLenum p, GLuint* o), (i, p, o))
GLS_QUERY(GetVertexAttribLdv, (GLuint i, GLenum p, GLdouble* o), (i, p, o))
GLS_QUERY(GetVertexAttribPointerv, (GLuint i, GLenum p, void** o), (i, p, o))
GLS_QUERY(GetPointerv, (GLenum p, void** o), (p, o))  // the application's pointers (the server's mean nothing)
GLS_QUERY(GetVertexArrayiv, (GLuint a, GLenum p, GLint* o), (a, p, o))
GLS_QUERY(GetVertexArrayIndexediv, (GLuint a, GLuint i, GLenum p, GLint* o), (a, i, p, o))
GLS_QUERY(GetVertexArrayIndexed64iv, (GLuint a, GLuint i, GLenum p, GLint64* o), (a, i, p, o))
GLS_QUERY_RETURNING(GLboolean, IsVertexArray, (GLuint a), (a))
GLS_QUERY(GetFramebufferParameteriv, (GLenum t, GLenum p, GLint* o), (t, p, o))
GLS_QUERY(GetNamedFramebufferParameteriv, (GLuint f, GLenum p, GLint* o), (f, p, o))
GLS_QUERY(GetFramebufferAttachmentParameteriv, (GLenum t, GLenum a, GLenum p, GLint* o), (t, a, p, o))
GLS_QUERY(GetNamedFramebufferAttachmentParameteriv, (GLuint f, GLenum a, GLenum p, GLint* o), (f, a, p, o))
GLS_QUERY_RETURNING(GLboolean, IsFramebuffer, (GLuint f), (f))
GLS_QUERY_RETURNING(GLboolean, IsRenderbuffer, (GLuint rb), (rb))
GLS_QUERY(GetRenderbufferParameteriv, (GLenum t, GLenum p, GLint* o), (t, p, o))
GLS_QUERY(GetNamedRenderbufferParameteriv, (GLuint rb, GLenum p, GLint* o), (rb, p, o))
GLS_QUERY_RETURNING(GLboolean, IsTexture, (GLuint t), (t))
GLS_QUERY_RETURNING(GLboolean, IsList, (GLuint l), (l))
GLS_QUERY_RETURNING(GLboolean, IsEnabled, (GLenum c), (c))
GLS_QUERY_RETURNING(GLboolean, IsEnabledi, (GLenum c, GLuint i), (c, i))
GLS_QUERY_RETURNING(const GLubyte*, GetString, (GLenum n), (n))
GLS_QUERY_RETURNING(const GLubyte*, GetStringi, (GLenum n, GLuint i), (n, i))
#undef GLS_QUERY
#undef GLS_QUERY_RETURNING

// glGetError always asks the server: it executes calls the tracker does not cover.
GLenum GLAPIENTRY query_GetError() {
  GLenum e = forward.glGetError();
  if (AppContext* a = current) {
    if (e == GL_NO_ERROR) e = a->query_error;
    a->query_error = GL_NO_ERROR;
  }
  return e;
}

// --- buffer maps: the packer maps a client shadow and never sends glMapBuffer*/
// glUnmapBuffer* (client_maps.cpp), so the server raises none of their errors; the
// tracker validates them as Mesa does, and its error is kept here for glGetError (after
// an error the server already holds it comes one glGetError later than GL's).
GlsDispatch tracked_maps{};  // the tracking entries of the map commands

template <class F>
auto keep_map_error(F call) {
  AppContext* a = current;
  const bool tracked = a && a->state && a->in_sync;
  if (tracked) a->state->get_error();  // earlier tracked errors: the server raised them itself
  auto r = call();
  if (tracked)
    if (GLenum e = a->state->get_error(); e != GL_NO_ERROR && a->query_error == GL_NO_ERROR) a->query_error = e;
  return r;
}

#define GLS_MAP(Type, Name, Params, Args) \
  Type GLAPIENTRY map_##Name Params { return keep_map_error([&] { return tracked_maps.gl##Name Args; }); }
GLS_MAP(void*, MapBuffer, (GLenum t, GLenum a), (t, a))
GLS_MAP(void*, MapBufferRange, (GLenum t, GLintptr o, GLsizeiptr l, GLbitfield a), (t, o, l, a))
GLS_MAP(void*, MapNamedBuffer, (GLuint b, GLenum a), (b, a))
GLS_MAP(void*, MapNamedBufferRange, (GLuint b, GLintptr o, GLsizeiptr l, GLbitfield a), (b, o, l, a))
GLS_MAP(GLboolean, UnmapBuffer, (GLenum t), (t))
GLS_MAP(GLboolean, UnmapNamedBuffer, (GLuint b), (b))
GLS_MAP(void*, MapBufferARB, (GLenum t, GLenum a), (t, a))
GLS_MAP(GLboolean, UnmapBufferARB, (GLenum t), (t))
#undef GLS_MAP

// --- calls the tracker cannot follow ---
// The current context's tracker stops answering (`name`: the call it could not follow).
void stop_local_answers(const char* name) {
  if (AppContext* a = current; a && a->state && a->in_sync) {
    a->in_sync = false;
    lost_sync++;
    const char* expected = nullptr;
    first_lost_sync.compare_exchange_strong(expected, name);
    point_tracking();
  }
}
void lose_sync(void*, const GlsCall* call) {
  stop_local_answers(gls_function_table[call->function].name);
  host->forward(&follow_lost, call);
}

// glPopAttrib/glPopClientAttrib: tracked, but a pop that restored state the tracker does
// not hold (texture objects, vertex array objects, draw buffers) ends local answers.
GlsDispatch tracked_pops{};
void lost_at_pop(const char* name) {
  if (AppContext* a = current; a && a->state && a->in_sync && a->state->take_inexact_pop()) stop_local_answers(name);
}
void GLAPIENTRY pop_PopAttrib() {
  tracked_pops.glPopAttrib();
  lost_at_pop("glPopAttrib");
}
void GLAPIENTRY pop_PopClientAttrib() {
  tracked_pops.glPopClientAttrib();
  lost_at_pop("glPopClientAttrib");
}

// glCallList/glCallLists/glEndList: tracked (display lists record the tracked calls), but
// a list holding a call the tracker could not record, or any list of a share group (other
// contexts' lists are unknown here), ends local answers (Context::take_lost_list()).
GlsDispatch tracked_lists{};
void lost_at_list(const char* name) {
  if (AppContext* a = current; a && a->state && a->in_sync && a->state->take_lost_list()) stop_local_answers(name);
}
void GLAPIENTRY list_CallList(GLuint list) {
  tracked_lists.glCallList(list);
  lost_at_list("glCallList");
}
void GLAPIENTRY list_CallLists(GLsizei n, GLenum type, const void* lists) {
  tracked_lists.glCallLists(n, type, lists);
  lost_at_list("glCallLists");
}
void GLAPIENTRY list_EndList() {
  tracked_lists.glEndList();
  lost_at_list("glEndList");
}

// The command without its type suffix: glColor3ub, glColor4fv -> glColor.
std::string family(const std::string& name) {
  static const std::regex suffix("([1-4])?(i64|ub|us|ui|b|s|i|f|d|x)?(_v|v)?(ARB|EXT|NV|SGIS|OES|MESA|ATI|IBM)?$");
  return std::regex_replace(name, suffix, "");
}

// Untracked commands that change state the tracker answers: untracked variants of a
// tracked setter (same family), and these, which change tracked state as a side effect.
// Deleting a shader, program, sync or query object changes none (a program deleted while
// in use stays GL_CURRENT_PROGRAM; the program cache follows the deletion itself).
const std::regex kSideEffects(
    "gl(ClientAttribDefaultEXT|PushClientAttribDefaultEXT|"
    "Delete(?!(Shader|Program|ObjectARB|Sync|Queries|QueriesARB)$).*|Eval(Coord|Point|Mesh).*|ArrayElement|"
    "Framebuffer(Texture|Renderbuffer).*|NamedFramebuffer.*|"
    "Framebuffer(Draw|Read)Buffers?EXT|(Named)?RenderbufferStorage.*(EXT|AMD|NV)|"
    "Matrix(Load|Mult|Rotate|Scale|Translate|Ortho|Frustum|Push|Pop).*EXT|MultiTex.*EXT|VertexArray.*|"
    "BlendFuncSeparateINGR|BlendEquation.*EXT|ResetMinmax|"
    // current attributes the tracker does not store: integer and double generic ones, packed forms
    "VertexAttrib[IL][1-4].*|(Color|SecondaryColor|Normal|TexCoord|MultiTexCoord|VertexAttrib)P[1-4].*|"
    // other extensions' forms of the legacy array pointers (legacy_arrays.cpp follows the core and EXT ones)
    "(Vertex|Normal|Color|SecondaryColor|FogCoord|Index|EdgeFlag|TexCoord)Pointer(ListIBM|vINTEL)|"
    // texture and buffer objects made or given storage by calls the tracker does not follow
    "EGLImageTarget.*|TexStorageMem.*|TextureStorageMem.*|(Named)?BufferStorage(Mem|External).*)");

std::vector<std::string> unfollowed_commands() {
  GlsDispatch tracked{};
  state::install_tracking(&tracked);
  auto* slots = reinterpret_cast<void* const*>(&tracked);
  static_assert(sizeof(GlsDispatch) == GLS_FUNCTION_COUNT * sizeof(void*), "a GlsDispatch is one slot per function");
  std::set<std::string> tracked_families;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn)
    if (slots[fn]) tracked_families.insert(family(gls_function_table[fn].name));
  std::vector<std::string> out;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    std::string name = gls_function_table[fn].name;
    if (slots[fn] || name.rfind("gls", 0) == 0 || name.rfind("glGet", 0) == 0 || name.rfind("glIs", 0) == 0) continue;
    if (tracked_families.count(family(name)) || std::regex_match(name, kSideEffects)) out.push_back(name);
  }
  return out;
}

}  // namespace

Result<void> install_local_state(const GlsHost* h, GlsDispatch* self, std::function<const net::GlConstants&()> constants,
                                 std::function<uint64_t()> round_trips) {
  host = h;
  constants_of_thread = std::move(constants);
  round_trips_of_thread = std::move(round_trips);
  forward = *self;
  server_queries = forward;
  server_queries.glGetBooleanv = constant_GetBooleanv;
  server_queries.glGetIntegerv = constant_GetIntegerv;
  server_queries.glGetInteger64v = constant_GetInteger64v;
  server_queries.glGetFloatv = constant_GetFloatv;
  server_queries.glGetDoublev = constant_GetDoublev;

  std::vector<std::string> names = unfollowed_commands();
  std::vector<const char*> list;
  for (const auto& n : names) list.push_back(n.c_str());
  list.push_back(nullptr);
  if (list.size() > 1 && host->intercept(self, list.data(), lose_sync, nullptr, &follow_lost) < 0)
    return Error{"cannot intercept the calls the state tracker does not follow"};

  state::install_tracking(self);
  tracked_pops = *self;
  self->glPopAttrib = pop_PopAttrib;
  self->glPopClientAttrib = pop_PopClientAttrib;
  tracked_lists = *self;
  self->glCallList = list_CallList;
  self->glCallLists = list_CallLists;
  self->glEndList = list_EndList;
  tracked_maps = *self;
  self->glMapBuffer = map_MapBuffer;
  self->glMapBufferRange = map_MapBufferRange;
  self->glMapNamedBuffer = map_MapNamedBuffer;
  self->glMapNamedBufferRange = map_MapNamedBufferRange;
  self->glUnmapBuffer = map_UnmapBuffer;
  self->glUnmapNamedBuffer = map_UnmapNamedBuffer;
  self->glMapBufferARB = map_MapBufferARB;  // (the tracking follows gl.xml's aliases)
  self->glUnmapBufferARB = map_UnmapBufferARB;
  state::install_local_queries(&local_entries);
  // Format pnames the driver's choice decides: the tracker's errors, then a cache per format.
  install_format_cache(&local_entries, &forward, [] {
    AppContext* a = current;
    return a && a->state && a->in_sync ? FormatCacheUse{a->state.get(), &a->formats} : FormatCacheUse{};
  });
  // Queries the tracker answers that are not wrapped below: answer_directly() (the end).
  state::install_local_queries(self);
  self->glGetBooleanv = query_GetBooleanv;
  self->glGetIntegerv = query_GetIntegerv;
  self->glGetInteger64v = query_GetInteger64v;
  self->glGetFloatv = query_GetFloatv;
  self->glGetDoublev = query_GetDoublev;
  self->glGetBooleani_v = query_GetBooleani_v;
  self->glGetIntegeri_v = query_GetIntegeri_v;
  self->glGetInteger64i_v = query_GetInteger64i_v;
  self->glGetFloati_v = query_GetFloati_v;
  self->glGetDoublei_v = query_GetDoublei_v;
  self->glGetLightfv = query_GetLightfv;
  self->glGetLightiv = query_GetLightiv;
  self->glGetTexParameterfv = query_GetTexParameterfv;
  self->glGetTexParameteriv = query_GetTexParameteriv;
  self->glGetTexParameterIiv = query_GetTexParameterIiv;
  self->glGetTexParameterIuiv = query_GetTexParameterIuiv;
  self->glGetTextureParameterfv = query_GetTextureParameterfv;
  self->glGetTextureParameteriv = query_GetTextureParameteriv;
  self->glGetTextureParameterIiv = query_GetTextureParameterIiv;
  self->glGetTextureParameterIuiv = query_GetTextureParameterIuiv;
  self->glGetTexLevelParameteriv = query_GetTexLevelParameteriv;
  self->glGetTexLevelParameterfv = query_GetTexLevelParameterfv;
  self->glGetTextureLevelParameteriv = query_GetTextureLevelParameteriv;
  self->glGetTextureLevelParameterfv = query_GetTextureLevelParameterfv;
  self->glGetBufferParameteriv = query_GetBufferParameteriv;
  self->glGetBufferParameteri64v = query_GetBufferParameteri64v;
  self->glGetNamedBufferParameteriv = query_GetNamedBufferParameteriv;
  self->glGetNamedBufferParameteri64v = query_GetNamedBufferParameteri64v;
  self->glIsBuffer = query_IsBuffer;
  // ARB_vertex_buffer_object's names of the same queries (the tracker follows its setters).
  self->glGetBufferParameterivARB = query_GetBufferParameteriv;
  self->glIsBufferARB = query_IsBuffer;
  self->glGetVertexAttribfv = query_GetVertexAttribfv;
  self->glGetVertexAttribiv = query_GetVertexAttribiv;
  self->glGetVertexAttribdv = query_GetVertexAttribdv;
  self->glGetVertexAttribIiv = query_GetVertexAttribIiv;
  self->glGetVertexAttribIuiv = query_GetVertexAttribIuiv;
  self->glGetVertexAttribLdv = query_GetVertexAttribLdv;
  self->glGetVertexAttribPointerv = query_GetVertexAttribPointerv;
  self->glGetPointerv = query_GetPointerv;
  self->glGetVertexArrayiv = query_GetVertexArrayiv;
  self->glGetVertexArrayIndexediv = query_GetVertexArrayIndexediv;
  self->glGetVertexArrayIndexed64iv = query_GetVertexArrayIndexed64iv;
  self->glIsVertexArray = query_IsVertexArray;
  self->glGetFramebufferParameteriv = query_GetFramebufferParameteriv;
  self->glGetNamedFramebufferParameteriv = query_GetNamedFramebufferParameteriv;
  self->glGetFramebufferAttachmentParameteriv = query_GetFramebufferAttachmentParameteriv;
  self->glGetNamedFramebufferAttachmentParameteriv = query_GetNamedFramebufferAttachmentParameteriv;
  self->glIsFramebuffer = query_IsFramebuffer;
  self->glIsRenderbuffer = query_IsRenderbuffer;
  self->glGetRenderbufferParameteriv = query_GetRenderbufferParameteriv;
  self->glGetNamedRenderbufferParameteriv = query_GetNamedRenderbufferParameteriv;
  self->glIsTexture = query_IsTexture;
  self->glIsList = query_IsList;
  self->glIsEnabled = query_IsEnabled;
  self->glIsEnabledi = query_IsEnabledi;
  self->glGetString = query_GetString;
  self->glGetStringi = query_GetStringi;
  self->glGetError = query_GetError;
  self->glsContextCreate = context_create;
  self->glsContextDestroy = context_destroy;
  self->glsMakeCurrent = make_current;
  self->glsWindowCreate = window_create;
  self->glsWindowSize = window_size;
  self->glsWindowDestroy = window_destroy;
  // The tracker's other query entries (glGetTexGenfv, glGetMaterialfv, glGetClipPlane...):
  // through answer() too, by a generic closure, so their errors are kept and they count.
  std::vector<const char*> direct;
  auto* mine = reinterpret_cast<void* const*>(self);
  auto* tracker_entries = reinterpret_cast<void* const*>(&local_entries);
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn)
    if (tracker_entries[fn] && mine[fn] == tracker_entries[fn]) direct.push_back(gls_function_table[fn].name);
  direct.push_back(nullptr);
  if (direct.size() > 1 && host->intercept(self, direct.data(), answer_directly, nullptr, &direct_entries) < 0)
    return Error{"cannot intercept the state tracker's query entries"};
  // Program queries (over every entry above).
  install_program_cache(self, [] {
    AppContext* a = current;
    return a && !a->shares_objects.load() ? &a->programs : nullptr;
  });
  return {};
}

LocalStats local_stats() {
  return {local_answers.load() + program_cache_local_answers(), untracked.load(), lost_sync.load(),
          first_lost_sync.load()};
}

}  // namespace gls::send
