// Client arrays at draw time: gl*Pointer is tracked, never sent as an address. A pointer
// into a bound GL_ARRAY_BUFFER is an offset and travels at once (glsClientArrayOffset).
// A pointer into client memory travels at each draw: exactly the referenced elements of
// every enabled array (from first/count, or from a scan of the indices), in the
// application's own layout and stride (glsClientArrayData), before the draw record.
#include <algorithm>
#include <cstring>
#include <vector>

#include "entries.h"
#include "glstream/multi_draw.h"
#include "glstream/wire_model.h"

namespace gls::client_memory {

namespace {

constexpr uint64_t kNoElements = ~0ull;

void set_pointer(ArrayPointer& a, GLenum array, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                 const void* pointer, GLuint index) {
  ContextState& s = current_state();
  a.array = array;
  a.size = size, a.type = type, a.normalized = normalized, a.stride = stride, a.pointer = pointer;
  a.buffer = s.binding(GL_ARRAY_BUFFER);
  if (a.buffer != 0)
    packed.glsClientArrayOffset(array, index, size, type, normalized, stride,
                                uint64_t(reinterpret_cast<uintptr_t>(pointer)));
}

ContextState& st() { return current_state(); }
ArrayPointer& slot(int i) { return st().current_vao->arrays[i]; }

void GLAPIENTRY VertexPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  set_pointer(slot(kVertex), GL_VERTEX_ARRAY, size, type, GL_FALSE, stride, p, 0);
}
void GLAPIENTRY NormalPointer(GLenum type, GLsizei stride, const void* p) {
  set_pointer(slot(kNormal), GL_NORMAL_ARRAY, 3, type, GL_FALSE, stride, p, 0);
}
void GLAPIENTRY ColorPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  set_pointer(slot(kColor), GL_COLOR_ARRAY, size, type, GL_FALSE, stride, p, 0);
}
void GLAPIENTRY SecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  set_pointer(slot(kSecondaryColor), GL_SECONDARY_COLOR_ARRAY, size, type, GL_FALSE, stride, p, 0);
}
void GLAPIENTRY FogCoordPointer(GLenum type, GLsizei stride, const void* p) {
  set_pointer(slot(kFogCoord), GL_FOG_COORD_ARRAY, 1, type, GL_FALSE, stride, p, 0);
}
void GLAPIENTRY IndexPointer(GLenum type, GLsizei stride, const void* p) {
  set_pointer(slot(kIndex), GL_INDEX_ARRAY, 1, type, GL_FALSE, stride, p, 0);
}
void GLAPIENTRY EdgeFlagPointer(GLsizei stride, const void* p) {
  set_pointer(slot(kEdgeFlag), GL_EDGE_FLAG_ARRAY, 1, GL_BOOL, GL_FALSE, stride, p, 0);
}
void GLAPIENTRY TexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  unsigned unit = st().client_active_texture - GL_TEXTURE0;
  if (unit >= kTextureUnits) return cannot_pack(GLS_FN_glTexCoordPointer).fallback->glTexCoordPointer(size, type, stride, p);
  set_pointer(slot(kTexCoord0 + int(unit)), GL_TEXTURE_COORD_ARRAY, size, type, GL_FALSE, stride, p, unit);
}
void generic(GLenum kind, GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
             const void* p, GlsFunctionId fn) {
  if (index >= kGenericAttribs) {
    const GlsDispatch& f = *cannot_pack(fn).fallback;
    if (kind == GLS_GENERIC_ARRAY) return f.glVertexAttribPointer(index, size, type, normalized, stride, p);
    if (kind == GLS_GENERIC_INTEGER_ARRAY) return f.glVertexAttribIPointer(index, size, type, stride, p);
    return f.glVertexAttribLPointer(index, size, type, stride, p);
  }
  set_pointer(slot(kGeneric0 + int(index)), kind, size, type, normalized, stride, p, index);
}
void GLAPIENTRY VertexAttribPointer(GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                                    const void* p) {
  generic(GLS_GENERIC_ARRAY, index, size, type, normalized, stride, p, GLS_FN_glVertexAttribPointer);
}
void GLAPIENTRY VertexAttribIPointer(GLuint index, GLint size, GLenum type, GLsizei stride, const void* p) {
  generic(GLS_GENERIC_INTEGER_ARRAY, index, size, type, GL_FALSE, stride, p, GLS_FN_glVertexAttribIPointer);
}
void GLAPIENTRY VertexAttribLPointer(GLuint index, GLint size, GLenum type, GLsizei stride, const void* p) {
  generic(GLS_GENERIC_LONG_ARRAY, index, size, type, GL_FALSE, stride, p, GLS_FN_glVertexAttribLPointer);
}

