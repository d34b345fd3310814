// Buffer objects: names, bindings' objects, size, usage, storage flags and the map state,
// validated in the order Mesa 22.3's bufferobj.c checks them (compatibility profile,
// llvmpipe's extensions: ARB_buffer_storage, ARB_map_buffer_range, ARB_direct_state_
// access; no ARB_sparse_buffer). Contents are not kept.
#include "glstream/state/context.h"

namespace gls::state {

namespace {

// The generic binding points the tracker follows and their fields (the setters:
// Context::set_bound_buffer).
struct BufferBinding {
  GLenum target;
  GLuint (Values::*field)[1];
};
#define GLS_BINDING(target, id) {target, &Values::id}
const BufferBinding kBufferBindings[] = {
    GLS_BINDING(GL_ARRAY_BUFFER, array_buffer_binding),
    GLS_BINDING(GL_COPY_READ_BUFFER, copy_read_buffer_binding),
    GLS_BINDING(GL_COPY_WRITE_BUFFER, copy_write_buffer_binding),
    GLS_BINDING(GL_DISPATCH_INDIRECT_BUFFER, dispatch_indirect_buffer_binding),
    GLS_BINDING(GL_DRAW_INDIRECT_BUFFER, draw_indirect_buffer_binding),
    GLS_BINDING(GL_PIXEL_PACK_BUFFER, pixel_pack_buffer_binding),
    GLS_BINDING(GL_PIXEL_UNPACK_BUFFER, pixel_unpack_buffer_binding),
    GLS_BINDING(GL_QUERY_BUFFER, query_buffer_binding),
    GLS_BINDING(GL_SHADER_STORAGE_BUFFER, shader_storage_buffer_binding),
    GLS_BINDING(GL_TEXTURE_BUFFER, texture_buffer_binding),
    GLS_BINDING(GL_TRANSFORM_FEEDBACK_BUFFER, transform_feedback_buffer_binding),
    GLS_BINDING(GL_UNIFORM_BUFFER, uniform_buffer_binding),
    GLS_BINDING(GL_ATOMIC_COUNTER_BUFFER, atomic_counter_buffer_binding),
    GLS_BINDING(GL_PARAMETER_BUFFER, parameter_buffer_binding),
};
#undef GLS_BINDING
constexpr size_t kBufferBindingCount = sizeof kBufferBindings / sizeof kBufferBindings[0];

// Buffers larger than this may fail with GL_OUT_OF_MEMORY, which leaves the object as GL
// has it: such an object becomes opaque (the tracker does not guess the outcome).
constexpr GLint64 kSizeSureToFit = GLint64(1) << 28;

constexpr GLbitfield kStorageFlags = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT |
                                     GL_MAP_COHERENT_BIT | GL_DYNAMIC_STORAGE_BIT | GL_CLIENT_STORAGE_BIT;
constexpr GLbitfield kMapAccess = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT |
                                  GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_FLUSH_EXPLICIT_BIT |
                                  GL_MAP_UNSYNCHRONIZED_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;

}  // namespace

const BufferParameterPname kBufferParameterPnames[] = {
#define GLS_PNAME(p) {p, #p}
    GLS_PNAME(GL_BUFFER_SIZE),          GLS_PNAME(GL_BUFFER_USAGE),      GLS_PNAME(GL_BUFFER_ACCESS),
    GLS_PNAME(GL_BUFFER_MAPPED),        GLS_PNAME(GL_BUFFER_ACCESS_FLAGS), GLS_PNAME(GL_BUFFER_MAP_OFFSET),
    GLS_PNAME(GL_BUFFER_MAP_LENGTH),    GLS_PNAME(GL_BUFFER_IMMUTABLE_STORAGE), GLS_PNAME(GL_BUFFER_STORAGE_FLAGS),
#undef GLS_PNAME
};
const size_t kBufferParameterPnameCount = sizeof kBufferParameterPnames / sizeof kBufferParameterPnames[0];

// --- names and bindings ---

bool Context::bound_buffer(GLenum target, GLuint* name) const {
  if (target == GL_ELEMENT_ARRAY_BUFFER) {  // the bound vertex array's (vertex_arrays.cpp)
    *name = bound_vertex_array().element_array_buffer;
    return true;
  }
  for (const BufferBinding& b : kBufferBindings) {
    if (b.target == target) {
      *name = (v.*b.field)[0];
      return true;
    }
  }
  return false;
}

void Context::set_bound_buffer(size_t binding, GLuint name) {
  using Setter = void (Context::*)(GLuint);
  static constexpr Setter kSetters[kBufferBindingCount] = {
      &Context::set_array_buffer_binding, &Context::set_copy_read_buffer_binding,
      &Context::set_copy_write_buffer_binding, &Context::set_dispatch_indirect_buffer_binding,
      &Context::set_draw_indirect_buffer_binding, &Context::set_pixel_pack_buffer_binding,
      &Context::set_pixel_unpack_buffer_binding, &Context::set_query_buffer_binding,
      &Context::set_shader_storage_buffer_binding, &Context::set_texture_buffer_binding,
      &Context::set_transform_feedback_buffer_binding, &Context::set_uniform_buffer_binding,
      &Context::set_atomic_counter_buffer_binding, &Context::set_parameter_buffer_binding};
  (this->*kSetters[binding])(name);
}

void Context::bind_buffer_object(GLuint buffer) {
  // The compatibility profile takes any name (Mesa's _mesa_handle_bind_buffer_gen).
  if (buffer && !objects_left_to_gl_ && !objects_.buffers().find(buffer)) objects_.buffers().create(buffer);
}

void Context::create_buffers(GLsizei n, const GLuint* buffers) {
  if (n < 0) return error(GL_INVALID_VALUE);
  if (objects_left_to_gl_) return;
  for (GLsizei i = 0; i < n; ++i)
    if (buffers[i]) objects_.buffers().create(buffers[i]) = BufferObject{};
}

void Context::delete_buffers(GLsizei n, const GLuint* buffers) {
  if (n < 0) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = buffers[i];
    // Mesa unbinds only an object that exists (not a name glGenBuffers made, never bound).
    if (!name || (!objects_left_to_gl_ && !objects_.buffers().find(name))) continue;
    // Mesa's delete_buffers: every binding point of the current context (other contexts
    // keep theirs), the bound vertex array's included; indexed bindings read back with a
    // zero range; of the transform feedback objects, only the bound one's bindings. The
    // slots are unbound as by glBindBufferBase(target, slot, 0), which clears the generic
    // binding too, whatever it holds (StateBufferSequences found it).
    for (unsigned k = 0; k < unit_limit(kUnits_uniform_buffer); ++k)
      if (v.uniform_buffer_slot_binding[k][0] == name) {
        set_uniform_buffer_slot(k, 0, 0, 0);
        set_uniform_buffer_binding(0);
      }
    for (unsigned k = 0; k < unit_limit(kUnits_shader_storage_buffer); ++k)
      if (v.shader_storage_buffer_slot_binding[k][0] == name) {
        set_shader_storage_buffer_slot(k, 0, 0, 0);
        set_shader_storage_buffer_binding(0);
      }
    for (unsigned k = 0; k < unit_limit(kUnits_atomic_counter_buffer); ++k)
      if (v.atomic_counter_buffer_slot_binding[k][0] == name) {
        set_atomic_counter_buffer_slot(k, 0, 0, 0);
        set_atomic_counter_buffer_binding(0);
      }
    for (size_t b = 0; b < kBufferBindingCount; ++b)
      if ((v.*kBufferBindings[b].field)[0] == name) set_bound_buffer(b, 0);
    // The bound transform feedback object's slots (not those that hold an older, deleted
    // object of this name); the others' slots keep the deleted object.
    const GLuint feedback = v.transform_feedback_binding[0];
    const uint32_t stale = stale_feedback_slots_[feedback];
    for (unsigned k = 0; k < unit_limit(kUnits_transform_feedback_buffer); ++k)
      if (v.transform_feedback_buffer_slot_binding[k][0] == name && !(stale & (1u << k))) {
        set_transform_feedback_buffer_slot(k, 0, 0, 0);
        set_transform_feedback_buffer_binding(0);
      }
    for (const auto& [id, slots] : transform_feedback_objects_)
      if (id != feedback)
        for (unsigned k = 0; k < kMaxTransformFeedbackBuffers; ++k)
          if (slots.buffer[k] == name) stale_feedback_slots_[id] |= 1u << k;
    unbind_buffer_from_vertex_array(name);  // and the bound VAO's (vertex_arrays.cpp)
    note_buffer_deleted_under_client_attribs(name);  // (attrib_stacks.cpp)
    objects_.buffers().erase(name);
  }
}

