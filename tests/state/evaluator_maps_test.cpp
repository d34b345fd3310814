// The evaluator maps against Mesa step by step (beyond the random differential,
// evaluator_map_oracle.cpp): the initial maps, every target at the order limits, the
// order of Mesa's checks, double points, glGetMapiv's rounding, display lists and
// GL_EVAL_BIT. Each step compares every map through every query form
// (compare_evaluator_maps) and the last call's error.
#include <cmath>
#include <limits>
#include <vector>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateEvaluatorMaps : public TrackedMesaTest {
 protected:
  void expect_same(const std::string& step) {
    EXPECT_EQ(gl->glGetError(), t.get_error()) << step;
    EXPECT_EQ(compare_evaluator_maps(*gl, t), "") << step;
  }
  // Points 0.25, 1.25, 2.25, ... (distinct, exact in float).
  static std::vector<GLfloat> points(size_t n, float offset = 0.25f) {
    std::vector<GLfloat> p(n);
    for (size_t i = 0; i < n; ++i) p[i] = GLfloat(i) + offset;
    return p;
  }
};

TEST_F(StateEvaluatorMaps, InitialMapsAndLimitAreMesas) {
  expect_limits_as_mesa({{GL_MAX_EVAL_ORDER, t.limits().max_eval_order}});
  expect_same("a fresh context");
}

TEST_F(StateEvaluatorMaps, EveryTargetAtEveryOrderAndStride) {
  const int max = t.limits().max_eval_order;
  for (GLenum target = GL_MAP1_COLOR_4; target <= GL_MAP1_VERTEX_4; ++target) {
    const int k = evaluator_components(target);
    for (GLint order : {1, 2, 7, max, max + 1}) {
      for (GLint stride : {k, k + 3}) {
        const auto p = points(size_t(order) * size_t(stride) + 8);
        track->glMap1f(target, -1.5f, 2.0f, stride, order, p.data());
        expect_same(std::string("glMap1f ") + gls_enum_name(target, nullptr) + " order " + std::to_string(order) +
                    " stride " + std::to_string(stride));
      }
    }
  }
  for (GLenum target = GL_MAP2_COLOR_4; target <= GL_MAP2_VERTEX_4; ++target) {
    const int k = evaluator_components(target);
    for (auto [uorder, vorder] : {std::pair{1, 1}, {2, 3}, {max, 2}, {3, max}, {max + 1, 1}, {1, max + 1}}) {
      // Packed (ustride = vorder * k), and u-major with gaps both ways.
      for (auto [ustride, vstride] : {std::pair{vorder * k, k}, {k + 1, uorder * (k + 1) + 2}}) {
        const auto p = points(size_t(uorder) * size_t(ustride) + size_t(vorder) * size_t(vstride) + 8);
        track->glMap2f(target, 0.5f, -0.5f, ustride, uorder, 2.0f, 3.0f, vstride, vorder, p.data());
        expect_same(std::string("glMap2f ") + gls_enum_name(target, nullptr) + " orders " + std::to_string(uorder) +
                    "x" + std::to_string(vorder) + " strides " + std::to_string(ustride) + "," + std::to_string(vstride));
      }
    }
  }
}

TEST_F(StateEvaluatorMaps, ErrorsInMesasOrder) {
  const auto p = points(64);
  // The domain first, then the order, the points (glMap1), the target, the stride.
  track->glMap1f(GL_RED, 1, 1, 0, 0, nullptr);
  expect_same("glMap1f: every argument wrong");
  track->glMap1f(GL_RED, 0, 1, 0, 0, nullptr);
  expect_same("glMap1f: order 0, null points, bad target");
  track->glMap1f(GL_RED, 0, 1, 0, 1, nullptr);
  expect_same("glMap1f: null points, bad target");
  track->glMap1f(GL_RED, 0, 1, 0, 1, p.data());
  expect_same("glMap1f: bad target, stride 0");
  track->glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 1, p.data());
  expect_same("glMap1f: stride below the components");
  track->glMap1f(GL_MAP2_VERTEX_3, 0, 1, 2, 1, p.data());
  expect_same("glMap1f: a MAP2 target with a short stride");
  track->glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 1, p.data());
  expect_same("glMap1f: a MAP2 target");
  track->glMap2f(GL_MAP2_NORMAL, 0, 1, 3, 1, 2, 2, 3, 0, p.data());
  expect_same("glMap2f: v1 == v2, vorder 0");
  track->glMap2f(GL_MAP2_NORMAL, 0, 1, 3, 1, 0, 1, 2, 0, p.data());
  expect_same("glMap2f: vorder 0, vstride short");
  track->glMap2f(GL_MAP1_NORMAL, 0, 1, 3, 1, 0, 1, 2, 1, p.data());
  expect_same("glMap2f: a MAP1 target, vstride short");
  track->glMap2f(GL_MAP1_NORMAL, 0, 1, 3, 1, 0, 1, 3, 1, p.data());
  expect_same("glMap2f: a MAP1 target");
  // A texture unit other than 0: GL_INVALID_OPERATION after the other checks.
  track->glActiveTexture(GL_TEXTURE1);
  track->glMap1f(GL_MAP1_INDEX, 0, 1, 1, 2, p.data());
  expect_same("glMap1f on texture unit 1");
  track->glMap2f(GL_MAP1_INDEX, 0, 1, 1, 2, 0, 1, 1, 2, p.data());
  expect_same("glMap2f of a MAP1 target on texture unit 1");
  track->glActiveTexture(GL_TEXTURE0);
  // glMap2 does not check its points: a map without control points.
  track->glMap2f(GL_MAP2_INDEX, 0, 1, 1, 2, 0, 1, 2, 2, nullptr);
  expect_same("glMap2f with null points");
  track->glMap2d(GL_MAP2_VERTEX_4, 0, 1, 4, 2, 0, 1, 8, 2, nullptr);
  expect_same("glMap2d with null points");
  // The double forms compare the domain as floats.
  track->glMap1d(GL_MAP1_INDEX, 1.0, 1.0 + 1e-12, 1, 1, std::vector<GLdouble>{2.0}.data());
  expect_same("glMap1d with ends equal as floats");
}

