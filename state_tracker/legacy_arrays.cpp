// The legacy client arrays' formats, strides, pointers and buffers (glVertexPointer,
// glNormalPointer, glColorPointer, glSecondaryColorPointer, glFogCoordPointer,
// glIndexPointer, glEdgeFlagPointer, glTexCoordPointer of the client active texture),
// as Mesa 22.3's varray.c keeps them: attributes of the bound VAO in slots of their own
// (VertexArrayObject::legacy, glapi's legacy_array_slot), validated by the same
// validate_array/validate_array_format as the generic arrays (vertex_arrays.cpp) with
// each array's types and sizes; the buffer is GL_ARRAY_BUFFER's at the call. Answered:
// GL_*_ARRAY_SIZE/TYPE/STRIDE/BUFFER_BINDING and glGetPointerv (the array pointers, and
// the selection and feedback buffers of render_modes.cpp). The enables: client_arrays.cpp.
#include <iterator>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

constexpr unsigned k2101010 = kUint2101010 | kInt2101010;
constexpr unsigned kColorTypes = kByte | kUnsignedByte | kShort | kUnsignedShort | kInt | kUnsignedInt | kHalf |
                                 kFloat | kDouble | k2101010;

// Mesa's _mesa_*Pointer arguments to validate_array_and_format (desktop GL).
struct LegacyArrayRule {
  ArrayFormatRule format;
  bool normalized;
  GLint size;   // the size of the arrays that take none (0: the call's)
  GLenum type;  // the type of glEdgeFlagPointer (0: the call's)
};

const LegacyArrayRule& rule_of_slot(int slot) {
  static const LegacyArrayRule kRules[kLegacyArrayTexCoord0 + 1] = {
      {{kShort | kInt | kFloat | kDouble | kHalf | k2101010, 2, 4, false}, false, 0, 0},               // vertex
      {{kByte | kShort | kInt | kHalf | kFloat | kDouble | k2101010, 3, 3, false}, true, 3, 0},       // normal
      {{kColorTypes, 3, 4, true}, true, 0, 0},                                                       // color
      {{kColorTypes, 3, 4, true}, true, 0, 0},                                                       // secondary color
      {{kHalf | kFloat | kDouble, 1, 1, false}, false, 1, 0},                                        // fog coordinate
      {{kUnsignedByte | kShort | kInt | kFloat | kDouble, 1, 1, false}, false, 1, 0},                // color index
      {{kUnsignedByte, 1, 1, false}, false, 1, GL_UNSIGNED_BYTE},                                    // edge flag
      {{kShort | kInt | kHalf | kFloat | kDouble | k2101010, 1, 4, false}, false, 0, 0},             // texture coords
  };
  return kRules[slot < kLegacyArrayTexCoord0 ? slot : kLegacyArrayTexCoord0];
}

// What a legacy glGet pname reads of which array.
enum class Part { size, type, stride, buffer };
struct LegacyArrayPname {
  GLenum pname;
  GLenum cap;
  Part part;
};
constexpr LegacyArrayPname kArrayPnames[] = {
    {GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY, Part::size},
    {GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY, Part::type},
    {GL_VERTEX_ARRAY_STRIDE, GL_VERTEX_ARRAY, Part::stride},
    {GL_VERTEX_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY, Part::buffer},
    {GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY, Part::type},
    {GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY, Part::stride},
    {GL_NORMAL_ARRAY_BUFFER_BINDING, GL_NORMAL_ARRAY, Part::buffer},
    {GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY, Part::size},
    {GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY, Part::type},
    {GL_COLOR_ARRAY_STRIDE, GL_COLOR_ARRAY, Part::stride},
    {GL_COLOR_ARRAY_BUFFER_BINDING, GL_COLOR_ARRAY, Part::buffer},
    {GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY, Part::size},
    {GL_SECONDARY_COLOR_ARRAY_TYPE, GL_SECONDARY_COLOR_ARRAY, Part::type},
    {GL_SECONDARY_COLOR_ARRAY_STRIDE, GL_SECONDARY_COLOR_ARRAY, Part::stride},
    {GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, GL_SECONDARY_COLOR_ARRAY, Part::buffer},
    {GL_FOG_COORD_ARRAY_TYPE, GL_FOG_COORD_ARRAY, Part::type},
    {GL_FOG_COORD_ARRAY_STRIDE, GL_FOG_COORD_ARRAY, Part::stride},
    {GL_FOG_COORD_ARRAY_BUFFER_BINDING, GL_FOG_COORD_ARRAY, Part::buffer},
    {GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY, Part::type},
    {GL_INDEX_ARRAY_STRIDE, GL_INDEX_ARRAY, Part::stride},
    {GL_INDEX_ARRAY_BUFFER_BINDING, GL_INDEX_ARRAY, Part::buffer},
    {GL_EDGE_FLAG_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY, Part::stride},
    {GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, GL_EDGE_FLAG_ARRAY, Part::buffer},
    {GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY, Part::size},
    {GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY, Part::type},
    {GL_TEXTURE_COORD_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY, Part::stride},
    {GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, GL_TEXTURE_COORD_ARRAY, Part::buffer},
};