bool Context::is_buffer(GLuint buffer, GLboolean* out) const {
  if (objects_left_to_gl_) return false;
  *out = buffer && objects_.buffers().find(buffer) ? GL_TRUE : GL_FALSE;
  return true;
}

// --- the object a call changes ---

// Mesa's get_buffer: GL_INVALID_ENUM for a target that is none, GL_INVALID_OPERATION
// when no buffer is bound.
BufferObject* Context::buffer_of_target(GLenum target) {
  if (!is_buffer_target(target)) {
    error(GL_INVALID_ENUM);
    return nullptr;
  }
  if (objects_left_to_gl_) return nullptr;
  GLuint name = 0;
  if (!bound_buffer(target, &name)) {
    // AMD_pinned_memory's target (its binding is not kept): the call changes an object
    // the tracker cannot name, and its errors are GL's.
    objects_.buffers().make_all_opaque();
    return nullptr;
  }
  if (!name) {
    error(GL_INVALID_OPERATION);
    return nullptr;
  }
  BufferObject* o = objects_.buffers().find(name);
  return o && !o->opaque ? o : nullptr;  // (bound names exist)
}

// Mesa's _mesa_lookup_bufferobj_err.
BufferObject* Context::buffer_of_name(GLuint buffer) {
  if (objects_left_to_gl_) return nullptr;
  BufferObject* o = buffer ? objects_.buffers().find(buffer) : nullptr;
  if (!o) {
    error(GL_INVALID_OPERATION);
    return nullptr;
  }
  return o->opaque ? nullptr : o;
}

