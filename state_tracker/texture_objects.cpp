// Texture objects: names, targets and the parameters of glTexParameter*, validated and
// converted as Mesa 22.3's texobj.c/texparam.c do for llvmpipe's extensions in the
// compatibility profile (EXT_texture_filter_anisotropic, ARB_shadow, ARB_stencil_
// texturing, EXT_texture_swizzle, EXT_texture_sRGB_decode, texture_filter_minmax,
// AMD_seamless_cubemap_per_texture, EXT_memory_object, ARB_texture_view; no sparse or
// bindless textures). Level images: texture_levels.cpp.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "glstream/state/context.h"

namespace gls::state {

const GLenum kTextureTargets[TextureObjects::kTargetCount] = {
    GL_TEXTURE_1D,        GL_TEXTURE_2D,       GL_TEXTURE_3D,       GL_TEXTURE_1D_ARRAY,
    GL_TEXTURE_2D_ARRAY,  GL_TEXTURE_RECTANGLE, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_ARRAY,
    GL_TEXTURE_BUFFER,    GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_2D_MULTISAMPLE_ARRAY};

int texture_target_index(GLenum target) {
  for (int i = 0; i < TextureObjects::kTargetCount; ++i)
    if (kTextureTargets[i] == target) return i;
  return -1;
}

namespace {

bool is_multisample(GLenum target) {
  return target == GL_TEXTURE_2D_MULTISAMPLE || target == GL_TEXTURE_2D_MULTISAMPLE_ARRAY;
}

// Mesa's is_texparameteri_target_valid: the targets with parameters (not buffers).
bool has_parameters(GLenum target) { return target != 0 && target != GL_TEXTURE_BUFFER; }

// glTexParameterf's rounding of a float for an integer pname (Mesa: +-0.5, then the C
// cast; the double arithmetic as Mesa's `param + 0.5` promotes it).
GLint round_param(GLfloat param) {
  const auto cast = [](double d) { return d > -2147483649.0 && d < 2147483648.0 ? GLint(d) : GLint(-2147483647 - 1); };
  if (param > 0) return param > 2147483647.0f ? 2147483647 : cast(double(param) + 0.5);
  return param < -2147483648.0f ? GLint(-2147483647 - 1) : cast(double(param) - 0.5);
}

// Mesa's LCLAMPF: a float rounded to the nearest integer, saturated (NaN: INT_MIN).
GLint lclampf(GLfloat a) {
  if (!(a > -2147483648.0f)) return GLint(-2147483647 - 1);
  if (a >= 2147483648.0f) return 2147483647;
  return GLint(std::lround(a));
}

// Mesa's CLAMP (NaN becomes the low bound, unlike std::clamp).
GLfloat mesa_clamp(GLfloat x, GLfloat lo, GLfloat hi) { return x > lo ? (x > hi ? hi : x) : lo; }

// Mesa's FLOAT_TO_INT of a value in [0, 1].
GLint float_to_int(GLfloat x) { return GLint(2147483647.0 * double(x)); }

bool is_swizzle(GLint c) {
  return c == GL_RED || c == GL_GREEN || c == GL_BLUE || c == GL_ALPHA || c == GL_ZERO || c == GL_ONE;
}


// Mesa's validate_texture_wrap_mode for llvmpipe (ATI_texture_mirror_once,
// EXT_texture_mirror_clamp, ARB_texture_mirror_clamp_to_edge).
bool valid_wrap(GLenum target, GLint wrap) {
  switch (GLenum(wrap)) {
    case GL_CLAMP: case GL_CLAMP_TO_EDGE: case GL_CLAMP_TO_BORDER: return true;
    case GL_REPEAT: case GL_MIRRORED_REPEAT: case GL_MIRROR_CLAMP_EXT: case GL_MIRROR_CLAMP_TO_EDGE:
    case GL_MIRROR_CLAMP_TO_BORDER_EXT:
      return target != GL_TEXTURE_RECTANGLE;
    default: return false;
  }
}

// The pnames glTexParameterf/fv take as integers (Mesa converts, then set_tex_parameteri).
bool is_integer_pname(GLenum pname, bool with_swizzles) {
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: case GL_TEXTURE_MAG_FILTER: case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T:
    case GL_TEXTURE_WRAP_R: case GL_TEXTURE_BASE_LEVEL: case GL_TEXTURE_MAX_LEVEL: case GL_GENERATE_MIPMAP:
    case GL_TEXTURE_COMPARE_MODE: case GL_TEXTURE_COMPARE_FUNC: case GL_DEPTH_TEXTURE_MODE:
    case GL_DEPTH_STENCIL_TEXTURE_MODE: case GL_TEXTURE_SRGB_DECODE_EXT: case GL_TEXTURE_REDUCTION_MODE_ARB:
    case GL_TEXTURE_CUBE_MAP_SEAMLESS: case GL_TEXTURE_SPARSE_ARB: case GL_VIRTUAL_PAGE_SIZE_INDEX_ARB:
      return true;
    case GL_TEXTURE_SWIZZLE_R: case GL_TEXTURE_SWIZZLE_G: case GL_TEXTURE_SWIZZLE_B: case GL_TEXTURE_SWIZZLE_A:
      return with_swizzles;
    default: return false;
  }
}

// The pnames glTexParameteri/iv take as floats.
bool is_float_pname(GLenum pname) {
  return pname == GL_TEXTURE_MIN_LOD || pname == GL_TEXTURE_MAX_LOD || pname == GL_TEXTURE_PRIORITY ||
         pname == GL_TEXTURE_MAX_ANISOTROPY || pname == GL_TEXTURE_LOD_BIAS;
}

}  // namespace

