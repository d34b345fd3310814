// Framebuffer and renderbuffer objects beyond the random oracle (StateDifferential
// compares names and default parameters after random binds, deletions and
// glFramebufferParameteri calls): the limits validated against, created names,
// generated names that are no objects until bound, deletion of bound objects, and the
// answers given with no child. Each step is compared with a real Mesa context driven
// through the tracking dispatch.
#include <gtest/gtest.h>

#include <cstdio>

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

// The default framebuffer's visual the oracle's tracker is given (fresh_context) is Mesa's.
TEST_F(StateFramebuffers, DefaultFramebufferVisualIsMesas) {
  GLboolean doublebuffer = GL_TRUE;
  gl->glGetBooleanv(GL_DOUBLEBUFFER, &doublebuffer);
  EXPECT_EQ(int(doublebuffer), t.limits().doublebuffer);
  expect_limits_as_mesa({{GL_MAX_COLOR_ATTACHMENTS, Limits{}.max_color_attachments}});
}

TEST_F(StateFramebuffers, DrawAndReadBuffersOfTheDefaultFramebufferAsMesa) {
  const NamePools pools = {{"framebuffer", {{0, {}}}}, {"renderbuffer", {{0, {}}}}};
  expect_same("defaults (single-buffered: GL_FRONT)", pools);
  for (GLenum buffer : {GLenum(GL_FRONT_AND_BACK), GLenum(GL_BACK), GLenum(GL_LEFT), GLenum(GL_NONE),
                        GLenum(GL_BACK_RIGHT), GLenum(GL_RIGHT), GLenum(GL_COLOR_ATTACHMENT0), GLenum(GL_AUX0),
                        GLenum(GL_COLOR_ATTACHMENT9), GLenum(0x1234), GLenum(GL_BACK_LEFT)}) {
    track->glDrawBuffer(buffer);
    expect_same(("glDrawBuffer(" + std::to_string(buffer) + ")").c_str(), pools);
    track->glReadBuffer(buffer);
    expect_same(("glReadBuffer(" + std::to_string(buffer) + ")").c_str(), pools);
  }
  const GLenum back[] = {GL_BACK}, back_none[] = {GL_BACK, GL_NONE}, front[] = {GL_FRONT},
               twice[] = {GL_FRONT_LEFT, GL_BACK_LEFT}, left_none[] = {GL_FRONT_LEFT, GL_NONE, GL_NONE};
  track->glDrawBuffers(1, back);
  expect_same("glDrawBuffers({GL_BACK}): allowed alone (4.5)", pools);
  track->glDrawBuffers(2, back_none);
  expect_same("glDrawBuffers({GL_BACK, GL_NONE}): GL_INVALID_OPERATION", pools);
  track->glDrawBuffers(1, front);
  expect_same("glDrawBuffers({GL_FRONT}): GL_INVALID_ENUM", pools);
  track->glDrawBuffers(2, twice);
  expect_same("glDrawBuffers: GL_BACK_LEFT is the front-left buffer, twice", pools);
  track->glDrawBuffers(3, left_none);
  expect_same("glDrawBuffers of three", pools);
  track->glDrawBuffers(9, left_none);
  expect_same("glDrawBuffers(9): GL_INVALID_VALUE", pools);
  track->glDrawBuffers(0, left_none);
  expect_same("glDrawBuffers(0): every draw buffer GL_NONE", pools);
  // A later make-current may give the window other buffers: left to GL until set.
  t.made_current_again();
  GLint value = 0;
  EXPECT_FALSE(t.get_integerv(GL_DRAW_BUFFER, &value));
  EXPECT_FALSE(t.get_integerv(GL_READ_BUFFER, &value));
  track->glDrawBuffer(GL_FRONT);
  EXPECT_TRUE(t.get_integerv(GL_DRAW_BUFFER, &value));
  EXPECT_FALSE(t.get_integerv(GL_READ_BUFFER, &value));
  track->glReadBuffer(GL_FRONT);
  expect_same("both set again", pools);
}

