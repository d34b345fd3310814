// The legacy client arrays' enables, as Mesa 22.3's enable.c (client_state) and varray.c
// (glInterleavedArrays) change them: bits of the bound vertex array object (Mesa's
// VERT_BIT_POS... of ctx->Array.VAO->Enabled), the texture coordinate array of the
// client active texture. glEnable/glDisable of the array caps are the same calls. The
// arrays' formats and pointers are not kept: their queries go to GL.
#include "glstream/state/context.h"

namespace gls::state {
namespace {

// Mesa's VERT_ATTRIB_* of a client array cap (the texture coordinates: of unit 0), or -1.
int client_array_bit(GLenum cap) {
  switch (cap) {
    case GL_VERTEX_ARRAY: return 0;
    case GL_NORMAL_ARRAY: return 1;
    case GL_COLOR_ARRAY: return 2;
    case GL_SECONDARY_COLOR_ARRAY: return 3;
    case GL_FOG_COORD_ARRAY: return 4;
    case GL_INDEX_ARRAY: return 5;
    case GL_EDGE_FLAG_ARRAY: return 6;
    case GL_TEXTURE_COORD_ARRAY: return 7;
    default: return -1;
  }
}

void set_bit(VertexArrayObject& o, int bit, bool enabled) {
  const uint16_t mask = uint16_t(1u << bit);
  o.client_arrays_enabled = enabled ? uint16_t(o.client_arrays_enabled | mask) : uint16_t(o.client_arrays_enabled & ~mask);
}

}  // namespace

void Context::client_state(GLenum cap, bool enabled) {
  // NV_primitive_restart's client state is the primitive restart enable.
  if (cap == GL_PRIMITIVE_RESTART_NV) return set_enable_primitive_restart(enabled);
  int bit = client_array_bit(cap);
  if (bit < 0) return error(GL_INVALID_ENUM);
  if (cap == GL_TEXTURE_COORD_ARRAY) bit += int(v.client_active_texture[0] - GL_TEXTURE0);
  set_bit(bound_vertex_array(), bit, enabled);
}

// Mesa's client_state_i (EXT_direct_state_access): the texture coordinate array of `unit`
// (< GL_MAX_TEXTURE_COORDS), no other cap.
void Context::client_state_unit(GLenum cap, GLuint unit, bool enabled) {
  if (cap != GL_TEXTURE_COORD_ARRAY) return error(GL_INVALID_ENUM);
  if (unit >= GLuint(limits_.max_texture_coords)) return error(GL_INVALID_VALUE);
  set_bit(bound_vertex_array(), 7 + int(unit), enabled);
}

// _mesa_InterleavedArrays: the stride, then the format; then the edge flag and index
// arrays off, the texture coordinates (client active unit), color and normal arrays on
// or off by the format, the vertex array on (fog and secondary color left alone). The
// gl*Pointer calls it makes record their stride and "no buffer" errors and go on (the
// component pointers are `pointer` plus offsets: non-null past the first component).
void Context::interleaved_arrays(GLenum format, GLsizei stride, const void* pointer) {
  if (stride < 0) return error(GL_INVALID_VALUE);
  bool texture = false, color = false, normal = false;
  switch (format) {
    case GL_V2F: case GL_V3F: break;
    case GL_C4UB_V2F: case GL_C4UB_V3F: case GL_C3F_V3F: color = true; break;
    case GL_N3F_V3F: normal = true; break;
    case GL_C4F_N3F_V3F: color = normal = true; break;
    case GL_T2F_V3F: case GL_T4F_V4F: texture = true; break;
    case GL_T2F_C4UB_V3F: case GL_T2F_C3F_V3F: texture = color = true; break;
    case GL_T2F_N3F_V3F: texture = normal = true; break;
    case GL_T2F_C4F_N3F_V3F: case GL_T4F_C4F_N3F_V4F: texture = color = normal = true; break;
    default: return error(GL_INVALID_ENUM);
  }
  if (stride > limits_.max_vertex_attrib_stride) error(GL_INVALID_VALUE);
  if (v.vertex_array_binding[0] != 0 && v.array_buffer_binding[0] == 0 && (pointer || texture || color || normal))
    error(GL_INVALID_OPERATION);
  client_state(GL_EDGE_FLAG_ARRAY, false);
  client_state(GL_INDEX_ARRAY, false);
  client_state(GL_TEXTURE_COORD_ARRAY, texture);
  client_state(GL_COLOR_ARRAY, color);
  client_state(GL_NORMAL_ARRAY, normal);
  client_state(GL_VERTEX_ARRAY, true);
}

// glIsEnabled / glGet of an array cap: the bound VAO's bit (the texture coordinates of
// the client active texture); false for other pnames and VAOs left to GL.
bool Context::client_array_query(GLenum cap, double* value) const {
  int bit = client_array_bit(cap);
  if (bit < 0) return false;
  const VertexArrayObject& o = bound_vertex_array();
  if (o.opaque) return false;
  if (cap == GL_TEXTURE_COORD_ARRAY) bit += int(v.client_active_texture[0] - GL_TEXTURE0);
  *value = (o.client_arrays_enabled >> bit) & 1u;
  return true;
}

}  // namespace gls::state
