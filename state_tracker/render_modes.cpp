// The render mode, the selection and feedback buffers and the name stack, as Mesa 22.3's
// feedback.c validates and changes them. The buffers are the application's memory,
// which GL writes later: the calls still go to GL (the send SPU's packer keeps the
// buffers on the client and copies GL's answer back when glRenderMode leaves the mode);
// the tracker keeps what glGet answers about them.
#include "glstream/state/context.h"

namespace gls::state {

const LegacyPname kLegacyPnames[] = {
    {GL_RENDER_MODE, "GL_RENDER_MODE"},
    {GL_SELECTION_BUFFER_SIZE, "GL_SELECTION_BUFFER_SIZE"},
    {GL_FEEDBACK_BUFFER_SIZE, "GL_FEEDBACK_BUFFER_SIZE"},
    {GL_FEEDBACK_BUFFER_TYPE, "GL_FEEDBACK_BUFFER_TYPE"},
    {GL_NAME_STACK_DEPTH, "GL_NAME_STACK_DEPTH"},
    {GL_PIXEL_MAP_I_TO_I_SIZE, "GL_PIXEL_MAP_I_TO_I_SIZE"},
    {GL_PIXEL_MAP_S_TO_S_SIZE, "GL_PIXEL_MAP_S_TO_S_SIZE"},
    {GL_PIXEL_MAP_I_TO_R_SIZE, "GL_PIXEL_MAP_I_TO_R_SIZE"},
    {GL_PIXEL_MAP_I_TO_G_SIZE, "GL_PIXEL_MAP_I_TO_G_SIZE"},
    {GL_PIXEL_MAP_I_TO_B_SIZE, "GL_PIXEL_MAP_I_TO_B_SIZE"},
    {GL_PIXEL_MAP_I_TO_A_SIZE, "GL_PIXEL_MAP_I_TO_A_SIZE"},
    {GL_PIXEL_MAP_R_TO_R_SIZE, "GL_PIXEL_MAP_R_TO_R_SIZE"},
    {GL_PIXEL_MAP_G_TO_G_SIZE, "GL_PIXEL_MAP_G_TO_G_SIZE"},
    {GL_PIXEL_MAP_B_TO_B_SIZE, "GL_PIXEL_MAP_B_TO_B_SIZE"},
    {GL_PIXEL_MAP_A_TO_A_SIZE, "GL_PIXEL_MAP_A_TO_A_SIZE"},
    {GL_ATTRIB_STACK_DEPTH, "GL_ATTRIB_STACK_DEPTH"},
    {GL_CLIENT_ATTRIB_STACK_DEPTH, "GL_CLIENT_ATTRIB_STACK_DEPTH"},
    // The bound VAO's client array enables (client_arrays.cpp), glIsEnabled too.
    {GL_VERTEX_ARRAY, "GL_VERTEX_ARRAY"},
    {GL_NORMAL_ARRAY, "GL_NORMAL_ARRAY"},
    {GL_COLOR_ARRAY, "GL_COLOR_ARRAY"},
    {GL_SECONDARY_COLOR_ARRAY, "GL_SECONDARY_COLOR_ARRAY"},
    {GL_FOG_COORD_ARRAY, "GL_FOG_COORD_ARRAY"},
    {GL_INDEX_ARRAY, "GL_INDEX_ARRAY"},
    {GL_EDGE_FLAG_ARRAY, "GL_EDGE_FLAG_ARRAY"},
    {GL_TEXTURE_COORD_ARRAY, "GL_TEXTURE_COORD_ARRAY"},
    // Their formats, strides and buffers (legacy_arrays.cpp).
#define GLS_PNAME(p) {p, #p}
    GLS_PNAME(GL_VERTEX_ARRAY_SIZE), GLS_PNAME(GL_VERTEX_ARRAY_TYPE), GLS_PNAME(GL_VERTEX_ARRAY_STRIDE),
    GLS_PNAME(GL_VERTEX_ARRAY_BUFFER_BINDING), GLS_PNAME(GL_NORMAL_ARRAY_TYPE), GLS_PNAME(GL_NORMAL_ARRAY_STRIDE),
    GLS_PNAME(GL_NORMAL_ARRAY_BUFFER_BINDING), GLS_PNAME(GL_COLOR_ARRAY_SIZE), GLS_PNAME(GL_COLOR_ARRAY_TYPE),
    GLS_PNAME(GL_COLOR_ARRAY_STRIDE), GLS_PNAME(GL_COLOR_ARRAY_BUFFER_BINDING),
    GLS_PNAME(GL_SECONDARY_COLOR_ARRAY_SIZE), GLS_PNAME(GL_SECONDARY_COLOR_ARRAY_TYPE),
    GLS_PNAME(GL_SECONDARY_COLOR_ARRAY_STRIDE), GLS_PNAME(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING),
    GLS_PNAME(GL_FOG_COORD_ARRAY_TYPE), GLS_PNAME(GL_FOG_COORD_ARRAY_STRIDE),
    GLS_PNAME(GL_FOG_COORD_ARRAY_BUFFER_BINDING), GLS_PNAME(GL_INDEX_ARRAY_TYPE), GLS_PNAME(GL_INDEX_ARRAY_STRIDE),
    GLS_PNAME(GL_INDEX_ARRAY_BUFFER_BINDING), GLS_PNAME(GL_EDGE_FLAG_ARRAY_STRIDE),
    GLS_PNAME(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING), GLS_PNAME(GL_TEXTURE_COORD_ARRAY_SIZE),
    GLS_PNAME(GL_TEXTURE_COORD_ARRAY_TYPE), GLS_PNAME(GL_TEXTURE_COORD_ARRAY_STRIDE),
    GLS_PNAME(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING),
#undef GLS_PNAME
};
const size_t kLegacyPnameCount = std::size(kLegacyPnames);

bool Context::legacy_query(GLenum pname, double* value) const {
  switch (pname) {
    case GL_RENDER_MODE: *value = double(render_mode_.mode); return true;
    case GL_SELECTION_BUFFER_SIZE: *value = double(render_mode_.selection_buffer_size); return true;
    case GL_FEEDBACK_BUFFER_SIZE: *value = double(render_mode_.feedback_buffer_size); return true;
    case GL_FEEDBACK_BUFFER_TYPE: *value = double(render_mode_.feedback_buffer_type); return true;
    case GL_NAME_STACK_DEPTH: *value = double(render_mode_.name_stack_depth); return true;
    default: break;
  }
  if (pname >= GL_PIXEL_MAP_I_TO_I_SIZE && pname <= GL_PIXEL_MAP_A_TO_A_SIZE) {
    const PixelMap& m = pixel_maps_[pname - GL_PIXEL_MAP_I_TO_I_SIZE];
    if (!m.known) return false;
    *value = double(m.size);
    return true;
  }
  return attrib_stack_query(pname, value) || client_array_query(pname, value);
}

// Mesa's _mesa_RenderMode: leaving GL_SELECT empties the name stack (and ends the hit
// count), then the new mode is checked; a mode whose buffer was never given (size 0)
// raises GL_INVALID_OPERATION and is entered all the same. An invalid new mode raises
// GL_INVALID_ENUM after the old one was left, and keeps it.
void Context::render_mode(GLenum mode) {
  if (render_mode_.mode == GL_SELECT) render_mode_.name_stack_depth = 0;
  switch (mode) {
    case GL_RENDER: break;
    case GL_SELECT:
      if (render_mode_.selection_buffer_size == 0) error(GL_INVALID_OPERATION);
      break;
    case GL_FEEDBACK:
      if (render_mode_.feedback_buffer_size == 0) error(GL_INVALID_OPERATION);
      break;
    default: return error(GL_INVALID_ENUM);
  }
  render_mode_.mode = mode;
}

// _mesa_SelectBuffer: the size is checked before the mode.
void Context::select_buffer(GLsizei size, const void* buffer) {
  if (size < 0) return error(GL_INVALID_VALUE);
  if (render_mode_.mode == GL_SELECT) return error(GL_INVALID_OPERATION);
  render_mode_.selection_buffer_size = size;
  render_mode_.selection_buffer = buffer;
}

// _mesa_FeedbackBuffer: the mode before the size; a null buffer of a positive size
// raises GL_INVALID_VALUE and sets the size to 0; the type is checked last.
void Context::feedback_buffer(GLsizei size, GLenum type, const void* buffer) {
  if (render_mode_.mode == GL_FEEDBACK) return error(GL_INVALID_OPERATION);
  if (size < 0) return error(GL_INVALID_VALUE);
  if (!buffer && size > 0) {
    render_mode_.feedback_buffer_size = 0;
    return error(GL_INVALID_VALUE);
  }
  switch (type) {
    case GL_2D: case GL_3D: case GL_3D_COLOR: case GL_3D_COLOR_TEXTURE: case GL_4D_COLOR_TEXTURE: break;
    default: return error(GL_INVALID_ENUM);
  }
  render_mode_.feedback_buffer_type = type;
  render_mode_.feedback_buffer_size = size;
  render_mode_.feedback_buffer = buffer;
}

// The name stack: glInitNames empties it in any mode; the others do nothing outside
// GL_SELECT (no error either).
void Context::init_names() { render_mode_.name_stack_depth = 0; }

void Context::push_name() {
  if (render_mode_.mode != GL_SELECT) return;
  if (render_mode_.name_stack_depth >= limits_.max_name_stack_depth) return error(GL_STACK_OVERFLOW);
  ++render_mode_.name_stack_depth;
}

void Context::pop_name() {
  if (render_mode_.mode != GL_SELECT) return;
  if (render_mode_.name_stack_depth == 0) return error(GL_STACK_UNDERFLOW);
  --render_mode_.name_stack_depth;
}

void Context::load_name() {
  if (render_mode_.mode != GL_SELECT) return;
  if (render_mode_.name_stack_depth == 0) error(GL_INVALID_OPERATION);
}

}  // namespace gls::state
