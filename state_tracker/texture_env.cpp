// The texture environment: glTexEnv's validation as Mesa 22's texenv.c does it, and the
// glGetTexEnv answers. State per unit: GL_TEXTURE_ENV and GL_COORD_REPLACE for the
// coordinate units (kUnits_texture_coord), the LOD bias for every image unit.
#include <cstring>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

bool in_range(GLenum pname, GLenum first, int terms) { return pname >= first && pname < first + GLenum(terms); }

}  // namespace

void Context::tex_env(GLenum target, GLenum pname, const GLfloat* p) {
  const unsigned unit = active_unit();
  const GLint iparam = to_int(p[0]);
  const GLenum eparam = GLenum(iparam);
  const int terms = limits_.nv_texture_env_combine4 ? 4 : 3;
  if (target == GL_POINT_SPRITE && pname == GL_COORD_REPLACE && unit >= unit_limit(kUnits_texture_coord))
    return error(GL_INVALID_OPERATION);
  switch (target) {
    case GL_TEXTURE_ENV: break;
    case GL_TEXTURE_FILTER_CONTROL:
      if (pname != GL_TEXTURE_LOD_BIAS) return error(GL_INVALID_ENUM);
      set_texture_lod_bias(unit, p[0]);
      return;
    case GL_POINT_SPRITE:
      if (pname != GL_COORD_REPLACE) return error(GL_INVALID_ENUM);
      if (iparam != GL_TRUE && iparam != GL_FALSE) return error(GL_INVALID_VALUE);
      set_coord_replace(unit, iparam == GL_TRUE);
      return;
    default: return error(GL_INVALID_ENUM);
  }
  // GL_TEXTURE_ENV: ignored (no error) past the fixed-function units.
  if (unit >= unit_limit(kUnits_texture_coord)) return;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      switch (eparam) {
        case GL_MODULATE: case GL_BLEND: case GL_DECAL: case GL_REPLACE: case GL_ADD: case GL_COMBINE:
          return set_tex_env_mode(unit, eparam);
        case GL_REPLACE_EXT: return set_tex_env_mode(unit, GL_REPLACE);  // a distinct enum, the same mode
        case GL_COMBINE4_NV:
          if (limits_.nv_texture_env_combine4) return set_tex_env_mode(unit, eparam);
          return error(GL_INVALID_ENUM);
        default: return error(GL_INVALID_ENUM);
      }
    case GL_TEXTURE_ENV_COLOR: return set_tex_env_color(unit, p[0], p[1], p[2], p[3]);
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA: {
      bool legal = false;
      switch (eparam) {
        case GL_REPLACE: case GL_MODULATE: case GL_ADD: case GL_ADD_SIGNED: case GL_INTERPOLATE: case GL_SUBTRACT:
          legal = true;
          break;
        case GL_DOT3_RGB_EXT: case GL_DOT3_RGBA_EXT:
          legal = limits_.ext_texture_env_dot3 && pname == GL_COMBINE_RGB;
          break;
        case GL_DOT3_RGB: case GL_DOT3_RGBA: legal = pname == GL_COMBINE_RGB; break;
        case GL_MODULATE_ADD_ATI: case GL_MODULATE_SIGNED_ADD_ATI: case GL_MODULATE_SUBTRACT_ATI:
          legal = limits_.ati_texture_env_combine3;
          break;
        default: break;
      }
      if (!legal) return error(GL_INVALID_ENUM);
      if (pname == GL_COMBINE_RGB) set_combine_rgb(unit, eparam);
      else set_combine_alpha(unit, eparam);
      return;
    }
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      if (p[0] != 1.0f && p[0] != 2.0f && p[0] != 4.0f) return error(GL_INVALID_VALUE);
      if (pname == GL_RGB_SCALE) set_tex_env_rgb_scale(unit, p[0]);
      else set_tex_env_alpha_scale(unit, p[0]);
      return;
    default: break;
  }
  const bool source_rgb = in_range(pname, GL_SOURCE0_RGB, 4), source_alpha = in_range(pname, GL_SOURCE0_ALPHA, 4);
  const bool operand_rgb = in_range(pname, GL_OPERAND0_RGB, 4),
             operand_alpha = in_range(pname, GL_OPERAND0_ALPHA, 4);
  if (!source_rgb && !source_alpha && !operand_rgb && !operand_alpha) return error(GL_INVALID_ENUM);
  const int term = int(pname - (source_rgb ? GL_SOURCE0_RGB : source_alpha ? GL_SOURCE0_ALPHA
                                 : operand_rgb ? GL_OPERAND0_RGB : GL_OPERAND0_ALPHA));
  if (term >= terms) return error(GL_INVALID_ENUM);
  bool legal = false;
  if (source_rgb || source_alpha) {
    switch (eparam) {
      case GL_TEXTURE: case GL_CONSTANT: case GL_PRIMARY_COLOR: case GL_PREVIOUS: legal = true; break;
      case GL_ZERO: legal = limits_.ati_texture_env_combine3 || limits_.nv_texture_env_combine4; break;
      case GL_ONE: legal = limits_.ati_texture_env_combine3; break;
      default:  // ARB_texture_env_crossbar: GL_TEXTURE0..7, below GL_MAX_TEXTURE_UNITS
        legal = eparam >= GL_TEXTURE0 && eparam <= GL_TEXTURE7 && eparam - GL_TEXTURE0 < GLenum(limits_.max_texture_units);
        break;
    }
  } else {
    legal = eparam == GL_SRC_ALPHA || eparam == GL_ONE_MINUS_SRC_ALPHA ||
            (operand_rgb && (eparam == GL_SRC_COLOR || eparam == GL_ONE_MINUS_SRC_COLOR));
  }
  if (!legal) return error(GL_INVALID_ENUM);
  using Setter = void (Context::*)(unsigned, GLenum);
  static constexpr Setter kSources[2][4] = {
      {&Context::set_src0_rgb, &Context::set_src1_rgb, &Context::set_src2_rgb, &Context::set_src3_rgb},
      {&Context::set_src0_alpha, &Context::set_src1_alpha, &Context::set_src2_alpha, &Context::set_src3_alpha}};
  static constexpr Setter kOperands[2][4] = {
      {&Context::set_operand0_rgb, &Context::set_operand1_rgb, &Context::set_operand2_rgb, &Context::set_operand3_rgb},
      {&Context::set_operand0_alpha, &Context::set_operand1_alpha, &Context::set_operand2_alpha,
       &Context::set_operand3_alpha}};
  const Setter set = source_rgb || source_alpha ? kSources[source_alpha][term] : kOperands[operand_alpha][term];
  (this->*set)(unit, eparam);
}