// --- data and storage ---

// Mesa's buffer_data_error, then buffer_data (which unmaps the buffer first).
void Context::buffer_data(BufferObject* o, GLsizeiptr size, GLenum usage) {
  if (!o) return;
  if (size < 0) return error(GL_INVALID_VALUE);
  if (!is_buffer_usage(usage)) return error(GL_INVALID_ENUM);
  if (o->immutable) return error(GL_INVALID_OPERATION);
  *o = BufferObject{};
  o->size = size;
  o->usage = usage;
  o->storage_flags = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_DYNAMIC_STORAGE_BIT;
  o->opaque = size > kSizeSureToFit;
}

// Mesa's validate_buffer_storage, then buffer_storage (usage GL_DYNAMIC_DRAW).
void Context::buffer_storage(BufferObject* o, GLsizeiptr size, GLbitfield flags) {
  if (!o) return;
  if (size <= 0) return error(GL_INVALID_VALUE);
  if (flags & ~kStorageFlags) return error(GL_INVALID_VALUE);
  if ((flags & GL_MAP_PERSISTENT_BIT) && !(flags & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT)))
    return error(GL_INVALID_VALUE);
  if ((flags & GL_MAP_COHERENT_BIT) && !(flags & GL_MAP_PERSISTENT_BIT)) return error(GL_INVALID_VALUE);
  if (o->immutable) return error(GL_INVALID_OPERATION);
  *o = BufferObject{};
  o->size = size;
  o->usage = GL_DYNAMIC_DRAW;
  o->storage_flags = flags;
  o->immutable = true;
  o->opaque = size > kSizeSureToFit;
}

