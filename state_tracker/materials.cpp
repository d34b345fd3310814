// Materials and GL_COLOR_MATERIAL: glMaterial's validation and the color tracking, as
// Mesa 22 does them (vbo_attrib_tmp.h Materialfv, light.c), and glGetMaterial{f,i}v.
#include "glstream/state/context.h"

namespace gls::state {
namespace {

// The material attributes glColorMaterial's mode selects.
bool mode_selects(GLenum mode, GLenum attribute) {
  return mode == attribute || (mode == GL_AMBIENT_AND_DIFFUSE && (attribute == GL_AMBIENT || attribute == GL_DIFFUSE));
}

}  // namespace

void Context::material(GLenum face, GLenum pname, const GLfloat* p) {
  if (!is_face(face)) return error(GL_INVALID_ENUM);
  const bool tracking = v.color_material[0] != 0;
  const GLenum cm_face = v.color_material_face[0], cm_mode = v.color_material_parameter[0];
  // Whether glMaterial changes `attribute` of side `side` (0 front, 1 back): the face
  // names it, and GL_COLOR_MATERIAL does not own it.
  const auto changes = [&](GLenum attribute, unsigned side) {
    if (face == (side ? GL_FRONT : GL_BACK)) return false;
    if (!tracking || !mode_selects(cm_mode, attribute)) return true;
    return cm_face == (side ? GL_FRONT : GL_BACK);
  };
  const auto color = [&](GLenum attribute) {
    for (unsigned side = 0; side < 2; ++side) {
      if (!changes(attribute, side)) continue;
      switch (attribute) {
        case GL_AMBIENT: set_material_ambient(side, p[0], p[1], p[2], p[3]); break;
        case GL_DIFFUSE: set_material_diffuse(side, p[0], p[1], p[2], p[3]); break;
        case GL_SPECULAR: set_material_specular(side, p[0], p[1], p[2], p[3]); break;
        default: set_material_emission(side, p[0], p[1], p[2], p[3]); break;
      }
    }
  };
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
      color(pname);
      return;
    case GL_AMBIENT_AND_DIFFUSE:
      color(GL_AMBIENT);
      color(GL_DIFFUSE);
      return;
    case GL_SHININESS:
      if (p[0] < 0 || p[0] > limits_.max_shininess) return error(GL_INVALID_VALUE);
      for (unsigned side = 0; side < 2; ++side)
        if (changes(GL_SHININESS, side)) set_material_shininess(side, p[0]);
      return;
    case GL_COLOR_INDEXES:
      for (unsigned side = 0; side < 2; ++side)
        if (changes(GL_COLOR_INDEXES, side)) set_material_color_indexes(side, p[0], p[1], p[2]);
      return;
    default:
      return error(GL_INVALID_ENUM);
  }
}

void Context::color_material_follow() {
  if (!v.color_material[0]) return;
  const GLfloat* c = v.current_color;
  const GLenum face = v.color_material_face[0], mode = v.color_material_parameter[0];
  for (unsigned side = 0; side < 2; ++side) {
    if (face == (side ? GL_FRONT : GL_BACK)) continue;
    if (mode_selects(mode, GL_AMBIENT)) set_material_ambient(side, c[0], c[1], c[2], c[3]);
    if (mode_selects(mode, GL_DIFFUSE)) set_material_diffuse(side, c[0], c[1], c[2], c[3]);
    if (mode == GL_SPECULAR) set_material_specular(side, c[0], c[1], c[2], c[3]);
    if (mode == GL_EMISSION) set_material_emission(side, c[0], c[1], c[2], c[3]);
  }
}

namespace {
template <typename T, typename Convert>
bool read_material(const Values& v, GLenum face, GLenum pname, T* out, Convert convert) {
  const int found = field_for_material_pname(pname);
  if (found < 0) return false;
  const FieldInfo& f = kFields[found];
  const unsigned side = face == GL_BACK ? 1 : 0;
  const GLfloat* data =
      reinterpret_cast<const GLfloat*>(reinterpret_cast<const uint8_t*>(&v) + f.offset + side * f.unit_stride);
  for (int i = 0; i < f.count; ++i) out[i] = convert(f, data[i]);
  return true;
}
}  // namespace

bool Context::get_materialfv(GLenum face, GLenum pname, GLfloat* out) const {
  if (field_for_material_pname(pname) < 0) return false;
  if (face != GL_FRONT && face != GL_BACK) {
    error(GL_INVALID_ENUM);
    return true;
  }
  return read_material(v, face, pname, out, [](const FieldInfo&, GLfloat x) { return x; });
}

bool Context::get_materialiv(GLenum face, GLenum pname, GLint* out) const {
  if (field_for_material_pname(pname) < 0) return false;
  if (face != GL_FRONT && face != GL_BACK) {
    error(GL_INVALID_ENUM);
    return true;
  }
  // Mesa: FLOAT_TO_INT for colors, lroundf for shininess and color indexes.
  return read_material(v, face, pname, out, [](const FieldInfo& f, GLfloat x) -> GLint {
    if (f.normalized) {
      const double y = 2147483647.0 * double(x);
      return y > -2147483649.0 && y < 2147483648.0 ? GLint(y) : GLint(-2147483647 - 1);
    }
    return iround(x);
  });
}

}  // namespace gls::state