// glGetPointerv's array pnames and their caps.
GLenum cap_of_pointer_pname(GLenum pname) {
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: return GL_VERTEX_ARRAY;
    case GL_NORMAL_ARRAY_POINTER: return GL_NORMAL_ARRAY;
    case GL_COLOR_ARRAY_POINTER: return GL_COLOR_ARRAY;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: return GL_SECONDARY_COLOR_ARRAY;
    case GL_FOG_COORD_ARRAY_POINTER: return GL_FOG_COORD_ARRAY;
    case GL_INDEX_ARRAY_POINTER: return GL_INDEX_ARRAY;
    case GL_EDGE_FLAG_ARRAY_POINTER: return GL_EDGE_FLAG_ARRAY;
    case GL_TEXTURE_COORD_ARRAY_POINTER: return GL_TEXTURE_COORD_ARRAY;
    default: return 0;
  }
}

}  // namespace

const LegacyPname kLegacyPointerPnames[] = {
#define GLS_PNAME(p) {p, #p}
    GLS_PNAME(GL_VERTEX_ARRAY_POINTER),     GLS_PNAME(GL_NORMAL_ARRAY_POINTER),
    GLS_PNAME(GL_COLOR_ARRAY_POINTER),      GLS_PNAME(GL_SECONDARY_COLOR_ARRAY_POINTER),
    GLS_PNAME(GL_FOG_COORD_ARRAY_POINTER),  GLS_PNAME(GL_INDEX_ARRAY_POINTER),
    GLS_PNAME(GL_EDGE_FLAG_ARRAY_POINTER),  GLS_PNAME(GL_TEXTURE_COORD_ARRAY_POINTER),
    GLS_PNAME(GL_FEEDBACK_BUFFER_POINTER),  GLS_PNAME(GL_SELECTION_BUFFER_POINTER),
#undef GLS_PNAME
};
const size_t kLegacyPointerPnameCount = std::size(kLegacyPointerPnames);

// The slot of `cap` in the bound VAO (GL_TEXTURE_COORD_ARRAY: of the client active
// texture), or -1.
int Context::legacy_array_slot_of(GLenum cap) const {
  return legacy_array_slot(cap, v.client_active_texture[0] - GL_TEXTURE0, kLegacyTexCoordSets);
}

// Mesa's _mesa_*Pointer: validate_array's errors are recorded and the call goes on, a
// format error stops it; then update_array (format, stride, pointer, and the array's own
// buffer binding: GL_ARRAY_BUFFER's buffer, the pointer as offset, the effective stride).
void Context::legacy_array_pointer(GLenum cap, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  const int slot = legacy_array_slot_of(cap);
  if (slot < 0) return;  // a client active texture past the coordinate sets (glClientActiveTexture refused it)
  const LegacyArrayRule& rule = rule_of_slot(slot);
  if (rule.size) size = rule.size;
  if (rule.type) type = rule.type;
  record_array_pointer_errors(stride, pointer);
  if (!array_format_valid(rule.format, size, type, rule.normalized, 0)) return;
  VertexArrayObject& o = bound_vertex_array();
  VertexAttribArray& a = o.legacy[size_t(slot)];
  a.bgra = rule.format.bgra && size == GL_BGRA;
  a.size = a.bgra ? 4 : size;
  a.type = type;
  a.normalized = rule.normalized;
  a.element_size = vertex_element_size(a.size, type);
  a.stride = int16_t(stride);  // Mesa's GLshort
  a.pointer = reinterpret_cast<uintptr_t>(pointer);
  VertexBufferBinding& b = o.legacy_bindings[size_t(slot)];
  b.buffer = v.array_buffer_binding[0];
  b.offset = GLint64(reinterpret_cast<intptr_t>(pointer));
  b.stride = stride != 0 ? stride : a.element_size;
}

