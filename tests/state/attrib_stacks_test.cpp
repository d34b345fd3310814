// glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib against Mesa (beyond
// the random differential): overflow and underflow at Mesa's depths, Mesa's rule that a
// pop restores only the groups changed since the last push or pop, and the pops the
// tracker cannot follow exactly being flagged (take_inexact_pop).
#include <gtest/gtest.h>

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
               {GL_CLIENT_VERTEX_ARRAY_BIT, true, true}};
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
