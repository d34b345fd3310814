// Vertex array objects: names, the generic attribute arrays and vertex buffer bindings,
// the element array buffer, validated and answered as Mesa 22.3's arrayobj.c/varray.c
// do for llvmpipe in the compatibility profile (EXT_vertex_array_bgra,
// ARB_vertex_type_2_10_10_10_rev, ARB_vertex_type_10f_11f_11f_rev, ARB_ES2_compatibility
// (GL_FIXED), ARB_half_float_vertex, ARB_instanced_arrays, ARB_vertex_attrib_64bit; no
// bindless textures, so no GL_UNSIGNED_INT64_ARB attributes).
#include <cstring>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

constexpr unsigned kIntegerTypes = kByte | kUnsignedByte | kShort | kUnsignedShort | kInt | kUnsignedInt;
// glVertexAttribPointer and glVertexAttribFormat take the same types on desktop GL.
constexpr unsigned kFloatTypes =
    kIntegerTypes | kHalf | kFloat | kDouble | kFixed | kUint2101010 | kInt2101010 | kUint10f11f11f;
constexpr unsigned kLongTypes = kDouble;  // GL_UNSIGNED_INT64_ARB needs ARB_bindless_texture

}  // namespace

// Mesa's type_to_bit, less the types no array takes (GL_BOOL).
unsigned vertex_type_bit(GLenum type) {
  switch (type) {
    case GL_BYTE: return kByte;
    case GL_UNSIGNED_BYTE: return kUnsignedByte;
    case GL_SHORT: return kShort;
    case GL_UNSIGNED_SHORT: return kUnsignedShort;
    case GL_INT: return kInt;
    case GL_UNSIGNED_INT: return kUnsignedInt;
    case GL_HALF_FLOAT:
    case GL_HALF_FLOAT_OES: return kHalf;
    case GL_FLOAT: return kFloat;
    case GL_DOUBLE: return kDouble;
    case GL_FIXED: return kFixed;
    case GL_UNSIGNED_INT_2_10_10_10_REV: return kUint2101010;
    case GL_INT_2_10_10_10_REV: return kInt2101010;
    case GL_UNSIGNED_INT_10F_11F_11F_REV: return kUint10f11f11f;
    default: return 0;
  }
}

uint8_t vertex_element_size(GLint size, GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return uint8_t(size);
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
    case GL_HALF_FLOAT:
    case GL_HALF_FLOAT_OES: return uint8_t(2 * size);
    case GL_DOUBLE: return uint8_t(8 * size);
    case GL_INT_2_10_10_10_REV:
    case GL_UNSIGNED_INT_2_10_10_10_REV:
    case GL_UNSIGNED_INT_10F_11F_11F_REV: return 4;
    default: return uint8_t(4 * size);
  }
}

const VertexArrayPname kVertexAttribArrayPnames[] = {
#define GLS_PNAME(p) {p, #p}
    GLS_PNAME(GL_VERTEX_ATTRIB_ARRAY_ENABLED),  GLS_PNAME(GL_VERTEX_ATTRIB_ARRAY_SIZE),
    GLS_PNAME(GL_VERTEX_ATTRIB_ARRAY_STRIDE),   GLS_PNAME(GL_VERTEX_ATTRIB_ARRAY_TYPE),
    GLS_PNAME(GL_VERTEX_ATTRIB_ARRAY_NORMALIZED), GLS_PNAME(GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING),
    GLS_PNAME(GL_VERTEX_ATTRIB_ARRAY_INTEGER),  GLS_PNAME(GL_VERTEX_ATTRIB_ARRAY_LONG),
    GLS_PNAME(GL_VERTEX_ATTRIB_ARRAY_DIVISOR),  GLS_PNAME(GL_VERTEX_ATTRIB_BINDING),
    GLS_PNAME(GL_VERTEX_ATTRIB_RELATIVE_OFFSET),
};
const size_t kVertexAttribArrayPnameCount = std::size(kVertexAttribArrayPnames);
const VertexArrayPname kVertexBindingPnames[] = {
    GLS_PNAME(GL_VERTEX_BINDING_OFFSET), GLS_PNAME(GL_VERTEX_BINDING_STRIDE), GLS_PNAME(GL_VERTEX_BINDING_DIVISOR),
    GLS_PNAME(GL_VERTEX_BINDING_BUFFER),
#undef GLS_PNAME
};
const size_t kVertexBindingPnameCount = std::size(kVertexBindingPnames);