// glInterleavedArrays: the GL 1.1 table (spec §2.8) as pointer/enable calls.
void GLAPIENTRY InterleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
  struct Format { GLenum format; int t, c, n, v; GLenum ctype; int pc, pn, pv, size; };
  const int f = sizeof(GLfloat);
  const Format table[] = {
      {GL_V2F, 0, 0, 0, 2, 0, 0, 0, 0, 2 * f},
      {GL_V3F, 0, 0, 0, 3, 0, 0, 0, 0, 3 * f},
      {GL_C4UB_V2F, 0, 4, 0, 2, GL_UNSIGNED_BYTE, 0, 0, 4, 4 + 2 * f},
      {GL_C4UB_V3F, 0, 4, 0, 3, GL_UNSIGNED_BYTE, 0, 0, 4, 4 + 3 * f},
      {GL_C3F_V3F, 0, 3, 0, 3, GL_FLOAT, 0, 0, 3 * f, 6 * f},
      {GL_N3F_V3F, 0, 0, 1, 3, 0, 0, 0, 3 * f, 6 * f},
      {GL_C4F_N3F_V3F, 0, 4, 1, 3, GL_FLOAT, 0, 4 * f, 7 * f, 10 * f},
      {GL_T2F_V3F, 2, 0, 0, 3, 0, 0, 0, 2 * f, 5 * f},
      {GL_T4F_V4F, 4, 0, 0, 4, 0, 0, 0, 4 * f, 8 * f},
      {GL_T2F_C4UB_V3F, 2, 4, 0, 3, GL_UNSIGNED_BYTE, 2 * f, 0, 2 * f + 4, 2 * f + 4 + 3 * f},
      {GL_T2F_C3F_V3F, 2, 3, 0, 3, GL_FLOAT, 2 * f, 0, 5 * f, 8 * f},
      {GL_T2F_N3F_V3F, 2, 0, 1, 3, 0, 0, 2 * f, 5 * f, 8 * f},
      {GL_T2F_C4F_N3F_V3F, 2, 4, 1, 3, GL_FLOAT, 2 * f, 6 * f, 9 * f, 12 * f},
      {GL_T4F_C4F_N3F_V4F, 4, 4, 1, 4, GL_FLOAT, 4 * f, 8 * f, 11 * f, 15 * f},
  };
  const Format* fmt = nullptr;
  for (const Format& candidate : table)
    if (candidate.format == format) fmt = &candidate;
  if (!fmt || stride < 0)  // GL raises INVALID_ENUM / INVALID_VALUE
    return cannot_pack(GLS_FN_glInterleavedArrays).fallback->glInterleavedArrays(format, stride, pointer);
  GLsizei s = stride ? stride : fmt->size;
  const auto* base = static_cast<const uint8_t*>(pointer);
  // GL: the call disables the edge flag, index, secondary colour and fog arrays.
  enable_client_state(GL_EDGE_FLAG_ARRAY, false);
  enable_client_state(GL_INDEX_ARRAY, false);
  enable_client_state(GL_SECONDARY_COLOR_ARRAY, false);
  enable_client_state(GL_FOG_COORD_ARRAY, false);
  if (fmt->t) {
    enable_client_state(GL_TEXTURE_COORD_ARRAY, true);
    TexCoordPointer(fmt->t, GL_FLOAT, s, base);
  } else {
    enable_client_state(GL_TEXTURE_COORD_ARRAY, false);
  }
  if (fmt->c) {
    enable_client_state(GL_COLOR_ARRAY, true);
    ColorPointer(fmt->c, fmt->ctype, s, base + fmt->pc);
  } else {
    enable_client_state(GL_COLOR_ARRAY, false);
  }
  if (fmt->n) {
    enable_client_state(GL_NORMAL_ARRAY, true);
    NormalPointer(GL_FLOAT, s, base + fmt->pn);
  } else {
    enable_client_state(GL_NORMAL_ARRAY, false);
  }
  enable_client_state(GL_VERTEX_ARRAY, true);
  VertexPointer(fmt->v, GL_FLOAT, s, base + fmt->pv);
}

