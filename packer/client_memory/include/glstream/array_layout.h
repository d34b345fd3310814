// Vertex-array element sizes, shared by the client (which sends the referenced bytes of
// each client array) and the server's layer (which checks that a draw stays inside them).
#pragma once
#include <cstdint>

#include "glstream/gl_api.h"

namespace gls::client_memory {

// Bytes of one element of an array of `size` components (GL_BGRA counts 4) of `type`;
// 0 for a combination GL refuses.
inline uint64_t array_element_bytes(GLint size, GLenum type) {
  const uint64_t components = size == GL_BGRA ? 4 : size > 0 && size <= 4 ? uint64_t(size) : 0;
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_BOOL: return components;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_HALF_FLOAT: return 2 * components;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_FIXED: return 4 * components;
    case GL_DOUBLE: return 8 * components;
    case GL_INT_2_10_10_10_REV: case GL_UNSIGNED_INT_2_10_10_10_REV: case GL_UNSIGNED_INT_10F_11F_11F_REV:
      return components ? 4 : 0;
    default: return 0;
  }
}

}  // namespace gls::client_memory
