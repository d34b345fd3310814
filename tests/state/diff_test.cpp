// Oracles for Diff and Switch against real Mesa: the calls they emit, sent to a real
// context in the "from" state, must leave it answering every covered pname as "to".
#include <gtest/gtest.h>

#include "state_oracle.h"

namespace gls::state::test {
namespace {

std::string context_text(const char* what, uint64_t seed) {
  return std::string(what) + " (seed " + std::to_string(seed) + ")";
}

// One source context feeding two destinations (ids 0 and 200, i.e. in different words
// of the bit vectors), each a real Mesa context mirrored by a tracker: after every
// round of random changes, Diff brings one destination up to date.
TEST(StateDiff, IncrementalDiffBringsEachDestinationToTheSource) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 2, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  Context source = fresh_context();
  Context mirror[2] = {fresh_context(), fresh_context()};
  const unsigned dest[2] = {0, 200};
  uint64_t emitted = 0;
  for (uint64_t round = 0; round < 600; ++round) {
    RandomArgs r(1000000 + round, real.pools);
    random_calls_tracked(r, source, nullptr, 1 + r.below(16));
    source.get_error();
    const int k = r.below(2);
    ASSERT_TRUE(real.mesa->make_current(real.contexts[k]));
    const unsigned other = dest[1 - k];
    const bool other_dirty_before = source.dirty().context(other);
    const EmitStats stats = diff(mirror[k], source, &gl, dest[k]);
    emitted += stats.calls;
    ASSERT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR)) << context_text("Diff emitted an invalid call", round);
    ASSERT_FALSE(source.dirty().context(dest[k]));
    ASSERT_EQ(source.dirty().count_items(dest[k]), 0u);
    ASSERT_EQ(source.dirty().context(other), other_dirty_before) << "Diff for one destination touched another's bits";
    ASSERT_EQ(compare_values(mirror[k], source), "") << context_text("the mirror was not updated", round);
    const std::string diff_text = compare_state(gl, source);
    ASSERT_EQ(diff_text, "") << context_text("after Diff", round) << "\n"
                             << [&] {
                                  std::string s;
                                  for (const auto& c : r.calls) s += "  " + c + "\n";
                                  return s;
                                }();
    // Nothing changed since: a second Diff emits nothing.
    ASSERT_EQ(diff(mirror[k], source, &gl, dest[k]).calls, 0u);
  }
  EXPECT_GT(emitted, 600u);
}

// Switch between two unrelated contexts A and B: a real context in state A (reached by
// Switch from the defaults) receives Switch(A -> B) and must then read as B.
TEST(StateSwitch, RandomPairsReadAsTheTargetAfterSwitch) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  const Context defaults = fresh_context();
  for (uint64_t pair = 0; pair < 400; ++pair) {
    Context a = fresh_context(), b = fresh_context();
    RandomArgs ra(2000000 + pair, real.pools), rb(3000000 + pair, real.pools);
    random_calls_tracked(ra, a, nullptr, 1 + ra.below(40));
    random_calls_tracked(rb, b, nullptr, 1 + rb.below(40));
    a.get_error();
    b.get_error();
    switch_context(defaults, a, &gl);
    ASSERT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR)) << context_text("Switch(defaults -> A)", pair);
    ASSERT_EQ(compare_state(gl, a), "") << context_text("after Switch(defaults -> A)", pair);
    const EmitStats stats = switch_context(a, b, &gl);
    ASSERT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR)) << context_text("Switch(A -> B)", pair);
    ASSERT_EQ(compare_state(gl, b), "") << context_text("after Switch(A -> B)", pair);
    // At most a call per setter call (broadcasts cover what glBlendFunc & co. set for
    // every unit), the active unit, and what a change of transform feedback object
    // invalidates (its indexed bindings, then the generic binding; GL_COLOR_MATERIAL
    // after a color, a material or glColorMaterial).
    const uint64_t invalidated = kMaxTransformFeedbackBuffers + 1 + 1;
    ASSERT_LE(stats.calls, uint64_t(ra.calls.size() + rb.calls.size() + 2 + invalidated))
        << "Switch emitted more than changed";
    switch_context(b, defaults, &gl);
  }
}

