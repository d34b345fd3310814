// Materials and GL_COLOR_MATERIAL against Mesa: random sequences of only the calls that
// interact (glEnable/glDisable(GL_COLOR_MATERIAL), glColor, glColorMaterial, glMaterial),
// so that the color tracking is exercised far more often than in the full differential;
// then Diff of such contexts into a real one.
#include <gtest/gtest.h>

#include "state_oracle.h"

namespace gls::state::test {
namespace {

void random_material_call(RandomArgs& r, const GlsDispatch* d) {
  static const GLenum faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
  static const GLenum modes[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
  static const GLenum pnames[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE,
                                  GL_SHININESS, GL_COLOR_INDEXES};
  const GLenum face = faces[r.below(3)];
  GLfloat v[4];
  for (auto& x : v) x = GLfloat(r.real(-1.5, 1.5));
  switch (r.below(5)) {
    case 0:
      r.log("glEnable(GL_COLOR_MATERIAL)", {});
      d->glEnable(GL_COLOR_MATERIAL);
      break;
    case 1:
      r.log("glDisable(GL_COLOR_MATERIAL)", {});
      d->glDisable(GL_COLOR_MATERIAL);
      break;
    case 2:
      r.log("glColor4fv", {r.show(v)});
      d->glColor4fv(v);
      r.flush_material();
      break;
    case 3: {
      const GLenum mode = modes[r.below(5)];
      r.log("glColorMaterial", {r.show(face), r.show(mode)});
      d->glColorMaterial(face, mode);
      break;
    }
    default: {
      const GLenum pname = pnames[r.below(7)];
      if (pname == GL_SHININESS) v[0] = GLfloat(r.real(0, 128));
      r.log("glMaterialfv", {r.show(face), r.show(pname), r.show(v)});
      d->glMaterialfv(face, pname, v);
      r.flush_material();
      break;
    }
  }
}

std::string calls_text(const RandomArgs& r) {
  std::string s;
  for (const auto& c : r.calls) s += "  " + c + "\n";
  return s;
}

TEST(StateMaterials, ColorMaterialFollowsTheColorAsInMesa) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  const Context defaults = fresh_context();
  Context previous = fresh_context();
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    switch_context(previous, defaults, &gl);
    GLfloat shininess = 0;
    gl.glGetMaterialfv(GL_FRONT, GL_SHININESS, &shininess);
    Context t = fresh_context();
    RandomArgs r(5000000 + seed, real.pools);
    current_tracking() = {&t, &gl};
    const int length = 1 + r.below(12);
    for (int k = 0; k < length; ++k) random_material_call(r, tracking_table());
    current_tracking() = {};
    ASSERT_EQ(gl.glGetError(), t.get_error()) << calls_text(r);
    ASSERT_EQ(compare_state(gl, t), "") << "seed " << seed << "\n" << calls_text(r);
    previous = std::move(t);
  }
  switch_context(previous, defaults, &gl);
}

// Diff between such contexts: a real context receiving each Diff reads as the source.
TEST(StateMaterials, DiffRestoresMaterialsUnderColorMaterial) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  Context source = fresh_context(), mirror = fresh_context();
  for (uint64_t round = 0; round < 1500; ++round) {
    RandomArgs r(6000000 + round, real.pools);
    current_tracking() = {&source, nullptr};
    const int length = 1 + r.below(6);
    for (int k = 0; k < length; ++k) random_material_call(r, tracking_table());
    current_tracking() = {};
    source.get_error();
    diff(mirror, source, &gl, 0);
    ASSERT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
    ASSERT_EQ(compare_state(gl, source), "") << "round " << round << "\n" << calls_text(r);
  }
}

}  // namespace
}  // namespace gls::state::test
