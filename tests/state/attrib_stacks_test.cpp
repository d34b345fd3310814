// glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib against Mesa (beyond
// the random differential): overflow and underflow at Mesa's depths, Mesa's rule that a
// pop restores only the groups changed since the last push or pop, and the pops the
// tracker cannot follow exactly being flagged (take_inexact_pop).
#include <gtest/gtest.h>

#include <utility>

#include "state_oracle.h"

namespace gls::state::test {
namespace {

struct Tracked {
  RealGl real;
  Context t = fresh_context();
  const GlsDispatch* gl = nullptr;
  const GlsDispatch* table = tracking_table();
  bool open(std::string& error) {
    if (!open_real_gl(real, 1, error)) return false;
    gl = &real.mesa->gl();
    current_tracking() = {&t, gl};
    return true;
  }
  ~Tracked() { current_tracking() = {}; }
  // Both errors after the last call, as "mesa/tracker".
  std::string errors() { return std::to_string(gl->glGetError()) + "/" + std::to_string(t.get_error()); }
};

TEST(StateAttribStacks, OverflowAndUnderflowAsMesa) {
  Tracked s;
  std::string error;
  ASSERT_TRUE(s.open(error)) << error;
  const std::string none = std::to_string(GL_NO_ERROR) + "/" + std::to_string(GL_NO_ERROR);
  s.table->glPopAttrib();
  EXPECT_EQ(s.errors(), std::to_string(GL_STACK_UNDERFLOW) + "/" + std::to_string(GL_STACK_UNDERFLOW));
  s.table->glPopClientAttrib();
  EXPECT_EQ(s.errors(), std::to_string(GL_STACK_UNDERFLOW) + "/" + std::to_string(GL_STACK_UNDERFLOW));
  GLint max_depth = 0, max_client_depth = 0;
  s.gl->glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max_depth);
  s.gl->glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max_client_depth);
  ASSERT_GT(max_depth, 0);
  for (int i = 0; i <= max_depth; ++i) {
    s.table->glPushAttrib(GL_ENABLE_BIT);
    EXPECT_EQ(s.errors(), i < max_depth ? none : std::to_string(GL_STACK_OVERFLOW) + "/" + std::to_string(GL_STACK_OVERFLOW));
  }
  for (int i = 0; i <= max_client_depth; ++i) {
    s.table->glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    EXPECT_EQ(s.errors(), i < max_client_depth ? none
                                              : std::to_string(GL_STACK_OVERFLOW) + "/" + std::to_string(GL_STACK_OVERFLOW));
  }
  EXPECT_EQ(compare_attrib_stack_depths(*s.gl, s.t), "");
  RandomArgs unused(0, s.real.pools);
  pop_attrib_stacks(*s.gl, s.t, unused);
  EXPECT_EQ(compare_attrib_stack_depths(*s.gl, s.t), "");
  EXPECT_EQ(compare_state(*s.gl, s.t), "");
}

// Mesa 22 keeps, per push, the groups changed before it (OldPopAttribStateMask) and sets
// them back at the matching pop: a change made inside a nested push/pop of other groups
// is not undone by the outer pop. Mirrored, and compared.
TEST(StateAttribStacks, NestedPopRestoresOnlyGroupsChangedSinceTheLastEvent) {
  Tracked s;
  std::string error;
  ASSERT_TRUE(s.open(error)) << error;
  s.table->glPushAttrib(GL_FOG_BIT);
  s.table->glFogf(GL_FOG_DENSITY, 0.5f);
  s.table->glPushAttrib(GL_LINE_BIT);
  s.table->glFogf(GL_FOG_START, 2.0f);
  s.table->glLineWidth(3.0f);
  s.table->glPopAttrib();
  s.table->glFogf(GL_FOG_END, 7.0f);
  s.table->glPopAttrib();
  EXPECT_EQ(s.errors(), std::to_string(GL_NO_ERROR) + "/" + std::to_string(GL_NO_ERROR));
  EXPECT_EQ(compare_state(*s.gl, s.t), "");
  EXPECT_FALSE(s.t.take_inexact_pop());
}

