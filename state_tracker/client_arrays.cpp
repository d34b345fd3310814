// The legacy client arrays' enables, as Mesa 22.3's enable.c (client_state) and varray.c
// (glInterleavedArrays) change them: the `enabled` of the bound vertex array object's
// legacy arrays (Mesa's VERT_BIT_* of ctx->Array.VAO->Enabled), the texture coordinate
// array of the client active texture. glEnable/glDisable of the array caps are the same
// calls. Their formats and pointers: legacy_arrays.cpp.
#include "glstream/state/context.h"

namespace gls::state {

void Context::client_state(GLenum cap, bool enabled) {
  // NV_primitive_restart's client state is the primitive restart enable.
  if (cap == GL_PRIMITIVE_RESTART_NV) return set_enable_primitive_restart(enabled);
  if (legacy_array_slot(cap, 0, 1) < 0) return error(GL_INVALID_ENUM);
  const int slot = legacy_array_slot_of(cap);
  if (slot >= 0) bound_vertex_array().legacy[size_t(slot)].enabled = enabled;
}

// Mesa's client_state_i (EXT_direct_state_access): the texture coordinate array of `unit`
// (< GL_MAX_TEXTURE_COORDS), no other cap.
void Context::client_state_unit(GLenum cap, GLuint unit, bool enabled) {
  if (cap != GL_TEXTURE_COORD_ARRAY) return error(GL_INVALID_ENUM);
  if (unit >= GLuint(limits_.max_texture_coords)) return error(GL_INVALID_VALUE);
  if (unit < kLegacyTexCoordSets) bound_vertex_array().legacy[size_t(kLegacyArrayTexCoord0) + unit].enabled = enabled;
}

namespace {

// Mesa's _mesa_InterleavedArrays table: which arrays a format has, their component counts,
// the color's type, the byte offsets of color, normal and vertex, and the stride a zero
// stride stands for (f: a float, c: four unsigned bytes padded to floats).
struct InterleavedFormat {
  GLenum format;
  GLint texture_size, color_size, vertex_size;  // 0: no such array
  bool normal;
  GLenum color_type;
  int color_offset, normal_offset, vertex_offset, stride;
};
constexpr int f = int(sizeof(GLfloat)), c = f * ((4 * int(sizeof(GLubyte)) + f - 1) / f);
constexpr InterleavedFormat kInterleavedFormats[] = {
    {GL_V2F, 0, 0, 2, false, 0, 0, 0, 0, 2 * f},
    {GL_V3F, 0, 0, 3, false, 0, 0, 0, 0, 3 * f},
    {GL_C4UB_V2F, 0, 4, 2, false, GL_UNSIGNED_BYTE, 0, 0, c, c + 2 * f},
    {GL_C4UB_V3F, 0, 4, 3, false, GL_UNSIGNED_BYTE, 0, 0, c, c + 3 * f},
    {GL_C3F_V3F, 0, 3, 3, false, GL_FLOAT, 0, 0, 3 * f, 6 * f},
    {GL_N3F_V3F, 0, 0, 3, true, 0, 0, 0, 3 * f, 6 * f},
    {GL_C4F_N3F_V3F, 0, 4, 3, true, GL_FLOAT, 0, 4 * f, 7 * f, 10 * f},
    {GL_T2F_V3F, 2, 0, 3, false, 0, 0, 0, 2 * f, 5 * f},
    {GL_T4F_V4F, 4, 0, 4, false, 0, 0, 0, 4 * f, 8 * f},
    {GL_T2F_C4UB_V3F, 2, 4, 3, false, GL_UNSIGNED_BYTE, 2 * f, 0, c + 2 * f, c + 5 * f},
    {GL_T2F_C3F_V3F, 2, 3, 3, false, GL_FLOAT, 2 * f, 0, 5 * f, 8 * f},
    {GL_T2F_N3F_V3F, 2, 0, 3, true, 0, 0, 2 * f, 5 * f, 8 * f},
    {GL_T2F_C4F_N3F_V3F, 2, 4, 3, true, GL_FLOAT, 2 * f, 6 * f, 9 * f, 12 * f},
    {GL_T4F_C4F_N3F_V4F, 4, 4, 4, true, GL_FLOAT, 4 * f, 8 * f, 11 * f, 15 * f},
};

// The pointer `offset` bytes past `base` (an address or a buffer offset: never read).
const void* offset_pointer(const void* base, int offset) {
  return reinterpret_cast<const void*>(reinterpret_cast<uintptr_t>(base) + uintptr_t(offset));
}

}  // namespace

// _mesa_InterleavedArrays: the stride, then the format (a zero stride becomes the
// format's); then the edge flag and index arrays off, and for the texture coordinates
// (client active unit), color and normal arrays: on and their pointer call, or off; the
// vertex array on and its pointer call (fog and secondary color left alone). The
// pointer calls record their own errors (legacy_arrays.cpp).
void Context::interleaved_arrays(GLenum format, GLsizei stride, const void* pointer) {
  if (stride < 0) return error(GL_INVALID_VALUE);
  const InterleavedFormat* fmt = nullptr;
  for (const InterleavedFormat& candidate : kInterleavedFormats)
    if (candidate.format == format) fmt = &candidate;
  if (!fmt) return error(GL_INVALID_ENUM);
  if (stride == 0) stride = fmt->stride;
  client_state(GL_EDGE_FLAG_ARRAY, false);
  client_state(GL_INDEX_ARRAY, false);
  client_state(GL_TEXTURE_COORD_ARRAY, fmt->texture_size != 0);
  if (fmt->texture_size) legacy_array_pointer(GL_TEXTURE_COORD_ARRAY, fmt->texture_size, GL_FLOAT, stride, pointer);
  client_state(GL_COLOR_ARRAY, fmt->color_size != 0);
  if (fmt->color_size)
    legacy_array_pointer(GL_COLOR_ARRAY, fmt->color_size, fmt->color_type, stride,
                         offset_pointer(pointer, fmt->color_offset));
  client_state(GL_NORMAL_ARRAY, fmt->normal);
  if (fmt->normal) legacy_array_pointer(GL_NORMAL_ARRAY, 3, GL_FLOAT, stride, offset_pointer(pointer, fmt->normal_offset));
  client_state(GL_VERTEX_ARRAY, true);
  legacy_array_pointer(GL_VERTEX_ARRAY, fmt->vertex_size, GL_FLOAT, stride, offset_pointer(pointer, fmt->vertex_offset));
}

// glIsEnabled / glGet of an array cap: the bound VAO's enable (the texture coordinates of
// the client active texture); the arrays' formats and buffers (legacy_array_query); false
// for other pnames and VAOs left to GL.
bool Context::client_array_query(GLenum cap, double* value) const {
  const int slot = legacy_array_slot_of(cap);
  const VertexArrayObject& o = bound_vertex_array();
  if (slot < 0 || o.opaque) return legacy_array_query(cap, value);
  *value = o.legacy[size_t(slot)].enabled;
  return true;
}

}  // namespace gls::state
