// Fixed-function state kept outside the generated Values: the render mode, the selection
// and feedback buffers' sizes and the name stack (render_modes.cpp, Mesa 22.3's
// feedback.c), the pixel maps (pixel_maps.cpp, Mesa 22.3's pixel.c). Diff/Switch leave
// it to the stream (a destination's glRenderMode needs the application's buffers), as
// they leave objects; the getters answer it.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

#include "glstream/gl_api.h"

namespace gls::state {

struct RenderModeState {
  GLenum mode = GL_RENDER;
  GLsizei selection_buffer_size = 0;  // glSelectBuffer's size (0: none yet)
  GLsizei feedback_buffer_size = 0;
  GLenum feedback_buffer_type = GL_2D;
  GLint name_stack_depth = 0;
  // The application's buffers (glGetPointerv's GL_SELECTION/FEEDBACK_BUFFER_POINTER).
  const void* selection_buffer = nullptr;
  const void* feedback_buffer = nullptr;
};

// Mesa's MAX_PIXEL_MAP_TABLE (the storage bound; Limits::max_pixel_map_table the count).
constexpr int kMaxPixelMapTable = 256;
// GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A (0x0C70-0x0C79), in that order.
constexpr int kPixelMapCount = 10;

struct PixelMap {
  GLint size = 1;  // one entry, 0.0 (Mesa's init_pixelmap)
  bool known = true;  // false after a call through a pixel unpack buffer: GL answers
  std::array<GLfloat, kMaxPixelMapTable> values{};  // as Mesa stores them (floats)
};

// A pname the tracker answers from this state (for the oracles and coverage).
struct LegacyPname {
  GLenum pname;
  const char* name;
};
extern const LegacyPname kLegacyPnames[];
extern const size_t kLegacyPnameCount;
// The glGetPointerv pnames the tracker answers (legacy_arrays.cpp): the legacy arrays'
// pointers of the bound VAO, the selection and feedback buffers.
extern const LegacyPname kLegacyPointerPnames[];
extern const size_t kLegacyPointerPnameCount;

}  // namespace gls::state