void TextureObject::initialize(GLenum bound_target, bool generated) {
  *this = TextureObject{};
  target = bound_target;
  // Mesa's finish_texture_init, at the first binding of a generated name, gives
  // multisample textures their own defaults; an object made by binding a name never
  // generated, and a default texture, keeps the 2D ones.
  if (bound_target == GL_TEXTURE_RECTANGLE || (is_multisample(bound_target) && generated)) {
    wrap_s = wrap_t = wrap_r = GL_CLAMP_TO_EDGE;
    min_filter = mag_filter = bound_target == GL_TEXTURE_RECTANGLE ? GL_LINEAR : GL_NEAREST;
  }
}

TextureObjects::TextureObjects() {
  for (int i = 0; i < kTargetCount; ++i) defaults_[i].initialize(kTextureTargets[i]);
}

// --- names and bindings ---

GLuint Context::bound_texture(unsigned unit, int target_index) const {
  static constexpr GLuint (Values::*kBindings[TextureObjects::kTargetCount])[kMaxTextureUnits][1] = {
      &Values::texture_binding_1d, &Values::texture_binding_2d, &Values::texture_binding_3d,
      &Values::texture_binding_1d_array, &Values::texture_binding_2d_array, &Values::texture_binding_rectangle,
      &Values::texture_binding_cube_map, &Values::texture_binding_cube_map_array, &Values::texture_binding_buffer,
      &Values::texture_binding_2d_multisample, &Values::texture_binding_2d_multisample_array};
  return (v.*kBindings[target_index])[unit][0];
}

void Context::set_bound_texture(unsigned unit, int target_index, GLuint name) {
  using Setter = void (Context::*)(unsigned, GLuint);
  static constexpr Setter kSetters[TextureObjects::kTargetCount] = {
      &Context::set_texture_binding_1d, &Context::set_texture_binding_2d, &Context::set_texture_binding_3d,
      &Context::set_texture_binding_1d_array, &Context::set_texture_binding_2d_array,
      &Context::set_texture_binding_rectangle, &Context::set_texture_binding_cube_map,
      &Context::set_texture_binding_cube_map_array, &Context::set_texture_binding_buffer,
      &Context::set_texture_binding_2d_multisample, &Context::set_texture_binding_2d_multisample_array};
  (this->*kSetters[target_index])(unit, name);
}

bool Context::bind_texture_object(GLenum target, GLuint texture) {
  if (texture == 0 || objects_left_to_gl_) return true;
  TextureObjects& objects = objects_.textures();
  if (TextureObject* o = objects.find(texture)) {
    if (o->target && o->target != target) {
      error(GL_INVALID_OPERATION);  // a name keeps the target of its first binding
      return false;
    }
    if (!o->target) o->initialize(target, true);  // a generated name
    return true;
  }
  objects.create(texture).initialize(target);  // the compatibility profile takes any name
  return true;
}

void Context::gen_textures(GLsizei n, const GLuint* textures) {
  if (n < 0) return error(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < n; ++i)
    if (textures[i] && !objects_.textures().find(textures[i])) objects_.textures().create(textures[i]);
}

void Context::delete_textures(GLsizei n, const GLuint* textures) {
  if (n < 0) return error(GL_INVALID_VALUE);
  TextureObjects& objects = objects_.textures();
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = textures[i];
    if (!name) continue;
    // Mesa unbinds it from every unit of the current context (others keep theirs); a
    // name is bound to its object's target only.
    for (int index = 0; index < TextureObjects::kTargetCount; ++index)
      for (unsigned unit = 0; unit < unit_limit(kUnits_texture); ++unit)
        if (bound_texture(unit, index) == name) set_bound_texture(unit, index, 0);
    if (objects.find(name)) detach_deleted_object(GL_TEXTURE, name);  // framebuffer_attachments.cpp
    if (objects.find(name)) unbind_deleted_image_texture(name);       // image_units.cpp
    objects.erase(name);
  }
}