// ---------------------------------------------------------------- draws

bool sendable(const ArrayPointer& a) { return a.enabled && a.buffer == 0 && a.pointer; }

void GLAPIENTRY DrawArrays(GLenum mode, GLint first, GLsizei count) {
  ContextState& s = st();
  if (first >= 0 && count > 0) send_client_arrays(s, uint64_t(first), uint64_t(count), 1, 0);
  packed.glDrawArrays(mode, first, count);
}

void GLAPIENTRY DrawArraysInstanced(GLenum mode, GLint first, GLsizei count, GLsizei instances) {
  ContextState& s = st();
  if (first >= 0 && count > 0 && instances > 0)
    send_client_arrays(s, uint64_t(first), uint64_t(count), uint64_t(instances), 0);
  packed.glDrawArraysInstanced(mode, first, count, instances);
}

void GLAPIENTRY DrawArraysInstancedBaseInstance(GLenum mode, GLint first, GLsizei count, GLsizei instances,
                                                GLuint base_instance) {
  ContextState& s = st();
  if (first >= 0 && count > 0 && instances > 0)
    send_client_arrays(s, uint64_t(first), uint64_t(count), uint64_t(instances), base_instance);
  packed.glDrawArraysInstancedBaseInstance(mode, first, count, instances, base_instance);
}

void GLAPIENTRY MultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  ContextState& s = st();
  uint64_t lo = kNoElements, hi = 0;
  for (GLsizei i = 0; first && count && i < drawcount; ++i) {
    if (first[i] < 0 || count[i] <= 0) continue;
    lo = std::min(lo, uint64_t(first[i]));
    hi = std::max(hi, uint64_t(first[i]) + uint64_t(count[i]));
  }
  if (lo != kNoElements) send_client_arrays(s, lo, hi - lo, 1, 0);
  packed.glMultiDrawArrays(mode, first, count, drawcount);
}

// Smallest and largest index of `count` indices, restart indices excluded.
bool index_range(const ContextState& s, GLenum type, const uint8_t* p, uint64_t count, uint64_t* lo,
                 uint64_t* hi) {
  const uint32_t size = index_type_bytes(type);
  uint64_t restart = ~0ull;
  if (s.primitive_restart_fixed) restart = size == 1 ? 0xFFu : size == 2 ? 0xFFFFu : 0xFFFFFFFFu;
  else if (s.primitive_restart) restart = s.restart_index;
  uint64_t mn = ~0ull, mx = 0;
  for (uint64_t i = 0; i < count; ++i) {
    uint64_t v;
    if (size == 1) v = p[i];
    else if (size == 2) { uint16_t x; std::memcpy(&x, p + 2 * i, 2); v = x; }
    else { uint32_t x; std::memcpy(&x, p + 4 * i, 4); v = x; }
    if (v == restart) continue;
    mn = std::min(mn, v), mx = std::max(mx, v);
  }
  if (mn == ~0ull) return false;
  *lo = mn, *hi = mx;
  return true;
}

