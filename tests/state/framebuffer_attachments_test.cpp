// Framebuffer attachments against real Mesa: the limits the tracker validates with, a
// walk through Mesa's cases (each step compared), and random sequences of attachment
// calls mixed with binds, renderbuffer storage and deletes of framebuffers, textures and
// renderbuffers (glGetError after every call; every attachment query after each
// sequence). GLS_ATTACHMENT_SEQUENCES sets their number, GLS_ATTACHMENT_SEED=N replays one.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

#include "glstream/state/random_calls.inc"

// The calls of the random sequences: attachments twice as often as the others.
void (*const kAttachmentCalls[])(RandomArgs&, const GlsDispatch*) = {
    random_glFramebufferTexture,      random_glFramebufferTextureLayer,      random_glFramebufferTexture1D,
    random_glFramebufferTexture2D,    random_glFramebufferTexture3D,         random_glFramebufferRenderbuffer,
    random_glNamedFramebufferTexture, random_glNamedFramebufferTextureLayer, random_glNamedFramebufferRenderbuffer,
    random_glFramebufferTexture,      random_glFramebufferTextureLayer,      random_glFramebufferTexture2D,
    random_glFramebufferTexture3D,    random_glFramebufferRenderbuffer,      random_glNamedFramebufferTexture,
    random_glNamedFramebufferTextureLayer, random_glNamedFramebufferRenderbuffer,
    random_glBindFramebuffer,         random_glBindFramebuffer,              random_glBindRenderbuffer,
    random_glBindTexture,             random_glDeleteTextures,               random_glDeleteRenderbuffers,
    random_glDeleteFramebuffers,      random_glRenderbufferStorage,          random_glNamedRenderbufferStorage,
};

// Mesa's level count for a size limit: ffs(util_next_power_of_two(size)).
int levels_of(GLint size) {
  int levels = 1;
  while ((1 << (levels - 1)) < size) ++levels;
  return levels;
}

class StateAttachments : public TrackedMesaTest {
 protected:
  void expect_same(const char* step, const NamePools& pools) {
    expect_same_error_and_state(step);
    EXPECT_EQ(compare_framebuffer_attachments(*gl, t, pools, true), "") << step;
  }
  GLint attachment(GLuint fb, GLenum point, GLenum pname) {
    GLint v = -1;
    EXPECT_TRUE(t.get_named_framebuffer_attachment_parameteriv(fb, point, pname, &v));
    return v;
  }
};

TEST_F(StateAttachments, LimitsAreMesas) {
  const Limits l;
  GLint size = 0;
  gl->glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
  EXPECT_EQ(levels_of(size), l.max_texture_levels);
  gl->glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &size);
  EXPECT_EQ(levels_of(size), l.max_3d_texture_levels);
  gl->glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &size);
  EXPECT_EQ(levels_of(size), l.max_cube_texture_levels);
  expect_limits_as_mesa({{GL_MAX_ARRAY_TEXTURE_LAYERS, l.max_array_texture_layers}});
}

