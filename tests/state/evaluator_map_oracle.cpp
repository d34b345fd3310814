// The evaluator maps in the random differential (evaluator_maps.cpp): random_call mixes
// a glMap1{f,d} or glMap2{f,d} in now and then (every target and a few invalid ones,
// orders around 1 and GL_MAX_EVAL_ORDER, strides around the components, equal domain
// ends, points that round at .5 for glGetMapiv); after each sequence compare_evaluator_maps
// reads every target's GL_COEFF, GL_ORDER and GL_DOMAIN (and an invalid query) through
// glGetMap{f,i,d}v from both sides (glGetnMap*v are forwarded: OSMesa's context refuses
// them); reset_evaluator_maps gives Mesa's maps their initial values again.
#include "state_oracle.h"

namespace gls::state::test {
namespace {

constexpr GLenum kMap1Targets[] = {GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
                                   GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4,
                                   GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4};
constexpr GLenum kMap2Targets[] = {GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1,
                                   GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4,
                                   GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4};

GLenum random_target(RandomArgs& r, bool two_d) {
  if (r.below(10) == 0) return r.enum_of({GL_MAP1_COLOR_4, GL_MAP2_VERTEX_4, GL_MAP1_GRID_DOMAIN});
  if (r.below(8) == 0) two_d = !two_d;  // the other dimension's target (GL_INVALID_ENUM)
  return two_d ? kMap2Targets[r.below(9)] : kMap1Targets[r.below(9)];
}

GLint random_order(RandomArgs& r) {
  static const GLint kEdges[] = {-1, 0, 1, 29, 30, 31, 40};
  return r.below(6) == 0 ? kEdges[r.below(int(std::size(kEdges)))] : GLint(r.integer(1, 6));
}

// Never negative: Mesa's display lists copy the points before any check.
GLint random_stride(RandomArgs& r, int k, GLint packed) {
  switch (r.below(8)) {
    case 0: return std::max(k - 1, 0);
    case 1: return GLint(r.integer(0, 12));
    case 2: case 3: return packed + GLint(r.integer(0, 3));
    default: return packed;
  }
}

// Domain ends: equal now and then (GL_INVALID_VALUE), halves that round either way.
double random_end(RandomArgs& r) {
  if (r.below(3) == 0) return double(r.integer(-4, 4)) + 0.5;
  return r.real(-3, 3);
}

template <class T>
std::vector<T> random_points(RandomArgs& r, size_t n) {
  std::vector<T> points(n);
  for (auto& p : points) p = T(r.below(4) == 0 ? double(r.integer(-6, 6)) + 0.5 : r.real(-4, 4));
  return points;
}

}  // namespace

void random_evaluator_map_call(RandomArgs& r, const GlsDispatch* table) {
  const bool two_d = r.below(2) == 1, doubles = r.below(2) == 1;
  const GLenum target = random_target(r, two_d);
  const int k = std::max(evaluator_components(target), 1);
  const GLint uorder = random_order(r), vorder = two_d ? random_order(r) : 1;
  const GLint vstride = two_d ? random_stride(r, k, k) : k;
  const GLint ustride = random_stride(r, k, two_d ? std::max(vorder, 1) * vstride : k);
  const double u1 = random_end(r), u2 = r.below(10) == 0 ? u1 : random_end(r);
  const double v1 = random_end(r), v2 = r.below(10) == 0 ? v1 : random_end(r);
  // Every point any order and stride above may read (a list copies before it checks).
  const size_t n = size_t(std::max(uorder, 1)) * size_t(std::max(ustride, 1)) +
                   size_t(std::max(vorder, 1)) * size_t(std::max(vstride, 1)) + 8;
  if (!two_d && !doubles) {
    const auto points = random_points<GLfloat>(r, n);
    r.log("glMap1f", {r.show(target), r.show(u1), r.show(u2), r.show(ustride), r.show(uorder), r.show(points[0]) + "..."});
    table->glMap1f(target, GLfloat(u1), GLfloat(u2), ustride, uorder, points.data());
  } else if (!two_d) {
    const auto points = random_points<GLdouble>(r, n);
    r.log("glMap1d", {r.show(target), r.show(u1), r.show(u2), r.show(ustride), r.show(uorder), r.show(points[0]) + "..."});
    table->glMap1d(target, u1, u2, ustride, uorder, points.data());
  } else if (!doubles) {
    const auto points = random_points<GLfloat>(r, n);
    r.log("glMap2f", {r.show(target), r.show(u1), r.show(u2), r.show(ustride), r.show(uorder), r.show(v1), r.show(v2),
                      r.show(vstride), r.show(vorder), r.show(points[0]) + "..."});
    table->glMap2f(target, GLfloat(u1), GLfloat(u2), ustride, uorder, GLfloat(v1), GLfloat(v2), vstride, vorder,
                   points.data());
  } else {
    const auto points = random_points<GLdouble>(r, n);
    r.log("glMap2d", {r.show(target), r.show(u1), r.show(u2), r.show(ustride), r.show(uorder), r.show(v1), r.show(v2),
                      r.show(vstride), r.show(vorder), r.show(points[0]) + "..."});
    table->glMap2d(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points.data());
  }
}

std::string compare_evaluator_maps(const GlsDispatch& gl, const Context& t) {
  std::string out;
  std::vector<GLenum> targets(std::begin(kMap1Targets), std::end(kMap1Targets));
  targets.insert(targets.end(), std::begin(kMap2Targets), std::end(kMap2Targets));
  targets.push_back(GL_MAP1_GRID_DOMAIN);  // no map: GL_INVALID_ENUM
  for (GLenum target : targets) {
    // The answer's size from the tracker (GL_COEFF: its order(s) times the components),
    // a few elements more to see that nothing is written past it.
    GLint order[2] = {1, 1};
    t.get_mapiv(target, GL_ORDER, order);
    t.get_error();
    const bool two_d = target >= GL_MAP2_COLOR_4;
    const size_t coeff = size_t(order[0]) * size_t(two_d ? order[1] : 1) * size_t(evaluator_components(target));
    for (GLenum query : {GLenum(GL_COEFF), GLenum(GL_ORDER), GLenum(GL_DOMAIN), GLenum(GL_POINT)}) {
      const size_t n = (query == GL_COEFF ? coeff : 4) + 4;
      const std::string what = std::string(gls_enum_name(target, nullptr)) + ", " + gls_enum_name(query, nullptr);
      const auto compare_form = [&](const std::string& form, auto unwritten, auto real, auto mine) {
        using T = decltype(unwritten);
        std::vector<T> a(n, unwritten), b(n, unwritten);
        real(a.data());
        mine(b.data());
        const GLenum real_error = gl.glGetError(), mine_error = t.get_error();
        for (size_t i = 0; i < n; ++i)
          if (a[i] != b[i] && !(std::isnan(double(a[i])) && std::isnan(double(b[i])))) {
            out += form + "(" + what + ")[" + std::to_string(i) + "]: mesa " + std::to_string(a[i]) + " tracker " +
                   std::to_string(b[i]) + "\n";
            break;
          }
        if (real_error != mine_error)
          out += form + "(" + what + "): mesa raised " + std::to_string(real_error) + ", tracker " +
                 std::to_string(mine_error) + "\n";
      };
      compare_form("glGetMapfv", GLfloat(-7), [&](GLfloat* v) { gl.glGetMapfv(target, query, v); },
                   [&](GLfloat* v) { t.get_mapfv(target, query, v); });
      if (query == GL_POINT) continue;  // (an invalid query: one form is enough)
      compare_form("glGetMapiv", GLint(-7), [&](GLint* v) { gl.glGetMapiv(target, query, v); },
                   [&](GLint* v) { t.get_mapiv(target, query, v); });
      compare_form("glGetMapdv", GLdouble(-7), [&](GLdouble* v) { gl.glGetMapdv(target, query, v); },
                   [&](GLdouble* v) { t.get_mapdv(target, query, v); });
    }
    if (out.size() > 2000) break;
  }
  return out;
}

void reset_evaluator_maps(const GlsDispatch& gl) {
  // (Texture unit 0 is active: glMap* refuses any other.)
  const Context fresh = fresh_context();
  for (const GLenum* list : {kMap1Targets, kMap2Targets})
    for (int i = 0; i < kEvaluatorTargets; ++i) {
      const GLenum target = list[i];
      const int k = evaluator_components(target);
      std::vector<GLfloat> initial(static_cast<size_t>(k));
      fresh.get_mapfv(target, GL_COEFF, initial.data());
      if (target < GL_MAP2_COLOR_4) gl.glMap1f(target, 0, 1, k, 1, initial.data());
      else gl.glMap2f(target, 0, 1, k, 1, 0, 1, k, 1, initial.data());
    }
}

}  // namespace gls::state::test