// --- objects ---

// Mesa's init_array of each attribute: the generic ones read binding i; the legacy
// arrays start as 4 floats but the normal and secondary color (3), the fog coordinate and
// color index (1 float) and the edge flag (1 unsigned byte).
VertexArrayObject::VertexArrayObject() {
  for (unsigned i = 0; i < kVertexAttribArrays; ++i) attribs[i].binding = i;
  for (unsigned i = 0; i < kLegacyArrays; ++i) {
    VertexAttribArray& a = legacy[i];
    a.binding = i;
    a.size = i == 1 || i == 3 ? 3 : i == 4 || i == 5 || i == 6 ? 1 : 4;
    a.type = i == 6 ? GL_UNSIGNED_BYTE : GL_FLOAT;
    a.element_size = vertex_element_size(a.size, a.type);
    legacy_bindings[i].stride = a.element_size;
  }
}

VertexArrayObject& Context::bound_vertex_array() {
  VertexArrayObject* o = vertex_arrays_.find(v.vertex_array_binding[0]);
  return o ? *o : *vertex_arrays_.find(0);  // (a bound name exists)
}
const VertexArrayObject& Context::bound_vertex_array() const {
  return const_cast<Context*>(this)->bound_vertex_array();
}

// Mesa's _mesa_lookup_vao: 0 is the default VAO; any other name's lookup replaces the
// cached last looked-up object (with none, for a name that is no VAO).
VertexArrayObject* Context::lookup_vertex_array(GLuint array) const {
  VertexArrays& arrays = const_cast<VertexArrays&>(vertex_arrays_);
  VertexArrayObject* o = arrays.find(array);
  if (array != 0) arrays.last_looked_up = o ? array : 0;
  return o;
}

// Mesa's bind_vertex_array: rebinding is a no-op; a name glGenVertexArrays did not make
// (or deleted) is GL_INVALID_OPERATION, in the compatibility profile too.
bool Context::bind_vertex_array_object(GLuint array) {
  if (array == v.vertex_array_binding[0] || array == 0) return true;
  VertexArrayObject* o = lookup_vertex_array(array);
  if (!o) {
    error(GL_INVALID_OPERATION);
    return false;
  }
  o->ever_bound = true;
  return true;
}

void Context::gen_vertex_arrays(GLsizei n, const GLuint* arrays, bool create) {
  if (n < 0) return error(GL_INVALID_VALUE);
  if (!arrays) return;
  for (GLsizei i = 0; i < n; ++i)
    if (arrays[i]) vertex_arrays_.create(arrays[i]).ever_bound = create;
}

void Context::delete_vertex_arrays(GLsizei n, const GLuint* arrays) {
  if (n < 0) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = arrays[i];
    if (!name || !lookup_vertex_array(name)) continue;
    if (v.vertex_array_binding[0] == name) set_vertex_array_binding(0);  // the default VAO becomes current
    vertex_arrays_.erase(name);
    if (vertex_arrays_.last_looked_up == name) vertex_arrays_.last_looked_up = 0;
  }
}

// Mesa's _mesa_lookup_vao_err (not the EXT_direct_state_access variant): 0 is the
// default VAO; a name never bound is refused unless it is the last one looked up.
VertexArrayObject* Context::vertex_array_for_dsa(GLuint vaobj) const {
  VertexArrays& arrays = const_cast<VertexArrays&>(vertex_arrays_);
  if (vaobj == 0) return arrays.find(0);
  VertexArrayObject* o = arrays.find(vaobj);
  if (o && vaobj == arrays.last_looked_up) return o;
  if (!o || !o->ever_bound) {
    error(GL_INVALID_OPERATION);
    return nullptr;
  }
  arrays.last_looked_up = vaobj;
  return o;
}

bool Context::is_vertex_array(GLuint array, GLboolean* out) const {
  const VertexArrayObject* o = lookup_vertex_array(array);
  *out = o && o->ever_bound ? GL_TRUE : GL_FALSE;
  return true;
}

// --- setters ---

void Context::vertex_attrib_enable(VertexArrayObject* o, GLuint index, bool enabled) {
  if (!o) return;
  if (index >= kVertexAttribArrays || index >= unsigned(limits_.max_vertex_attribs)) return error(GL_INVALID_VALUE);
  o->attribs[index].enabled = enabled;
}