TEST_F(StateFramebuffers, DrawAndReadBuffersOfFramebufferObjectsAsMesa) {
  GLuint generated[1] = {}, created[2] = {};
  gl->glGenFramebuffers(1, generated);
  track->glCreateFramebuffers(2, created);
  const NamePools pools = {{"framebuffer", {{0, {generated[0], created[0], created[1]}}}},
                           {"renderbuffer", {{0, {}}}}};
  expect_same("created: GL_COLOR_ATTACHMENT0", pools);
  track->glBindFramebuffer(GL_FRAMEBUFFER, created[0]);
  const GLenum four[] = {GL_COLOR_ATTACHMENT3, GL_NONE, GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT7},
               eighth[] = {GL_COLOR_ATTACHMENT8}, twice[] = {GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT1},
               back[] = {GL_BACK}, front_left[] = {GL_FRONT_LEFT};
  track->glDrawBuffers(4, four);
  track->glReadBuffer(GL_COLOR_ATTACHMENT5);
  expect_same("the bound object's draw and read buffers", pools);
  track->glDrawBuffers(1, eighth);
  expect_same("GL_COLOR_ATTACHMENT8: GL_INVALID_OPERATION", pools);
  track->glDrawBuffers(2, twice);
  expect_same("an attachment twice: GL_INVALID_OPERATION", pools);
  track->glDrawBuffers(1, back);
  expect_same("glDrawBuffers({GL_BACK}) of an object: GL_INVALID_ENUM", pools);
  track->glDrawBuffers(1, front_left);
  expect_same("glDrawBuffers({GL_FRONT_LEFT}) of an object: GL_INVALID_OPERATION", pools);
  for (GLenum buffer : {GLenum(GL_BACK), GLenum(GL_FRONT), GLenum(GL_COLOR_ATTACHMENT8), GLenum(GL_NONE),
                        GLenum(GL_COLOR_ATTACHMENT6)}) {
    track->glDrawBuffer(buffer);
    expect_same(("glDrawBuffer(" + std::to_string(buffer) + ") of an object").c_str(), pools);
    track->glReadBuffer(buffer);
    expect_same(("glReadBuffer(" + std::to_string(buffer) + ") of an object").c_str(), pools);
  }
  // The named forms: the default framebuffer while an object is bound, another object,
  // a generated name that is no object yet.
  track->glNamedFramebufferDrawBuffer(0, GL_BACK);
  track->glNamedFramebufferReadBuffer(0, GL_BACK_LEFT);
  expect_same("the default framebuffer's, an object bound", pools);
  track->glNamedFramebufferDrawBuffers(0, 1, back);
  expect_same("glNamedFramebufferDrawBuffers(0, {GL_BACK}), an object bound", pools);
  track->glNamedFramebufferDrawBuffers(created[1], 4, four);
  track->glNamedFramebufferReadBuffer(created[1], GL_NONE);
  expect_same("another object's", pools);
  track->glNamedFramebufferDrawBuffer(generated[0], GL_COLOR_ATTACHMENT0);
  expect_same("a generated name: GL_INVALID_OPERATION", pools);
  track->glNamedFramebufferDrawBuffers(generated[0], -1, four);
  expect_same("a generated name before n < 0: GL_INVALID_OPERATION", pools);
  track->glBindFramebuffer(GL_READ_FRAMEBUFFER, created[1]);
  expect_same("draw and read framebuffers apart", pools);
  track->glDeleteFramebuffers(2, created);
  expect_same("bound objects deleted: the default framebuffer's again", pools);
  // With no child, the queries are the tracker's.
  current_tracking() = {&t, nullptr};
  GLint value = 0;
  EXPECT_TRUE(t.get_integerv(GL_DRAW_BUFFER, &value));
  EXPECT_EQ(GLenum(value), GLenum(GL_BACK));
  EXPECT_TRUE(t.get_integerv(GL_READ_BUFFER, &value));
  EXPECT_EQ(GLenum(value), GLenum(GL_BACK_LEFT));
  EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR));
}

TEST_F(StateFramebuffers, RenderbufferStorageAsMesa) {
  expect_limits_as_mesa({{GL_MAX_RENDERBUFFER_SIZE, Limits{}.max_renderbuffer_size}});
  GLuint generated[1] = {}, created[2] = {};
  gl->glGenRenderbuffers(1, generated);
  track->glCreateRenderbuffers(2, created);
  const NamePools pools = {{"framebuffer", {{0, {}}}}, {"renderbuffer", {{0, {generated[0], created[0], created[1]}}}}};
  expect_same("new objects: 0 x 0, GL_RGBA", pools);
  track->glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 16, 16);
  expect_same("none bound: GL_INVALID_OPERATION", pools);
  track->glBindRenderbuffer(GL_RENDERBUFFER, created[0]);
  track->glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 31, 7);
  expect_same("the bound one's", pools);
  track->glRenderbufferStorage(GL_TEXTURE_2D, GL_RGBA8, 16, 16);
  expect_same("a target that is none: GL_INVALID_ENUM", pools);
  track->glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 16385, 16);
  expect_same("a width past GL_MAX_RENDERBUFFER_SIZE: GL_INVALID_VALUE", pools);
  track->glRenderbufferStorageMultisample(GL_RENDERBUFFER, -1, GL_RGBA8, 4, 4);
  expect_same("samples -1: GL_INVALID_VALUE", pools);
  track->glRenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_R32F, 4, 5);
  expect_same("samples 0", pools);
  track->glNamedRenderbufferStorage(created[1], GL_SRGB8_ALPHA8, 64, 1);
  track->glNamedRenderbufferStorageMultisample(generated[0], 0, GL_RGBA8, 2, 2);
  expect_same("named: a created one, a generated name (GL_INVALID_OPERATION)", pools);
  // Multisampling: llvmpipe rounds a count up to one it has for the format (3 -> 4); the
  // tracker leaves the object's queries to GL, which answers Mesa's count.
  track->glRenderbufferStorageMultisample(GL_RENDERBUFFER, 3, GL_RGBA8, 8, 8);
  EXPECT_EQ(gl->glGetError(), t.get_error());
  GLint samples = -1, width = -1;
  EXPECT_FALSE(t.get_renderbuffer_parameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples));
  gl->glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
  std::printf("llvmpipe: glRenderbufferStorageMultisample(3) gives GL_RENDERBUFFER_SAMPLES %d\n", samples);
  EXPECT_GT(samples, 3);
  // A format the tracker does not follow: opaque as well; storage it follows makes the
  // object known again.
  track->glNamedRenderbufferStorage(created[1], GL_RGB9_E5, 4, 4);
  EXPECT_FALSE(t.get_named_renderbuffer_parameteriv(created[1], GL_RENDERBUFFER_WIDTH, &width));
  track->glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA, 5, 6);
  track->glNamedRenderbufferStorage(created[1], GL_DEPTH_COMPONENT24, 9, 10);
  while (gl->glGetError() != GL_NO_ERROR) {
  }
  t.get_error();
  expect_same("followed storage again", pools);
  track->glDeleteRenderbuffers(1, &created[0]);
  expect_same("the bound one deleted: none bound", pools);
  // With no child, the queries are the tracker's.
  current_tracking() = {&t, nullptr};
  EXPECT_TRUE(t.get_named_renderbuffer_parameteriv(created[1], GL_RENDERBUFFER_WIDTH, &width));
  EXPECT_EQ(width, 9);
  EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace gls::state::test