// Mesa 22.3's GL_ENABLE_BIT pop leaves the light enables alone (GL_LIGHTING_BIT's
// restores them), though glEnable(GL_LIGHTi) marks the enable group changed: here the
// outer pop restores GL_DEPTH_TEST, changed inside a nested push/pop, only because of a
// light enable after it.
TEST(StateAttribStacks, LightEnablesPopWithTheLightingGroupOnly) {
  Tracked s;
  std::string error;
  ASSERT_TRUE(s.open(error)) << error;
  const auto* t = s.table;
  const GLbitfield masks[] = {GL_ENABLE_BIT, GL_LIGHTING_BIT, GL_ENABLE_BIT | GL_LIGHTING_BIT};
  for (GLbitfield mask : masks) {
    t->glPushAttrib(mask);
    t->glEnable(GL_LIGHT2);
    t->glEnable(GL_LIGHTING);
    t->glPopAttrib();
    EXPECT_EQ(compare_state(*s.gl, s.t), "") << "mask " << mask;
    t->glDisable(GL_LIGHT2);
    t->glDisable(GL_LIGHTING);
  }
  t->glPushAttrib(GL_ENABLE_BIT);
  t->glPushAttrib(0);
  t->glEnable(GL_DEPTH_TEST);
  t->glPopAttrib();
  t->glEnable(GL_LIGHT5);
  t->glPopAttrib();
  EXPECT_EQ(s.errors(), std::to_string(GL_NO_ERROR) + "/" + std::to_string(GL_NO_ERROR));
  EXPECT_EQ(compare_state(*s.gl, s.t), "");
  GLboolean depth_test = GL_TRUE, light5 = GL_FALSE;
  EXPECT_TRUE(s.t.get_booleanv(GL_DEPTH_TEST, &depth_test));
  EXPECT_TRUE(s.t.get_booleanv(GL_LIGHT5, &light5));
  // The case this test is about (Mesa's values, compared above): the depth test restored,
  // the light enable kept.
  EXPECT_EQ(depth_test, GL_FALSE);
  EXPECT_EQ(light5, GL_TRUE);
  EXPECT_FALSE(s.t.take_inexact_pop());
}