// Mesa's validate_array_format; `size` as given (GL_BGRA where `sizes` allows it).
bool Context::vertex_format_valid(VertexAttribKind kind, GLint size, GLenum type, bool normalized,
                                  GLuint relative_offset) {
  const unsigned legal = kind == VertexAttribKind::integer ? kIntegerTypes
                         : kind == VertexAttribKind::doubles ? kLongTypes
                                                             : kFloatTypes;
  return array_format_valid({legal, 1, 4, kind == VertexAttribKind::floats}, size, type, normalized, relative_offset);
}

// validate_array_format for any array: the types and sizes it takes, whether GL_BGRA is
// a size (the generic float arrays, the colors).
bool Context::array_format_valid(const ArrayFormatRule& rule, GLint size, GLenum type, bool normalized,
                                 GLuint relative_offset) {
  const unsigned bit = vertex_type_bit(type);
  if (!(bit & rule.legal_types)) {
    error(GL_INVALID_ENUM);
    return false;
  }
  if (rule.bgra && size == GL_BGRA) {
    if (type != GL_UNSIGNED_INT_2_10_10_10_REV && type != GL_INT_2_10_10_10_REV && type != GL_UNSIGNED_BYTE) {
      error(GL_INVALID_OPERATION);
      return false;
    }
    if (!normalized) {
      error(GL_INVALID_OPERATION);
      return false;
    }
    size = 4;
  } else if (size < rule.size_min || size > rule.size_max) {
    error(GL_INVALID_VALUE);
    return false;
  }
  if ((type == GL_UNSIGNED_INT_2_10_10_10_REV || type == GL_INT_2_10_10_10_REV) && size != 4) {
    error(GL_INVALID_OPERATION);
    return false;
  }
  if (relative_offset > GLuint(limits_.max_vertex_attrib_relative_offset)) {
    error(GL_INVALID_VALUE);
    return false;
  }
  if (type == GL_UNSIGNED_INT_10F_11F_11F_REV && size != 3) {
    error(GL_INVALID_OPERATION);
    return false;
  }
  return true;
}

// Mesa's validate_array: its errors are recorded and the call goes on (Mesa 22 returns
// from validate_array only); a negative or too large stride, then a non-null pointer in a
// VAO other than the default one with no array buffer bound.
void Context::record_array_pointer_errors(GLsizei stride, const void* pointer) {
  if (stride < 0) error(GL_INVALID_VALUE);
  else if (stride > limits_.max_vertex_attrib_stride) error(GL_INVALID_VALUE);
  else if (pointer && v.vertex_array_binding[0] != 0 && v.array_buffer_binding[0] == 0) error(GL_INVALID_OPERATION);
}

// Mesa's _mesa_update_array_format (after validation).
// Mesa keeps `normalized` in a one-bit GLboolean field: its low bit (the validation
// above took any nonzero value as true).
void Context::set_vertex_format(VertexArrayObject& o, GLuint index, VertexAttribKind kind, GLint size, GLenum type,
                                GLboolean normalized, GLuint relative_offset) {
  VertexAttribArray& a = o.attribs[index];
  a.bgra = kind == VertexAttribKind::floats && size == GL_BGRA;
  a.size = a.bgra ? 4 : size;
  a.type = type;
  a.normalized = kind == VertexAttribKind::floats && (normalized & 1);
  a.integer = kind == VertexAttribKind::integer;
  a.doubles = kind == VertexAttribKind::doubles;
  a.relative_offset = relative_offset;
  a.element_size = vertex_element_size(a.size, type);
}

// glVertexAttrib{,I,L}Pointer: Mesa's validate_array_and_format, then update_array. Mesa
// 22 records the stride and buffer errors of validate_array without stopping the call:
// only a format error does (mirrored).
void Context::vertex_attrib_pointer(GLuint index, VertexAttribKind kind, GLint size, GLenum type, GLboolean normalized,
                                    GLsizei stride, const void* pointer) {
  if (index >= kVertexAttribArrays || index >= unsigned(limits_.max_vertex_attribs)) return error(GL_INVALID_VALUE);
  VertexArrayObject& o = bound_vertex_array();
  const GLuint array_buffer = v.array_buffer_binding[0];
  record_array_pointer_errors(stride, pointer);
  if (!vertex_format_valid(kind, size, type, normalized != GL_FALSE, 0)) return;
  set_vertex_format(o, index, kind, size, type, normalized, 0);
  VertexAttribArray& a = o.attribs[index];
  a.binding = index;
  a.stride = int16_t(stride);
  a.pointer = reinterpret_cast<uintptr_t>(pointer);
  VertexBufferBinding& b = o.bindings[index];
  b.buffer = array_buffer;
  b.offset = GLint64(reinterpret_cast<intptr_t>(pointer));
  b.stride = stride != 0 ? stride : a.element_size;
}

