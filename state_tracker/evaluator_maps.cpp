// The evaluator maps (glMap1{f,d}, glMap2{f,d}, glGetMap{f,d,i}v, glGetnMap{f,d,i}v) as
// Mesa 22.3's eval.c checks, copies and converts them (evaluator_maps.h). The checks in
// Mesa's order: the domain (u1 == u2, compared as floats: the double forms convert
// first), the order(s) against MAX_EVAL_ORDER, glMap1's null points, the target, the
// stride(s) against the target's components, GL_INVALID_OPERATION while a texture unit
// other than 0 is active, then a target of the other dimension (GL_INVALID_ENUM). glMap2 does not check its points: a null pointer leaves
// the map without control points (GL_COEFF then writes nothing). The points are copied
// packed, as floats (a double rounded to float), and the call marks GL_EVAL_BIT as
// Mesa's FLUSH_VERTICES(ctx, 0, GL_EVAL_BIT) does.
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

bool is_map1(GLenum target) { return target >= GL_MAP1_COLOR_4 && target <= GL_MAP1_VERTEX_4; }

size_t slot_of(GLenum target) {
  return is_map1(target) ? size_t(target - GL_MAP1_COLOR_4) : size_t(kEvaluatorTargets + target - GL_MAP2_COLOR_4);
}

// Control point (i, j) of a call's array at i * ustride + j * vstride, k components.
template <class T>
std::vector<GLfloat> packed_points(const T* points, int k, GLint ustride, GLint uorder, GLint vstride, GLint vorder) {
  std::vector<GLfloat> out;
  out.reserve(size_t(uorder) * size_t(vorder) * size_t(k));
  for (GLint i = 0; i < uorder; ++i)
    for (GLint j = 0; j < vorder; ++j)
      for (int c = 0; c < k; ++c)
        out.push_back(GLfloat(points[ptrdiff_t(i) * ustride + ptrdiff_t(j) * vstride + c]));
  return out;
}

// Mesa's glGetMapiv: lroundf of the stored float, its long kept to 32 bits (glibc's
// lroundf gives LONG_MIN, low bits 0, for NaN and out of range).
GLint rounded(GLfloat f) { return GLint(uint32_t(uint64_t(std::lroundf(f)))); }

template <class T>
T converted(GLfloat f) {
  if constexpr (std::is_same_v<T, GLint>) return rounded(f);
  else return T(f);
}

}  // namespace

int evaluator_components(GLenum target) {
  switch (target) {
    case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: return 3;
    case GL_MAP1_VERTEX_4: case GL_MAP2_VERTEX_4: case GL_MAP1_COLOR_4: case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4: case GL_MAP2_TEXTURE_COORD_4: return 4;
    default: return 0;
  }
}

std::array<EvaluatorMap, 2 * kEvaluatorTargets> initial_evaluator_maps() {
  // Mesa's _mesa_init_eval: vertices (0, 0, 0, 1), texture coordinates the same, normals
  // (0, 0, 1), the index 1, colors (1, 1, 1, 1); the first k of each.
  std::array<EvaluatorMap, 2 * kEvaluatorTargets> maps;
  for (GLenum first : {GLenum(GL_MAP1_COLOR_4), GLenum(GL_MAP2_COLOR_4)})
    for (GLenum target = first; target < first + kEvaluatorTargets; ++target) {
      const GLenum kind = target - first + GL_MAP1_COLOR_4;
      std::vector<GLfloat> initial = {0, 0, 0, 1};
      if (kind == GL_MAP1_COLOR_4) initial = {1, 1, 1, 1};
      if (kind == GL_MAP1_NORMAL) initial = {0, 0, 1};
      if (kind == GL_MAP1_INDEX) initial = {1};
      initial.resize(size_t(evaluator_components(target)));
      maps[slot_of(target)].points = initial;
    }
  return maps;
}

void Context::map1(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* fpoints,
                   const GLdouble* dpoints) {
  if (u1 == u2) return error(GL_INVALID_VALUE);
  if (order < 1 || order > limits_.max_eval_order) return error(GL_INVALID_VALUE);
  if (!fpoints && !dpoints) return error(GL_INVALID_VALUE);
  const int k = evaluator_components(target);
  if (k == 0) return error(GL_INVALID_ENUM);
  if (stride < k) return error(GL_INVALID_VALUE);
  if (active_unit() != 0) return error(GL_INVALID_OPERATION);  // GL 1.2.1 spec, F.2.13
  if (!is_map1(target)) return error(GL_INVALID_ENUM);          // a MAP2 target: no 1-D map
  attrib_group_set(GL_EVAL_BIT);
  EvaluatorMap& m = evaluator_maps_[slot_of(target)];
  m.uorder = order, m.u1 = u1, m.u2 = u2;
  m.points = fpoints ? packed_points(fpoints, k, stride, order, k, 1) : packed_points(dpoints, k, stride, order, k, 1);
}

void Context::map2(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
                   GLint vstride, GLint vorder, const GLfloat* fpoints, const GLdouble* dpoints) {
  if (u1 == u2 || v1 == v2) return error(GL_INVALID_VALUE);
  if (uorder < 1 || uorder > limits_.max_eval_order || vorder < 1 || vorder > limits_.max_eval_order)
    return error(GL_INVALID_VALUE);
  const int k = evaluator_components(target);
  if (k == 0) return error(GL_INVALID_ENUM);
  if (ustride < k || vstride < k) return error(GL_INVALID_VALUE);
  if (active_unit() != 0) return error(GL_INVALID_OPERATION);
  if (is_map1(target)) return error(GL_INVALID_ENUM);
  attrib_group_set(GL_EVAL_BIT);
  EvaluatorMap& m = evaluator_maps_[slot_of(target)];
  m.uorder = uorder, m.vorder = vorder, m.u1 = u1, m.u2 = u2, m.v1 = v1, m.v2 = v2;
  if (fpoints) m.points = packed_points(fpoints, k, ustride, uorder, vstride, vorder);
  else if (dpoints) m.points = packed_points(dpoints, k, ustride, uorder, vstride, vorder);
  else m.points.clear();  // Mesa's copy of no points: none
}

// Mesa's _mesa_GetMap{f,d,i}v: the target, then the query.
template <class T>
bool Context::get_map(GLenum target, GLenum query, T* out) const {
  const int k = evaluator_components(target);
  if (k == 0) {
    error(GL_INVALID_ENUM);
    return true;
  }
  const EvaluatorMap& m = evaluator_maps_[slot_of(target)];
  const bool one_d = is_map1(target);
  switch (query) {
    case GL_COEFF:
      for (size_t i = 0; i < m.points.size(); ++i) out[i] = converted<T>(m.points[i]);
      return true;
    case GL_ORDER:
      out[0] = T(m.uorder);
      if (!one_d) out[1] = T(m.vorder);
      return true;
    case GL_DOMAIN: {
      const GLfloat domain[4] = {m.u1, m.u2, m.v1, m.v2};
      for (int i = 0; i < (one_d ? 2 : 4); ++i) out[i] = converted<T>(domain[i]);
      return true;
    }
    default: error(GL_INVALID_ENUM); return true;
  }
}

bool Context::get_mapfv(GLenum target, GLenum query, GLfloat* out) const { return get_map(target, query, out); }
bool Context::get_mapiv(GLenum target, GLenum query, GLint* out) const { return get_map(target, query, out); }
bool Context::get_mapdv(GLenum target, GLenum query, GLdouble* out) const { return get_map(target, query, out); }

}  // namespace gls::state