// Mesa 22.3 setters mark their group changed for the next pop (ctx->PopAttribState)
// either always (glClearDepth, glClearColor, glClearIndex, glClearStencil,
// glStencil{Func,Mask}Separate, glClampColor, glMapGrid*, glListBase,
// glMatrixMode(GL_TEXTURE)) or only when the value changes (the others, e.g.
// glDepthFunc, glClearAccum, glStencilFunc). Each setter sets a value inside a nested
// push/pop (which leaves the group unmarked), then the same value again: whether the
// outer pop undoes it is compared with Mesa.
TEST(StateAttribStacks, SameValueSettersMarkTheirGroupAsMesa) {
  Tracked s;
  std::string error;
  ASSERT_TRUE(s.open(error)) << error;
  struct Case {
    const char* what;
    GLbitfield group;
    void (*set)(const GlsDispatch*);
  } cases[] = {
      {"glClearDepth", GL_DEPTH_BUFFER_BIT, [](const GlsDispatch* d) { d->glClearDepth(0.25); }},
      {"glClearDepthf", GL_DEPTH_BUFFER_BIT, [](const GlsDispatch* d) { d->glClearDepthf(0.5f); }},
      {"glDepthFunc", GL_DEPTH_BUFFER_BIT, [](const GlsDispatch* d) { d->glDepthFunc(GL_GREATER); }},
      {"glClearColor", GL_COLOR_BUFFER_BIT, [](const GlsDispatch* d) { d->glClearColor(0.5f, 0, 0, 1); }},
      {"glClearIndex", GL_COLOR_BUFFER_BIT, [](const GlsDispatch* d) { d->glClearIndex(3); }},
      {"glClampColor(read)", GL_COLOR_BUFFER_BIT, [](const GlsDispatch* d) { d->glClampColor(GL_CLAMP_READ_COLOR, GL_TRUE); }},
      {"glClampColor(vertex)", GL_LIGHTING_BIT,
       [](const GlsDispatch* d) { d->glClampColor(GL_CLAMP_VERTEX_COLOR, GL_FALSE); }},
      {"glClearStencil", GL_STENCIL_BUFFER_BIT, [](const GlsDispatch* d) { d->glClearStencil(5); }},
      {"glStencilFunc", GL_STENCIL_BUFFER_BIT, [](const GlsDispatch* d) { d->glStencilFunc(GL_LESS, 1, 3); }},
      {"glStencilFuncSeparate", GL_STENCIL_BUFFER_BIT,
       [](const GlsDispatch* d) { d->glStencilFuncSeparate(GL_BACK, GL_GREATER, 2, 7); }},
      {"glStencilMaskSeparate", GL_STENCIL_BUFFER_BIT, [](const GlsDispatch* d) { d->glStencilMaskSeparate(GL_FRONT, 3); }},
      {"glClearAccum", GL_ACCUM_BUFFER_BIT, [](const GlsDispatch* d) { d->glClearAccum(0.25f, 0.5f, 0, 1); }},
      {"glMapGrid1f", GL_EVAL_BIT, [](const GlsDispatch* d) { d->glMapGrid1f(3, 0, 1); }},
      {"glMapGrid2f", GL_EVAL_BIT, [](const GlsDispatch* d) { d->glMapGrid2f(3, 0, 1, 4, 0, 1); }},
      {"glListBase", GL_LIST_BIT, [](const GlsDispatch* d) { d->glListBase(7); }},
      {"glMatrixMode(GL_TEXTURE)", GL_TRANSFORM_BIT, [](const GlsDispatch* d) { d->glMatrixMode(GL_TEXTURE); }},
      {"glMatrixMode(GL_PROJECTION)", GL_TRANSFORM_BIT, [](const GlsDispatch* d) { d->glMatrixMode(GL_PROJECTION); }},
  };
  for (const Case& c : cases) {
    s.table->glPushAttrib(c.group);
    s.table->glPushAttrib(0);
    c.set(s.table);
    s.table->glPopAttrib();
    c.set(s.table);  // the same value: marks the group in Mesa or not
    s.table->glPopAttrib();
    EXPECT_EQ(s.errors(), std::to_string(GL_NO_ERROR) + "/" + std::to_string(GL_NO_ERROR)) << c.what;
    EXPECT_EQ(compare_state(*s.gl, s.t), "") << c.what;
    s.table->glMatrixMode(GL_MODELVIEW);
  }
}

// glClampColor marks GL_ENABLE_BIT as well (the vertex and read colors at every call,
// the fragment color when it changes): the enable group's pop then restores an enable
// changed inside a nested push/pop.
TEST(StateAttribStacks, ClampColorMarksTheEnableGroupAsMesa) {
  Tracked s;
  std::string error;
  ASSERT_TRUE(s.open(error)) << error;
  const std::pair<GLenum, GLenum> calls[] = {{GL_CLAMP_VERTEX_COLOR, GL_TRUE},   {GL_CLAMP_READ_COLOR, GL_FIXED_ONLY},
                                             {GL_CLAMP_FRAGMENT_COLOR, GL_TRUE}, {GL_CLAMP_FRAGMENT_COLOR, GL_TRUE},
                                             {GL_CLAMP_FRAGMENT_COLOR, GL_FALSE}};
  for (const auto& [target, clamp] : calls) {
    s.table->glPushAttrib(GL_ENABLE_BIT);
    s.table->glPushAttrib(0);
    s.table->glEnable(GL_DEPTH_TEST);
    s.table->glPopAttrib();
    s.table->glClampColor(target, clamp);
    s.table->glPopAttrib();
    EXPECT_EQ(s.errors(), std::to_string(GL_NO_ERROR) + "/" + std::to_string(GL_NO_ERROR)) << target << " " << clamp;
    EXPECT_EQ(compare_state(*s.gl, s.t), "") << target << " " << clamp;
    s.table->glDisable(GL_DEPTH_TEST);
  }
}