void Context::vertex_attrib_format(VertexArrayObject* o, GLuint index, VertexAttribKind kind, GLint size, GLenum type,
                                   GLboolean normalized, GLuint relative_offset) {
  if (!o) return;
  if (index >= kVertexAttribArrays || index >= unsigned(limits_.max_vertex_attribs)) return error(GL_INVALID_VALUE);
  if (!vertex_format_valid(kind, size, type, normalized != GL_FALSE, relative_offset)) return;
  set_vertex_format(*o, index, kind, size, type, normalized, relative_offset);
}

void Context::vertex_attrib_binding(VertexArrayObject* o, GLuint index, GLuint binding) {
  if (!o) return;
  if (index >= kVertexAttribArrays || index >= unsigned(limits_.max_vertex_attribs)) return error(GL_INVALID_VALUE);
  if (binding >= kVertexAttribArrays || binding >= unsigned(limits_.max_vertex_attrib_bindings))
    return error(GL_INVALID_VALUE);
  o->attribs[index].binding = binding;
}

void Context::vertex_binding_divisor(VertexArrayObject* o, GLuint binding, GLuint divisor) {
  if (!o) return;
  if (binding >= kVertexAttribArrays || binding >= unsigned(limits_.max_vertex_attrib_bindings))
    return error(GL_INVALID_VALUE);
  o->bindings[binding].divisor = divisor;
}

// glVertexAttribDivisor: glVertexAttribBinding(index, index), glVertexBindingDivisor(index, divisor).
void Context::vertex_attrib_divisor(GLuint index, GLuint divisor) {
  if (index >= kVertexAttribArrays || index >= unsigned(limits_.max_vertex_attribs)) return error(GL_INVALID_VALUE);
  VertexArrayObject& o = bound_vertex_array();
  o.attribs[index].binding = index;
  o.bindings[index].divisor = divisor;
}

// Mesa's vertex_array_vertex_buffer_err. The compatibility profile takes any buffer name
// (a new one is made), so the buffer raises nothing.
void Context::bind_vertex_buffer(VertexArrayObject* o, GLuint binding, GLuint buffer, GLintptr offset, GLsizei stride) {
  if (!o) return;
  if (binding >= kVertexAttribArrays || binding >= unsigned(limits_.max_vertex_attrib_bindings))
    return error(GL_INVALID_VALUE);
  if (offset < 0 || stride < 0 || stride > limits_.max_vertex_attrib_stride) return error(GL_INVALID_VALUE);
  bind_buffer_object(buffer);  // any name: Mesa makes the object (buffer_objects.cpp)
  VertexBufferBinding& b = o->bindings[binding];
  b.buffer = buffer;
  b.offset = offset;
  b.stride = stride;
}

void Context::bind_element_array_buffer(GLuint buffer) { bound_vertex_array().element_array_buffer = buffer; }

// glDeleteBuffers of an existing object: Mesa unbinds it from the bound VAO's bindings
// (keeping their offsets and strides) and element array buffer; other VAOs keep it.
void Context::unbind_buffer_from_vertex_array(GLuint buffer) {
  VertexArrayObject& o = bound_vertex_array();
  for (VertexBufferBinding& b : o.bindings)
    if (b.buffer == buffer) b.buffer = 0;
  for (VertexBufferBinding& b : o.legacy_bindings)
    if (b.buffer == buffer) b.buffer = 0;
  if (o.element_array_buffer == buffer) o.element_array_buffer = 0;
}

// --- queries ---

