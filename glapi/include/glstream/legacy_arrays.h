// The fixed-function ("legacy") client arrays by slot: one number per array cap, in
// Mesa's fixed-function attribute order (position, normal, color, secondary color, fog
// coordinate, color index, edge flag, then one slot per texture coordinate set). The
// state tracker keeps each VAO's legacy arrays in these slots; the unpacker's client
// memory layer keeps its copies of the application's arrays in them (followed by the
// generic attributes). C++ only.
#pragma once

#include "glstream/gl_api.h"

namespace gls {

constexpr int kLegacyArrayTexCoord0 = 7;  // GL_TEXTURE_COORD_ARRAY of coordinate set 0; set n is 7 + n

// The slot of `cap` (GL_VERTEX_ARRAY ... GL_EDGE_FLAG_ARRAY; GL_TEXTURE_COORD_ARRAY of
// texture coordinate set `unit`, below `units`), or -1 for another cap or a unit past them.
constexpr int legacy_array_slot(GLenum cap, GLuint unit, GLuint units) {
  switch (cap) {
    case GL_VERTEX_ARRAY: return 0;
    case GL_NORMAL_ARRAY: return 1;
    case GL_COLOR_ARRAY: return 2;
    case GL_SECONDARY_COLOR_ARRAY: return 3;
    case GL_FOG_COORD_ARRAY: return 4;
    case GL_INDEX_ARRAY: return 5;
    case GL_EDGE_FLAG_ARRAY: return 6;
    case GL_TEXTURE_COORD_ARRAY: return unit < units ? kLegacyArrayTexCoord0 + int(unit) : -1;
    default: return -1;
  }
}

}  // namespace gls
