// Per-unit state beyond the random oracle: Diff sends one broadcast call where every
// draw buffer/viewport takes the same value, transform feedback objects keep their own
// indexed bindings, a binding call's side effect on the generic binding is undone, and
// matrix stacks are rebuilt only when their lower levels change. Each case is checked
// against a real Mesa context reading as the tracker.
#include <gtest/gtest.h>

#include "state_oracle.h"

namespace gls::state::test {
namespace {

class IndexedState : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
    gl = &real.mesa->gl();
  }
  // Diff from the mirror into the real context; the real context must then read as t.
  EmitStats sync() {
    const EmitStats stats = diff(mirror, t, gl, 0);
    EXPECT_EQ(gl->glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(compare_state(*gl, t), "");
    return stats;
  }
  RealGl real;
  const GlsDispatch* gl = nullptr;
  Context t = fresh_context(), mirror = fresh_context();
};

TEST_F(IndexedState, OneCallSetsEveryDrawBufferAndViewportWhenTheyAgree) {
  t.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);  // 8 draw buffers
  t.glViewport(1, 2, 30, 40);                           // 16 viewports
  t.glEnable(GL_SCISSOR_TEST);
  EXPECT_EQ(sync().calls, 3u);
  // Seven buffers agree, one differs: the broadcast of the common value, one fix-up.
  t.glBlendFunc(GL_ONE, GL_ONE);
  t.glBlendFunci(5, GL_ZERO, GL_SRC_COLOR);
  EXPECT_EQ(sync().calls, 2u);
  // A fractional viewport has no glViewport form: per viewport.
  t.glViewportIndexedf(3, 0.5f, 0, 10, 10);
  EXPECT_EQ(sync().calls, 1u);
  GLfloat vp[4];
  ASSERT_TRUE(t.get_floati_v(GL_VIEWPORT, 3, vp));
  EXPECT_EQ(vp[0], 0.5f);
}

TEST_F(IndexedState, TransformFeedbackObjectsKeepTheirIndexedBindings) {
  const GLuint buffer = real.pools.at("buffer").at(0)[0];
  const GLuint object = real.pools.at("transform_feedback").at(0)[0];
  t.glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 1, buffer, 16, 32);
  sync();
  t.glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, object);  // a fresh object: nothing bound
  GLint bound = -1;
  ASSERT_TRUE(t.get_integeri_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 1, &bound));
  EXPECT_EQ(bound, 0);
  // The generic binding is context state: glBindBufferRange set it.
  t.get_integerv(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, &bound);
  EXPECT_EQ(GLuint(bound), buffer);
  sync();
  t.glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 2, buffer);
  t.glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);  // back: index 1 as set before
  GLint64 start = -1;
  ASSERT_TRUE(t.get_integer64i_v(GL_TRANSFORM_FEEDBACK_BUFFER_START, 1, &start));
  EXPECT_EQ(start, 16);
  sync();
  t.glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, object);  // its index 2 again
  sync();
  ASSERT_TRUE(t.get_integeri_v(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING, 2, &bound));
  EXPECT_EQ(GLuint(bound), buffer);
  t.glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
  sync();
}

TEST_F(IndexedState, AnIndexedBindingCallDoesNotLeaveTheGenericBindingBehind) {
  const auto& buffers = real.pools.at("buffer").at(0);
  t.glBindBufferBase(GL_UNIFORM_BUFFER, 7, buffers[0]);
  t.glBindBuffer(GL_UNIFORM_BUFFER, buffers[1]);  // generic differs from index 7
  sync();
  GLint generic = 0;
  gl->glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &generic);
  EXPECT_EQ(GLuint(generic), buffers[1]);
}

TEST_F(IndexedState, MatrixStacksAreRebuiltOnlyWhenTheirLowerLevelsChange) {
  t.glMatrixMode(GL_PROJECTION);
  t.glOrtho(-1, 1, -1, 1, -1, 1);
  t.glMatrixMode(GL_MODELVIEW);
  for (int i = 0; i < 3; ++i) {
    t.glTranslatef(1, 2, 3);
    t.glPushMatrix();
  }
  t.glActiveTexture(GL_TEXTURE2);
  t.glMatrixMode(GL_TEXTURE);
  t.glScalef(2, 2, 2);
  t.glActiveTexture(GL_TEXTURE0);
  sync();
  // The top only: one item (load the top), plus restoring the matrix mode.
  t.glMatrixMode(GL_MODELVIEW);
  t.glRotatef(30, 0, 1, 0);
  EXPECT_EQ(sync().calls, 2u);
  GLint depth = 0;
  gl->glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 4);
  // Lower levels: popped, then pushed again from the tracked levels.
  t.glPopMatrix();
  t.glPopMatrix();
  t.glScalef(3, 3, 3);
  t.glPushMatrix();
  sync();
  // A full resend assumes stacks at depth 1, as a fresh destination has them.
  RealGl fresh;
  std::string error;
  ASSERT_TRUE(open_real_gl(fresh, 1, error)) << error;
  emit_full(t, &fresh.mesa->gl());
  EXPECT_EQ(fresh.mesa->gl().glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(compare_state(fresh.mesa->gl(), t), "");
  ASSERT_TRUE(real.mesa->make_current(real.contexts[0]));
}

TEST_F(IndexedState, LocalIndexedQueriesAndIndexErrors) {
  GlsDispatch local{};
  install_local_queries(&local);
  current_tracking() = {&t, nullptr};
  t.glEnablei(GL_BLEND, 3);
  EXPECT_EQ(local.glIsEnabledi(GL_BLEND, 3), GL_TRUE);
  EXPECT_EQ(local.glIsEnabledi(GL_BLEND, 2), GL_FALSE);
  EXPECT_EQ(local.glIsEnabled(GL_BLEND), GL_FALSE);  // index 0
  EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR));
  GLint v[4] = {7, 7, 7, 7};
  local.glGetIntegeri_v(GL_BLEND_SRC_RGB, 8, v);  // past GL_MAX_DRAW_BUFFERS
  EXPECT_EQ(t.get_error(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(v[0], 7);
  local.glGetIntegeri_v(GL_SCISSOR_TEST, 0, v);  // glIsEnabledi only, as in Mesa
  EXPECT_EQ(t.get_error(), GLenum(GL_INVALID_ENUM));
  current_tracking() = {};
}

}  // namespace
}  // namespace gls::state::test
