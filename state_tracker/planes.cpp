// Planes given in object coordinates and kept in eye coordinates (user clip planes,
// texgen eye planes): transformed by the inverse of the modelview when set, as Mesa
// does; and texture coordinate generation (glTexGen, glGetTexGen).
#include <cmath>
#include <cstring>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

// The inverse of a column-major 4x4 matrix by Gauss-Jordan elimination with partial
// pivoting, in double (Mesa inverts in float by matrix type; both agree within float
// rounding for well-conditioned matrices). False if singular.
bool invert(const GLfloat* m, double* inv) {
  double a[4][8];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      a[r][c] = m[r + 4 * c];
      a[r][c + 4] = r == c ? 1.0 : 0.0;
    }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    if (a[pivot][c] == 0.0) return false;
    if (pivot != c)
      for (int k = 0; k < 8; ++k) std::swap(a[c][k], a[pivot][k]);
    const double scale = 1.0 / a[c][c];
    for (int k = 0; k < 8; ++k) a[c][k] *= scale;
    for (int r = 0; r < 4; ++r) {
      if (r == c || a[r][c] == 0.0) continue;
      const double f = a[r][c];
      for (int k = 0; k < 8; ++k) a[r][k] -= f * a[c][k];
    }
  }
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) inv[r + 4 * c] = a[r][c + 4];
  return true;
}

}  // namespace

void Context::to_eye_plane(const GLfloat* p, GLfloat* out) const {
  double inv[16];
  if (!invert(v.modelview_top, inv)) {
    for (int i = 0; i < 16; ++i) inv[i] = kIdentityMatrix[i];
  }
  // Row vector times matrix: out[j] = sum_i p[i] * inv(i, j).
  for (int j = 0; j < 4; ++j)
    out[j] = GLfloat(p[0] * inv[0 + 4 * j] + p[1] * inv[1 + 4 * j] + p[2] * inv[2 + 4 * j] + p[3] * inv[3 + 4 * j]);
}

void Context::clip_plane(GLenum plane, const GLdouble* equation) {
  const GLuint p = plane - GL_CLIP_PLANE0;
  if (plane < GL_CLIP_PLANE0 || p >= GLuint(limits_.max_clip_planes)) return error(GL_INVALID_ENUM);
  const GLfloat object[4] = {GLfloat(equation[0]), GLfloat(equation[1]), GLfloat(equation[2]), GLfloat(equation[3])};
  GLfloat eye[4];
  to_eye_plane(object, eye);
  set_clip_plane(p, eye[0], eye[1], eye[2], eye[3]);
}

bool Context::get_clip_plane(GLenum plane, GLdouble* equation) const {
  const GLuint p = plane - GL_CLIP_PLANE0;
  if (plane < GL_CLIP_PLANE0 || p >= unit_limit(kUnits_clip_plane)) return false;
  for (int i = 0; i < 4; ++i) equation[i] = v.clip_plane[p][i];
  return true;
}