// Every glDraw*Elements* variant: indices in client memory travel in the record;
// indices in the bound element buffer travel as an offset. Client vertex arrays are
// sent for the range of the indices (read back from the element buffer if needed).
void draw_elements(GlsFunctionId fn, uint32_t opcode, GLenum mode, GLsizei count, GLenum type,
                   const void* indices, GLuint start, GLuint end, GLsizei instances, GLint base_vertex,
                   GLuint base_instance) {
  ContextState& s = st();
  const uint32_t size = index_type_bytes(type);
  const GLuint element_buffer = s.current_vao->element_buffer;
  const uint64_t bytes = count > 0 ? uint64_t(count) * size : 0;
  if (element_buffer == 0 && !indices && bytes > 0) {
    cannot_pack(fn);  // GL would read address 0 (the application's bug): not executed
    return;
  }
  if (bytes > 0 && instances > 0 && has_client_arrays(s)) {
    std::vector<uint8_t> fetched;
    const uint8_t* p = static_cast<const uint8_t*>(indices);
    if (element_buffer != 0) {
      fetched.resize(bytes);
      packed.glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(reinterpret_cast<uintptr_t>(indices)),
                                GLsizeiptr(bytes), fetched.data());
      p = fetched.data();
    }
    uint64_t first, vertices;
    if (indexed_vertex_range(s, type, p, uint64_t(count), base_vertex, &first, &vertices))
      send_client_arrays(s, first, vertices, uint64_t(instances), base_instance);
  }
  if (element_buffer != 0)
    packed.glsDrawElements(opcode, mode, count, type, start, end, instances, base_vertex, base_instance,
                           uint64_t(reinterpret_cast<uintptr_t>(indices)), 0, nullptr);
  else
    packed.glsDrawElements(opcode, mode, count, type, start, end, instances, base_vertex, base_instance, 0,
                           GLsizeiptr(bytes), indices);
}

using namespace gls::wire;

void GLAPIENTRY DrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  draw_elements(GLS_FN_glDrawElements, OP_glDrawElements, mode, count, type, indices, 0, 0, 1, 0, 0);
}
void GLAPIENTRY DrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                  const void* indices) {
  draw_elements(GLS_FN_glDrawRangeElements, OP_glDrawRangeElements, mode, count, type, indices, start, end, 1, 0, 0);
}
void GLAPIENTRY DrawElementsInstanced(GLenum mode, GLsizei count, GLenum type, const void* indices, GLsizei n) {
  draw_elements(GLS_FN_glDrawElementsInstanced, OP_glDrawElementsInstanced, mode, count, type, indices, 0, 0, n, 0, 0);
}
void GLAPIENTRY DrawElementsBaseVertex(GLenum mode, GLsizei count, GLenum type, const void* indices, GLint bv) {
  draw_elements(GLS_FN_glDrawElementsBaseVertex, OP_glDrawElementsBaseVertex, mode, count, type, indices, 0, 0, 1, bv, 0);
}
void GLAPIENTRY DrawRangeElementsBaseVertex(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                            const void* indices, GLint bv) {
  draw_elements(GLS_FN_glDrawRangeElementsBaseVertex, OP_glDrawRangeElementsBaseVertex, mode, count, type, indices,
                start, end, 1, bv, 0);
}
void GLAPIENTRY DrawElementsInstancedBaseVertex(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                                GLsizei n, GLint bv) {
  draw_elements(GLS_FN_glDrawElementsInstancedBaseVertex, OP_glDrawElementsInstancedBaseVertex, mode, count, type,
                indices, 0, 0, n, bv, 0);
}
void GLAPIENTRY DrawElementsInstancedBaseInstance(GLenum mode, GLsizei count, GLenum type, const void* indices,
                                                  GLsizei n, GLuint bi) {
  draw_elements(GLS_FN_glDrawElementsInstancedBaseInstance, OP_glDrawElementsInstancedBaseInstance, mode, count,
                type, indices, 0, 0, n, 0, bi);
}
void GLAPIENTRY DrawElementsInstancedBaseVertexBaseInstance(GLenum mode, GLsizei count, GLenum type,
                                                            const void* indices, GLsizei n, GLint bv, GLuint bi) {
  draw_elements(GLS_FN_glDrawElementsInstancedBaseVertexBaseInstance,
                OP_glDrawElementsInstancedBaseVertexBaseInstance, mode, count, type, indices, 0, 0, n, bv, bi);
}
// Multi-element-draws travel as one glsMultiDraw (client_multi_draw.cpp), which the
// server makes one multi-draw, so that gl_DrawID counts the draws. Arguments GL refuses
// go to the fallback; element-buffer offsets that Mesa would not draw as one multi-draw
// (not whole indices apart, multi_draw.h) travel as one draw each.
void multi_draw_elements(GlsFunctionId fn, GLenum mode, const GLsizei* count, GLenum type,
                         const void* const* indices, GLsizei drawcount, const GLint* bv) {
  switch (send_multi_draw_elements(bv ? OP_glMultiDrawElementsBaseVertex : OP_glMultiDrawElements, mode, count,
                                   type, indices, drawcount, bv)) {
    case MultiDrawRoute::kSent: return;
    case MultiDrawRoute::kSplit: break;
    case MultiDrawRoute::kFallback: {
      const GlsDispatch& f = *cannot_pack(fn).fallback;
      if (fn == GLS_FN_glMultiDrawElementsEXT) return f.glMultiDrawElementsEXT(mode, count, type, indices, drawcount);
      if (!bv) return f.glMultiDrawElements(mode, count, type, indices, drawcount);
      return f.glMultiDrawElementsBaseVertex(mode, count, type, indices, drawcount, bv);
    }
  }
  for (GLsizei i = 0; i < drawcount; ++i)
    draw_elements(fn, bv ? OP_glDrawElementsBaseVertex : OP_glDrawElements, mode, count[i], type, indices[i], 0, 0,
                  1, bv ? bv[i] : 0, 0);
}
void GLAPIENTRY MultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                                  GLsizei drawcount) {
  multi_draw_elements(GLS_FN_glMultiDrawElements, mode, count, type, indices, drawcount, nullptr);
}
void GLAPIENTRY MultiDrawElementsBaseVertex(GLenum mode, const GLsizei* count, GLenum type,
                                            const void* const* indices, GLsizei drawcount, const GLint* bv) {
  if (!bv) return cannot_pack(GLS_FN_glMultiDrawElementsBaseVertex)
                      .fallback->glMultiDrawElementsBaseVertex(mode, count, type, indices, drawcount, bv);
  multi_draw_elements(GLS_FN_glMultiDrawElementsBaseVertex, mode, count, type, indices, drawcount, bv);
}