void Context::texture_storage_named(GLuint texture) {
  if (TextureObject* o = texture ? objects_.textures().find(texture) : nullptr) o->opaque = true;
}

bool Context::is_texture(GLuint texture, GLboolean* out) const {
  if (objects_left_to_gl_) return false;
  const TextureObject* o = texture ? objects_.textures().find(texture) : nullptr;
  *out = o && o->target ? GL_TRUE : GL_FALSE;
  return true;
}

// --- glTexParameter* ---

TextureObject* Context::texture_of_target(GLenum target) {
  const int index = texture_target_index(target);
  if (index < 0 || target == GL_TEXTURE_BUFFER) {
    error(GL_INVALID_ENUM);
    return nullptr;
  }
  const GLuint name = bound_texture(active_unit(), index);
  if (!name) return &objects_.textures().default_object(index);
  TextureObject* o = objects_.textures().find(name);
  return o ? o : &objects_.textures().default_object(index);  // (bound names exist)
}

TextureObject* Context::texture_of_name(GLuint texture) {
  if (objects_left_to_gl_) return nullptr;  // (GL validates the name)
  TextureObject* o = texture ? objects_.textures().find(texture) : nullptr;
  if (!o || !has_parameters(o->target)) {
    error(GL_INVALID_OPERATION);  // no such texture, never bound, or a buffer texture
    return nullptr;
  }
  return o;
}

