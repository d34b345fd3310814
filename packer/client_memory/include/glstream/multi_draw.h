// glsMultiDraw's commands (glapi/glstream.xml), shared by the client, which resolves a
// multi-draw or indirect draw into them, and the server's layer, which checks them and
// makes them one multi-draw (so that gl_DrawID counts the draws).
#pragma once
#include <cstdint>

#include "glstream/gl_api.h"

namespace gls::client_memory {

// One command of the record: DrawElementsIndirectCommand's layout; for array draws
// `first` is the first vertex and base_vertex 0.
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

}  // namespace gls::client_memory