// ARB/EXT spellings: the same arrays travel; the draw keeps the application's name
// (array draws) or the core command's opcode (element draws).
void GLAPIENTRY DrawArraysEXT(GLenum mode, GLint first, GLsizei count) {
  if (first >= 0 && count > 0) send_client_arrays(st(), uint64_t(first), uint64_t(count), 1, 0);
  packed.glDrawArraysEXT(mode, first, count);
}
void GLAPIENTRY DrawArraysInstancedARB(GLenum mode, GLint first, GLsizei count, GLsizei instances) {
  if (first >= 0 && count > 0 && instances > 0)
    send_client_arrays(st(), uint64_t(first), uint64_t(count), uint64_t(instances), 0);
  packed.glDrawArraysInstancedARB(mode, first, count, instances);
}
void GLAPIENTRY DrawArraysInstancedEXT(GLenum mode, GLint first, GLsizei count, GLsizei instances) {
  if (first >= 0 && count > 0 && instances > 0)
    send_client_arrays(st(), uint64_t(first), uint64_t(count), uint64_t(instances), 0);
  packed.glDrawArraysInstancedEXT(mode, first, count, instances);
}
void GLAPIENTRY MultiDrawArraysEXT(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  MultiDrawArrays(mode, first, count, drawcount);
}
void GLAPIENTRY DrawRangeElementsEXT(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                     const void* indices) {
  draw_elements(GLS_FN_glDrawRangeElementsEXT, OP_glDrawRangeElements, mode, count, type, indices, start, end, 1, 0, 0);
}
void GLAPIENTRY DrawElementsInstancedARB(GLenum mode, GLsizei count, GLenum type, const void* indices, GLsizei n) {
  draw_elements(GLS_FN_glDrawElementsInstancedARB, OP_glDrawElementsInstanced, mode, count, type, indices, 0, 0, n, 0, 0);
}
void GLAPIENTRY DrawElementsInstancedEXT(GLenum mode, GLsizei count, GLenum type, const void* indices, GLsizei n) {
  draw_elements(GLS_FN_glDrawElementsInstancedEXT, OP_glDrawElementsInstanced, mode, count, type, indices, 0, 0, n, 0, 0);
}
void GLAPIENTRY MultiDrawElementsEXT(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                                     GLsizei drawcount) {
  multi_draw_elements(GLS_FN_glMultiDrawElementsEXT, mode, count, type, indices, drawcount, nullptr);
}
// Transform-feedback draws take their vertex count from the server: with client arrays
// the client cannot know the range to send.
void GLAPIENTRY DrawTransformFeedback(GLenum mode, GLuint id) {
  if (has_client_arrays(st())) return cannot_pack(GLS_FN_glDrawTransformFeedback).fallback->glDrawTransformFeedback(mode, id);
  packed.glDrawTransformFeedback(mode, id);
}
void GLAPIENTRY DrawTransformFeedbackInstanced(GLenum mode, GLuint id, GLsizei n) {
  if (has_client_arrays(st()))
    return cannot_pack(GLS_FN_glDrawTransformFeedbackInstanced).fallback->glDrawTransformFeedbackInstanced(mode, id, n);
  packed.glDrawTransformFeedbackInstanced(mode, id, n);
}
void GLAPIENTRY DrawTransformFeedbackStream(GLenum mode, GLuint id, GLuint stream) {
  if (has_client_arrays(st()))
    return cannot_pack(GLS_FN_glDrawTransformFeedbackStream).fallback->glDrawTransformFeedbackStream(mode, id, stream);
  packed.glDrawTransformFeedbackStream(mode, id, stream);
}
void GLAPIENTRY DrawTransformFeedbackStreamInstanced(GLenum mode, GLuint id, GLuint stream, GLsizei n) {
  if (has_client_arrays(st()))
    return cannot_pack(GLS_FN_glDrawTransformFeedbackStreamInstanced)
        .fallback->glDrawTransformFeedbackStreamInstanced(mode, id, stream, n);
  packed.glDrawTransformFeedbackStreamInstanced(mode, id, stream, n);
}

}  // namespace

