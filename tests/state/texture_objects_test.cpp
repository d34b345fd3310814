// Texture objects beyond the random oracle (StateDifferential compares every parameter
// after random glTexParameter*/glTextureParameter*/glBindTexture/glDeleteTextures):
// generated names, names bound to a second target, deletion while bound on several units,
// immutable storage (left to GL), local answers without a child, share groups. Each step
// is compared with a real Mesa context driven through the tracking dispatch.
#include <gtest/gtest.h>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateTextures : public TrackedMesaTest {
 protected:
  // The tracker and Mesa agree: the last call's error, the tracked state, the objects.
  void expect_same(const char* step, const NamePools& pools) {
    expect_same_error_and_state(step);
    EXPECT_EQ(compare_texture_objects(*gl, t, pools), "") << step;
  }
};

TEST_F(StateTextures, GeneratedNamesSecondTargetsAndDeletionAsMesa) {
  GLuint generated[2] = {};
  track->glGenTextures(2, generated);
  const GLuint never_generated = 900;
  const NamePools pools = {{"texture", {{GL_TEXTURE_2D_MULTISAMPLE, {generated[0], generated[1]}},
                                        {GL_TEXTURE_2D, {never_generated}}}}};
  expect_same("generated, not bound: no textures yet", pools);
  track->glGenTextures(-1, generated);
  expect_same("glGenTextures(-1)", pools);

  // A generated name gets the multisample defaults at its first binding; a name bound
  // without glGenTextures (the compatibility profile takes it) keeps the 2D ones.
  track->glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, generated[0]);
  expect_same("generated multisample texture bound", pools);
  track->glBindTexture(GL_TEXTURE_2D, never_generated);
  expect_same("a name never generated bound", pools);
  track->glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, never_generated);
  expect_same("a name bound to a second target: GL_INVALID_OPERATION", pools);
  track->glTextureParameteri(generated[0], GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  expect_same("sampler state of a multisample texture by name: GL_INVALID_OPERATION", pools);
  track->glTextureParameteri(generated[1], GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  expect_same("a generated name never bound, by name: GL_INVALID_OPERATION", pools);
  track->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  track->glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, 64.0f);
  expect_same("parameters of the bound 2D texture (anisotropy clamped)", pools);

  // Deleting a texture bound on two units unbinds it on both.
  track->glActiveTexture(GL_TEXTURE3);
  track->glBindTexture(GL_TEXTURE_2D, never_generated);
  expect_same("bound on unit 3 too", pools);
  track->glDeleteTextures(1, &never_generated);
  expect_same("deleted (unit 3 active)", pools);
  track->glActiveTexture(GL_TEXTURE0);
  expect_same("deleted (unit 0 active)", pools);
  track->glDeleteTextures(-1, &never_generated);
  expect_same("glDeleteTextures(-1)", pools);
  // Bound again after deletion: a new object with the defaults.
  track->glBindTexture(GL_TEXTURE_2D, never_generated);
  expect_same("bound again after deletion", pools);
}

// glTexStorage* of a listed format is tracked (immutable levels clamp later base and max
// levels); one the tracker cannot validate (a format not listed) leaves the object to GL.
TEST_F(StateTextures, ImmutableStorageTrackedOrLeftToGl) {
  const GLuint storage = 31, plain = 32, by_name = 33, unlisted = 34;
  const NamePools pools = {{"texture", {{GL_TEXTURE_2D, {storage}}, {GL_TEXTURE_1D, {plain}}, {GL_TEXTURE_3D, {by_name}}}}};
  track->glBindTexture(GL_TEXTURE_2D, storage);
  track->glTexStorage2D(GL_TEXTURE_2D, 3, GL_RGBA8, 8, 8);
  track->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 5);  // clamped to the 3 levels
  track->glBindTexture(GL_TEXTURE_1D, plain);
  track->glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_BASE_LEVEL, 5);
  track->glBindTexture(GL_TEXTURE_3D, by_name);
  track->glTextureStorage3D(by_name, 2, GL_RGBA8, 4, 4, 4);
  track->glBindTexture(GL_TEXTURE_2D_ARRAY, unlisted);
  track->glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGB10_A2, 4, 4, 2);
  EXPECT_EQ(gl->glGetError(), GLenum(GL_NO_ERROR));
  GLint mine = -1;
  EXPECT_TRUE(t.get_tex_parameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &mine)) << "tracked storage";
  EXPECT_EQ(mine, 2) << "GL clamps the base level to the immutable levels";
  EXPECT_FALSE(t.get_texture_parameteriv(unlisted, GL_TEXTURE_IMMUTABLE_FORMAT, &mine)) << "not listed: asks GL";
  // Through the local query entries the forwarded answers are GL's own.
  GlsDispatch local{};
  install_local_queries(&local);
  GLint real = -1, answered = -2;
  gl->glGetTextureParameteriv(unlisted, GL_TEXTURE_IMMUTABLE_FORMAT, &real);
  local.glGetTextureParameteriv(unlisted, GL_TEXTURE_IMMUTABLE_FORMAT, &answered);
  EXPECT_EQ(answered, real);
  EXPECT_EQ(gl->glGetError(), t.get_error());
  // The tracked objects are compared pname by pname (the opaque one is left out).
  EXPECT_EQ(compare_texture_objects(*gl, t, pools), "");
}

