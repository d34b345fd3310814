// Framebuffer and renderbuffer objects beyond the random oracle (StateDifferential
// compares names and default parameters after random binds, deletions and
// glFramebufferParameteri calls): the limits validated against, created names,
// generated names that are no objects until bound, deletion of bound objects, and the
// answers given with no child. Each step is compared with a real Mesa context driven
// through the tracking dispatch.
#include <gtest/gtest.h>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateFramebuffers : public TrackedMesaTest {
 protected:
  void expect_same(const char* step, const NamePools& pools) {
    expect_same_error_and_state(step);
    EXPECT_EQ(compare_framebuffer_objects(*gl, t, pools), "") << step;
  }
};

TEST_F(StateFramebuffers, LimitsAreMesas) {
  const Limits l;
  expect_limits_as_mesa({{GL_MAX_FRAMEBUFFER_WIDTH, l.max_framebuffer_width},
                         {GL_MAX_FRAMEBUFFER_HEIGHT, l.max_framebuffer_height},
                         {GL_MAX_FRAMEBUFFER_LAYERS, l.max_framebuffer_layers},
                         {GL_MAX_FRAMEBUFFER_SAMPLES, l.max_framebuffer_samples}});
}

TEST_F(StateFramebuffers, NamesAndDefaultParametersAsMesa) {
  GLuint generated[2] = {}, created[1] = {}, renderbuffers[2] = {}, created_rb[1] = {};
  gl->glGenFramebuffers(2, generated);  // no objects yet: the tracker need not see them
  gl->glGenRenderbuffers(2, renderbuffers);
  track->glCreateFramebuffers(1, created);
  track->glCreateRenderbuffers(1, created_rb);
  const NamePools pools = {{"framebuffer", {{0, {generated[0], generated[1], created[0], 900}}}},
                           {"renderbuffer", {{0, {renderbuffers[0], renderbuffers[1], created_rb[0], 901}}}}};
  expect_same("generated names (no objects) and created objects", pools);
  track->glNamedFramebufferParameteri(generated[0], GL_FRAMEBUFFER_DEFAULT_WIDTH, 64);
  expect_same("DSA on a generated name never bound: GL_INVALID_OPERATION", pools);
  track->glNamedFramebufferParameteri(created[0], GL_FRAMEBUFFER_DEFAULT_WIDTH, 64);
  track->glNamedFramebufferParameteri(created[0], GL_FRAMEBUFFER_DEFAULT_SAMPLES, 2);
  track->glNamedFramebufferParameteri(created[0], GL_FRAMEBUFFER_DEFAULT_FIXED_SAMPLE_LOCATIONS, 7);
  expect_same("default parameters of a created framebuffer", pools);
  track->glFramebufferParameteri(GL_FRAMEBUFFER, GL_FRAMEBUFFER_DEFAULT_HEIGHT, 32);
  expect_same("the default framebuffer's: GL_INVALID_OPERATION", pools);
  track->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, generated[0]);
  track->glBindFramebuffer(GL_READ_FRAMEBUFFER, 900);  // a name never generated: made too
  track->glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
  track->glFramebufferParameteri(GL_DRAW_FRAMEBUFFER, GL_FRAMEBUFFER_DEFAULT_LAYERS, 3);
  track->glFramebufferParameteri(GL_READ_FRAMEBUFFER, GL_FRAMEBUFFER_FLIP_Y_MESA, 1);
  expect_same("bound objects and their parameters", pools);
  track->glFramebufferParameteri(GL_DRAW_FRAMEBUFFER, GL_FRAMEBUFFER_DEFAULT_WIDTH, 16385);
  expect_same("a width past GL_MAX_FRAMEBUFFER_WIDTH: GL_INVALID_VALUE", pools);
  track->glDeleteFramebuffers(1, &generated[0]);
  track->glDeleteRenderbuffers(2, renderbuffers);
  expect_same("bound objects deleted: the bindings revert to 0", pools);
  track->glDeleteFramebuffers(-1, generated);
  expect_same("glDeleteFramebuffers(-1)", pools);
  // With no child, every compared query is the tracker's.
  current_tracking() = {&t, nullptr};
  GLint width = -1;
  GLboolean is = GL_FALSE;
  EXPECT_TRUE(t.get_named_framebuffer_parameteriv(created[0], GL_FRAMEBUFFER_DEFAULT_WIDTH, &width));
  EXPECT_EQ(width, 64);
  EXPECT_TRUE(t.is_framebuffer(900, &is));
  EXPECT_EQ(is, GL_TRUE);
  EXPECT_TRUE(t.is_renderbuffer(created_rb[0], &is));
  EXPECT_EQ(is, GL_TRUE);
  EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace gls::state::test
