// Image units (glBindImageTexture), as Mesa 22.3's shaderimage.c: every argument is
// validated before the texture name (all GL_INVALID_VALUE), and a unit keeps `layered`
// and `layer` only for a texture whose target has layers; otherwise they read back as
// GL_FALSE and 0. Deleting a texture returns the units holding it to their defaults.
#include "glstream/state/context.h"

namespace gls::state {
namespace {

// _mesa_tex_target_is_layered. A generated name never bound has no target (0): no layers.
bool has_layers(GLenum target) {
  switch (target) {
    case GL_TEXTURE_3D:
    case GL_TEXTURE_1D_ARRAY:
    case GL_TEXTURE_2D_ARRAY:
    case GL_TEXTURE_CUBE_MAP:
    case GL_TEXTURE_CUBE_MAP_ARRAY:
    case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
      return true;
    default:
      return false;
  }
}

}  // namespace

void Context::bind_image_texture(GLuint unit, GLuint texture, GLint level, GLboolean layered, GLint layer,
                                 GLenum access, GLenum format) {
  if (unit >= unit_limit(kUnits_image_unit)) return error(GL_INVALID_VALUE);
  if (level < 0 || layer < 0) return error(GL_INVALID_VALUE);
  if (!is_image_access(access) || !is_image_format(format)) return error(GL_INVALID_VALUE);
  GLenum target = 0;
  if (texture && !objects_left_to_gl_) {
    const TextureObject* o = objects_.textures().find(texture);
    if (!o) return error(GL_INVALID_VALUE);  // never generated, or deleted
    target = o->target;
  }
  // With objects left to GL the name's target is unknown: the queries go to GL
  // (read_indexed_components), the rest of the state stays the tracker's.
  const bool keeps_layers = has_layers(target);
  set_image_unit(unit, texture, level, keeps_layers ? layered : GLboolean(GL_FALSE), keeps_layers ? layer : 0, access,
                 format);
}

void Context::unbind_deleted_image_texture(GLuint texture) {
  for (unsigned unit = 0; unit < unit_limit(kUnits_image_unit); ++unit)
    if (v.image_binding_name[unit][0] == texture) set_image_unit(unit, 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8);
}

}  // namespace gls::state