// Mesa's set_tex_parameteri. A parameter set to the value it has returns before the
// value is checked (Mesa's order).
void Context::set_tex_parameteri(TextureObject& o, GLenum pname, const GLint* p, bool dsa) {
  // Sampler state of a multisample texture: GL_INVALID_OPERATION for the DSA forms.
  const GLenum sampler_error = dsa ? GL_INVALID_OPERATION : GL_INVALID_ENUM;
  const bool ms = is_multisample(o.target);
  const GLint x = p[0];
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (ms) return error(sampler_error);
      if (GLint(o.min_filter) == x) return;
      switch (GLenum(x)) {
        case GL_NEAREST: case GL_LINEAR: o.min_filter = GLenum(x); return;
        case GL_NEAREST_MIPMAP_NEAREST: case GL_LINEAR_MIPMAP_NEAREST: case GL_NEAREST_MIPMAP_LINEAR:
        case GL_LINEAR_MIPMAP_LINEAR:
          if (o.target == GL_TEXTURE_RECTANGLE) return error(GL_INVALID_ENUM);
          o.min_filter = GLenum(x);
          return;
        default: return error(GL_INVALID_ENUM);
      }
    case GL_TEXTURE_MAG_FILTER:
      if (ms) return error(sampler_error);
      if (GLint(o.mag_filter) == x) return;
      if (x != GL_NEAREST && x != GL_LINEAR) return error(GL_INVALID_ENUM);
      o.mag_filter = GLenum(x);
      return;
    case GL_TEXTURE_WRAP_S:
    case GL_TEXTURE_WRAP_T:
    case GL_TEXTURE_WRAP_R: {
      if (ms) return error(sampler_error);
      GLenum& wrap = pname == GL_TEXTURE_WRAP_S ? o.wrap_s : pname == GL_TEXTURE_WRAP_T ? o.wrap_t : o.wrap_r;
      if (GLint(wrap) == x) return;
      if (!valid_wrap(o.target, x)) return error(GL_INVALID_ENUM);
      wrap = GLenum(x);
      return;
    }
    case GL_TEXTURE_BASE_LEVEL:
      if (o.base_level == x) return;
      if ((ms || o.target == GL_TEXTURE_RECTANGLE) && x != 0) return error(GL_INVALID_OPERATION);
      if (x < 0) return error(GL_INVALID_VALUE);
      // Immutable storage clamps the level to its levels (Mesa's ARB_texture_storage note).
      o.base_level = o.immutable ? std::min(o.immutable_levels - 1, x) : x;
      return;
    case GL_TEXTURE_MAX_LEVEL:
      if (o.max_level == x) return;
      if (x < 0 || (o.target == GL_TEXTURE_RECTANGLE && x > 0)) return error(GL_INVALID_VALUE);
      // Mesa's CLAMP(x, base, levels - 1), whose low bound wins when base is the larger
      if (o.immutable) o.max_level = x < o.base_level ? o.base_level : std::min(x, o.immutable_levels - 1);
      else o.max_level = x;
      return;
    case GL_GENERATE_MIPMAP:
      o.generate_mipmap = x ? GL_TRUE : GL_FALSE;
      // Mesa then makes the other levels at every upload of the base level.
      if (x) o.levels_unknown = true;
      return;
    case GL_TEXTURE_COMPARE_MODE:
      if (ms) return error(sampler_error);
      if (GLint(o.compare_mode) == x) return;
      if (x != GL_NONE && x != GL_COMPARE_REF_TO_TEXTURE) return error(GL_INVALID_ENUM);
      o.compare_mode = GLenum(x);
      return;
    case GL_TEXTURE_COMPARE_FUNC:
      if (ms) return error(sampler_error);
      if (GLint(o.compare_func) == x) return;
      if (!is_compare_func(GLenum(x))) return error(GL_INVALID_ENUM);  // the generated list check
      o.compare_func = GLenum(x);
      return;
    case GL_DEPTH_TEXTURE_MODE:
      if (GLint(o.depth_mode) == x) return;
      if (x != GL_LUMINANCE && x != GL_INTENSITY && x != GL_ALPHA && x != GL_RED) return error(GL_INVALID_ENUM);
      o.depth_mode = GLenum(x);
      return;
    case GL_DEPTH_STENCIL_TEXTURE_MODE:
      if (x != GL_STENCIL_INDEX && x != GL_DEPTH_COMPONENT) return error(GL_INVALID_ENUM);
      o.stencil_sampling = x == GL_STENCIL_INDEX;
      return;
    case GL_TEXTURE_SWIZZLE_R:
    case GL_TEXTURE_SWIZZLE_G:
    case GL_TEXTURE_SWIZZLE_B:
    case GL_TEXTURE_SWIZZLE_A:
      if (!is_swizzle(x)) return error(GL_INVALID_ENUM);
      o.swizzle[pname - GL_TEXTURE_SWIZZLE_R] = GLenum(x);
      return;
    case GL_TEXTURE_SWIZZLE_RGBA:
      for (int c = 0; c < 4; ++c) {  // Mesa stores the components before a bad one
        if (!is_swizzle(p[c])) return error(GL_INVALID_ENUM);
        o.swizzle[c] = GLenum(p[c]);
      }
      return;
    case GL_TEXTURE_SRGB_DECODE_EXT:
      if (ms) return error(sampler_error);
      if (x != GL_DECODE_EXT && x != GL_SKIP_DECODE_EXT) return error(GL_INVALID_ENUM);
      o.srgb_decode = GLenum(x);
      return;
    case GL_TEXTURE_REDUCTION_MODE_ARB:
      if (ms) return error(sampler_error);
      if (x != GL_WEIGHTED_AVERAGE_ARB && x != GL_MIN && x != GL_MAX) return error(GL_INVALID_ENUM);
      o.reduction_mode = GLenum(x);
      return;
    case GL_TEXTURE_CUBE_MAP_SEAMLESS:
      if (ms) return error(sampler_error);
      if (x != GL_TRUE && x != GL_FALSE) return error(GL_INVALID_ENUM);
      o.cube_map_seamless = GLboolean(x);
      return;
    case GL_TEXTURE_TILING_EXT:
      if (o.immutable) return error(GL_INVALID_ENUM);  // Mesa refuses it for immutable textures
      o.tiling = uint16_t(x);  // Mesa keeps it in 16 bits
      return;
    default: return error(GL_INVALID_ENUM);
  }
}

// Mesa's set_tex_parameterf.
void Context::set_tex_parameterf(TextureObject& o, GLenum pname, const GLfloat* p, bool dsa) {
  const GLenum sampler_error = dsa ? GL_INVALID_OPERATION : GL_INVALID_ENUM;
  const bool ms = is_multisample(o.target);
  switch (pname) {
    case GL_TEXTURE_MIN_LOD:
      if (ms) return error(sampler_error);
      o.min_lod = p[0];
      return;
    case GL_TEXTURE_MAX_LOD:
      if (ms) return error(sampler_error);
      o.max_lod = p[0];
      return;
    case GL_TEXTURE_PRIORITY: o.priority = mesa_clamp(p[0], 0.0f, 1.0f); return;
    case GL_TEXTURE_MAX_ANISOTROPY:
      if (ms) return error(sampler_error);
      if (o.max_anisotropy == p[0]) return;
      if (p[0] < 1.0f) return error(GL_INVALID_VALUE);
      o.max_anisotropy = std::min(p[0], limits_.max_texture_max_anisotropy);
      return;
    case GL_TEXTURE_LOD_BIAS:
      if (ms) return error(sampler_error);
      o.lod_bias = p[0];
      return;
    case GL_TEXTURE_BORDER_COLOR:
      if (ms) return error(GL_INVALID_ENUM);  // the DSA forms too
      std::memcpy(o.border_color.data(), p, 16);  // ARB_texture_float: not clamped
      return;
    case GL_TEXTURE_TILING_EXT: o.tiling = uint16_t(to_int(p[0])); return;  // Mesa's GLenum16
    default: return error(GL_INVALID_ENUM);
  }
}