TEST_F(StateTextures, LocalQueriesNeedNoChild) {
  const GLuint name = 41;
  track->glBindTexture(GL_TEXTURE_CUBE_MAP, name);
  track->glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
  const GLfloat border[4] = {0.25f, 2.0f, -1.0f, 0.5f};
  track->glTexParameterfv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BORDER_COLOR, border);
  const GLint swizzle[4] = {GL_BLUE, GL_ONE, GL_ZERO, GL_RED};
  track->glTextureParameteriv(name, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
  track->glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_LOD, -2.5f);
  EXPECT_EQ(gl->glGetError(), t.get_error());
  GlsDispatch local{};
  install_local_queries(&local);
  current_tracking() = {&t, nullptr};  // no child: every answer must come from the tracker
  for (size_t k = 0; k < kTexParameterPnameCount; ++k) {
    const TexParameterPname& p = kTexParameterPnames[k];
    GLint mine[4] = {7, 7, 7, 7}, real_values[4] = {7, 7, 7, 7};
    GLfloat mine_f[4] = {7, 7, 7, 7}, real_f[4] = {7, 7, 7, 7};
    local.glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, p.pname, mine);
    local.glGetTextureParameterfv(name, p.pname, mine_f);
    gl->glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, p.pname, real_values);
    gl->glGetTextureParameterfv(name, p.pname, real_f);
    for (int c = 0; c < p.count; ++c) {
      EXPECT_EQ(mine[c], real_values[c]) << p.name << "[" << c << "]";
      EXPECT_EQ(mine_f[c], real_f[c]) << p.name << "[" << c << "]";
    }
  }
  EXPECT_EQ(local.glIsTexture(name), gl->glIsTexture(name));
  EXPECT_EQ(local.glIsTexture(name + 1), gl->glIsTexture(name + 1));
  EXPECT_EQ(gl->glGetError(), t.get_error());
}

// Contexts of a share group see each other's objects; a copy of a context is a snapshot.
// (OSMesa here makes no shared contexts: the tracker's semantics alone.)
TEST(StateTextureSharing, ShareGroupsSeeOneObjectsCopiesTheirOwn) {
  Context a, b;
  b.share_objects_with(a);
  a.glBindTexture(GL_TEXTURE_2D, 3);
  a.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  GLboolean exists = GL_FALSE;
  b.is_texture(3, &exists);
  EXPECT_EQ(exists, GL_TRUE);
  GLint filter = 0;
  ASSERT_TRUE(b.get_texture_parameteriv(3, GL_TEXTURE_MIN_FILTER, &filter));
  EXPECT_EQ(filter, GL_LINEAR);
  b.glBindTexture(GL_TEXTURE_3D, 3);  // the name is the group's 2D texture
  EXPECT_EQ(b.get_error(), GLenum(GL_INVALID_OPERATION));
  Context c = a;
  c.glTextureParameteri(3, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  ASSERT_TRUE(a.get_texture_parameteriv(3, GL_TEXTURE_MIN_FILTER, &filter));
  EXPECT_EQ(filter, GL_LINEAR) << "a copy changed the original's texture";
  b.glDeleteTextures(1, std::array<GLuint, 1>{3}.data());
  a.is_texture(3, &exists);
  EXPECT_EQ(exists, GL_FALSE);
  c.is_texture(3, &exists);
  EXPECT_EQ(exists, GL_TRUE);
}

// A context whose share group the tracker cannot see whole (the send SPU's shared
// contexts): names are not validated and object queries are left to GL.
TEST(StateTextureSharing, ObjectsLeftToGlAreNeitherValidatedNorAnswered) {
  Context c;
  c.leave_objects_to_gl();
  c.glBindTexture(GL_TEXTURE_2D, 3);
  c.glBindTexture(GL_TEXTURE_3D, 3);
  EXPECT_EQ(c.get_error(), GLenum(GL_NO_ERROR));
  GLint v = 0;
  EXPECT_FALSE(c.get_texture_parameteriv(3, GL_TEXTURE_MIN_FILTER, &v));
  EXPECT_FALSE(c.get_tex_parameteriv(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, &v));
  GLboolean exists = GL_FALSE;
  EXPECT_FALSE(c.is_texture(3, &exists));
  GLint binding = 0;
  ASSERT_TRUE(c.get_integerv(GL_TEXTURE_BINDING_3D, &binding));
  EXPECT_EQ(binding, 3) << "the binding is still tracked";
  c.glDeleteTextures(1, std::array<GLuint, 1>{3}.data());
  ASSERT_TRUE(c.get_integerv(GL_TEXTURE_BINDING_3D, &binding));
  EXPECT_EQ(binding, 0) << "deleting a bound name unbinds it";
}

}  // namespace
}  // namespace gls::state::test
