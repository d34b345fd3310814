// Image units beyond the random oracle (StateDifferential binds random pool names with
// random arguments): the unit count, which textures keep `layered` and `layer`, a
// generated name that has no target yet, every argument Mesa refuses, and deletion of a
// bound texture. Each step is compared with a real Mesa context driven through the
// tracking dispatch (every image unit's fields, by glGet*i_v).
#include <gtest/gtest.h>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateImageUnits : public TrackedMesaTest {};

TEST_F(StateImageUnits, LimitsAreMesas) { expect_limits_as_mesa({{GL_MAX_IMAGE_UNITS, Limits{}.max_image_units}}); }

TEST_F(StateImageUnits, BindingsAndErrorsAsMesa) {
  GLuint textures[3] = {};
  track->glGenTextures(3, textures);
  track->glBindTexture(GL_TEXTURE_2D_ARRAY, textures[0]);
  track->glBindTexture(GL_TEXTURE_2D, textures[1]);  // textures[2]: generated, never bound
  track->glBindTexture(GL_TEXTURE_2D, 0);
  expect_same_error_and_state("textures made");

  track->glBindImageTexture(1, textures[0], 2, GL_TRUE, 3, GL_READ_WRITE, GL_RGBA8);
  expect_same_error_and_state("an array texture keeps layered and layer");
  track->glBindImageTexture(2, textures[1], 0, GL_TRUE, 5, GL_WRITE_ONLY, GL_R32F);
  expect_same_error_and_state("a 2D texture does not");
  track->glBindImageTexture(3, textures[2], 1, GL_TRUE, 1, GL_READ_ONLY, GL_RG16_SNORM);
  expect_same_error_and_state("a name without a target");
  track->glBindImageTexture(0, 0, 4, GL_TRUE, 2, GL_WRITE_ONLY, GL_RG8);
  expect_same_error_and_state("no texture");

  const struct {
    const char* step;
    GLuint unit, texture;
    GLint level, layer;
    GLenum access, format;
  } refused[] = {
      {"unit past GL_MAX_IMAGE_UNITS", GLuint(Limits{}.max_image_units), textures[0], 0, 0, GL_READ_ONLY, GL_R8},
      {"negative level", 4, textures[0], -1, 0, GL_READ_ONLY, GL_R8},
      {"negative layer", 4, textures[0], 0, -1, GL_READ_ONLY, GL_R8},
      {"access not an access", 4, textures[0], 0, 0, GL_RGBA, GL_R8},
      {"format without image support", 4, textures[0], 0, 0, GL_READ_ONLY, GL_RGB8},
      {"a name never generated", 4, 777, 0, 0, GL_READ_ONLY, GL_R8},
  };
  for (const auto& r : refused) {
    track->glBindImageTexture(r.unit, r.texture, r.level, GL_FALSE, r.layer, r.access, r.format);
    expect_same_error_and_state(r.step);
  }

  track->glBindImageTexture(5, textures[0], 0, GL_FALSE, 1, GL_READ_ONLY, GL_R32UI);
  track->glDeleteTextures(1, &textures[0]);  // units 1 and 5 return to their defaults
  expect_same_error_and_state("a bound texture deleted");
  track->glBindImageTexture(6, textures[0], 0, GL_FALSE, 0, GL_READ_ONLY, GL_R8);
  expect_same_error_and_state("a deleted name");
}

}  // namespace
}  // namespace gls::state::test
