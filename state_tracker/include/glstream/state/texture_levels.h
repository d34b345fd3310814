// Texture level images as the tracker keeps them (texture_levels.cpp): what
// glTexImage{1,2,3}D and glTexStorage*/glTextureStorage* set per level (per face of a
// cube map) and glGetTexLevelParameter*/glGetTextureLevelParameter* answer. Only calls
// the tracker knows Mesa 22.3 accepts are applied (a list of formats, sizes well inside
// GL's minimum limits, no unpack buffer); any other level-changing call makes its level,
// or the whole object, unknown and its queries go to GL. The pixel data is not state.
#pragma once
#include <cstddef>
#include <cstdint>

#include "glstream/gl_api.h"

namespace gls::state {

struct TextureLevel {
  bool known = true;  // false: changed by a call the tracker could not follow
  GLint width = 0, height = 0, depth = 0;
  GLenum internal_format = 0;
  // glTexImage's format and type (0: glTexStorage's image): with the object's target and
  // the internal format, what Mesa's choice of a format depends on (the send SPU's format
  // cache keys its facts by them, spu/send/format_cache.h).
  GLenum format = 0, type = 0;
  // Mesa gives a level the format of the level below when that one has an image of the
  // same internal format (_mesa_choose_texture_format): format and type are then that
  // level's; false where that level was unknown (its format is GL's).
  bool format_key_known = true;
  bool operator==(const TextureLevel&) const = default;
};

// The level image a query reads (Context::queried_tex_level): the object's target (a
// cube map's for its faces) and the level; level null where the tracker does not know it.
struct QueriedTexLevel {
  GLenum target = 0;
  const TextureLevel* level = nullptr;
};

// The level pnames answered locally (every other one, whose value depends on the format
// Mesa chose, goes to GL): the oracles and `glstream api coverage --state` list them.
struct TexLevelPname {
  GLenum pname;
  const char* name;
};
extern const TexLevelPname kTexLevelPnames[];
extern const size_t kTexLevelPnameCount;

// glTexImage's (internal format, format, type) triples the tracker applies: ones Mesa
// accepts for every image target.
struct TexImageFormat {
  GLenum internal_format, format, type;
};
extern const TexImageFormat kTexImageFormats[];
extern const size_t kTexImageFormatCount;

// Levels the tracker answers (0 .. kKnownLevels - 1): below every target's level count
// for GL's minimum texture sizes (a 256 texel 3D texture has 9 levels); a query of a
// level past them goes to GL, which knows its limits.
constexpr int kKnownLevels = 9;
// Sizes applied: within GL 3.0's minimum GL_MAX_3D_TEXTURE_SIZE and
// GL_MAX_ARRAY_TEXTURE_LAYERS (256), so no limit decides whether GL accepts them.
constexpr GLint kKnownSize = 256;

// GL_TEXTURE_CUBE_MAP_POSITIVE_X..NEGATIVE_Z, and a target's face index (Mesa's
// _mesa_tex_target_to_face: 0 for the other targets).
constexpr bool is_cube_face(GLenum target) {
  return target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
}
constexpr int face_of(GLenum target) { return is_cube_face(target) ? int(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) : 0; }

// The key of a level image in TextureObject::levels (face: 0 but for cube map faces).
constexpr uint16_t texture_level_key(int face, int level) { return uint16_t(face * 64 + level); }

}  // namespace gls::state