TEST_F(StateAttachments, MesasCasesStepByStep) {
  GLuint fb[2] = {}, rb[2] = {}, tex[4] = {};
  track->glCreateFramebuffers(2, fb);
  track->glCreateRenderbuffers(2, rb);
  track->glGenTextures(4, tex);
  const NamePools pools = {{"framebuffer", {{0, {fb[0], fb[1]}}}}};
  track->glBindTexture(GL_TEXTURE_2D, tex[0]);
  track->glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
  track->glBindTexture(GL_TEXTURE_3D, tex[2]);
  track->glBindTexture(GL_TEXTURE_2D_ARRAY, tex[3]);
  track->glTexStorage3D(GL_TEXTURE_2D_ARRAY, 2, GL_RGBA8, 4, 4, 3);
  expect_same("nothing attached", pools);
  track->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[0], 1);
  expect_same("the default framebuffer's attachments are immutable: GL_INVALID_OPERATION", pools);
  track->glBindFramebuffer(GL_FRAMEBUFFER, fb[0]);
  track->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[0], 1);
  track->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, tex[1], 2);
  track->glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_3D, tex[2], 0, 5);
  track->glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT3, tex[3], 1, 2);
  track->glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT4, tex[2], 3);
  expect_same("a 2D level, a cube face, a 3D slice, an array layer, a layered 3D texture", pools);
  EXPECT_EQ(attachment(fb[0], GL_COLOR_ATTACHMENT1, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE),
            GL_TEXTURE_CUBE_MAP_NEGATIVE_Y);
  EXPECT_EQ(attachment(fb[0], GL_COLOR_ATTACHMENT4, GL_FRAMEBUFFER_ATTACHMENT_LAYERED), GL_TRUE);
  track->glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT3, tex[3], 2, 0);
  expect_same("an immutable texture's level past its levels: GL_INVALID_VALUE", pools);
  track->glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT5, tex[1], 0, 1);
  expect_same("a cube map through glFramebufferTextureLayer: the layer is the face", pools);
  track->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT5, GL_TEXTURE_3D, tex[0], 0);
  expect_same("a textarget of another texture: GL_INVALID_OPERATION", pools);
  track->glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT5, 777, 0);
  expect_same("glFramebufferTexture of no texture: GL_INVALID_VALUE", pools);
  // Depth and stencil: one texture image attached to both shares Mesa's wrapper.
  GLuint depth_tex = 0;
  track->glGenTextures(1, &depth_tex);
  track->glBindTexture(GL_TEXTURE_2D, depth_tex);
  track->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_TEXTURE_2D, depth_tex, 0);
  track->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_tex, 0);
  expect_same("the stencil attachment's image at the depth attachment", pools);
  track->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_tex, 1);
  expect_same("the same texture at another level (Mesa keeps the shared wrapper)", pools);
  track->glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  track->glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
  track->glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[0]);
  expect_same("a color renderbuffer at GL_DEPTH_STENCIL_ATTACHMENT: GL_INVALID_OPERATION", pools);
  track->glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  expect_same("a renderbuffer with no storage at GL_DEPTH_STENCIL_ATTACHMENT", pools);
  track->glNamedFramebufferRenderbuffer(fb[1], GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  track->glNamedFramebufferTexture(fb[1], GL_COLOR_ATTACHMENT1, tex[0], 0);
  expect_same("attachments of a framebuffer not bound", pools);
  // Deletes detach from the bound framebuffers only.
  track->glDeleteTextures(1, &tex[0]);
  track->glDeleteRenderbuffers(1, &rb[0]);
  expect_same("a texture and a renderbuffer deleted", pools);
  EXPECT_EQ(attachment(fb[0], GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE), GL_NONE);
  EXPECT_EQ(attachment(fb[1], GL_COLOR_ATTACHMENT1, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME), GLint(tex[0]));
  track->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, 0, 0);
  expect_same("GL_DEPTH_STENCIL_ATTACHMENT detached", pools);
  // With no child, the tracker answers alone.
  current_tracking() = {&t, nullptr};
  EXPECT_EQ(attachment(fb[0], GL_COLOR_ATTACHMENT2, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER), 5);
  EXPECT_EQ(attachment(fb[0], GL_COLOR_ATTACHMENT3, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL), 1);
  EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR));
}

// An opaque texture's level count is GL's: level 0 is followed, a level below 0 refused,
// any other leaves the framebuffer's attachments to GL.
TEST_F(StateAttachments, OpaqueTextureLevelsAreLeftToGl) {
  GLuint fb = 0, ms = 0;
  track->glCreateFramebuffers(1, &fb);
  track->glGenTextures(1, &ms);
  track->glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, ms);
  track->glTexStorage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, 2, GL_RGBA8, 4, 4, GL_TRUE);
  const NamePools pools = {{"framebuffer", {{0, {fb}}}}};
  track->glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT0, ms, 0);
  expect_same("level 0 of an opaque texture", pools);
  track->glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT1, ms, -1);
  expect_same("level -1: GL_INVALID_VALUE", pools);
  EXPECT_EQ(attachment(fb, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME), GLint(ms));
  EXPECT_EQ(t.attachment_calls_left_to_gl(), 0u);
  track->glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT1, ms, 1);
  EXPECT_EQ(t.attachment_calls_left_to_gl(), 1u);
  EXPECT_NE(gl->glGetError(), GLenum(GL_NO_ERROR));  // Mesa's: one level
  EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR));      // (the tracker cannot know)
  GLint v = -1;
  EXPECT_FALSE(t.get_named_framebuffer_attachment_parameteriv(fb, GL_COLOR_ATTACHMENT0,
                                                              GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v));
  EXPECT_EQ(compare_framebuffer_attachments(*gl, t, pools, true), "");
}

