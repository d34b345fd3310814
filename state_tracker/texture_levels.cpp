// Texture level images: what glTexImage{1,2,3}D and glTexStorage* set per level and
// face, and glGetTexLevelParameter*/glGetTextureLevelParameter*, as Mesa 22.3's
// teximage.c/texstorage.c/texparam.c do in the compatibility profile. The tracker
// applies only calls it knows Mesa accepts: the formats of kTexImageFormats/
// kStorageFormats, sizes within GL 3.0's minimum limits (kKnownSize), no border and no
// pixel unpack buffer (whose bounds Mesa checks). Any other call that may change a level
// makes that level unknown (glTexStorage*: the object opaque) and leaves its error to GL.
#include <algorithm>

#include "glstream/state/context.h"

namespace gls::state {

// Color formats only: depth formats are refused for 3D textures.
const TexImageFormat kTexImageFormats[] = {
    {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE},        {GL_RGBA, GL_RGBA, GL_UNSIGNED_BYTE},
    {GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE},          {GL_RGB, GL_RGB, GL_UNSIGNED_BYTE},
    {GL_R8, GL_RED, GL_UNSIGNED_BYTE},            {GL_RG8, GL_RG, GL_UNSIGNED_BYTE},
    {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT},         {GL_RGBA32F, GL_RGBA, GL_FLOAT},
    {GL_R32F, GL_RED, GL_FLOAT},                  {GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE},
    {GL_RGBA8UI, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE}, {GL_RGBA, GL_BGRA, GL_UNSIGNED_BYTE},
    {GL_RGBA8, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV}, {GL_LUMINANCE8, GL_LUMINANCE, GL_UNSIGNED_BYTE}};
const size_t kTexImageFormatCount = sizeof kTexImageFormats / sizeof kTexImageFormats[0];

namespace {

// glTexStorage's sized color formats Mesa accepts for every target.
constexpr GLenum kStorageFormats[] = {GL_RGBA8, GL_RGB8,  GL_R8,           GL_RG8,
                                      GL_RGBA16F, GL_RGBA32F, GL_SRGB8_ALPHA8, GL_R32F, GL_RGBA8UI};

bool is_proxy(GLenum target) {
  switch (target) {
    case GL_PROXY_TEXTURE_1D: case GL_PROXY_TEXTURE_2D: case GL_PROXY_TEXTURE_3D: case GL_PROXY_TEXTURE_1D_ARRAY:
    case GL_PROXY_TEXTURE_2D_ARRAY: case GL_PROXY_TEXTURE_RECTANGLE: case GL_PROXY_TEXTURE_CUBE_MAP:
    case GL_PROXY_TEXTURE_CUBE_MAP_ARRAY: case GL_PROXY_TEXTURE_2D_MULTISAMPLE:
    case GL_PROXY_TEXTURE_2D_MULTISAMPLE_ARRAY:
      return true;
    default: return false;
  }
}

// Mesa's legal_teximage_target (proxies included) and legal_texobj_target (glTexStorage).
bool is_image_target(int dims, GLenum target) {
  switch (dims) {
    case 1: return target == GL_TEXTURE_1D;
    case 2:
      return target == GL_TEXTURE_2D || target == GL_TEXTURE_1D_ARRAY || target == GL_TEXTURE_RECTANGLE ||
             is_cube_face(target);
    default: return target == GL_TEXTURE_3D || target == GL_TEXTURE_2D_ARRAY || target == GL_TEXTURE_CUBE_MAP_ARRAY;
  }
}
bool is_image_proxy(int dims, GLenum target) {
  switch (dims) {
    case 1: return target == GL_PROXY_TEXTURE_1D;
    case 2:
      return target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_1D_ARRAY ||
             target == GL_PROXY_TEXTURE_RECTANGLE || target == GL_PROXY_TEXTURE_CUBE_MAP;
    default:
      return target == GL_PROXY_TEXTURE_3D || target == GL_PROXY_TEXTURE_2D_ARRAY ||
             target == GL_PROXY_TEXTURE_CUBE_MAP_ARRAY;
  }
}
bool is_storage_target(int dims, GLenum target) {
  if (dims == 2 && target == GL_TEXTURE_CUBE_MAP) return true;
  return !is_cube_face(target) && is_image_target(dims, target);
}

// Which sizes are layers (not minified by levels): 1D arrays' height, 2D and cube map
// arrays' depth.
bool height_is_layers(GLenum target) { return target == GL_TEXTURE_1D_ARRAY; }
bool depth_is_layers(GLenum target) { return target == GL_TEXTURE_2D_ARRAY || target == GL_TEXTURE_CUBE_MAP_ARRAY; }
bool is_cube(GLenum target) { return target == GL_TEXTURE_CUBE_MAP || is_cube_face(target); }

// Whether the sizes of a level are ones every GL accepts for `target` (square faces,
// cube map arrays of whole cubes, a rectangle's one level).
bool known_sizes(GLenum target, GLint level, GLsizei width, GLsizei height, GLsizei depth, bool storage) {
  const GLsizei low = storage ? 1 : 0;
  const GLint mip_limit = storage ? kKnownSize : kKnownSize >> level;
  const GLint layer_limit = kKnownSize;
  if (width < low || width > mip_limit) return false;
  if (height < low || height > (height_is_layers(target) ? layer_limit : mip_limit)) return false;
  if (depth < low || depth > (depth_is_layers(target) ? layer_limit : mip_limit)) return false;
  if ((is_cube(target) || target == GL_TEXTURE_CUBE_MAP_ARRAY) && width != height) return false;
  if (target == GL_TEXTURE_CUBE_MAP_ARRAY && depth % 6 != 0) return false;
  if (target == GL_TEXTURE_RECTANGLE && level != 0) return false;
  return true;
}

// Mesa's _mesa_get_tex_max_num_levels.
GLint max_levels_for(GLenum target, GLsizei width, GLsizei height, GLsizei depth) {
  GLsizei size = width;
  if (target == GL_TEXTURE_RECTANGLE) return 1;
  if (target != GL_TEXTURE_1D && target != GL_TEXTURE_1D_ARRAY) size = std::max(size, height);
  if (target == GL_TEXTURE_3D) size = std::max(size, depth);
  GLint levels = 1;
  while (size >>= 1) ++levels;
  return levels;
}

// The level count of a target glGetTexLevelParameter knows as Mesa's
// _mesa_max_texture_levels: 1 for rectangles and multisample textures; others have at
// least kKnownLevels (-1: a level past those is GL's to judge).
GLint query_level_count(GLenum target) {
  switch (target) {
    case GL_TEXTURE_RECTANGLE: case GL_TEXTURE_2D_MULTISAMPLE: case GL_TEXTURE_2D_MULTISAMPLE_ARRAY: return 1;
    default: return -1;
  }
}

// Mesa's legal_get_tex_level_parameter_target without proxies and buffers (left to GL):
// GL_TEXTURE_CUBE_MAP only by name (its +X face).
bool is_level_query_target(GLenum target, bool dsa) {
  switch (target) {
    case GL_TEXTURE_1D: case GL_TEXTURE_2D: case GL_TEXTURE_3D: case GL_TEXTURE_1D_ARRAY: case GL_TEXTURE_2D_ARRAY:
    case GL_TEXTURE_RECTANGLE: case GL_TEXTURE_CUBE_MAP_ARRAY: case GL_TEXTURE_2D_MULTISAMPLE:
    case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
      return true;
    case GL_TEXTURE_CUBE_MAP: return dsa;
    default: return is_cube_face(target);
  }
}

bool is_level_pname(GLenum pname) {
  for (size_t k = 0; k < kTexLevelPnameCount; ++k)
    if (kTexLevelPnames[k].pname == pname) return true;
  return false;
}

}  // namespace

const TexLevelPname kTexLevelPnames[] = {
#define GLS_PNAME(p) {p, #p}
    GLS_PNAME(GL_TEXTURE_WIDTH),   GLS_PNAME(GL_TEXTURE_HEIGHT),     GLS_PNAME(GL_TEXTURE_DEPTH),
    GLS_PNAME(GL_TEXTURE_INTERNAL_FORMAT), GLS_PNAME(GL_TEXTURE_BORDER), GLS_PNAME(GL_TEXTURE_COMPRESSED),
    GLS_PNAME(GL_TEXTURE_SAMPLES), GLS_PNAME(GL_TEXTURE_FIXED_SAMPLE_LOCATIONS),
#undef GLS_PNAME
};
const size_t kTexLevelPnameCount = sizeof kTexLevelPnames / sizeof kTexLevelPnames[0];

// --- the calls that set levels ---

TextureObject* Context::level_object(GLenum target) {
  const int index = texture_target_index(is_cube_face(target) ? GL_TEXTURE_CUBE_MAP : target);
  if (index < 0) return nullptr;
  const GLuint name = bound_texture(active_unit(), index);
  return name ? objects_.textures().find(name) : &objects_.textures().default_object(index);
}

void Context::tex_image(int dims, GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                        GLsizei depth, GLint border, GLenum format, GLenum type) {
  if (objects_left_to_gl_) return;
  if (!is_image_target(dims, target)) {
    if (is_image_proxy(dims, target)) ++texture_calls_left_to_gl_;  // proxies' state is GL's
    else error(GL_INVALID_ENUM);
    return;
  }
  TextureObject* o = level_object(target);
  if (!o || o->opaque) {
    ++texture_calls_left_to_gl_;
    return;
  }
  if (dims < 2) height = 1;
  if (dims < 3) depth = 1;
  const bool known_format =
      std::any_of(kTexImageFormats, kTexImageFormats + kTexImageFormatCount, [&](const TexImageFormat& f) {
        return GLint(f.internal_format) == internalformat && f.format == format && f.type == type;
      });
  const bool known = level >= 0 && level < kKnownLevels && border == 0 && known_format &&
                     known_sizes(target, level, width, height, depth, false) && v.pixel_unpack_buffer_binding[0] == 0;
  if (!known) {
    ++texture_calls_left_to_gl_;
    // GL may have changed the level (an immutable texture's levels it refuses).
    if (level >= 0 && level < kKnownLevels && !o->immutable)
      o->levels[texture_level_key(face_of(target), level)].known = false;
    return;
  }
  if (o->immutable) return error(GL_INVALID_OPERATION);
  TextureLevel image{true, width, height, depth, GLenum(internalformat), format, type};
  // Mesa reuses the format of the level below for the same internal format.
  if (level > 0)
    if (auto below = o->levels.find(texture_level_key(face_of(target), level - 1));
        below != o->levels.end() && (!below->second.known || (below->second.width > 0 &&
                                                              below->second.internal_format == image.internal_format))) {
      image.format = below->second.format, image.type = below->second.type;
      image.format_key_known = below->second.known && below->second.format_key_known;
    }
  o->levels[texture_level_key(face_of(target), level)] = image;
}

void Context::tex_storage(int dims, TextureObject* o, GLenum target, GLsizei levels, GLenum internalformat,
                          GLsizei width, GLsizei height, GLsizei depth) {
  if (dims < 2) height = 1;
  if (dims < 3) depth = 1;
  const bool known = o && !o->opaque && is_storage_target(dims, target) &&
                     std::find(std::begin(kStorageFormats), std::end(kStorageFormats), internalformat) !=
                         std::end(kStorageFormats) &&
                     known_sizes(target, 0, width, height, depth, true) && levels >= 1 &&
                     levels <= max_levels_for(target, width, height, depth);
  if (!known) {
    ++texture_calls_left_to_gl_;
    if (o) o->opaque = true;  // GL may have given it storage: its parameters and levels are GL's
    return;
  }
  if (o->immutable) return error(GL_INVALID_OPERATION);
  // Mesa makes the first `levels` levels of every face; images of later levels stay.
  const int faces = target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
  for (GLint level = 0; level < levels; ++level) {
    const GLsizei w = std::max(1, width >> level);
    const GLsizei h = height_is_layers(target) ? height : std::max(1, height >> level);
    const GLsizei d = target == GL_TEXTURE_3D ? std::max(1, depth >> level) : depth;
    for (int face = 0; face < faces; ++face) o->levels[texture_level_key(face, level)] = {true, w, h, d, internalformat};
  }
  o->immutable = true;
  o->immutable_levels = o->view_num_levels = levels;
  o->view_num_layers = target == GL_TEXTURE_1D_ARRAY ? height : depth_is_layers(target) ? depth : faces;
}

void Context::tex_storage_bound(int dims, GLenum target, GLsizei levels, GLenum internalformat, GLsizei width,
                                GLsizei height, GLsizei depth) {
  if (objects_left_to_gl_) return;
  if (!is_storage_target(dims, target)) {
    if (is_image_proxy(dims, target)) ++texture_calls_left_to_gl_;
    else error(GL_INVALID_ENUM);
    return;
  }
  // The default texture: left to GL (Mesa's rules for it differ by API).
  TextureObject* o = bound_texture(active_unit(), texture_target_index(target)) ? level_object(target) : nullptr;
  if (!o) {
    ++texture_calls_left_to_gl_;
    if (TextureObject* d = level_object(target)) d->opaque = true;
    return;
  }
  tex_storage(dims, o, target, levels, internalformat, width, height, depth);
}

void Context::tex_storage_named(int dims, GLuint texture, GLsizei levels, GLenum internalformat, GLsizei width,
                                GLsizei height, GLsizei depth) {
  if (objects_left_to_gl_) return;
  TextureObject* o = texture ? objects_.textures().find(texture) : nullptr;
  if (!o || !o->target) {
    ++texture_calls_left_to_gl_;  // GL refuses it (no such texture, or never bound)
    return;
  }
  tex_storage(dims, o, o->target, levels, internalformat, width, height, depth);
}

void Context::texture_levels_unknown_bound(GLenum target) {
  if (objects_left_to_gl_) return;
  ++texture_calls_left_to_gl_;
  if (TextureObject* o = level_object(target); o && !o->immutable) o->levels_unknown = true;
}

void Context::texture_levels_unknown_named(GLuint texture) {
  if (objects_left_to_gl_) return;
  ++texture_calls_left_to_gl_;
  if (TextureObject* o = texture ? objects_.textures().find(texture) : nullptr; o && !o->immutable)
    o->levels_unknown = true;
}

// --- glGetTexLevelParameter* ---

// One level pname of `o` (Mesa's get_tex_level_parameter_image); false: GL answers.
bool Context::read_tex_level_parameter(const TextureObject& o, GLenum target, GLint level, GLenum pname, GLint* out) const {
  const GLint count = query_level_count(target);
  if (level < 0 || (count > 0 && level >= count)) {
    error(GL_INVALID_VALUE);
    return true;
  }
  if (level >= kKnownLevels || o.opaque || o.levels_unknown) return false;
  const auto it = o.levels.find(texture_level_key(face_of(target), level));
  if (it == o.levels.end()) {
    // No image: Mesa's defaults (GL_RGBA, fixed sample locations, 0 for the rest).
    *out = pname == GL_TEXTURE_INTERNAL_FORMAT ? GL_RGBA : pname == GL_TEXTURE_FIXED_SAMPLE_LOCATIONS ? GL_TRUE : 0;
    return true;
  }
  const TextureLevel& l = it->second;
  if (!l.known) return false;
  switch (pname) {
    case GL_TEXTURE_WIDTH: *out = l.width; return true;
    case GL_TEXTURE_HEIGHT: *out = l.height; return true;
    case GL_TEXTURE_DEPTH: *out = l.depth; return true;
    case GL_TEXTURE_INTERNAL_FORMAT: *out = GLint(l.internal_format); return true;
    // The applied images are uncompressed, single-sampled and borderless.
    case GL_TEXTURE_BORDER: case GL_TEXTURE_COMPRESSED: case GL_TEXTURE_SAMPLES: *out = 0; return true;
    case GL_TEXTURE_FIXED_SAMPLE_LOCATIONS: *out = GL_TRUE; return true;
    default: return false;
  }
}

bool Context::tex_level_parameter(GLenum target, GLuint texture, bool dsa, GLint level, GLenum pname, GLint* out,
                                  bool* object_found) const {
  *object_found = false;
  if (objects_left_to_gl_ || !is_level_pname(pname)) return false;
  const TextureObject* o = nullptr;
  if (dsa) {
    o = texture ? objects_.textures().find(texture) : nullptr;
    if (!o) {
      error(GL_INVALID_OPERATION);  // no such texture
      return true;
    }
    target = o->target;
  }
  if (is_proxy(target) || target == GL_TEXTURE_BUFFER) return false;  // their images are GL's
  if (!is_level_query_target(target, dsa)) {
    error(GL_INVALID_ENUM);  // (by name: a generated name never bound)
    return true;
  }
  if (!dsa) {
    const int index = texture_target_index(is_cube_face(target) ? GL_TEXTURE_CUBE_MAP : target);
    const GLuint name = bound_texture(active_unit(), index);
    o = name ? objects_.textures().find(name) : &objects_.textures().default_object(index);
  }
  if (!o) return false;
  *object_found = true;
  return read_tex_level_parameter(*o, target, level, pname, out);
}

// The lookup of tex_level_parameter and read_tex_level_parameter, without their errors.
QueriedTexLevel Context::queried_tex_level(GLenum target, GLuint texture, bool dsa, GLint level) const {
  if (objects_left_to_gl_) return {};
  const TextureObject* o = nullptr;
  if (dsa) {
    o = texture ? objects_.textures().find(texture) : nullptr;
    if (!o) return {};
    target = o->target;
  }
  if (is_proxy(target) || target == GL_TEXTURE_BUFFER || !is_level_query_target(target, dsa)) return {};
  const GLenum object_target = is_cube_face(target) ? GL_TEXTURE_CUBE_MAP : target;
  if (!dsa) {
    const int index = texture_target_index(object_target);
    const GLuint name = bound_texture(active_unit(), index);
    o = name ? objects_.textures().find(name) : &objects_.textures().default_object(index);
  }
  const GLint count = query_level_count(target);
  if (!o || level < 0 || (count > 0 && level >= count) || level >= kKnownLevels || o->opaque || o->levels_unknown)
    return {};
  const auto it = o->levels.find(texture_level_key(face_of(target), level));
  if (it == o->levels.end() || !it->second.known) return {};
  return {object_target, &it->second};
}

bool Context::get_tex_level_parameteriv(GLenum target, GLint level, GLenum pname, GLint* out) const {
  bool found = false;
  return tex_level_parameter(target, 0, false, level, pname, out, &found);
}
bool Context::get_texture_level_parameteriv(GLuint texture, GLint level, GLenum pname, GLint* out) const {
  bool found = false;
  return tex_level_parameter(0, texture, true, level, pname, out, &found);
}
// Mesa's fv forms find the object, then convert what the iv form wrote into a zeroed
// integer: 0 after a level error, nothing after a target or name error.
bool Context::get_tex_level_parameterfv(GLenum target, GLint level, GLenum pname, GLfloat* out) const {
  GLint i = 0;
  bool found = false;
  if (!tex_level_parameter(target, 0, false, level, pname, &i, &found)) return false;
  if (found) *out = GLfloat(i);
  return true;
}
bool Context::get_texture_level_parameterfv(GLuint texture, GLint level, GLenum pname, GLfloat* out) const {
  GLint i = 0;
  bool found = false;
  if (!tex_level_parameter(0, texture, true, level, pname, &i, &found)) return false;
  if (found) *out = GLfloat(i);
  return true;
}

}  // namespace gls::state
