#include "glstream/client_memory_layer.h"

#include <fmt/format.h>

#include <array>
#include <algorithm>
#include <atomic>
#include <climits>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <span>
#include <vector>

#include "glstream/array_layout.h"
#include "glstream/gl_api_info.h"
#include "glstream/legacy_arrays.h"
#include "glstream/multi_draw.h"
#include "glstream/pixel_layout.h"
#include "glstream/pixel_readbacks.h"
#include "glstream/wire_model.h"
#include "format_facts_reply.h"
#include "program_interface_reply.h"

namespace gls::client_memory {

namespace {

using namespace gls::wire;

const GlsDispatch* next = nullptr;  // the one layer's next table
std::atomic<bool> layer_exists{false};
std::mutex error_mutex;
std::string first_error;

constexpr uint32_t kTexUnits = 32, kAttribs = 64;  // bounds on indices a record may name

void refuse(const std::string& why) {
  std::lock_guard lock(error_mutex);
  if (first_error.empty()) first_error = why;
}

const char* enum_name(GLenum e, const char* group) { return gls_enum_name(e, group); }

const char* function_of(uint32_t opcode) {
  if (opcode >= GLS_WIRE_OPCODE_COUNT) return "?";
  int32_t fn = gls_wire_opcode_function[opcode];
  return fn < 0 ? "?" : gls_function_table[fn].name;
}

// Binding queries: a GL that does not answer leaves `unknown`, taken as "bound": then
// there is no real GL behind to read an address anyway.
GLint query(GLenum pname, GLint unknown) {
  GLint v = unknown;
  next->glGetIntegerv(pname, &v);
  return v;
}

bool buffer_bound(GLenum binding_pname, const char* record, const char* target) {
  if (query(binding_pname, 1) != 0) return true;
  refuse(fmt::format("{}: an offset with no buffer bound to {} (GL would read it as an address)", record, target));
  return false;
}

// The server's pack or unpack state must be the default for data in the normal layout.
bool default_store(bool pack, const char* record) {
  const GLenum names[][2] = {{GL_PACK_ROW_LENGTH, GL_UNPACK_ROW_LENGTH}, {GL_PACK_SKIP_ROWS, GL_UNPACK_SKIP_ROWS},
                             {GL_PACK_SKIP_PIXELS, GL_UNPACK_SKIP_PIXELS}, {GL_PACK_SWAP_BYTES, GL_UNPACK_SWAP_BYTES},
                             {GL_PACK_LSB_FIRST, GL_UNPACK_LSB_FIRST}, {GL_PACK_IMAGE_HEIGHT, GL_UNPACK_IMAGE_HEIGHT},
                             {GL_PACK_SKIP_IMAGES, GL_UNPACK_SKIP_IMAGES}};
  for (const auto& n : names) {
    GLint v = query(n[pack ? 0 : 1], 0);
    if (v != 0) {
      refuse(fmt::format("{}: data in the normal layout while the stream left {} at {}", record,
                         enum_name(n[pack ? 0 : 1], ""), v));
      return false;
    }
  }
  GLint alignment = query(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, 4);
  if (alignment != 4) {
    refuse(fmt::format("{}: data in the normal layout while the stream left the alignment at {}", record, alignment));
    return false;
  }
  return true;
}

// ---------------------------------------------------------------- arrays

// Copies of array data, per thread (each app thread of a loopback decodes on its own)
// and per array slot (slot_of).
constexpr size_t kArraySlots = size_t(kLegacyArrayTexCoord0) + kTexUnits + kAttribs;
thread_local std::array<std::vector<uint8_t>, kArraySlots> array_copies;

// What each copy covers, so that a draw reading past the bytes a record sent is refused
// instead of letting GL read past the copy (a hostile or broken client).
struct LiveCopy {
  bool live = false;
  GLenum array = 0;
  GLuint index = 0;
  const void* base = nullptr;  // the pointer GL was given
  uint64_t lo = 0, hi = 0;     // bytes [lo, hi) relative to base are in the copy
  uint64_t stride = 0, element = 0;
};
thread_local std::array<LiveCopy, kArraySlots> live_copies;

// The copy slot of a record's array: the legacy arrays' (glapi's legacy_array_slot, the
// texture coordinates of unit `index`), then the generic attributes.
int slot_of(GLenum array, GLuint index) {
  switch (array) {
    case GLS_GENERIC_ARRAY: case GLS_GENERIC_INTEGER_ARRAY: case GLS_GENERIC_LONG_ARRAY:
      return index < kAttribs ? int(kLegacyArrayTexCoord0 + kTexUnits + index) : -1;
    default: return legacy_array_slot(array, index, kTexUnits);
  }
}

// The application's pointer call. The client has made the right texture unit active
// (glClientActiveTexture records) and GL_ARRAY_BUFFER what the application had.
void set_pointer(GLenum array, GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                 const void* p) {
  switch (array) {
    case GL_VERTEX_ARRAY: return next->glVertexPointer(size, type, stride, p);
    case GL_NORMAL_ARRAY: return next->glNormalPointer(type, stride, p);
    case GL_COLOR_ARRAY: return next->glColorPointer(size, type, stride, p);
    case GL_SECONDARY_COLOR_ARRAY: return next->glSecondaryColorPointer(size, type, stride, p);
    case GL_FOG_COORD_ARRAY: return next->glFogCoordPointer(type, stride, p);
    case GL_INDEX_ARRAY: return next->glIndexPointer(type, stride, p);
    case GL_EDGE_FLAG_ARRAY: return next->glEdgeFlagPointer(stride, p);
    case GL_TEXTURE_COORD_ARRAY: return next->glTexCoordPointer(size, type, stride, p);
    case GLS_GENERIC_ARRAY: return next->glVertexAttribPointer(index, size, type, normalized, stride, p);
    case GLS_GENERIC_INTEGER_ARRAY: return next->glVertexAttribIPointer(index, size, type, stride, p);
    case GLS_GENERIC_LONG_ARRAY: return next->glVertexAttribLPointer(index, size, type, stride, p);
    default: return;
  }
}

void GLAPIENTRY ClientArrayData(GLenum array, GLuint index, GLint size, GLenum type, GLboolean normalized,
                                GLsizei stride, GLuint64 first_byte, GLsizeiptr bytes, const void* data) {
  int slot = slot_of(array, index);
  if (slot < 0 || bytes <= 0 || !data || first_byte > (1ull << 62)) {
    return refuse(fmt::format("glsClientArrayData: array {} index {} with {} bytes at {} is not a client array",
                              enum_name(array, "GlsClientArray"), index, bytes, first_byte));
  }
  if (query(GL_ARRAY_BUFFER_BINDING, 0) != 0)
    return refuse("glsClientArrayData: GL_ARRAY_BUFFER is bound (the pointer would be an offset)");
  // A copy: the record's memory is gone when the message is; GL reads at the draw.
  std::vector<uint8_t>& copy = array_copies[size_t(slot)];
  copy.assign(static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + bytes);
  // Rebased so that byte first_byte of the application's array is the copy's first:
  // the draw's own first/indices then address it unchanged. The address is only
  // formed, never dereferenced outside the copy by a draw of the sent range.
  const void* base = reinterpret_cast<const void*>(reinterpret_cast<uintptr_t>(copy.data()) - first_byte);
  const uint64_t element = array_element_bytes(size, type);
  live_copies[size_t(slot)] = {true, array, index, base, first_byte, first_byte + uint64_t(bytes),
                               stride > 0 ? uint64_t(stride) : element, element};
  set_pointer(array, index, size, type, normalized, stride, base);
}

// Whether GL still reads the copy in `slot` at a draw: its pointer is still ours and the
// array is enabled. A GL that does not answer leaves the pointer unknown: not ours.
bool copy_in_use(LiveCopy& c, GLuint* divisor) {
  void* p = nullptr;
  GLint enabled = 0;
  *divisor = 0;
  if (c.array == GL_TEXTURE_COORD_ARRAY) {
    GLint active = GL_TEXTURE0;
    next->glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &active);
    next->glClientActiveTexture(GL_TEXTURE0 + c.index);
    next->glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
    enabled = next->glIsEnabled(GL_TEXTURE_COORD_ARRAY);
    next->glClientActiveTexture(GLenum(active));
  } else if (c.array == GLS_GENERIC_ARRAY || c.array == GLS_GENERIC_INTEGER_ARRAY || c.array == GLS_GENERIC_LONG_ARRAY) {
    GLint d = 0;
    next->glGetVertexAttribPointerv(c.index, GL_VERTEX_ATTRIB_ARRAY_POINTER, &p);
    next->glGetVertexAttribiv(c.index, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
    next->glGetVertexAttribiv(c.index, GL_VERTEX_ATTRIB_ARRAY_DIVISOR, &d);
    *divisor = GLuint(d);
  } else {
    GLenum pname = c.array == GL_VERTEX_ARRAY           ? GL_VERTEX_ARRAY_POINTER
                   : c.array == GL_NORMAL_ARRAY          ? GL_NORMAL_ARRAY_POINTER
                   : c.array == GL_COLOR_ARRAY           ? GL_COLOR_ARRAY_POINTER
                   : c.array == GL_SECONDARY_COLOR_ARRAY ? GL_SECONDARY_COLOR_ARRAY_POINTER
                   : c.array == GL_FOG_COORD_ARRAY       ? GL_FOG_COORD_ARRAY_POINTER
                   : c.array == GL_INDEX_ARRAY           ? GL_INDEX_ARRAY_POINTER
                                                         : GL_EDGE_FLAG_ARRAY_POINTER;
    next->glGetPointerv(pname, &p);
    enabled = next->glIsEnabled(c.array);
  }
  if (p != c.base) {
    c.live = false;  // replaced (another record, an offset, the application): never again
    return false;
  }
  return enabled != 0;
}

// Refuses a draw of elements [first, first + count) (instanced: `instances` from
// `base_instance` for arrays with a divisor) that reads outside a copy GL would use.
bool draw_inside_copies(const char* draw, uint64_t first, uint64_t count, uint64_t instances,
                        uint64_t base_instance) {
  for (LiveCopy& c : live_copies) {
    GLuint divisor = 0;
    if (!c.live || !copy_in_use(c, &divisor)) continue;
    uint64_t lo_element = first, elements = count;
    if (divisor != 0) lo_element = base_instance, elements = (instances + divisor - 1) / divisor;
    if (elements == 0) continue;
    uint64_t lo, span, hi;
    bool overflow = __builtin_mul_overflow(lo_element, c.stride, &lo) ||
                    __builtin_mul_overflow(elements - 1, c.stride, &span) ||
                    __builtin_add_overflow(lo, span, &hi) || __builtin_add_overflow(hi, c.element, &hi);
    if (overflow || lo < c.lo || hi > c.hi) {
      refuse(fmt::format("{}: reads bytes [{}, {}) of {} {} but its glsClientArrayData sent [{}, {})", draw, lo, hi,
                         enum_name(c.array, "GlsClientArray"), c.index, c.lo, c.hi));
      return false;
    }
  }
  return true;
}

bool any_copy_live() {
  for (const LiveCopy& c : live_copies)
    if (c.live) return true;
  return false;
}

void GLAPIENTRY DrawArrays(GLenum mode, GLint first, GLsizei count) {
  if (first < 0 || count <= 0 || draw_inside_copies("glDrawArrays", uint64_t(first), uint64_t(count), 1, 0))
    next->glDrawArrays(mode, first, count);
}
void GLAPIENTRY DrawArraysEXT(GLenum mode, GLint first, GLsizei count) {
  if (first < 0 || count <= 0 || draw_inside_copies("glDrawArraysEXT", uint64_t(first), uint64_t(count), 1, 0))
    next->glDrawArraysEXT(mode, first, count);
}
bool instanced_inside(const char* draw, GLint first, GLsizei count, GLsizei n, GLuint base_instance) {
  return first < 0 || count <= 0 || n <= 0 ||
         draw_inside_copies(draw, uint64_t(first), uint64_t(count), uint64_t(n), base_instance);
}
void GLAPIENTRY DrawArraysInstanced(GLenum mode, GLint first, GLsizei count, GLsizei n) {
  if (instanced_inside("glDrawArraysInstanced", first, count, n, 0)) next->glDrawArraysInstanced(mode, first, count, n);
}
void GLAPIENTRY DrawArraysInstancedARB(GLenum mode, GLint first, GLsizei count, GLsizei n) {
  if (instanced_inside("glDrawArraysInstancedARB", first, count, n, 0))
    next->glDrawArraysInstancedARB(mode, first, count, n);
}
void GLAPIENTRY DrawArraysInstancedEXT(GLenum mode, GLint first, GLsizei count, GLsizei n) {
  if (instanced_inside("glDrawArraysInstancedEXT", first, count, n, 0))
    next->glDrawArraysInstancedEXT(mode, first, count, n);
}
void GLAPIENTRY DrawArraysInstancedBaseInstance(GLenum mode, GLint first, GLsizei count, GLsizei n, GLuint bi) {
  if (instanced_inside("glDrawArraysInstancedBaseInstance", first, count, n, bi))
    next->glDrawArraysInstancedBaseInstance(mode, first, count, n, bi);
}
bool multi_inside(const char* draw, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  for (GLsizei i = 0; first && count && i < drawcount; ++i)
    if (first[i] >= 0 && count[i] > 0 && !draw_inside_copies(draw, uint64_t(first[i]), uint64_t(count[i]), 1, 0))
      return false;
  return true;
}
void GLAPIENTRY MultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  if (multi_inside("glMultiDrawArrays", first, count, drawcount)) next->glMultiDrawArrays(mode, first, count, drawcount);
}
void GLAPIENTRY MultiDrawArraysEXT(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  if (multi_inside("glMultiDrawArraysEXT", first, count, drawcount))
    next->glMultiDrawArraysEXT(mode, first, count, drawcount);
}
// Between glBegin and glEnd the arrays cannot be queried; the client sends glArrayElement
// as immediate-mode calls, so a glArrayElement record while copies exist is refused.
void GLAPIENTRY ArrayElement(GLint i) {
  if (!any_copy_live()) return next->glArrayElement(i);
  refuse("glArrayElement: a record while client arrays are copies (the client sends immediate-mode calls)");
}
// Their vertex count is on the server: no copy may be in use.
bool no_copy_in_use(const char* draw) {
  for (LiveCopy& c : live_copies) {
    GLuint divisor;
    if (c.live && copy_in_use(c, &divisor)) {
      refuse(fmt::format("{}: a draw whose vertex count is on the server, with client array {} {}", draw,
                         enum_name(c.array, "GlsClientArray"), c.index));
      return false;
    }
  }
  return true;
}
void GLAPIENTRY DrawTransformFeedback(GLenum mode, GLuint id) {
  if (no_copy_in_use("glDrawTransformFeedback")) next->glDrawTransformFeedback(mode, id);
}
void GLAPIENTRY DrawTransformFeedbackInstanced(GLenum mode, GLuint id, GLsizei n) {
  if (no_copy_in_use("glDrawTransformFeedbackInstanced")) next->glDrawTransformFeedbackInstanced(mode, id, n);
}
void GLAPIENTRY DrawTransformFeedbackStream(GLenum mode, GLuint id, GLuint stream) {
  if (no_copy_in_use("glDrawTransformFeedbackStream")) next->glDrawTransformFeedbackStream(mode, id, stream);
}
void GLAPIENTRY DrawTransformFeedbackStreamInstanced(GLenum mode, GLuint id, GLuint stream, GLsizei n) {
  if (no_copy_in_use("glDrawTransformFeedbackStreamInstanced"))
    next->glDrawTransformFeedbackStreamInstanced(mode, id, stream, n);
}

void GLAPIENTRY ClientArrayOffset(GLenum array, GLuint index, GLint size, GLenum type, GLboolean normalized,
                                  GLsizei stride, GLuint64 offset) {
  if (slot_of(array, index) < 0)
    return refuse(fmt::format("glsClientArrayOffset: unknown array {} index {}", enum_name(array, "GlsClientArray"),
                              index));
  if (!buffer_bound(GL_ARRAY_BUFFER_BINDING, "glsClientArrayOffset", "GL_ARRAY_BUFFER")) return;
  set_pointer(array, index, size, type, normalized, stride, reinterpret_cast<const void*>(uintptr_t(offset)));
}


// The index range of an element draw (restart indices excluded), checked against the
// copies; indices in the element buffer are read back from it. `record` names the
// record in the reason of a refusal.
bool elements_inside_copies(const char* record, uint32_t opcode, GLsizei count, GLenum type, const void* indices,
                            uint64_t offset, GLsizei instances, GLint base_vertex, GLuint base_instance) {
  const uint32_t size = index_type_bytes(type);
  const uint64_t bytes = uint64_t(count) * size;
  std::vector<uint8_t> fetched;
  const uint8_t* p = static_cast<const uint8_t*>(indices);
  if (!p) {
    fetched.assign(bytes, 0);
    next->glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(offset), GLsizeiptr(bytes), fetched.data());
    p = fetched.data();
  }
  uint64_t restart = ~0ull;
  if (next->glIsEnabled(GL_PRIMITIVE_RESTART_FIXED_INDEX)) restart = size == 1 ? 0xFFu : size == 2 ? 0xFFFFu : 0xFFFFFFFFu;
  else if (next->glIsEnabled(GL_PRIMITIVE_RESTART)) restart = uint64_t(uint32_t(query(GL_PRIMITIVE_RESTART_INDEX, 0)));
  uint64_t lo = ~0ull, hi = 0;
  for (GLsizei i = 0; i < count; ++i) {
    uint64_t v;
    if (size == 1) v = p[i];
    else if (size == 2) { uint16_t x; std::memcpy(&x, p + 2 * size_t(i), 2); v = x; }
    else { uint32_t x; std::memcpy(&x, p + 4 * size_t(i), 4); v = x; }
    if (v == restart) continue;
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (lo == ~0ull) return true;  // only restarts: nothing is read
  int64_t first = int64_t(lo) + base_vertex, last = int64_t(hi) + base_vertex;
  if (last < 0) return true;
  first = std::max<int64_t>(first, 0);
  const std::string draw = fmt::format("{}({})", record, function_of(opcode));
  return draw_inside_copies(draw.c_str(), uint64_t(first), uint64_t(last - first + 1), uint64_t(instances),
                            base_instance);
}

void GLAPIENTRY DrawElements(GLuint opcode, GLenum mode, GLsizei count, GLenum type, GLuint start, GLuint end,
                             GLsizei instances, GLint base_vertex, GLuint base_instance, GLuint64 offset,
                             GLsizeiptr bytes, const void* indices) {
  const void* p = indices;
  if (indices) {
    uint64_t want = count > 0 ? uint64_t(count) * index_type_bytes(type) : 0;
    if (uint64_t(bytes) != want)
      return refuse(fmt::format("glsDrawElements({}): carries {} bytes of indices but {} x {} needs {}",
                                function_of(opcode), bytes, count, enum_name(type, "DrawElementsType"), want));
  } else {
    if (count > 0 && !buffer_bound(GL_ELEMENT_ARRAY_BUFFER_BINDING, "glsDrawElements", "GL_ELEMENT_ARRAY_BUFFER"))
      return;
    p = reinterpret_cast<const void*>(uintptr_t(offset));
  }
  if (count > 0 && instances > 0 && index_type_bytes(type) != 0 && any_copy_live() &&
      !elements_inside_copies("glsDrawElements", opcode, count, type, indices, offset, instances, base_vertex,
                              base_instance))
    return;
  switch (opcode) {
    case OP_glDrawElements: return next->glDrawElements(mode, count, type, p);
    case OP_glDrawRangeElements: return next->glDrawRangeElements(mode, start, end, count, type, p);
    case OP_glDrawElementsInstanced: return next->glDrawElementsInstanced(mode, count, type, p, instances);
    case OP_glDrawElementsBaseVertex: return next->glDrawElementsBaseVertex(mode, count, type, p, base_vertex);
    case OP_glDrawRangeElementsBaseVertex:
      return next->glDrawRangeElementsBaseVertex(mode, start, end, count, type, p, base_vertex);
    case OP_glDrawElementsInstancedBaseVertex:
      return next->glDrawElementsInstancedBaseVertex(mode, count, type, p, instances, base_vertex);
    case OP_glDrawElementsInstancedBaseInstance:
      return next->glDrawElementsInstancedBaseInstance(mode, count, type, p, instances, base_instance);
    case OP_glDrawElementsInstancedBaseVertexBaseInstance:
      return next->glDrawElementsInstancedBaseVertexBaseInstance(mode, count, type, p, instances, base_vertex,
                                                                 base_instance);
    default:
      return refuse(fmt::format("glsDrawElements: opcode {} ({}) is not an element draw", opcode,
                                function_of(opcode)));
  }
}

// ---------------------------------------------------------------- pixels

// Bytes the call reads from its data pointer when it is in the normal layout; -1 when
// the arguments cannot be sized (GL will raise an error: nothing is read).
int64_t upload_bytes(uint32_t opcode, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                     GLsizei image_size) {
  switch (opcode) {
    case OP_glTexImage1D: case OP_glTexSubImage1D: case OP_glTextureSubImage1D: return normal_size(w, 1, 1, format, type);
    case OP_glTexImage2D: case OP_glTexSubImage2D: case OP_glTextureSubImage2D: case OP_glDrawPixels:
      return normal_size(w, h, 1, format, type);
    case OP_glTexImage3D: case OP_glTexSubImage3D: case OP_glTextureSubImage3D: return normal_size(w, h, d, format, type);
    case OP_glBitmap: return normal_size(w, h, 1, GL_COLOR_INDEX, GL_BITMAP);
    case OP_glPolygonStipple: return normal_size(32, 32, 1, GL_COLOR_INDEX, GL_BITMAP);
    case OP_glCompressedTexImage1D: case OP_glCompressedTexImage2D: case OP_glCompressedTexImage3D:
    case OP_glCompressedTexSubImage1D: case OP_glCompressedTexSubImage2D: case OP_glCompressedTexSubImage3D:
    case OP_glCompressedTextureSubImage1D: case OP_glCompressedTextureSubImage2D: case OP_glCompressedTextureSubImage3D:
      return image_size < 0 ? -1 : image_size;
    case OP_glPixelMapfv: case OP_glPixelMapuiv: return w < 0 ? -1 : int64_t(w) * 4;
    case OP_glPixelMapusv: return w < 0 ? -1 : int64_t(w) * 2;
    default: return -1;
  }
}

void GLAPIENTRY PixelUpload(GLuint opcode, GLuint texture, GLenum target, GLint level, GLint ifmt, GLint x, GLint y, GLint z,
                            GLsizei w, GLsizei h, GLsizei d, GLint border, GLenum format, GLenum type,
                            GLsizei image_size, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove,
                            GLuint64 offset, GLsizeiptr bytes, const void* pixels) {
  const std::string record = fmt::format("glsPixelUpload({})", function_of(opcode));
  const bool compressed = opcode == OP_glCompressedTexImage1D || opcode == OP_glCompressedTexImage2D ||
                          opcode == OP_glCompressedTexImage3D || opcode == OP_glCompressedTexSubImage1D ||
                          opcode == OP_glCompressedTexSubImage2D || opcode == OP_glCompressedTexSubImage3D ||
                          opcode == OP_glCompressedTextureSubImage1D || opcode == OP_glCompressedTextureSubImage2D ||
                          opcode == OP_glCompressedTextureSubImage3D;
  const bool pixel_map = opcode == OP_glPixelMapfv || opcode == OP_glPixelMapuiv || opcode == OP_glPixelMapusv;
  const void* p = pixels;
  if (pixels) {
    int64_t want = upload_bytes(opcode, w, h, d, format, type, image_size);
    if (want < 0 || bytes != want)
      return refuse(fmt::format("{}: carries {} bytes but {}x{}x{} {}/{} needs {}", record, bytes, w, h, d,
                                enum_name(format, "PixelFormat"), enum_name(type, "PixelType"), want));
    if (!compressed && !pixel_map && !default_store(false, record.c_str())) return;
  } else if (offset != 0 || query(GL_PIXEL_UNPACK_BUFFER_BINDING, 0) != 0) {
    if (!buffer_bound(GL_PIXEL_UNPACK_BUFFER_BINDING, record.c_str(), "GL_PIXEL_UNPACK_BUFFER")) return;
    p = reinterpret_cast<const void*>(uintptr_t(offset));
  } else if (opcode != OP_glTexImage1D && opcode != OP_glTexImage2D && opcode != OP_glTexImage3D &&
             opcode != OP_glCompressedTexImage1D && opcode != OP_glCompressedTexImage2D &&
             opcode != OP_glCompressedTexImage3D && opcode != OP_glBitmap) {
    // Only image specification (allocation) and glBitmap (a raster move) take NULL;
    // a sub-image or draw with no data and no buffer would make GL read address 0.
    return refuse(fmt::format("{}: no data and no pixel unpack buffer", record));
  }
  switch (opcode) {
    case OP_glTexImage1D: return next->glTexImage1D(target, level, ifmt, w, border, format, type, p);
    case OP_glTexImage2D: return next->glTexImage2D(target, level, ifmt, w, h, border, format, type, p);
    case OP_glTexImage3D: return next->glTexImage3D(target, level, ifmt, w, h, d, border, format, type, p);
    case OP_glTexSubImage1D: return next->glTexSubImage1D(target, level, x, w, format, type, p);
    case OP_glTexSubImage2D: return next->glTexSubImage2D(target, level, x, y, w, h, format, type, p);
    case OP_glTexSubImage3D: return next->glTexSubImage3D(target, level, x, y, z, w, h, d, format, type, p);
    // The DSA forms name the texture (translated by the decoder) instead of a target.
    case OP_glTextureSubImage1D: return next->glTextureSubImage1D(texture, level, x, w, format, type, p);
    case OP_glTextureSubImage2D: return next->glTextureSubImage2D(texture, level, x, y, w, h, format, type, p);
    case OP_glTextureSubImage3D:
      return next->glTextureSubImage3D(texture, level, x, y, z, w, h, d, format, type, p);
    case OP_glDrawPixels: return next->glDrawPixels(w, h, format, type, p);
    case OP_glBitmap: return next->glBitmap(w, h, xorig, yorig, xmove, ymove, static_cast<const GLubyte*>(p));
    case OP_glPolygonStipple: return next->glPolygonStipple(static_cast<const GLubyte*>(p));
    case OP_glCompressedTexImage1D:
      return next->glCompressedTexImage1D(target, level, GLenum(ifmt), w, border, image_size, p);
    case OP_glCompressedTexImage2D:
      return next->glCompressedTexImage2D(target, level, GLenum(ifmt), w, h, border, image_size, p);
    case OP_glCompressedTexImage3D:
      return next->glCompressedTexImage3D(target, level, GLenum(ifmt), w, h, d, border, image_size, p);
    case OP_glCompressedTexSubImage1D: return next->glCompressedTexSubImage1D(target, level, x, w, format, image_size, p);
    case OP_glCompressedTexSubImage2D:
      return next->glCompressedTexSubImage2D(target, level, x, y, w, h, format, image_size, p);
    case OP_glCompressedTexSubImage3D:
      return next->glCompressedTexSubImage3D(target, level, x, y, z, w, h, d, format, image_size, p);
    case OP_glCompressedTextureSubImage1D:
      return next->glCompressedTextureSubImage1D(texture, level, x, w, format, image_size, p);
    case OP_glCompressedTextureSubImage2D:
      return next->glCompressedTextureSubImage2D(texture, level, x, y, w, h, format, image_size, p);
    case OP_glCompressedTextureSubImage3D:
      return next->glCompressedTextureSubImage3D(texture, level, x, y, z, w, h, d, format, image_size, p);
    case OP_glPixelMapfv: return next->glPixelMapfv(target, w, static_cast<const GLfloat*>(p));
    case OP_glPixelMapuiv: return next->glPixelMapuiv(target, w, static_cast<const GLuint*>(p));
    case OP_glPixelMapusv: return next->glPixelMapusv(target, w, static_cast<const GLushort*>(p));
    default: return refuse(fmt::format("glsPixelUpload: opcode {} ({}) is not a pixel upload", opcode, function_of(opcode)));
  }
}

// The application's readback with a GL_PIXEL_PACK_BUFFER bound: the pointer is an offset
// into it, GL writes there under the application's pack state (synced by the client).
void GLAPIENTRY PixelPackOffset(GLuint opcode, GLuint texture, GLenum target, GLint level, GLint x, GLint y, GLint z,
                                GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type, GLsizei buf_size,
                                GLuint64 offset) {
  const std::string record = fmt::format("glsPixelPackOffset({})", function_of(opcode));
  // Evaluator maps are no pixel transfer: GL would take the offset as an address.
  if (!is_readback(opcode) || is_map_readback(opcode))
    return refuse(fmt::format("glsPixelPackOffset: opcode {} ({}) is not a pixel readback", opcode, function_of(opcode)));
  if (!buffer_bound(GL_PIXEL_PACK_BUFFER_BINDING, record.c_str(), "GL_PIXEL_PACK_BUFFER")) return;
  PixelRead r;
  r.opcode = opcode, r.texture = texture, r.target = target, r.level = level, r.x = x, r.y = y, r.z = z;
  r.width = w, r.height = h, r.depth = d, r.format = format, r.type = type, r.buf_size = buf_size;
  call_readback(*next, r, buf_size, reinterpret_cast<void*>(uintptr_t(offset)));
}

// ---------------------------------------------------------------- offsets and uniforms

void* at_offset(GLuint64 offset) { return reinterpret_cast<void*>(uintptr_t(offset)); }

// The application's glGetQueryObject*v with a QUERY_BUFFER bound: params is an offset.
void GLAPIENTRY GetQueryObjectOffset(GLuint opcode, GLuint id, GLenum pname, GLuint64 offset) {
  if (!buffer_bound(GL_QUERY_BUFFER_BINDING, "glsGetQueryObjectOffset", "GL_QUERY_BUFFER")) return;
  switch (opcode) {
    case OP_glGetQueryObjectiv: return next->glGetQueryObjectiv(id, pname, static_cast<GLint*>(at_offset(offset)));
    case OP_glGetQueryObjectuiv: return next->glGetQueryObjectuiv(id, pname, static_cast<GLuint*>(at_offset(offset)));
    case OP_glGetQueryObjecti64v:
      return next->glGetQueryObjecti64v(id, pname, static_cast<GLint64*>(at_offset(offset)));
    case OP_glGetQueryObjectui64v:
      return next->glGetQueryObjectui64v(id, pname, static_cast<GLuint64*>(at_offset(offset)));
    default:
      return refuse(fmt::format("glsGetQueryObjectOffset: opcode {} ({}) is not a glGetQueryObject*v", opcode,
                                function_of(opcode)));
  }
}

// The application's indirect draw with its commands in the bound DRAW_INDIRECT_BUFFER.
void GLAPIENTRY DrawIndirect(GLuint opcode, GLenum mode, GLenum type, GLuint64 indirect, GLint64 drawcount,
                             GLsizei max, GLsizei stride) {
  const char* draw = function_of(opcode);
  if (!buffer_bound(GL_DRAW_INDIRECT_BUFFER_BINDING, "glsDrawIndirect", "GL_DRAW_INDIRECT_BUFFER")) return;
  const bool counted = opcode == OP_glMultiDrawArraysIndirectCount || opcode == OP_glMultiDrawElementsIndirectCount;
  if (counted && !buffer_bound(GL_PARAMETER_BUFFER_BINDING, "glsDrawIndirect", "GL_PARAMETER_BUFFER")) return;
  if (!no_copy_in_use(draw)) return;
  const void* p = at_offset(indirect);
  const GLsizei n = GLsizei(std::clamp<GLint64>(drawcount, INT32_MIN, INT32_MAX));
  switch (opcode) {
    case OP_glDrawArraysIndirect: return next->glDrawArraysIndirect(mode, p);
    case OP_glDrawElementsIndirect: return next->glDrawElementsIndirect(mode, type, p);
    case OP_glMultiDrawArraysIndirect: return next->glMultiDrawArraysIndirect(mode, p, n, stride);
    case OP_glMultiDrawElementsIndirect: return next->glMultiDrawElementsIndirect(mode, type, p, n, stride);
    case OP_glMultiDrawArraysIndirectCount:
      return next->glMultiDrawArraysIndirectCount(mode, p, GLintptr(drawcount), max, stride);
    case OP_glMultiDrawElementsIndirectCount:
      return next->glMultiDrawElementsIndirectCount(mode, type, p, GLintptr(drawcount), max, stride);
    default:
      return refuse(fmt::format("glsDrawIndirect: opcode {} ({}) is not an indirect draw", opcode, draw));
  }
}

// ---------------------------------------------------------------- multi-draws

bool is_indirect_arrays(uint32_t opcode) {
  return opcode == OP_glDrawArraysIndirect || opcode == OP_glMultiDrawArraysIndirect ||
         opcode == OP_glMultiDrawArraysIndirectCount;
}
bool is_indirect_elements(uint32_t opcode) {
  return opcode == OP_glDrawElementsIndirect || opcode == OP_glMultiDrawElementsIndirect ||
         opcode == OP_glMultiDrawElementsIndirectCount;
}

// Whether every command stays inside what the record carries and, where GL reads a
// client-array copy, inside the copy; the reason of a refusal names the draw.
bool multi_draw_checks(uint32_t opcode, GLenum type, std::span<const MultiDrawCommand> commands,
                       const uint8_t* indices, uint64_t index_bytes) {
  const char* draw = function_of(opcode);
  const bool arrays = is_indirect_arrays(opcode), indirect = arrays || is_indirect_elements(opcode);
  const uint32_t size = arrays ? 0 : index_type_bytes(type);
  // glMultiDrawElements(BaseVertex): `first` is the application's pointer as a byte offset.
  const auto start = [&](const MultiDrawCommand& c) { return first_index_byte(c, size, !indirect); };
  bool draws = false;
  for (size_t i = 0; i < commands.size(); ++i) {
    const MultiDrawCommand& c = commands[i];
    if (c.count > uint32_t(INT32_MAX) || c.instance_count > uint32_t(INT32_MAX)) {
      refuse(fmt::format("glsMultiDraw({}): draw {} has {} vertices and {} instances (at most {})", draw, i, c.count,
                         c.instance_count, INT32_MAX));
      return false;
    }
    // The non-indirect commands are one draw each, without instances.
    if (!indirect && (c.instance_count != 1 || c.base_instance != 0 ||
                      (opcode == OP_glMultiDrawElements && c.base_vertex != 0))) {
      refuse(fmt::format("glsMultiDraw({}): draw {} has {} instances from {} and base vertex {}", draw, i,
                         c.instance_count, c.base_instance, c.base_vertex));
      return false;
    }
    const uint64_t end = start(c) + uint64_t(c.count) * size;  // < 2^36: no overflow
    if (indices && (end > index_bytes || start(c) % size != 0)) {
      refuse(fmt::format("glsMultiDraw({}): draw {} reads index bytes [{}, {}) of the {} the record carries", draw, i,
                         start(c), end, index_bytes));
      return false;
    }
    draws = draws || (c.count != 0 && c.instance_count != 0);
  }
  if (!draws) return true;
  if (!arrays && !indices &&
      !buffer_bound(GL_ELEMENT_ARRAY_BUFFER_BINDING, "glsMultiDraw", "GL_ELEMENT_ARRAY_BUFFER"))
    return false;
  if (!indirect && !indices && !element_offsets_one_multi_draw(commands, size)) {
    refuse(fmt::format("glsMultiDraw({}): element-buffer offsets that are not whole indices apart (GL would draw "
                       "them one at a time from the offset as a buffer)",
                       draw));
    return false;
  }
  if (!any_copy_live()) return true;
  for (const MultiDrawCommand& c : commands) {
    if (c.count == 0 || c.instance_count == 0) continue;
    if (!arrays && !indices && !element_offset_drawn(start(c), size)) continue;  // GL skips it: reads nothing
    const bool inside =
        arrays ? draw_inside_copies(draw, c.first, c.count, c.instance_count, c.base_instance)
               : elements_inside_copies("glsMultiDraw", opcode, GLsizei(c.count), type,
                                        indices ? indices + start(c) : nullptr, start(c),
                                        GLsizei(c.instance_count), c.base_vertex, c.base_instance);
    if (!inside) return false;
  }
  return true;
}

// The indirect commands as GL reads them from a scratch DRAW_INDIRECT_BUFFER, created
// for the draw and deleted after it (no name of the stream's is taken for longer), with
// the stream's binding restored.
void draw_from_scratch(GLenum mode, GLenum type, bool arrays, std::span<const MultiDrawCommand> commands) {
  std::vector<GLuint> words;
  words.reserve(commands.size() * 5);
  for (const MultiDrawCommand& c : commands) {
    if (arrays) words.insert(words.end(), {c.count, c.instance_count, c.first, c.base_instance});
    else words.insert(words.end(), {c.count, c.instance_count, c.first, GLuint(c.base_vertex), c.base_instance});
  }
  const GLint bound = query(GL_DRAW_INDIRECT_BUFFER_BINDING, 0);
  GLuint scratch = 0;
  next->glGenBuffers(1, &scratch);
  next->glBindBuffer(GL_DRAW_INDIRECT_BUFFER, scratch);
  next->glBufferData(GL_DRAW_INDIRECT_BUFFER, GLsizeiptr(words.size() * sizeof(GLuint)), words.data(), GL_STREAM_DRAW);
  const GLsizei n = GLsizei(commands.size());
  if (arrays) next->glMultiDrawArraysIndirect(mode, nullptr, n, 0);
  else next->glMultiDrawElementsIndirect(mode, type, nullptr, n, 0);
  next->glBindBuffer(GL_DRAW_INDIRECT_BUFFER, GLuint(bound));
  next->glDeleteBuffers(1, &scratch);
}

// A multi-draw the client resolved (glsMultiDraw), made one multi-draw so that gl_DrawID
// counts its draws: glMultiDrawElements(BaseVertex) with pointers into the record's
// indices (or element-buffer offsets), the indirect draws from a scratch buffer.
void GLAPIENTRY MultiDraw(GLuint opcode, GLenum mode, GLenum type, GLsizei drawcount, const GLuint* words,
                          GLsizeiptr index_bytes, const void* index_data) {
  const char* draw = function_of(opcode);
  const bool arrays = is_indirect_arrays(opcode), indirect = arrays || is_indirect_elements(opcode);
  if (!indirect && opcode != OP_glMultiDrawElements && opcode != OP_glMultiDrawElementsBaseVertex)
    return refuse(fmt::format("glsMultiDraw: opcode {} ({}) is not a multi-draw", opcode, draw));
  if (drawcount < 0 || drawcount > kMostMultiDraws || (drawcount > 0 && !words))
    return refuse(fmt::format("glsMultiDraw({}): {} draws (at most {})", draw, drawcount, kMostMultiDraws));
  const uint32_t size = index_type_bytes(type);
  if (!arrays && size == 0)
    return refuse(fmt::format("glsMultiDraw({}): index type {}", draw, enum_name(type, "DrawElementsType")));
  // Client indices only for the non-indirect draws, whose indices GL reads from memory.
  const auto* indices = index_bytes > 0 ? static_cast<const uint8_t*>(index_data) : nullptr;
  if (index_bytes < 0 || (index_bytes > 0 && (indirect || !indices || uint64_t(index_bytes) % size != 0)))
    return refuse(fmt::format("glsMultiDraw({}): {} bytes of {} indices", draw, index_bytes,
                              enum_name(type, "DrawElementsType")));
  std::vector<MultiDrawCommand> commands(static_cast<size_t>(drawcount));
  if (drawcount > 0) std::memcpy(commands.data(), words, commands.size() * sizeof(MultiDrawCommand));
  if (!multi_draw_checks(opcode, type, commands, indices, uint64_t(index_bytes))) return;
  if (indirect) {
    if (drawcount > 0) draw_from_scratch(mode, type, arrays, commands);
    return;
  }
  std::vector<GLsizei> counts;
  std::vector<const void*> pointers;
  std::vector<GLint> base_vertices;
  for (const MultiDrawCommand& c : commands) {
    counts.push_back(GLsizei(c.count));
    const uint64_t offset = c.first;  // the application's pointer as a byte offset
    pointers.push_back(indices ? static_cast<const void*>(indices + offset) : at_offset(offset));
    base_vertices.push_back(c.base_vertex);
  }
  if (opcode == OP_glMultiDrawElements)
    return next->glMultiDrawElements(mode, counts.data(), type, pointers.data(), drawcount);
  next->glMultiDrawElementsBaseVertex(mode, counts.data(), type, pointers.data(), drawcount, base_vertices.data());
}

// glGetUniform*v / glGetnUniform*v: params is the reply's 128 bytes (the largest uniform).
void GLAPIENTRY GetUniform(GLuint opcode, GLuint program, GLint location, GLsizei buf_size, GLsizei* written,
                           void* params) {
  if (!written || !params) return refuse("glsGetUniform: without its outputs");
  // How much GL writes depends on the uniform's type, and GL writes nothing when it
  // raises an error (which can depend on the type, too): the call is made twice, into
  // bytes of 0x00 and of 0xFF; GL writes a prefix, and exactly its bytes agree. The
  // second call raises the same error as the first, which GL then already holds.
  const GLsizei robust_size = std::min<GLsizei>(buf_size, 128);
  uint8_t runs[2][128];
  for (int run = 0; run < 2; ++run) {
    void* p = runs[run];
    std::memset(p, run ? 0xFF : 0x00, 128);
    switch (opcode) {
      case OP_glGetUniformfv: next->glGetUniformfv(program, location, static_cast<GLfloat*>(p)); break;
      case OP_glGetUniformiv: next->glGetUniformiv(program, location, static_cast<GLint*>(p)); break;
      case OP_glGetUniformuiv: next->glGetUniformuiv(program, location, static_cast<GLuint*>(p)); break;
      case OP_glGetUniformdv: next->glGetUniformdv(program, location, static_cast<GLdouble*>(p)); break;
      case OP_glGetnUniformfv: next->glGetnUniformfv(program, location, robust_size, static_cast<GLfloat*>(p)); break;
      case OP_glGetnUniformiv: next->glGetnUniformiv(program, location, robust_size, static_cast<GLint*>(p)); break;
      case OP_glGetnUniformuiv: next->glGetnUniformuiv(program, location, robust_size, static_cast<GLuint*>(p)); break;
      case OP_glGetnUniformdv: next->glGetnUniformdv(program, location, robust_size, static_cast<GLdouble*>(p)); break;
      default:
        *written = 0;
        return refuse(fmt::format("glsGetUniform: opcode {} ({}) is not a glGet(n)Uniform*v", opcode,
                                  function_of(opcode)));
    }
  }
  GLsizei n = 0;
  while (n < 128 && runs[0][n] == runs[1][n]) ++n;
  n -= n % 4;  // whole values (4 or 8 bytes; a double's bytes all agree or none do)
  std::memcpy(params, runs[0], size_t(n));
  *written = n;
}

// ---------------------------------------------------------------- sized readbacks

// Every readback into client memory: the reply must carry exactly the bytes the
// server's own state says GL writes in the normal layout (pixel_readbacks.h).
void GLAPIENTRY PixelReadback(GLuint opcode, GLuint texture, GLenum target, GLint level, GLint x, GLint y, GLint z,
                              GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type, GLsizei buf_size,
                              GLsizeiptr bytes, GLsizeiptr* written, void* pixels) {
  if (!written) return refuse("glsPixelReadback: without its written output");
  *written = 0;
  const char* fn = function_of(opcode);
  PixelRead r;
  r.opcode = opcode, r.texture = texture, r.target = target, r.level = level, r.x = x, r.y = y, r.z = z;
  r.width = w, r.height = h, r.depth = d, r.format = format, r.type = type, r.buf_size = buf_size;
  const int64_t need = is_readback(opcode) ? readback_bytes(*next, r) : -1;
  if (need < 0)
    return refuse(fmt::format("glsPixelReadback: opcode {} ({}) is not a readback this server can size", opcode, fn));
  const bool robust = is_robust_readback(opcode);
  const bool is_map = is_map_readback(opcode);
  // A robust call whose buffer is too small travels with no bytes; GL raises its error.
  // (For images the application's layout may be larger than the normal one: the client
  // decided; the server only passes GL a bufSize that can never exceed the reply.)
  const bool too_small = robust && bytes == 0 && need > 0;
  if (!pixels || (bytes != need && !too_small))
    return refuse(fmt::format("glsPixelReadback({}): a reply of {} bytes but the server's state needs {}", fn, bytes,
                              need));
  if (!is_map && query(GL_PIXEL_PACK_BUFFER_BINDING, 0) != 0)  // maps are not pixel transfers
    return refuse(fmt::format("glsPixelReadback({}): a pixel pack buffer is bound", fn));
  if (!is_map && !default_store(true, "glsPixelReadback")) return;
  // GL may write `need` bytes; with too small a buffer it gets a bufSize below that and
  // writes nothing, raising the error the application would see.
  const GLsizei b = normal_buf_size(r, need, !too_small);
  uint8_t none[8];
  if (!robust || too_small) {
    call_readback(*next, r, b, bytes ? pixels : none);
    *written = too_small ? 0 : bytes;
    return;
  }
  // A robust call GL may still refuse (its own reasons): it then writes nothing, which
  // two runs into 0x00 and 0xFF bytes tell apart. GL writes all of its data or nothing,
  // but not the padding between rows: it wrote when any byte agrees.
  std::vector<uint8_t> other(size_t(bytes) + 8, 0xFF);
  std::memset(pixels, 0, size_t(bytes));
  call_readback(*next, r, b, bytes ? pixels : none);
  call_readback(*next, r, b, other.data());
  const auto* first = static_cast<const uint8_t*>(pixels);
  bool wrote = false;
  for (GLsizeiptr i = 0; i < bytes && !wrote; ++i) wrote = first[i] == other[size_t(i)];
  *written = wrote ? bytes : 0;
}

// ---------------------------------------------------------------- feedback and selection

// The buffers the server's GL writes in feedback/selection mode, per decoding thread (a
// stream's contexts share them: a known limit when two contexts of one stream both use
// feedback at once). They must outlive the mode, so they are replaced only outside it.
constexpr GLsizei kMostRenderValues = 1 << 24;
thread_local std::vector<GLfloat> feedback_values;
thread_local std::vector<GLuint> selection_values;

void GLAPIENTRY RenderBuffer(GLuint opcode, GLsizei size, GLenum type) {
  if (size > kMostRenderValues)
    return refuse(fmt::format("glsRenderBuffer: {} values (at most {})", size, kMostRenderValues));
  const GLint mode = query(GL_RENDER_MODE, GL_RENDER);
  // A negative size, or a call in the mode, is GL's error: GL gets it with a buffer that
  // is never written (the current one, or none).
  if (opcode == OP_glFeedbackBuffer) {
    if (size < 0 || mode == GL_FEEDBACK) return next->glFeedbackBuffer(size, type, feedback_values.data());
    feedback_values.assign(size_t(size), 0.0f);
    return next->glFeedbackBuffer(size, type, feedback_values.data());
  }
  if (opcode == OP_glSelectBuffer) {
    if (size < 0 || mode == GL_SELECT) return next->glSelectBuffer(size, selection_values.data());
    selection_values.assign(size_t(size), 0u);
    return next->glSelectBuffer(size, selection_values.data());
  }
  refuse(fmt::format("glsRenderBuffer: opcode {} ({}) is not glFeedbackBuffer/glSelectBuffer", opcode,
                     function_of(opcode)));
}

// Leaves feedback/selection mode: the reply is GL's answer and the values it wrote.
GLint GLAPIENTRY RenderMode(GLenum mode, GLsizeiptr bytes, GLint* written, void* values) {
  const GLint leaving = query(GL_RENDER_MODE, GL_RENDER);
  const bool feedback = leaving == GL_FEEDBACK;
  const size_t size = feedback ? feedback_values.size() : selection_values.size();
  if (!written || !values || (leaving != GL_FEEDBACK && leaving != GL_SELECT) || uint64_t(bytes) != size * 4) {
    refuse(fmt::format("glsRenderMode: a reply of {} bytes while in mode {} with a buffer of {} values", bytes,
                       enum_name(GLenum(leaving), "RenderingMode"), size));
    return 0;
  }
  const GLint ret = next->glRenderMode(mode);
  size_t n = size;  // a negative answer: the buffer overflowed, all of it is written
  if (ret >= 0 && feedback) n = std::min(size, size_t(ret));
  if (ret >= 0 && !feedback) {  // hit records: {names, zmin, zmax, names...}
    n = 0;
    for (GLint hit = 0; hit < ret && n < size; ++hit) n += 3 + size_t(selection_values[n]);
    n = std::min(n, size);
  }
  std::memcpy(values, feedback ? static_cast<const void*>(feedback_values.data()) : selection_values.data(), n * 4);
  *written = GLint(n);
  return ret;
}

class Layer final : public ClientMemoryLayer {
 public:
  explicit Layer(const GlsDispatch& n) : table_(n) {
    next = &n;
    table_.glsClientArrayData = ClientArrayData;
    table_.glsClientArrayOffset = ClientArrayOffset;
    table_.glsDrawElements = DrawElements;
    table_.glsPixelUpload = PixelUpload;
    table_.glsPixelPackOffset = PixelPackOffset;
    table_.glsGetQueryObjectOffset = GetQueryObjectOffset;
    table_.glsDrawIndirect = DrawIndirect;
    table_.glsMultiDraw = MultiDraw;
    table_.glsGetUniform = GetUniform;
    table_.glsPixelReadback = PixelReadback;
    table_.glsRenderBuffer = RenderBuffer;
    table_.glsRenderMode = RenderMode;
    // The sync is the server's (the decoder translated the client's id).
    table_.glsObjectPtrLabel = [](GLsync sync, GLsizei length, const GLchar* label) {
      next->glObjectPtrLabel(sync, length, label);
    };
    table_.glsGetObjectPtrLabel = [](GLsync sync, GLsizei buf_size, GLsizei* length, GLchar* label) {
      next->glGetObjectPtrLabel(sync, buf_size, length, label);
    };
    table_.glsGetProgramInterface = [](GLuint program, GLbitfield stages, GLsizei buf_size, GLsizei* written,
                                       void* data) {
      answer_program_interface(*next, program, stages, buf_size, written, data);
    };
    table_.glsGetFormatFacts = [](GLenum kind, GLenum target, GLuint texture, GLuint renderbuffer, GLint level,
                                  GLsizei buf_size, GLsizei* written, void* data) {
      answer_format_facts(*next, kind, target, texture, renderbuffer, level, buf_size, written, data);
    };
    // Array draws that reach the arrays as the application left them: checked against
    // the copies before GL reads them.
    table_.glDrawArrays = DrawArrays;
    table_.glDrawArraysEXT = DrawArraysEXT;
    table_.glDrawArraysInstanced = DrawArraysInstanced;
    table_.glDrawArraysInstancedARB = DrawArraysInstancedARB;
    table_.glDrawArraysInstancedEXT = DrawArraysInstancedEXT;
    table_.glDrawArraysInstancedBaseInstance = DrawArraysInstancedBaseInstance;
    table_.glMultiDrawArrays = MultiDrawArrays;
    table_.glMultiDrawArraysEXT = MultiDrawArraysEXT;
    table_.glArrayElement = ArrayElement;
    table_.glDrawTransformFeedback = DrawTransformFeedback;
    table_.glDrawTransformFeedbackInstanced = DrawTransformFeedbackInstanced;
    table_.glDrawTransformFeedbackStream = DrawTransformFeedbackStream;
    table_.glDrawTransformFeedbackStreamInstanced = DrawTransformFeedbackStreamInstanced;
  }
  ~Layer() override {
    next = nullptr;
    layer_exists = false;
  }
  const GlsDispatch& dispatch() const override { return table_; }
  std::string take_error() override {
    std::lock_guard lock(error_mutex);
    return std::exchange(first_error, std::string());
  }

 private:
  GlsDispatch table_;
};

}  // namespace

Result<std::unique_ptr<ClientMemoryLayer>> make_client_memory_layer(const GlsDispatch& next_table) {
  if (layer_exists.exchange(true))
    return Error{"client-memory layer: one exists in this process already (GL entry points carry no instance)"};
  return std::unique_ptr<ClientMemoryLayer>(new Layer(next_table));
}

}  // namespace gls::client_memory