const FieldInfo* Context::tex_env_field(unsigned unit, GLenum target, GLenum pname, const uint8_t** data) const {
  if (target != GL_TEXTURE_ENV && target != GL_TEXTURE_FILTER_CONTROL && target != GL_POINT_SPRITE) return nullptr;
  const int found = field_for_tex_env_pname(pname);
  if (found < 0) return nullptr;
  const FieldInfo& f = kFields[found];
  *data = nullptr;
  if (target == GL_POINT_SPRITE && pname == GL_COORD_REPLACE && unit >= unit_limit(kUnits_texture_coord)) {
    error(GL_INVALID_OPERATION);
    return &f;
  }
  if (target == GL_TEXTURE_ENV && unit >= unit_limit(kUnits_texture_coord)) return &f;  // Mesa: nothing, no error
  const GLenum owner = pname == GL_TEXTURE_LOD_BIAS ? GL_TEXTURE_FILTER_CONTROL
                       : pname == GL_COORD_REPLACE  ? GL_POINT_SPRITE
                                                    : GL_TEXTURE_ENV;
  if (owner != target) {
    error(GL_INVALID_ENUM);
    return &f;
  }
  *data = reinterpret_cast<const uint8_t*>(&v) + f.offset + size_t(unit) * f.unit_stride;
  return &f;
}

bool Context::get_multi_tex_envfv(unsigned unit, GLenum target, GLenum pname, GLfloat* out) const {
  const uint8_t* data;
  const FieldInfo* f = tex_env_field(unit, target, pname, &data);
  if (!f) return false;
  if (!data) return true;
  for (int i = 0; i < f->count; ++i) out[i] = GLfloat(component(*f, data, i));  // the color clamped as glGetFloatv's
  return true;
}

bool Context::get_multi_tex_enviv(unsigned unit, GLenum target, GLenum pname, GLint* out) const {
  const uint8_t* data;
  const FieldInfo* f = tex_env_field(unit, target, pname, &data);
  if (!f) return false;
  if (!data) return true;
  for (int i = 0; i < f->count; ++i) {
    double x;
    if (f->type == Type::Float) {
      GLfloat value;
      std::memcpy(&value, data + 4 * i, 4);
      if (f->clamped_color) {  // Mesa: FLOAT_TO_INT of the clamped color, whatever the clamping
        x = std::clamp<double>(value, 0.0, 1.0) * 2147483647.0;
        out[i] = x > -2147483649.0 && x < 2147483648.0 ? GLint(x) : GLint(-2147483647 - 1);
      } else {
        out[i] = to_int(value);  // the LOD bias truncated, the scales exact
      }
    } else if (f->type == Type::Bool) {
      out[i] = data[i] ? GL_TRUE : GL_FALSE;
    } else {
      GLenum e;
      std::memcpy(&e, data + 4 * i, 4);
      out[i] = GLint(e);
    }
  }
  return true;
}

bool Context::get_tex_envfv(GLenum target, GLenum pname, GLfloat* out) const {
  return get_multi_tex_envfv(active_unit(), target, pname, out);
}

bool Context::get_tex_enviv(GLenum target, GLenum pname, GLint* out) const {
  return get_multi_tex_enviv(active_unit(), target, pname, out);
}

}  // namespace gls::state