bool indexed_vertex_range(const ContextState& s, GLenum type, const uint8_t* p, uint64_t count, GLint base_vertex,
                          uint64_t* first, uint64_t* vertices) {
  uint64_t lo, hi;
  if (!index_range(s, type, p, count, &lo, &hi)) return false;
  int64_t low = int64_t(lo) + base_vertex, last = int64_t(hi) + base_vertex;
  if (last < 0) return false;
  low = std::max<int64_t>(low, 0);
  *first = uint64_t(low), *vertices = uint64_t(last - low + 1);
  return true;
}

bool has_client_arrays(const ContextState& s) {
  for (const ArrayPointer& a : s.current_vao->arrays)
    if (sendable(a)) return true;
  return false;
}

void send_client_arrays(ContextState& s, uint64_t first, uint64_t count, std::span<const InstanceRange> instances) {
  const GLuint array_buffer = s.binding(GL_ARRAY_BUFFER);
  bool unbound = false;
  GLenum active = s.client_active_texture;
  for (int i = 0; i < kSlotCount; ++i) {
    const ArrayPointer& a = s.current_vao->arrays[i];
    if (!sendable(a)) continue;
    uint64_t lo_element = first, elements = count;
    if (i >= kGeneric0 && a.divisor != 0) {
      // Instance n of a draw reads element base + n / divisor: the union over the draws.
      uint64_t lo_i = ~0ull, hi_i = 0;
      for (const InstanceRange& r : instances) {
        if (r.count == 0) continue;
        lo_i = std::min(lo_i, r.base);
        hi_i = std::max(hi_i, r.base + (r.count + a.divisor - 1) / a.divisor);
      }
      lo_element = lo_i == ~0ull ? 0 : lo_i;
      elements = lo_i == ~0ull ? 0 : hi_i - lo_i;
    }
    const uint64_t size = element_bytes(a), stride = element_stride(a);
    uint64_t lo, span, bytes;
    if (size == 0 || elements == 0 || __builtin_mul_overflow(lo_element, stride, &lo) ||
        __builtin_mul_overflow(elements - 1, stride, &span) || __builtin_add_overflow(span, size, &bytes) ||
        bytes > uint64_t(INT64_MAX)) {
      cannot_pack(i >= kGeneric0 ? GLS_FN_glVertexAttribPointer : GLS_FN_glVertexPointer);
      continue;
    }
    // The server sets its pointer while GL_ARRAY_BUFFER is 0, like the application did.
    if (array_buffer != 0 && !unbound) {
      packed.glBindBuffer(GL_ARRAY_BUFFER, 0);
      unbound = true;
    }
    GLuint index = 0;
    if (a.array == GL_TEXTURE_COORD_ARRAY) {
      index = GLuint(i - kTexCoord0);
      if (active != GL_TEXTURE0 + index) packed.glClientActiveTexture(active = GL_TEXTURE0 + index);
    } else if (i >= kGeneric0) {
      index = GLuint(i - kGeneric0);
    }
    packed.glsClientArrayData(a.array, index, a.size, a.type, a.normalized, a.stride, lo, GLsizeiptr(bytes),
                              static_cast<const uint8_t*>(a.pointer) + lo);
  }
  if (active != s.client_active_texture) packed.glClientActiveTexture(s.client_active_texture);
  if (unbound) packed.glBindBuffer(GL_ARRAY_BUFFER, array_buffer);
}