// The full resend restores a context from any state, and costs far more than a Diff.
TEST(StateDiff, FullResendMatchesAndIsTheUpperBound) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  Context c = fresh_context();
  RandomArgs r(4000000, real.pools);
  random_calls_tracked(r, c, nullptr, 60);
  c.get_error();
  const EmitStats full = emit_full(c, &gl);
  ASSERT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
  ASSERT_EQ(compare_state(gl, c), "");
  Context mirror = fresh_context();
  const EmitStats d = diff(mirror, c, &gl, 0);
  EXPECT_LT(d.calls * 10, full.calls);
  EXPECT_LT(d.bytes * 10, full.bytes);
}

}  // namespace
}  // namespace gls::state::test

namespace gls::state::test {
namespace {

// Through a tracking table with local queries: covered pnames come from the tracker
// (here deliberately different from Mesa's), the others from Mesa.
TEST(StateTracking, LocalQueriesAnswerCoveredPnamesWithoutTheChild) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  GlsDispatch table = gl;
  install_tracking(&table);
  install_local_queries(&table);
  Context t = fresh_context();
  current_tracking() = {&t, nullptr};
  table.glDepthFunc(GL_GREATER);  // the tracker only
  current_tracking() = {&t, &gl};
  table.glEnable(GL_BLEND);  // both
  GLint v = 0;
  table.glGetIntegerv(GL_DEPTH_FUNC, &v);
  EXPECT_EQ(v, GL_GREATER);
  gl.glGetIntegerv(GL_DEPTH_FUNC, &v);
  EXPECT_EQ(v, GL_LESS);
  EXPECT_EQ(table.glIsEnabled(GL_BLEND), GL_TRUE);
  GLint max_size = 0, mesa_max_size = -1;
  table.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  gl.glGetIntegerv(GL_MAX_TEXTURE_SIZE, &mesa_max_size);
  EXPECT_EQ(max_size, mesa_max_size);
  EXPECT_GT(max_size, 0);
  current_tracking() = {};
  switch_context(t, fresh_context(), &gl);
}

}  // namespace
}  // namespace gls::state::test

namespace gls::state::test {
namespace {

// glGetError through the local queries: with_child merges the tracker's and Mesa's flags
// (an error only Mesa can know, one both raise, one only the tracker saw) and leaves both
// clear; tracker_only never asks Mesa.
TEST(StateTracking, MergedGlGetErrorReportsTrackedAndUntrackedErrors) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  GlsDispatch table = gl;
  install_tracking(&table);
  install_local_queries(&table);
  install_local_error_query(&table, ErrorSource::with_child);
  Context t = fresh_context();
  current_tracking() = {&t, &gl};
  // Untracked: a 2D texture name bound as a 3D one (object state the tracker has not).
  const GLuint name = real.pools.at("texture").at(GL_TEXTURE_2D)[0];
  table.glBindTexture(GL_TEXTURE_2D, name);
  table.glBindTexture(GL_TEXTURE_3D, name);
  EXPECT_EQ(table.glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(table.glGetError(), GLenum(GL_NO_ERROR));
  table.glDepthFunc(GL_ZERO);  // tracked: both raise it
  EXPECT_EQ(table.glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR));
  current_tracking() = {&t, nullptr};  // the tracker only (a call Mesa never got)
  table.glLineWidth(-1.0f);
  current_tracking() = {&t, &gl};
  EXPECT_EQ(table.glGetError(), GLenum(GL_INVALID_VALUE));
  install_local_error_query(&table, ErrorSource::tracker_only);
  table.glStencilOp(GL_ZERO, GL_ZERO, GL_ONE);  // both raise GL_INVALID_ENUM
  EXPECT_EQ(table.glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM)) << "tracker_only asked Mesa";
  current_tracking() = {};
  table.glBindTexture(GL_TEXTURE_2D, 0);
  switch_context(t, fresh_context(), &gl);
}

}  // namespace
}  // namespace gls::state::test