// Mesa's get_vertex_array_attrib: false for a pname not covered (left to GL); otherwise
// true, `*value` the answer (0 with the error recorded for a bad index).
bool Context::vertex_attrib_array_value(const VertexArrayObject& o, GLuint index, GLenum pname, GLuint* value) const {
  bool covered = false;
  for (const VertexArrayPname& p : kVertexAttribArrayPnames) covered = covered || p.pname == pname;
  if (!covered || o.opaque) return false;
  *value = 0;
  if (index >= kVertexAttribArrays || index >= unsigned(limits_.max_vertex_attribs)) {
    error(GL_INVALID_VALUE);
    return true;
  }
  const VertexAttribArray& a = o.attribs[index];
  switch (pname) {
    case GL_VERTEX_ATTRIB_ARRAY_ENABLED: *value = a.enabled; break;
    case GL_VERTEX_ATTRIB_ARRAY_SIZE: *value = a.bgra ? GL_BGRA : GLuint(a.size); break;
    case GL_VERTEX_ATTRIB_ARRAY_STRIDE: *value = GLuint(GLint(a.stride)); break;
    case GL_VERTEX_ATTRIB_ARRAY_TYPE: *value = a.type; break;
    case GL_VERTEX_ATTRIB_ARRAY_NORMALIZED: *value = a.normalized; break;
    case GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING: *value = o.bindings[a.binding].buffer; break;
    case GL_VERTEX_ATTRIB_ARRAY_INTEGER: *value = a.integer; break;
    case GL_VERTEX_ATTRIB_ARRAY_LONG: *value = a.doubles; break;
    case GL_VERTEX_ATTRIB_ARRAY_DIVISOR: *value = o.bindings[a.binding].divisor; break;
    case GL_VERTEX_ATTRIB_BINDING: *value = a.binding; break;
    case GL_VERTEX_ATTRIB_RELATIVE_OFFSET: *value = a.relative_offset; break;
  }
  return true;
}

bool Context::get_vertex_attrib_iiv(GLuint index, GLenum pname, GLint* out) const {
  GLuint value;
  if (!vertex_attrib_array_value(bound_vertex_array(), index, pname, &value)) return false;
  out[0] = GLint(value);
  return true;
}
bool Context::get_vertex_attrib_iuiv(GLuint index, GLenum pname, GLuint* out) const {
  GLuint value;
  if (!vertex_attrib_array_value(bound_vertex_array(), index, pname, &value)) return false;
  out[0] = value;
  return true;
}
bool Context::get_vertex_attrib_ldv(GLuint index, GLenum pname, GLdouble* out) const {
  GLuint value;
  if (!vertex_attrib_array_value(bound_vertex_array(), index, pname, &value)) return false;
  out[0] = GLdouble(value);
  return true;
}

bool Context::get_vertex_attrib_pointerv(GLuint index, GLenum pname, void** out) const {
  if (index >= kVertexAttribArrays || index >= unsigned(limits_.max_vertex_attribs)) {
    error(GL_INVALID_VALUE);
    return true;
  }
  if (pname != GL_VERTEX_ATTRIB_ARRAY_POINTER) {
    error(GL_INVALID_ENUM);
    return true;
  }
  *out = reinterpret_cast<void*>(bound_vertex_array().attribs[index].pointer);
  return true;
}

bool Context::get_vertex_arrayiv(GLuint vaobj, GLenum pname, GLint* out) const {
  const VertexArrayObject* o = vertex_array_for_dsa(vaobj);
  if (!o) return true;
  if (o->opaque) return false;
  if (pname != GL_ELEMENT_ARRAY_BUFFER_BINDING) {
    error(GL_INVALID_ENUM);
    return true;
  }
  out[0] = GLint(o->element_array_buffer);
  return true;
}

// Mesa checks no index for the binding pnames (and reads past its bindings for one past
// GL_MAX_VERTEX_ATTRIB_BINDINGS): those are left to GL.
bool Context::get_vertex_array_indexediv(GLuint vaobj, GLuint index, GLenum pname, GLint* out) const {
  bool binding_pname = false;
  for (const VertexArrayPname& p : kVertexBindingPnames) binding_pname = binding_pname || p.pname == pname;
  GLuint value;
  if (binding_pname) {
    if (index >= kVertexAttribArrays) return false;
  } else if (!vertex_attrib_array_value(VertexArrayObject{}, 0, pname, &value)) {
    return false;  // not covered
  }
  const VertexArrayObject* o = vertex_array_for_dsa(vaobj);
  if (!o) return true;
  if (o->opaque) return false;
  if (binding_pname) {
    const VertexBufferBinding& b = o->bindings[index];
    switch (pname) {
      case GL_VERTEX_BINDING_OFFSET: out[0] = GLint(b.offset); break;
      case GL_VERTEX_BINDING_STRIDE: out[0] = b.stride; break;
      case GL_VERTEX_BINDING_DIVISOR: out[0] = GLint(b.divisor); break;
      default: out[0] = GLint(b.buffer); break;
    }
    return true;
  }
  vertex_attrib_array_value(*o, index, pname, &value);
  out[0] = GLint(value);
  return true;
}