TEST_F(StateEvaluatorMaps, DoublesAndIntegerRounding) {
  // Double points stored as floats; glGetMapiv rounds halves away from zero (lroundf),
  // keeps the low 32 bits of large values, and NaN's.
  const std::vector<GLdouble> d = {0.1, -0.5, 0.5, 1.5, 2.5, -2.5, 0.49999997, 1e-40, 3e9, -3e9, 1e20,
                                   std::numeric_limits<double>::quiet_NaN()};
  track->glMap1d(GL_MAP1_TEXTURE_COORD_4, 0.1, 2.5, 4, 3, d.data());
  expect_same("glMap1d of values between floats");
  track->glMap2d(GL_MAP2_TEXTURE_COORD_2, -0.5, 1e-3, 2, 2, 1.0 / 3, 7.5, 4, 3, d.data());
  expect_same("glMap2d, u-major strides");
  std::vector<GLfloat> f = {-1.5f, 0.5f, -0.49999997f, 2147483648.0f, -2147483648.0f, 4294967296.0f,
                            std::numeric_limits<float>::infinity()};
  track->glMap1f(GL_MAP1_TEXTURE_COORD_1, -2.5f, 1e10f, 1, GLint(f.size()), f.data());
  expect_same("glMap1f of halves and values past GLint");
}

TEST_F(StateEvaluatorMaps, ListsCompileTheMapsAsMesa) {
  const auto p = points(64, 0.75f);
  track->glNewList(1, GL_COMPILE);
  track->glMap1f(GL_MAP1_VERTEX_4, 0, 2, 6, 3, p.data());       // a stride past the components
  track->glMap2d(GL_MAP2_NORMAL, 0, 1, 3, 2, 0, 1, 6, 2,         // v-major
                 std::vector<GLdouble>(p.begin(), p.end()).data());
  track->glMap1f(GL_MAP1_INDEX, 0, 1, 1, 31, p.data());          // an order past the limit
  track->glEndList();
  EXPECT_FALSE(t.take_lost_list());
  expect_same("the maps compiled, not executed");
  track->glCallList(1);
  expect_same("glCallList");
  track->glNewList(2, GL_COMPILE_AND_EXECUTE);
  track->glMap2f(GL_MAP2_INDEX, 0, 1, 2, 2, 0, 1, 1, 2, p.data());
  track->glEndList();
  EXPECT_FALSE(t.take_lost_list());
  expect_same("a map compiled and executed");
  // A stride below the components is none in a list (Mesa copies with it, then replays
  // packed): the tracker loses the list.
  track->glNewList(3, GL_COMPILE);
  track->glMap1f(GL_MAP1_VERTEX_3, 0, 1, 1, 2, p.data());
  track->glEndList();
  EXPECT_TRUE(t.take_lost_list());
}

TEST_F(StateEvaluatorMaps, PopAttribRestoresNotTheMaps) {
  const auto p = points(16);
  track->glPushAttrib(GL_EVAL_BIT);
  track->glEnable(GL_MAP1_VERTEX_3);
  track->glMapGrid1f(4, 0, 2);
  track->glMap1f(GL_MAP1_VERTEX_3, 0, 2, 3, 4, p.data());
  track->glPopAttrib();
  expect_same("glPopAttrib(GL_EVAL_BIT)");
  EXPECT_EQ(compare_state(*gl, t), "");
  EXPECT_FALSE(t.take_inexact_pop());
}

}  // namespace
}  // namespace gls::state::test
