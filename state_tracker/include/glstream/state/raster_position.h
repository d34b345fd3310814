// The current raster position (GL 2.1's GL_CURRENT_RASTER_*), kept outside the generated
// Values: glWindowPos, glRasterPos and glBitmap change it from other state (the current
// attributes, matrices, viewport), so Diff/Switch leave it to the stream, as they leave
// the render mode; the getters answer it (raster_position.cpp).
#pragma once
#include <cstddef>

#include "glstream/gl_api.h"
#include "glstream/state/legacy_state.h"

namespace gls::state {

// Mesa's MAX_TEXTURE_COORD_UNITS (llvmpipe's GL_MAX_TEXTURE_COORDS).
constexpr int kRasterTextureCoordSets = 8;

// Mesa 22.3's gl_current_attrib raster fields, with their initial values (_mesa_init_rastpos).
struct RasterPosition {
  // false after a glRasterPos (or glBitmap) the tracker cannot compute as Mesa does: the
  // GL_CURRENT_RASTER_* queries go to GL until a glWindowPos sets everything again.
  bool known = true;
  GLfloat position[4] = {0, 0, 0, 1};
  bool valid = true;
  GLfloat distance = 0;
  GLfloat color[4] = {1, 1, 1, 1};
  GLfloat secondary_color[4] = {0, 0, 0, 1};
  GLfloat texture_coords[kRasterTextureCoordSets][4] = {
      {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};
};

// The pnames the tracker answers from it (for the oracles and coverage).
extern const LegacyPname kRasterPnames[];
extern const size_t kRasterPnameCount;

}  // namespace gls::state