// --- mapping ---

// Mesa's get_map_buffer_access_flags (desktop GL).
GLbitfield Context::map_access_flags(GLenum access) {
  switch (access) {
    case GL_READ_ONLY: return GL_MAP_READ_BIT;
    case GL_WRITE_ONLY: return GL_MAP_WRITE_BIT;
    case GL_READ_WRITE: return GL_MAP_READ_BIT | GL_MAP_WRITE_BIT;
    default: return 0;
  }
}

// Mesa's validate_map_buffer_range, in its order; then map_buffer_range.
void Context::map_buffer_range(BufferObject* o, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  if (!o) return;
  if (offset < 0 || length < 0) return error(GL_INVALID_VALUE);
  if (length == 0) return error(GL_INVALID_OPERATION);
  if (access & ~kMapAccess) return error(GL_INVALID_VALUE);
  if (!(access & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT))) return error(GL_INVALID_OPERATION);
  if ((access & GL_MAP_READ_BIT) &&
      (access & (GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_UNSYNCHRONIZED_BIT)))
    return error(GL_INVALID_OPERATION);
  if ((access & GL_MAP_FLUSH_EXPLICIT_BIT) && !(access & GL_MAP_WRITE_BIT)) return error(GL_INVALID_OPERATION);
  for (GLbitfield bit : {GLbitfield(GL_MAP_READ_BIT), GLbitfield(GL_MAP_WRITE_BIT), GLbitfield(GL_MAP_COHERENT_BIT),
                         GLbitfield(GL_MAP_PERSISTENT_BIT)})
    if ((access & bit) && !(o->storage_flags & bit)) return error(GL_INVALID_OPERATION);
  // (Both are at most 2^63 - 1: their sum does not overflow as unsigned.)
  if (uint64_t(offset) + uint64_t(length) > uint64_t(o->size)) return error(GL_INVALID_VALUE);
  if (o->mapped) return error(GL_INVALID_OPERATION);
  o->mapped = true;
  o->access_flags = access;
  o->map_offset = offset;
  o->map_length = length;
}

void Context::feedback_slot_bound(GLuint index) {
  auto it = stale_feedback_slots_.find(v.transform_feedback_binding[0]);
  if (it != stale_feedback_slots_.end()) it->second &= ~(1u << index);
}

// Mesa's validate_and_unmap_buffer.
void Context::unmap_buffer(BufferObject* o) {
  if (!o) return;
  if (!o->mapped) return error(GL_INVALID_OPERATION);
  o->mapped = false;
  o->access_flags = 0;
  o->map_offset = o->map_length = 0;
}

// --- glGetBufferParameter*, glGetNamedBufferParameter* ---

const BufferObject* Context::buffer_for_target_query(GLenum target, bool* forward) const {
  *forward = objects_left_to_gl_;
  if (*forward) return nullptr;
  if (!is_buffer_target(target)) {
    error(GL_INVALID_ENUM);
    return nullptr;
  }
  GLuint name = 0;
  if (!bound_buffer(target, &name)) {
    *forward = true;  // AMD_pinned_memory's target (not kept)
    return nullptr;
  }
  if (!name) {
    error(GL_INVALID_OPERATION);
    return nullptr;
  }
  const BufferObject* o = objects_.buffers().find(name);
  *forward = !o || o->opaque;
  return *forward ? nullptr : o;
}

const BufferObject* Context::buffer_for_name_query(GLuint buffer, bool* forward) const {
  *forward = objects_left_to_gl_;
  if (*forward) return nullptr;
  const BufferObject* o = buffer ? objects_.buffers().find(buffer) : nullptr;
  if (!o) {
    error(GL_INVALID_OPERATION);
    return nullptr;
  }
  *forward = o->opaque;
  return *forward ? nullptr : o;
}