void Context::tex_gen(GLenum coord, GLenum pname, const GLfloat* p) {
  const unsigned unit = active_unit();
  if (unit >= unit_limit(kUnits_texture_coord)) return error(GL_INVALID_OPERATION);
  if (coord < GL_S || coord > GL_Q) return error(GL_INVALID_ENUM);
  const unsigned c = coord - GL_S;
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLenum mode = GLenum(to_int(p[0]));
      using ModeSetter = void (Context::*)(unsigned, GLenum);
      static constexpr ModeSetter kModes[4] = {&Context::set_tex_gen_mode_s, &Context::set_tex_gen_mode_t,
                                              &Context::set_tex_gen_mode_r, &Context::set_tex_gen_mode_q};
      const GLenum* modes[4] = {v.tex_gen_mode_s[unit], v.tex_gen_mode_t[unit], v.tex_gen_mode_r[unit],
                                v.tex_gen_mode_q[unit]};
      if (*modes[c] == mode) return;  // Mesa: before the checks
      bool legal = mode == GL_OBJECT_LINEAR || mode == GL_EYE_LINEAR;
      if (mode == GL_SPHERE_MAP) legal = coord == GL_S || coord == GL_T;
      if (mode == GL_NORMAL_MAP || mode == GL_REFLECTION_MAP) legal = coord != GL_Q;
      if (!legal) return error(GL_INVALID_ENUM);
      (this->*kModes[c])(unit, mode);
      return;
    }
    case GL_OBJECT_PLANE: {
      using PlaneSetter = void (Context::*)(unsigned, GLfloat, GLfloat, GLfloat, GLfloat);
      static constexpr PlaneSetter kPlanes[4] = {&Context::set_object_plane_s, &Context::set_object_plane_t,
                                                &Context::set_object_plane_r, &Context::set_object_plane_q};
      (this->*kPlanes[c])(unit, p[0], p[1], p[2], p[3]);
      return;
    }
    case GL_EYE_PLANE: {
      using PlaneSetter = void (Context::*)(unsigned, GLfloat, GLfloat, GLfloat, GLfloat);
      static constexpr PlaneSetter kPlanes[4] = {&Context::set_eye_plane_s, &Context::set_eye_plane_t,
                                                &Context::set_eye_plane_r, &Context::set_eye_plane_q};
      GLfloat eye[4];
      to_eye_plane(p, eye);
      (this->*kPlanes[c])(unit, eye[0], eye[1], eye[2], eye[3]);
      return;
    }
    default: return error(GL_INVALID_ENUM);
  }
}

const FieldInfo* Context::tex_gen_field(GLenum coord, GLenum pname, const uint8_t** data) const {
  static constexpr uint16_t kTable[3][4] = {
      {kField_tex_gen_mode_s, kField_tex_gen_mode_t, kField_tex_gen_mode_r, kField_tex_gen_mode_q},
      {kField_object_plane_s, kField_object_plane_t, kField_object_plane_r, kField_object_plane_q},
      {kField_eye_plane_s, kField_eye_plane_t, kField_eye_plane_r, kField_eye_plane_q}};
  const int row = pname == GL_TEXTURE_GEN_MODE ? 0 : pname == GL_OBJECT_PLANE ? 1 : pname == GL_EYE_PLANE ? 2 : -1;
  if (row < 0) return nullptr;
  const FieldInfo& any = kFields[kTable[row][0]];
  *data = nullptr;
  const unsigned unit = active_unit();
  if (unit >= unit_limit(kUnits_texture_coord)) {
    error(GL_INVALID_OPERATION);
    return &any;
  }
  if (coord < GL_S || coord > GL_Q) {
    error(GL_INVALID_ENUM);
    return &any;
  }
  const FieldInfo& f = kFields[kTable[row][coord - GL_S]];
  *data = reinterpret_cast<const uint8_t*>(&v) + f.offset + size_t(unit) * f.unit_stride;
  return &f;
}

namespace {
template <typename T, typename Convert>
bool read_tex_gen(const FieldInfo* f, const uint8_t* data, T* out, Convert convert) {
  if (!f) return false;
  if (!data) return true;
  for (int i = 0; i < f->count; ++i) {
    if (f->type == Type::Enum) {
      GLenum e;
      std::memcpy(&e, data, 4);
      out[i] = T(e);
    } else {
      GLfloat x;
      std::memcpy(&x, data + 4 * i, 4);
      out[i] = convert(x);
    }
  }
  return true;
}
}  // namespace

bool Context::get_tex_genfv(GLenum coord, GLenum pname, GLfloat* out) const {
  const uint8_t* data;
  const FieldInfo* f = tex_gen_field(coord, pname, &data);  // sets data first
  return read_tex_gen(f, data, out, [](GLfloat x) { return x; });
}

bool Context::get_tex_geniv(GLenum coord, GLenum pname, GLint* out) const {
  const uint8_t* data;
  const FieldInfo* f = tex_gen_field(coord, pname, &data);  // sets data first
  return read_tex_gen(f, data, out, [](GLfloat x) { return to_int(x); });
}

bool Context::get_tex_gendv(GLenum coord, GLenum pname, GLdouble* out) const {
  const uint8_t* data;
  const FieldInfo* f = tex_gen_field(coord, pname, &data);  // sets data first
  return read_tex_gen(f, data, out, [](GLfloat x) { return GLdouble(x); });
}

}  // namespace gls::state