TEST_F(StateAttachments, RandomAttachmentSequencesMatchMesa) {
  const long replay = env_or("GLS_ATTACHMENT_SEED", -1);
  const long count = replay >= 0 ? 1 : env_or("GLS_ATTACHMENT_SEQUENCES", 3000);
  current_tracking() = {};
  const Context defaults = fresh_context();
  Context previous = fresh_context();
  std::string error;
  long calls = 0, compared = 0, forwarded = 0, left_to_gl = 0, attached = 0;
  for (long i = 0; i < count; ++i) {
    const uint64_t seed = replay >= 0 ? uint64_t(replay) : uint64_t(i);
    switch_context(previous, defaults, gl);  // the bindings back to 0
    Context t2 = fresh_context();
    t2.copy_objects_from(previous);
    current_tracking() = {&t2, gl};
    reset_texture_objects(tracking_table(), real.pools, t2);
    ASSERT_TRUE(remake_pool_framebuffers(*gl, tracking_table(), real.pools, error)) << error;
    // Every pool texture gets its target (bound once); some get immutable levels.
    for (const auto& [target, names] : real.pools.at("texture"))
      for (GLuint name : names) {
        track->glBindTexture(target, name);
        if (name == names[0] && target == GL_TEXTURE_2D) track->glTexStorage2D(target, 2, GL_RGBA8, 4, 4);
        if (name == names[0] && target == GL_TEXTURE_2D_ARRAY) track->glTexStorage3D(target, 3, GL_RGBA8, 4, 4, 4);
        track->glBindTexture(target, 0);
      }
    // Both pool framebuffers made (the second bound), the renderbuffers given storage of
    // a depth/stencil and a color format.
    const std::vector<GLuint>& fbs = real.pools.at("framebuffer").begin()->second;
    const std::vector<GLuint>& rbs = real.pools.at("renderbuffer").begin()->second;
    for (GLuint name : fbs) track->glBindFramebuffer(GL_FRAMEBUFFER, name);
    for (size_t k = 0; k < rbs.size(); ++k) {
      track->glBindRenderbuffer(GL_RENDERBUFFER, rbs[k]);
      track->glRenderbufferStorage(GL_RENDERBUFFER, k == 0 ? GL_DEPTH24_STENCIL8 : GL_RGBA8, 4, 4);
    }
    track->glBindRenderbuffer(GL_RENDERBUFFER, 0);
    while (gl->glGetError() != GL_NO_ERROR) {
    }
    t2.get_error();
    RandomArgs r(seed, real.pools);
    const int length = 1 + r.below(24);
    for (int k = 0; k < length; ++k) {
      const uint64_t before = t2.attachment_calls_left_to_gl() + t2.texture_calls_left_to_gl();
      kAttachmentCalls[r.below(int(std::size(kAttachmentCalls)))](r, tracking_table());
      ++calls;
      const GLenum real_error = gl->glGetError(), mine = t2.get_error();
      if (t2.attachment_calls_left_to_gl() + t2.texture_calls_left_to_gl() != before) {
        ++left_to_gl;  // its error is GL's
        continue;
      }
      if (real_error != mine) {
        current_tracking() = {};
        FAIL() << "glGetError: mesa " << real_error << ", tracker " << mine << "; " << replay_text(seed, r, "GLS_ATTACHMENT_SEED");
      }
    }
    current_tracking() = {};
    for (GLuint name : real.pools.at("framebuffer").begin()->second)  // (how many images the queries met)
      if (const FramebufferObject* fb = t2.framebuffer_objects().framebuffer(name))
        for (const FramebufferAttachment& a : fb->attachments) attached += a.type != GL_NONE;
    std::string diff = compare_framebuffer_attachments(*gl, t2, real.pools, true, &compared, &forwarded);
    if (diff.empty()) diff = compare_framebuffer_objects(*gl, t2, real.pools);
    if (!diff.empty()) FAIL() << diff << replay_text(seed, r, "GLS_ATTACHMENT_SEED");
    previous = std::move(t2);
  }
  std::printf("%ld sequences, %ld calls (%ld left to GL), %ld images attached at the ends; attachment queries: %ld "
              "compared, %ld left to GL\n",
              count, calls, left_to_gl, attached, compared, forwarded);
  EXPECT_GT(compared, forwarded);
  if (replay < 0) {
    EXPECT_GT(attached, count / 4);  // the sequences do attach
  }
}

}  // namespace
}  // namespace gls::state::test