// glGet of GL_*_ARRAY_SIZE/TYPE/STRIDE/BUFFER_BINDING: the bound VAO's array (Mesa's
// get.c: GL_BGRA for a BGRA color's size, the stride as the GLshort it keeps).
bool Context::legacy_array_query(GLenum pname, double* value) const {
  for (const LegacyArrayPname& p : kArrayPnames) {
    if (p.pname != pname) continue;
    const VertexArrayObject& o = bound_vertex_array();
    const int slot = legacy_array_slot_of(p.cap);
    if (o.opaque || slot < 0) return false;
    const VertexAttribArray& a = o.legacy[size_t(slot)];
    switch (p.part) {
      case Part::size: *value = a.bgra ? double(GL_BGRA) : double(a.size); break;
      case Part::type: *value = double(a.type); break;
      case Part::stride: *value = double(a.stride); break;
      case Part::buffer: *value = double(o.legacy_bindings[size_t(slot)].buffer); break;
    }
    return true;
  }
  return false;
}

// Mesa 22.3 keeps the strides as GLshort (get.c's TYPE_SHORT), which its glGetInteger64v
// has no case for: it writes nothing and raises nothing (tested). True for those pnames
// (answered, nothing written) unless the VAO is left to GL.
bool Context::legacy_array_stride_unwritten_as_int64(GLenum pname) const {
  for (const LegacyArrayPname& p : kArrayPnames)
    if (p.pname == pname) return p.part == Part::stride && !bound_vertex_array().opaque;
  return false;
}

// glGetPointerv: the bound VAO's array pointers and the selection and feedback buffers;
// other pnames (the debug callback's, errors) are GL's.
bool Context::get_pointerv(GLenum pname, void** out) const {
  if (pname == GL_SELECTION_BUFFER_POINTER || pname == GL_FEEDBACK_BUFFER_POINTER) {
    *out = const_cast<void*>(pname == GL_SELECTION_BUFFER_POINTER ? render_mode_.selection_buffer
                                                                   : render_mode_.feedback_buffer);
    return true;
  }
  const GLenum cap = cap_of_pointer_pname(pname);
  const int slot = cap ? legacy_array_slot_of(cap) : -1;
  const VertexArrayObject& o = bound_vertex_array();
  if (slot < 0 || o.opaque) return false;
  *out = reinterpret_cast<void*>(o.legacy[size_t(slot)].pointer);
  return true;
}

}  // namespace gls::state

namespace gls::state {

// emit_vertex_array's part for the legacy arrays: the enables, then a pointer call for
// each array that differs, its buffer bound to GL_ARRAY_BUFFER for the call (0 again
// after it); the texture coordinate sets through EXT_direct_state_access's per-unit
// forms, which leave GL_CLIENT_ACTIVE_TEXTURE alone.
void emit_legacy_arrays(const VertexArrayObject& from, const VertexArrayObject& to, const GlsDispatch* d) {
  static const GLenum kCaps[kLegacyArrayTexCoord0] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY,
                                                      GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY, GL_INDEX_ARRAY,
                                                      GL_EDGE_FLAG_ARRAY};
  for (unsigned slot = 0; slot < kLegacyArrays; ++slot) {
    const VertexAttribArray& a = to.legacy[slot];
    const bool texture = slot >= unsigned(kLegacyArrayTexCoord0);
    const GLuint unit = slot - unsigned(kLegacyArrayTexCoord0);
    if (from.legacy[slot].enabled != a.enabled) {
      if (texture) (a.enabled ? d->glEnableClientStateiEXT : d->glDisableClientStateiEXT)(GL_TEXTURE_COORD_ARRAY, unit);
      else (a.enabled ? d->glEnableClientState : d->glDisableClientState)(kCaps[slot]);
    }
    VertexAttribArray have = from.legacy[slot];
    have.enabled = a.enabled;
    const GLuint buffer = to.legacy_bindings[slot].buffer;
    if (have == a && from.legacy_bindings[slot].buffer == buffer) continue;
    const GLint size = a.bgra ? GLint(GL_BGRA) : a.size;
    const void* pointer = reinterpret_cast<const void*>(a.pointer);
    if (buffer) d->glBindBuffer(GL_ARRAY_BUFFER, buffer);
    switch (texture ? int(kLegacyArrayTexCoord0) : int(slot)) {
      case 0: d->glVertexPointer(size, a.type, a.stride, pointer); break;
      case 1: d->glNormalPointer(a.type, a.stride, pointer); break;
      case 2: d->glColorPointer(size, a.type, a.stride, pointer); break;
      case 3: d->glSecondaryColorPointer(size, a.type, a.stride, pointer); break;
      case 4: d->glFogCoordPointer(a.type, a.stride, pointer); break;
      case 5: d->glIndexPointer(a.type, a.stride, pointer); break;
      case 6: d->glEdgeFlagPointer(a.stride, pointer); break;
      default: d->glMultiTexCoordPointerEXT(GL_TEXTURE0 + unit, size, a.type, a.stride, pointer); break;
    }
    if (buffer) d->glBindBuffer(GL_ARRAY_BUFFER, 0);
  }
}

}  // namespace gls::state