// Mesa's get_buffer_parameter (after the object checks): false to forward.
bool Context::read_buffer_parameter(const BufferObject* o, bool forward, GLenum pname, GLint64* out) const {
  if (forward) return false;
  if (!o) return true;  // refused, the error recorded
  switch (pname) {
    case GL_BUFFER_SIZE: *out = o->size; return true;
    case GL_BUFFER_USAGE: *out = o->usage; return true;
    case GL_BUFFER_ACCESS: {
      // Mesa's simplified_access_mode: an unmapped buffer answers GL_READ_WRITE.
      const GLbitfield rw = o->access_flags & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT);
      *out = rw == GL_MAP_READ_BIT ? GL_READ_ONLY : rw == GL_MAP_WRITE_BIT ? GL_WRITE_ONLY : GL_READ_WRITE;
      return true;
    }
    case GL_BUFFER_MAPPED: *out = o->mapped; return true;
    case GL_BUFFER_ACCESS_FLAGS: *out = o->access_flags; return true;
    case GL_BUFFER_MAP_OFFSET: *out = o->map_offset; return true;
    case GL_BUFFER_MAP_LENGTH: *out = o->map_length; return true;
    case GL_BUFFER_IMMUTABLE_STORAGE: *out = o->immutable; return true;
    case GL_BUFFER_STORAGE_FLAGS: *out = o->storage_flags; return true;
    default: return false;
  }
}

namespace {
bool covered_buffer_pname(GLenum pname) {
  for (size_t i = 0; i < kBufferParameterPnameCount; ++i)
    if (kBufferParameterPnames[i].pname == pname) return true;
  return false;
}
}  // namespace

bool Context::get_buffer_parameteri64v(GLenum target, GLenum pname, GLint64* out) const {
  if (!covered_buffer_pname(pname)) return false;
  bool forward = false;
  const BufferObject* o = buffer_for_target_query(target, &forward);
  return read_buffer_parameter(o, forward, pname, out);
}

bool Context::get_named_buffer_parameteri64v(GLuint buffer, GLenum pname, GLint64* out) const {
  if (!covered_buffer_pname(pname)) return false;
  bool forward = false;
  const BufferObject* o = buffer_for_name_query(buffer, &forward);
  return read_buffer_parameter(o, forward, pname, out);
}

// The iv forms: Mesa's (GLint) cast of the 64-bit value.
bool Context::get_buffer_parameteriv(GLenum target, GLenum pname, GLint* out) const {
  if (!covered_buffer_pname(pname)) return false;
  bool forward = false;
  const BufferObject* o = buffer_for_target_query(target, &forward);
  GLint64 x = 0;
  if (!read_buffer_parameter(o, forward, pname, &x)) return false;
  if (o) *out = GLint(uint32_t(uint64_t(x)));
  return true;
}

bool Context::get_named_buffer_parameteriv(GLuint buffer, GLenum pname, GLint* out) const {
  if (!covered_buffer_pname(pname)) return false;
  bool forward = false;
  const BufferObject* o = buffer_for_name_query(buffer, &forward);
  GLint64 x = 0;
  if (!read_buffer_parameter(o, forward, pname, &x)) return false;
  if (o) *out = GLint(uint32_t(uint64_t(x)));
  return true;
}

// --- glCreateTextures (texture objects, texture_objects.cpp) ---

// Mesa's _mesa_CreateTextures: the target first, then the count; the objects get the
// target's defaults at once (_mesa_initialize_texture_object).
void Context::create_textures(GLenum target, GLsizei n, const GLuint* textures) {
  if (texture_target_index(target) < 0) return error(GL_INVALID_ENUM);
  if (n < 0) return error(GL_INVALID_VALUE);
  if (objects_left_to_gl_) return;
  for (GLsizei i = 0; i < n; ++i)
    if (textures[i]) objects_.textures().create(textures[i]).initialize(target);
}

}  // namespace gls::state