void fill_array_entries(GlsDispatch* d) {
  d->glVertexPointer = VertexPointer;
  d->glNormalPointer = NormalPointer;
  d->glColorPointer = ColorPointer;
  d->glSecondaryColorPointer = SecondaryColorPointer;
  d->glFogCoordPointer = FogCoordPointer;
  d->glIndexPointer = IndexPointer;
  d->glEdgeFlagPointer = EdgeFlagPointer;
  d->glTexCoordPointer = TexCoordPointer;
  d->glVertexAttribPointer = VertexAttribPointer;
  d->glVertexAttribPointerARB = VertexAttribPointer;
  d->glVertexAttribIPointer = VertexAttribIPointer;
  d->glVertexAttribLPointer = VertexAttribLPointer;
  d->glInterleavedArrays = InterleavedArrays;
  d->glDrawArrays = DrawArrays;
  d->glDrawArraysInstanced = DrawArraysInstanced;
  d->glDrawArraysInstancedBaseInstance = DrawArraysInstancedBaseInstance;
  d->glMultiDrawArrays = MultiDrawArrays;
  d->glDrawElements = DrawElements;
  d->glDrawRangeElements = DrawRangeElements;
  d->glDrawElementsInstanced = DrawElementsInstanced;
  d->glDrawElementsBaseVertex = DrawElementsBaseVertex;
  d->glDrawRangeElementsBaseVertex = DrawRangeElementsBaseVertex;
  d->glDrawElementsInstancedBaseVertex = DrawElementsInstancedBaseVertex;
  d->glDrawElementsInstancedBaseInstance = DrawElementsInstancedBaseInstance;
  d->glDrawElementsInstancedBaseVertexBaseInstance = DrawElementsInstancedBaseVertexBaseInstance;
  d->glMultiDrawElements = MultiDrawElements;
  d->glMultiDrawElementsBaseVertex = MultiDrawElementsBaseVertex;
  d->glDrawArraysEXT = DrawArraysEXT;
  d->glDrawArraysInstancedARB = DrawArraysInstancedARB;
  d->glDrawArraysInstancedEXT = DrawArraysInstancedEXT;
  d->glMultiDrawArraysEXT = MultiDrawArraysEXT;
  d->glDrawRangeElementsEXT = DrawRangeElementsEXT;
  d->glDrawElementsInstancedARB = DrawElementsInstancedARB;
  d->glDrawElementsInstancedEXT = DrawElementsInstancedEXT;
  d->glMultiDrawElementsEXT = MultiDrawElementsEXT;
  d->glDrawTransformFeedback = DrawTransformFeedback;
  d->glDrawTransformFeedbackInstanced = DrawTransformFeedbackInstanced;
  d->glDrawTransformFeedbackStream = DrawTransformFeedbackStream;
  d->glDrawTransformFeedbackStreamInstanced = DrawTransformFeedbackStreamInstanced;
}

}  // namespace gls::client_memory
