// glsMultiDraw's commands (glapi/glstream.xml), shared by the client, which resolves a
// multi-draw or indirect draw into them, and the server's layer, which checks them and
// makes them one multi-draw (so that gl_DrawID counts the draws).
#pragma once
#include <algorithm>
#include <cstdint>
#include <span>

#include "glstream/gl_api.h"

namespace gls::client_memory {

// One command of the record: DrawElementsIndirectCommand's layout; for array draws
// `first` is the first vertex and base_vertex 0. glMultiDrawElements(BaseVertex) carry
// the application's pointer in `first` as a byte offset (into the record's indices or
// the element buffer), so that an element-buffer offset that is not a whole number of
// indices reaches GL as the application gave it; the indirect commands, firstIndex.
struct MultiDrawCommand {
  GLuint count, instance_count, first;
  GLint base_vertex;
  GLuint base_instance;
};
static_assert(sizeof(MultiDrawCommand) == 5 * sizeof(GLuint), "glsMultiDraw's commands are five GLuints");

// At most this many draws in one record (20 MiB of commands); the client hands larger
// multi-draws to its fallback, the server refuses them.
constexpr GLsizei kMostMultiDraws = 1 << 20;

// Bytes of one index of `type`; 0 for a type GL refuses.
inline uint32_t index_type_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return 1;
    case GL_UNSIGNED_SHORT: return 2;
    case GL_UNSIGNED_INT: return 4;
    default: return 0;
  }
}

// Where command `c`'s indices start, in bytes: `first` itself where it is a byte offset
// (glMultiDrawElements(BaseVertex)), else firstIndex indices of `index_size` bytes.
inline uint64_t first_index_byte(const MultiDrawCommand& c, uint32_t index_size, bool first_in_bytes) {
  return first_in_bytes ? uint64_t(c.first) : uint64_t(c.first) * index_size;
}

// Whether GL draws a command whose indices start `byte` bytes into the element buffer:
// Mesa 22.3 skips one whose offset is not a whole number of indices (draw.c,
// indices_aligned; a count of 0 in the multi-draw, its gl_DrawID still counted).
inline bool element_offset_drawn(uint64_t byte, uint32_t index_size) { return byte % index_size == 0; }

// Whether Mesa 22.3 (draw.c, _mesa_validated_multidrawelements) makes a
// glMultiDrawElements(BaseVertex) from the element buffer (byte offsets in `first`) one
// multi-draw: when every drawn command's offset is whole indices from the lowest drawn
// one (or the first command's, where that is lower, drawn or not). Otherwise it takes
// its one-draw-at-a-time path, meant for client indices, which hands the driver the
// offset as the index buffer: the client sends those calls as one draw each (GL skips
// the unaligned ones), the server refuses them.
inline bool element_offsets_one_multi_draw(std::span<const MultiDrawCommand> commands, uint32_t index_size) {
  if (commands.empty()) return true;
  uint64_t lowest = commands[0].first;
  for (const MultiDrawCommand& c : commands)
    if (c.count != 0) lowest = std::min<uint64_t>(lowest, c.first);
  for (const MultiDrawCommand& c : commands)
    if (c.count != 0 && (c.first - lowest) % index_size != 0) return false;
  return true;
}

}  // namespace gls::client_memory