void Context::tex_parameter(TextureObject* o, GLenum pname, TexParamForm form, const void* params, bool dsa) {
  if (!o || objects_left_to_gl_) return;
  if (o->opaque) {
    // Changed by a call the tracker did not follow: the object's values and errors are GL's.
    ++texture_calls_left_to_gl_;
    return;
  }
  switch (form) {
    case TexParamForm::f: {
      const GLfloat param = *static_cast<const GLfloat*>(params);
      if (is_integer_pname(pname, true)) {
        const GLint p[4] = {round_param(param), 0, 0, 0};
        return set_tex_parameteri(*o, pname, p, dsa);
      }
      if (pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_SWIZZLE_RGBA) return error(GL_INVALID_ENUM);
      const GLfloat p[4] = {param, 0, 0, 0};
      return set_tex_parameterf(*o, pname, p, dsa);
    }
    case TexParamForm::fv: {
      const GLfloat* fp = static_cast<const GLfloat*>(params);
      if (is_integer_pname(pname, false)) {
        const GLint p[4] = {to_int(fp[0]), 0, 0, 0};
        return set_tex_parameteri(*o, pname, p, dsa);
      }
      if (pname >= GL_TEXTURE_SWIZZLE_R && pname <= GL_TEXTURE_SWIZZLE_RGBA) {
        GLint p[4] = {to_int(fp[0]), 0, 0, 0};
        if (pname == GL_TEXTURE_SWIZZLE_RGBA)
          for (int c = 1; c < 4; ++c) p[c] = to_int(fp[c]);
        return set_tex_parameteri(*o, pname, p, dsa);
      }
      return set_tex_parameterf(*o, pname, fp, dsa);
    }
    case TexParamForm::i: {
      const GLint param = *static_cast<const GLint*>(params);
      if (is_float_pname(pname)) {
        const GLfloat p[4] = {GLfloat(param), 0, 0, 0};
        return set_tex_parameterf(*o, pname, p, dsa);
      }
      if (pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_SWIZZLE_RGBA) return error(GL_INVALID_ENUM);
      const GLint p[4] = {param, 0, 0, 0};
      return set_tex_parameteri(*o, pname, p, dsa);
    }
    case TexParamForm::Iiv:
    case TexParamForm::Iuiv:
      if (pname == GL_TEXTURE_BORDER_COLOR) {
        if (is_multisample(o->target)) return error(dsa ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
        std::memcpy(o->border_color.data(), params, 16);  // the integer border color, as it is
        return;
      }
      [[fallthrough]];
    case TexParamForm::iv: {
      const GLint* ip = static_cast<const GLint*>(params);
      if (pname == GL_TEXTURE_BORDER_COLOR) {
        GLfloat p[4];
        for (int c = 0; c < 4; ++c) p[c] = int_to_float_norm(ip[c]);
        return set_tex_parameterf(*o, pname, p, dsa);
      }
      if (is_float_pname(pname)) {
        const GLfloat p[4] = {GLfloat(ip[0]), 0, 0, 0};
        return set_tex_parameterf(*o, pname, p, dsa);
      }
      return set_tex_parameteri(*o, pname, ip, dsa);
    }
  }
}

// --- glGetTexParameter* ---

const TextureObject* Context::texture_for_query(GLenum target) const {
  const int index = texture_target_index(target);
  if (index < 0 || target == GL_TEXTURE_BUFFER) {
    error(GL_INVALID_ENUM);
    return nullptr;
  }
  const GLuint name = bound_texture(active_unit(), index);
  if (!name) return &objects_.textures().default_object(index);
  return objects_.textures().find(name);  // null only out of sync: GL answers
}

const TextureObject* Context::texture_for_query(GLuint texture, bool* refused) const {
  const TextureObject* o = texture ? objects_.textures().find(texture) : nullptr;
  *refused = !o || !has_parameters(o->target);
  if (*refused) error(GL_INVALID_OPERATION);
  return *refused ? nullptr : o;
}

// One parameter of `o` as glGetTexParameter{fv,iv,Iiv,Iuiv} give it (Mesa's
// get_tex_parameterfv/iv): false, nothing written, for a pname left to GL.
bool Context::read_tex_parameter(const TextureObject& o, GLenum pname, TexParamForm form, void* out) const {
  const bool floats = form == TexParamForm::fv;
  GLfloat* f = static_cast<GLfloat*>(out);
  GLint* i = static_cast<GLint*>(out);
  const auto put_enum = [&](GLenum e) {
    if (floats) *f = GLfloat(GLint(e));
    else *i = GLint(e);
  };
  const auto put_int = [&](GLint x) {
    if (floats) *f = GLfloat(x);
    else *i = x;
  };
  const auto put_float = [&](GLfloat x) {  // integer forms round (Mesa's LCLAMPF)
    if (floats) *f = x;
    else *i = lclampf(x);
  };
  switch (pname) {
    case GL_TEXTURE_MAG_FILTER: put_enum(o.mag_filter); return true;
    case GL_TEXTURE_MIN_FILTER: put_enum(o.min_filter); return true;
    case GL_TEXTURE_WRAP_S: put_enum(o.wrap_s); return true;
    case GL_TEXTURE_WRAP_T: put_enum(o.wrap_t); return true;
    case GL_TEXTURE_WRAP_R: put_enum(o.wrap_r); return true;
    case GL_TEXTURE_BORDER_COLOR:
      if (form == TexParamForm::Iiv || form == TexParamForm::Iuiv) {
        std::memcpy(out, o.border_color.data(), 16);
        return true;
      }
      for (int c = 0; c < 4; ++c) {
        GLfloat x;
        std::memcpy(&x, &o.border_color[c], 4);
        if (floats) f[c] = color_clamping() ? mesa_clamp(x, 0.0f, 1.0f) : x;
        else i[c] = float_to_int(mesa_clamp(x, 0.0f, 1.0f));
      }
      return true;
    case GL_TEXTURE_RESIDENT: put_int(1); return true;
    case GL_TEXTURE_PRIORITY:
      if (floats) *f = o.priority;
      else *i = float_to_int(o.priority);
      return true;
    case GL_TEXTURE_MIN_LOD: put_float(o.min_lod); return true;
    case GL_TEXTURE_MAX_LOD: put_float(o.max_lod); return true;
    case GL_TEXTURE_LOD_BIAS: put_float(o.lod_bias); return true;
    case GL_TEXTURE_MAX_ANISOTROPY: put_float(o.max_anisotropy); return true;
    case GL_TEXTURE_BASE_LEVEL: put_int(o.base_level); return true;
    case GL_TEXTURE_MAX_LEVEL: put_int(o.max_level); return true;
    case GL_GENERATE_MIPMAP: put_int(o.generate_mipmap); return true;
    case GL_TEXTURE_COMPARE_MODE: put_enum(o.compare_mode); return true;
    case GL_TEXTURE_COMPARE_FUNC: put_enum(o.compare_func); return true;
    case GL_DEPTH_TEXTURE_MODE: put_enum(o.depth_mode); return true;
    case GL_DEPTH_STENCIL_TEXTURE_MODE: put_enum(o.stencil_sampling ? GL_STENCIL_INDEX : GL_DEPTH_COMPONENT); return true;
    case GL_TEXTURE_SWIZZLE_R:
    case GL_TEXTURE_SWIZZLE_G:
    case GL_TEXTURE_SWIZZLE_B:
    case GL_TEXTURE_SWIZZLE_A: put_enum(o.swizzle[pname - GL_TEXTURE_SWIZZLE_R]); return true;
    case GL_TEXTURE_SWIZZLE_RGBA:
      for (int c = 0; c < 4; ++c) {
        if (floats) f[c] = GLfloat(GLint(o.swizzle[c]));
        else i[c] = GLint(o.swizzle[c]);
      }
      return true;
    case GL_TEXTURE_CUBE_MAP_SEAMLESS: put_int(o.cube_map_seamless); return true;
    case GL_TEXTURE_SRGB_DECODE_EXT: put_enum(o.srgb_decode); return true;
    case GL_TEXTURE_REDUCTION_MODE_ARB: put_enum(o.reduction_mode); return true;
    case GL_TEXTURE_TILING_EXT: put_enum(o.tiling); return true;
    // Immutable storage the tracker applied starts at level and layer 0 (views make the
    // object opaque).
    case GL_TEXTURE_IMMUTABLE_FORMAT: put_int(o.immutable); return true;
    case GL_TEXTURE_IMMUTABLE_LEVELS: put_int(o.immutable_levels); return true;
    case GL_TEXTURE_VIEW_NUM_LEVELS: put_int(o.view_num_levels); return true;
    case GL_TEXTURE_VIEW_NUM_LAYERS: put_int(o.view_num_layers); return true;
    case GL_TEXTURE_VIEW_MIN_LEVEL:
    case GL_TEXTURE_VIEW_MIN_LAYER: put_int(0); return true;
    case GL_IMAGE_FORMAT_COMPATIBILITY_TYPE: put_enum(GL_IMAGE_FORMAT_COMPATIBILITY_BY_SIZE); return true;
    default: return false;
  }
}

bool Context::query_tex_parameter(GLenum target, GLenum pname, TexParamForm form, void* out) const {
  if (tex_parameter_component_count(pname) == 0 || objects_left_to_gl_) return false;
  if (texture_target_index(target) < 0 || target == GL_TEXTURE_BUFFER) {
    error(GL_INVALID_ENUM);
    return true;
  }
  const TextureObject* o = texture_for_query(target);
  if (!o || o->opaque) return false;
  return read_tex_parameter(*o, pname, form, out);
}

bool Context::query_texture_parameter(GLuint texture, GLenum pname, TexParamForm form, void* out) const {
  if (tex_parameter_component_count(pname) == 0 || objects_left_to_gl_) return false;
  bool refused = false;
  const TextureObject* o = texture_for_query(texture, &refused);
  if (refused) return true;
  if (o->opaque) return false;
  return read_tex_parameter(*o, pname, form, out);
}

const TexParameterPname kTexParameterPnames[] = {
#define GLS_PNAME(p, n) {p, #p, n}
    GLS_PNAME(GL_TEXTURE_MAG_FILTER, 1), GLS_PNAME(GL_TEXTURE_MIN_FILTER, 1), GLS_PNAME(GL_TEXTURE_WRAP_S, 1),
    GLS_PNAME(GL_TEXTURE_WRAP_T, 1), GLS_PNAME(GL_TEXTURE_WRAP_R, 1), GLS_PNAME(GL_TEXTURE_BORDER_COLOR, 4),
    GLS_PNAME(GL_TEXTURE_RESIDENT, 1), GLS_PNAME(GL_TEXTURE_PRIORITY, 1), GLS_PNAME(GL_TEXTURE_MIN_LOD, 1),
    GLS_PNAME(GL_TEXTURE_MAX_LOD, 1), GLS_PNAME(GL_TEXTURE_LOD_BIAS, 1), GLS_PNAME(GL_TEXTURE_MAX_ANISOTROPY, 1),
    GLS_PNAME(GL_TEXTURE_BASE_LEVEL, 1), GLS_PNAME(GL_TEXTURE_MAX_LEVEL, 1), GLS_PNAME(GL_GENERATE_MIPMAP, 1),
    GLS_PNAME(GL_TEXTURE_COMPARE_MODE, 1), GLS_PNAME(GL_TEXTURE_COMPARE_FUNC, 1),
    GLS_PNAME(GL_DEPTH_TEXTURE_MODE, 1), GLS_PNAME(GL_DEPTH_STENCIL_TEXTURE_MODE, 1),
    GLS_PNAME(GL_TEXTURE_SWIZZLE_R, 1), GLS_PNAME(GL_TEXTURE_SWIZZLE_G, 1), GLS_PNAME(GL_TEXTURE_SWIZZLE_B, 1),
    GLS_PNAME(GL_TEXTURE_SWIZZLE_A, 1), GLS_PNAME(GL_TEXTURE_SWIZZLE_RGBA, 4),
    GLS_PNAME(GL_TEXTURE_CUBE_MAP_SEAMLESS, 1), GLS_PNAME(GL_TEXTURE_SRGB_DECODE_EXT, 1),
    GLS_PNAME(GL_TEXTURE_REDUCTION_MODE_ARB, 1), GLS_PNAME(GL_TEXTURE_TILING_EXT, 1),
    GLS_PNAME(GL_TEXTURE_IMMUTABLE_FORMAT, 1), GLS_PNAME(GL_TEXTURE_IMMUTABLE_LEVELS, 1),
    GLS_PNAME(GL_TEXTURE_VIEW_MIN_LEVEL, 1), GLS_PNAME(GL_TEXTURE_VIEW_NUM_LEVELS, 1),
    GLS_PNAME(GL_TEXTURE_VIEW_MIN_LAYER, 1), GLS_PNAME(GL_TEXTURE_VIEW_NUM_LAYERS, 1),
    GLS_PNAME(GL_IMAGE_FORMAT_COMPATIBILITY_TYPE, 1),
#undef GLS_PNAME
};
const size_t kTexParameterPnameCount = sizeof kTexParameterPnames / sizeof kTexParameterPnames[0];

int Context::tex_parameter_component_count(GLenum pname) {
  for (const TexParameterPname& p : kTexParameterPnames)
    if (p.pname == pname) return p.count;
  return 0;
}

bool Context::get_tex_parameterfv(GLenum target, GLenum pname, GLfloat* out) const {
  return query_tex_parameter(target, pname, TexParamForm::fv, out);
}
bool Context::get_tex_parameteriv(GLenum target, GLenum pname, GLint* out) const {
  return query_tex_parameter(target, pname, TexParamForm::iv, out);
}
bool Context::get_tex_parameter_iiv(GLenum target, GLenum pname, GLint* out) const {
  return query_tex_parameter(target, pname, TexParamForm::Iiv, out);
}
bool Context::get_tex_parameter_iuiv(GLenum target, GLenum pname, GLuint* out) const {
  return query_tex_parameter(target, pname, TexParamForm::Iuiv, out);
}
bool Context::get_texture_parameterfv(GLuint texture, GLenum pname, GLfloat* out) const {
  return query_texture_parameter(texture, pname, TexParamForm::fv, out);
}
bool Context::get_texture_parameteriv(GLuint texture, GLenum pname, GLint* out) const {
  return query_texture_parameter(texture, pname, TexParamForm::iv, out);
}
bool Context::get_texture_parameter_iiv(GLuint texture, GLenum pname, GLint* out) const {
  return query_texture_parameter(texture, pname, TexParamForm::Iiv, out);
}
bool Context::get_texture_parameter_iuiv(GLuint texture, GLenum pname, GLuint* out) const {
  return query_texture_parameter(texture, pname, TexParamForm::Iuiv, out);
}

// --- restoring parameters ---

void emit_texture_parameters(const TextureObject& from, const TextureObject& to, GLenum target, const GlsDispatch* d) {
  const auto enum_param = [&](GLenum pname, GLenum have, GLenum want) {
    if (have != want) d->glTexParameteri(target, pname, GLint(want));
  };
  const auto float_param = [&](GLenum pname, GLfloat have, GLfloat want) {
    if (std::memcmp(&have, &want, sizeof have) != 0) d->glTexParameterf(target, pname, want);
  };
  enum_param(GL_TEXTURE_MIN_FILTER, from.min_filter, to.min_filter);
  enum_param(GL_TEXTURE_MAG_FILTER, from.mag_filter, to.mag_filter);
  enum_param(GL_TEXTURE_WRAP_S, from.wrap_s, to.wrap_s);
  enum_param(GL_TEXTURE_WRAP_T, from.wrap_t, to.wrap_t);
  enum_param(GL_TEXTURE_WRAP_R, from.wrap_r, to.wrap_r);
  float_param(GL_TEXTURE_MIN_LOD, from.min_lod, to.min_lod);
  float_param(GL_TEXTURE_MAX_LOD, from.max_lod, to.max_lod);
  float_param(GL_TEXTURE_LOD_BIAS, from.lod_bias, to.lod_bias);
  float_param(GL_TEXTURE_MAX_ANISOTROPY, from.max_anisotropy, to.max_anisotropy);
  float_param(GL_TEXTURE_PRIORITY, from.priority, to.priority);
  enum_param(GL_TEXTURE_BASE_LEVEL, GLenum(from.base_level), GLenum(to.base_level));
  enum_param(GL_TEXTURE_MAX_LEVEL, GLenum(from.max_level), GLenum(to.max_level));
  enum_param(GL_GENERATE_MIPMAP, from.generate_mipmap, to.generate_mipmap);
  enum_param(GL_TEXTURE_COMPARE_MODE, from.compare_mode, to.compare_mode);
  enum_param(GL_TEXTURE_COMPARE_FUNC, from.compare_func, to.compare_func);
  enum_param(GL_DEPTH_TEXTURE_MODE, from.depth_mode, to.depth_mode);
  if (from.stencil_sampling != to.stencil_sampling)
    d->glTexParameteri(target, GL_DEPTH_STENCIL_TEXTURE_MODE, to.stencil_sampling ? GL_STENCIL_INDEX : GL_DEPTH_COMPONENT);
  if (from.swizzle != to.swizzle) {
    const GLint rgba[4] = {GLint(to.swizzle[0]), GLint(to.swizzle[1]), GLint(to.swizzle[2]), GLint(to.swizzle[3])};
    d->glTexParameteriv(target, GL_TEXTURE_SWIZZLE_RGBA, rgba);
  }
  if (from.border_color != to.border_color) d->glTexParameterIuiv(target, GL_TEXTURE_BORDER_COLOR, to.border_color.data());
  enum_param(GL_TEXTURE_SRGB_DECODE_EXT, from.srgb_decode, to.srgb_decode);
  enum_param(GL_TEXTURE_REDUCTION_MODE_ARB, from.reduction_mode, to.reduction_mode);
  enum_param(GL_TEXTURE_CUBE_MAP_SEAMLESS, from.cube_map_seamless, to.cube_map_seamless);
  enum_param(GL_TEXTURE_TILING_EXT, from.tiling, to.tiling);
}

}  // namespace gls::state
