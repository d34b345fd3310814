// Unit tests of the dirty bits: per destination, hierarchical (item, group, context),
// sized at run time, and of what Diff clears.
#include <gtest/gtest.h>

#include "glstream/state/context.h"

namespace gls::state {
namespace {

// A table that records nothing: every slot the emitters use does nothing.
struct NullTable {
  GlsDispatch d{};
  NullTable() {
#define GLS_FUNCTION(ret, name, params, args) d.name = nullptr;
#include "glstream/gl_functions.inc"
#undef GLS_FUNCTION
    d.glEnable = [](GLenum) {};
    d.glDisable = [](GLenum) {};
    d.glBlendFuncSeparate = [](GLenum, GLenum, GLenum, GLenum) {};
    d.glDepthFunc = [](GLenum) {};
    d.glViewport = [](GLint, GLint, GLsizei, GLsizei) {};
    d.glActiveTexture = [](GLenum) {};
    d.glBindTexture = [](GLenum, GLuint) {};
  }
};

const ItemInfo& item(ItemId id) { return kItems[id]; }
uint32_t group_instance(ItemId id, unsigned unit = 0) { return kGroups[kItems[id].group].first_instance + unit; }

TEST(StateBits, BitVectorSizedAtRunTime) {
  BitVector b(300);
  EXPECT_EQ(b.size(), 300u);
  EXPECT_FALSE(b.any());
  b.set(299);
  b.set(0);
  EXPECT_TRUE(b.test(299));
  EXPECT_EQ(b.count(), 2u);
  b.set_all();
  EXPECT_EQ(b.count(), 300u);  // no bits beyond the size
  b.reset(5);
  EXPECT_FALSE(b.test(5));
  b.reset_all();
  EXPECT_FALSE(b.any());
}

TEST(StateBits, ASetterMarksItemGroupAndContextForEveryDestination) {
  Context c(300);
  EXPECT_EQ(c.dirty().destinations(), 300u);
  for (unsigned d : {0u, 63u, 64u, 255u, 299u}) EXPECT_FALSE(c.dirty().context(d));
  c.glDepthFunc(GL_GREATER);
  for (unsigned d : {0u, 63u, 64u, 255u, 299u}) {
    EXPECT_TRUE(c.dirty().context(d));
    EXPECT_TRUE(c.dirty().group(group_instance(kItem_depth_func), d));
    EXPECT_TRUE(c.dirty().item(item(kItem_depth_func).first_instance, d));
    EXPECT_FALSE(c.dirty().item(item(kItem_blend_func).first_instance, d));
    EXPECT_FALSE(c.dirty().group(group_instance(kItem_blend_func), d));
    EXPECT_EQ(c.dirty().count_items(d), 1u);
  }
}

TEST(StateBits, SettingTheSameValueMarksNothing) {
  Context c;
  c.glDepthFunc(GL_LESS);  // the default
  EXPECT_FALSE(c.dirty().context(0));
  c.glEnable(GL_DITHER);  // on by default
  EXPECT_FALSE(c.dirty().context(0));
}

TEST(StateBits, InvalidArgumentsMarkNothingAndRecordTheError) {
  Context c;
  c.glDepthFunc(GL_TEXTURE_2D);
  EXPECT_FALSE(c.dirty().context(0));
  EXPECT_EQ(c.get_error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(c.get_error(), GLenum(GL_NO_ERROR));
  c.glLineWidth(-1);
  c.glDepthFunc(GL_TEXTURE_2D);  // the first error is kept
  EXPECT_EQ(c.get_error(), GLenum(GL_INVALID_VALUE));
}

TEST(StateBits, DiffClearsOnlyItsDestinationAndWalksDirtyGroups) {
  NullTable t;
  Context source, mirror0, mirror1;
  source.glDepthFunc(GL_GREATER);
  source.glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  EmitStats s = diff(mirror0, source, &t.d, 7);
  EXPECT_EQ(s.calls, 2u);
  EXPECT_FALSE(source.dirty().context(7));
  EXPECT_FALSE(source.dirty().group(group_instance(kItem_depth_func), 7));
  EXPECT_FALSE(source.dirty().item(item(kItem_blend_func).first_instance, 7));
  EXPECT_TRUE(source.dirty().context(8));
  EXPECT_TRUE(source.dirty().item(item(kItem_blend_func).first_instance, 8));
  GLint v = 0;
  ASSERT_TRUE(mirror0.get_integerv(GL_DEPTH_FUNC, &v));
  EXPECT_EQ(v, GL_GREATER);
  // A change back to what destination 7 already has is dirty but emits nothing there.
  source.glDepthFunc(GL_LESS);
  source.glDepthFunc(GL_GREATER);
  EXPECT_EQ(diff(mirror0, source, &t.d, 7).calls, 0u);
  EXPECT_FALSE(source.dirty().context(7));
  // Destination 8 still gets both.
  EXPECT_EQ(diff(mirror1, source, &t.d, 8).calls, 2u);
}

TEST(StateBits, PerUnitItemsHaveABitPerUnitAndRestoreTheActiveUnit) {
  NullTable t;
  static std::vector<GLenum> active_calls;
  active_calls.clear();
  t.d.glActiveTexture = [](GLenum e) { active_calls.push_back(e); };
  Context source, mirror;
  source.glActiveTexture(GL_TEXTURE5);
  source.glBindTexture(GL_TEXTURE_2D, 9);
  source.glActiveTexture(GL_TEXTURE2);
  const uint32_t unit5 = item(kItem_texture_binding_2d).first_instance + 5;
  EXPECT_TRUE(source.dirty().item(unit5, 0));
  EXPECT_FALSE(source.dirty().item(unit5 - 1, 0));
  EXPECT_TRUE(source.dirty().group(group_instance(kItem_texture_binding_2d, 5), 0));
  EXPECT_FALSE(source.dirty().group(group_instance(kItem_texture_binding_2d, 4), 0));
  const EmitStats s = diff(mirror, source, &t.d, 0);
  // glBindTexture on unit 5, then the active unit back to what the source has.
  EXPECT_EQ(active_calls, (std::vector<GLenum>{GL_TEXTURE5, GL_TEXTURE2}));
  EXPECT_EQ(s.calls, 3u);
  GLint bound = 0;
  mirror.glActiveTexture(GL_TEXTURE5);
  ASSERT_TRUE(mirror.get_integerv(GL_TEXTURE_BINDING_2D, &bound));
  EXPECT_EQ(bound, 9);
}

TEST(StateBits, ALateDestinationGetsEverythingChangedSinceTheDefaults) {
  NullTable t;
  Context source, mirror;
  source.glDepthFunc(GL_GREATER);
  source.glEnable(GL_BLEND);
  EXPECT_EQ(diff(mirror, source, &t.d, 3).calls, 2u);
  Context late;
  source.add_destination(3);
  EXPECT_EQ(diff(late, source, &t.d, 3).calls, 2u);
}

TEST(StateBits, ContextsAreIndependentObjects) {
  Context a, b;
  a.glDepthFunc(GL_NEVER);
  GLint v = 0;
  ASSERT_TRUE(b.get_integerv(GL_DEPTH_FUNC, &v));
  EXPECT_EQ(v, GL_LESS);
  EXPECT_FALSE(b.dirty().context(0));
}

TEST(StateQueries, UncoveredPnamesAreNotAnswered) {
  Context c;
  GLint v[4] = {7, 7, 7, 7};
  EXPECT_FALSE(c.get_integerv(GL_MAX_TEXTURE_SIZE, v));
  EXPECT_EQ(v[0], 7);
  c.glEnable(GL_LIGHTING);
  c.raster_pos(0, 0, 0, 1);  // a glRasterPos under lighting: the raster position is GL's
  EXPECT_FALSE(c.get_integerv(GL_CURRENT_RASTER_POSITION, v));
  EXPECT_EQ(v[0], 7);
  EXPECT_EQ(Context::component_count(GL_VIEWPORT), 4);
  EXPECT_EQ(Context::component_count(GL_MAX_TEXTURE_SIZE), 0);
}

}  // namespace
}  // namespace gls::state
