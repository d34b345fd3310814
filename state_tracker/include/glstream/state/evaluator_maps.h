// The evaluator maps (glMap1{f,d}, glMap2{f,d}; glGetMap{f,d,i}v and glGetnMap*v of
// GL_COEFF, GL_ORDER, GL_DOMAIN), as Mesa 22.3's eval.c stores them: per target its
// order(s), domain and control points copied to floats, k components each, packed
// (evaluator_maps.cpp). Object-like: Diff/Switch leave them to the stream, and Mesa's
// glPopAttrib(GL_EVAL_BIT) restores the enables and grids, not the maps.
#pragma once
#include <array>
#include <vector>

#include "glstream/gl_api.h"

namespace gls::state {

// Mesa's MAX_EVAL_ORDER (Limits::max_eval_order is the server's GL_MAX_EVAL_ORDER).
constexpr int kMaxEvalOrder = 30;
// GL_MAP1_COLOR_4 .. GL_MAP1_VERTEX_4 (0x0D90-0x0D98), then GL_MAP2_* (0x0DB0-0x0DB8).
constexpr int kEvaluatorTargets = 9;

struct EvaluatorMap {
  GLint uorder = 1, vorder = 1;  // vorder: 1 for a MAP1 target
  GLfloat u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  std::vector<GLfloat> points;  // uorder * vorder * components floats
};

// Components of one control point of `target` (a MAP1 or MAP2 target); 0 for another enum.
int evaluator_components(GLenum target);
// Mesa's initial maps (context.c's init_1d_map / init_2d_map): order 1, domain [0, 1].
std::array<EvaluatorMap, 2 * kEvaluatorTargets> initial_evaluator_maps();

}  // namespace gls::state