bool Context::get_vertex_array_indexed64iv(GLuint vaobj, GLuint index, GLenum pname, GLint64* out) const {
  const VertexArrayObject* o = vertex_array_for_dsa(vaobj);
  if (!o) return true;
  if (o->opaque) return false;
  if (pname != GL_VERTEX_BINDING_OFFSET) {
    error(GL_INVALID_ENUM);
    return true;
  }
  if (index >= kVertexAttribArrays || index >= unsigned(limits_.max_vertex_attrib_bindings)) {
    error(GL_INVALID_VALUE);
    return true;
  }
  out[0] = o->bindings[index].offset;
  return true;
}

// glGet*i_v of the bound VAO's bindings (Mesa's find_value_indexed: the offset an int64,
// the others ints; an index past GL_MAX_VERTEX_ATTRIB_BINDINGS is GL_INVALID_VALUE).
bool Context::vertex_binding_indexed(GLenum pname, GLuint index, GLint64* value, bool* refused) const {
  bool covered = false;
  for (const VertexArrayPname& p : kVertexBindingPnames) covered = covered || p.pname == pname;
  if (!covered || bound_vertex_array().opaque) return false;
  *refused = index >= kVertexAttribArrays || index >= unsigned(limits_.max_vertex_attrib_bindings);
  if (*refused) {
    error(GL_INVALID_VALUE);
    return true;
  }
  const VertexBufferBinding& b = bound_vertex_array().bindings[index];
  switch (pname) {
    case GL_VERTEX_BINDING_OFFSET: *value = b.offset; break;
    case GL_VERTEX_BINDING_STRIDE: *value = b.stride; break;
    case GL_VERTEX_BINDING_DIVISOR: *value = GLint(b.divisor); break;
    default: *value = GLint(b.buffer); break;
  }
  return true;
}

// --- restoring a VAO ---

void emit_vertex_array(const VertexArrayObject& from, const VertexArrayObject& to, const GlsDispatch* d) {
  std::array<bool, kVertexAttribArrays> binding_reset{};
  for (unsigned i = 0; i < kVertexAttribArrays; ++i) {
    const VertexAttribArray& a = to.attribs[i];
    if (from.attribs[i].enabled != a.enabled) {
      if (a.enabled) d->glEnableVertexAttribArray(i);
      else d->glDisableVertexAttribArray(i);
    }
    VertexAttribArray have = from.attribs[i], want = a;
    have.enabled = want.enabled;
    if (have == want) continue;
    // The pointer call sets the format, the stride, the pointer, binding i (then restored
    // below) and the attribute's binding; the format and binding calls then the rest.
    const GLint size = a.bgra ? GLint(GL_BGRA) : a.size;
    const void* pointer = reinterpret_cast<const void*>(a.pointer);
    if (a.integer) d->glVertexAttribIPointer(i, size, a.type, a.stride, pointer);
    else if (a.doubles) d->glVertexAttribLPointer(i, size, a.type, a.stride, pointer);
    else d->glVertexAttribPointer(i, size, a.type, a.normalized, a.stride, pointer);
    binding_reset[i] = true;
    if (a.relative_offset != 0) {
      if (a.integer) d->glVertexAttribIFormat(i, size, a.type, a.relative_offset);
      else if (a.doubles) d->glVertexAttribLFormat(i, size, a.type, a.relative_offset);
      else d->glVertexAttribFormat(i, size, a.type, a.normalized, a.relative_offset);
    }
    if (a.binding != i) d->glVertexAttribBinding(i, a.binding);
  }
  for (unsigned j = 0; j < kVertexAttribArrays; ++j) {
    const VertexBufferBinding& b = to.bindings[j];
    const VertexBufferBinding& had = from.bindings[j];
    if (binding_reset[j] || had.buffer != b.buffer || had.offset != b.offset || had.stride != b.stride)
      d->glBindVertexBuffer(j, b.buffer, GLintptr(b.offset), b.stride);
    if (binding_reset[j] || had.divisor != b.divisor) d->glVertexBindingDivisor(j, b.divisor);
  }
  if (from.element_array_buffer != to.element_array_buffer)
    d->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, to.element_array_buffer);
  emit_legacy_arrays(from, to, d);  // (legacy_arrays.cpp)
}

}  // namespace gls::state