// GL_COLOR_BUFFER_BIT's blend state (left out of the random masks: its pops are flagged
// for the draw buffers): per buffer while Mesa's per-buffer flags are set, else buffer
// 0's functions for every buffer, and one equation compared by its RGB part only.
TEST(StateAttribStacks, BlendStateRestoredAsMesa) {
  Tracked s;
  std::string error;
  ASSERT_TRUE(s.open(error)) << error;
  const auto* t = s.table;
  struct Step {
    const char* what;
    void (*inside)(const GlsDispatch*);
  } steps[] = {
      {"per-buffer functions, then one call", [](const GlsDispatch* d) { d->glBlendFunc(GL_ONE, GL_ONE); }},
      {"per-buffer functions changed per buffer", [](const GlsDispatch* d) { d->glBlendFunci(3, GL_ZERO, GL_ONE); }},
      {"equations", [](const GlsDispatch* d) { d->glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX); }},
      {"advanced equation per buffer", [](const GlsDispatch* d) { d->glBlendEquationi(1, GL_MULTIPLY_KHR); }},
  };
  for (const Step& step : steps) {
    t->glBlendFunci(1, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    t->glBlendEquationi(2, GL_FUNC_REVERSE_SUBTRACT);
    t->glPushAttrib(GL_COLOR_BUFFER_BIT);
    step.inside(t);
    t->glPopAttrib();
    EXPECT_EQ(s.errors(), std::to_string(GL_NO_ERROR) + "/" + std::to_string(GL_NO_ERROR)) << step.what;
    EXPECT_EQ(compare_state(*s.gl, s.t), "") << step.what;
    EXPECT_TRUE(s.t.take_inexact_pop()) << step.what;  // the draw buffers
    t->glBlendFunc(GL_ONE, GL_ZERO);  // uniform again, flags cleared
    t->glBlendEquation(GL_FUNC_ADD);
  }
}

// Pops that restore objects the tracker does not copy are flagged; others are not.
TEST(StateAttribStacks, PopsOfUntrackedObjectStateAreFlagged) {
  Tracked s;
  std::string error;
  ASSERT_TRUE(s.open(error)) << error;
  struct Case {
    GLbitfield mask;
    bool client, inexact;
  } cases[] = {{GL_LIGHTING_BIT | GL_ENABLE_BIT | GL_FOG_BIT, false, false},
               {GL_TEXTURE_BIT, false, true},
               {GL_COLOR_BUFFER_BIT, false, true},  // draw buffers
               {GL_CURRENT_BIT, false, true},       // glIndexf after the push
               {GL_CLIENT_PIXEL_STORE_BIT, true, false},
               {GL_CLIENT_VERTEX_ARRAY_BIT, true, false}};  // the VAO copy (StateLegacyArrays.Pop*)
  for (const Case& c : cases) {
    if (c.client) {
      s.table->glPushClientAttrib(c.mask);
      s.table->glPixelStorei(GL_PACK_ALIGNMENT, 2);
      s.table->glClientActiveTexture(GL_TEXTURE3);
      s.table->glPopClientAttrib();
    } else {
      s.table->glPushAttrib(c.mask);
      s.table->glEnable(GL_FOG);
      s.table->glActiveTexture(GL_TEXTURE2);
      s.table->glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
      if (c.mask == GL_CURRENT_BIT) s.table->glIndexf(3.0f);
      s.table->glPopAttrib();
    }
    EXPECT_EQ(s.t.take_inexact_pop(), c.inexact) << "mask " << c.mask;
    EXPECT_EQ(s.errors(), std::to_string(GL_NO_ERROR) + "/" + std::to_string(GL_NO_ERROR));
    EXPECT_EQ(compare_state(*s.gl, s.t), "") << "mask " << c.mask;
  }
}

}  // namespace
}  // namespace gls::state::test
