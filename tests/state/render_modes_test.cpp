// The render mode, selection and feedback buffers, name stack and pixel maps against Mesa
// step by step (beyond the random differential, legacy_oracle.cpp): the cases whose
// order of checks or limits a short random sequence rarely reaches.
#include <cmath>
#include <limits>
#include <vector>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateRenderModes : public TrackedMesaTest {
 protected:
  void expect_same(const char* step) {
    EXPECT_EQ(gl->glGetError(), t.get_error()) << step;
    long forwarded = 0;
    EXPECT_EQ(compare_legacy_state(*gl, t, &forwarded), "") << step;
    EXPECT_EQ(forwarded, 0) << step;  // every map through every form answered
  }
  GLuint selection[8] = {};
  GLfloat feedback[8] = {};
};

TEST_F(StateRenderModes, LimitsAreMesas) {
  expect_limits_as_mesa({{GL_MAX_NAME_STACK_DEPTH, t.limits().max_name_stack_depth},
                         {GL_MAX_PIXEL_MAP_TABLE, t.limits().max_pixel_map_table}});
}

TEST_F(StateRenderModes, SelectionWithoutABufferIsEnteredWithAnError) {
  track->glRenderMode(GL_SELECT);  // no glSelectBuffer yet: GL_INVALID_OPERATION, mode set
  expect_same("glRenderMode(GL_SELECT) before glSelectBuffer");
  track->glSelectBuffer(8, selection);  // refused while selecting
  expect_same("glSelectBuffer in GL_SELECT");
  track->glRenderMode(GL_RENDER);
  track->glSelectBuffer(-1, selection);
  expect_same("glSelectBuffer(-1)");
  track->glSelectBuffer(8, selection);
  track->glRenderMode(GL_FEEDBACK);  // no feedback buffer
  expect_same("glRenderMode(GL_FEEDBACK) before glFeedbackBuffer");
  track->glFeedbackBuffer(8, GL_3D, feedback);
  expect_same("glFeedbackBuffer in GL_FEEDBACK");
  track->glRenderMode(GL_RENDER);
  track->glFeedbackBuffer(4, GL_3D_COLOR, nullptr);  // a null buffer: size 0
  expect_same("glFeedbackBuffer(4, null)");
  track->glFeedbackBuffer(-1, GL_RED, feedback);
  expect_same("glFeedbackBuffer(-1, GL_RED)");
  track->glFeedbackBuffer(8, GL_RED, feedback);
  expect_same("glFeedbackBuffer(8, GL_RED)");
  track->glFeedbackBuffer(8, GL_4D_COLOR_TEXTURE, feedback);
  track->glRenderMode(GL_RED);  // the old mode is left, the new one refused
  expect_same("glRenderMode(GL_RED)");
}

TEST_F(StateRenderModes, NameStackAsMesa) {
  track->glPushName(1);  // ignored outside GL_SELECT
  track->glLoadName(2);
  track->glPopName();
  expect_same("name stack calls in GL_RENDER");
  track->glSelectBuffer(8, selection);
  track->glRenderMode(GL_SELECT);
  track->glLoadName(3);  // an empty stack
  expect_same("glLoadName on an empty stack");
  track->glPopName();
  expect_same("glPopName on an empty stack");
  for (int i = 0; i <= t.limits().max_name_stack_depth; ++i) {
    track->glPushName(GLuint(i));
    expect_same(i < t.limits().max_name_stack_depth ? "glPushName" : "glPushName past the maximum depth");
  }
  track->glLoadName(5);
  track->glRenderMode(GL_FEEDBACK);  // leaving GL_SELECT empties the stack (the mode refused: no buffer)
  expect_same("glRenderMode(GL_FEEDBACK) from GL_SELECT");
  track->glRenderMode(GL_SELECT);
  track->glPushName(1);
  track->glPushName(2);
  track->glInitNames();
  expect_same("glInitNames");
  track->glPushName(1);
  track->glRenderMode(GL_RENDER);
  track->glInitNames();  // in any mode
  expect_same("glRenderMode(GL_RENDER), glInitNames");
}

TEST_F(StateRenderModes, PixelMapsAsMesa) {
  std::vector<GLfloat> f(300);
  std::vector<GLuint> ui(300);
  std::vector<GLushort> us(300);
  for (size_t i = 0; i < f.size(); ++i) {
    f[i] = GLfloat(i) * 1.37f - 40.3f;
    ui[i] = GLuint(i * 2654435761u);
    us[i] = GLushort(i * 40503u);
  }
  for (GLenum map = GL_PIXEL_MAP_I_TO_I; map <= GL_PIXEL_MAP_A_TO_A; ++map) {
    for (GLsizei size : {0, 1, 3, 4, 256, 257}) {
      track->glPixelMapfv(map, size, f.data());
      expect_same("glPixelMapfv");
      track->glPixelMapuiv(map, size, ui.data());
      expect_same("glPixelMapuiv");
      track->glPixelMapusv(map, size, us.data());
      expect_same("glPixelMapusv");
    }
    track->glPixelMapfv(map, 8, f.data() + 30);  // index values near zero, color values in [0, 1]
    expect_same("glPixelMapfv of small values");
  }
  track->glPixelMapfv(GL_RED, 3, f.data());  // the size is checked before the map
  expect_same("glPixelMapfv(GL_RED, 3)");
  track->glPixelMapfv(GL_RED, 4, f.data());
  expect_same("glPixelMapfv(GL_RED, 4)");
}

// GL_PIXEL_MAP_I_TO_I keeps any float: glGetPixelMapuiv's FLOAT_TO_UINT of a value out of
// GLuint's range is C's undefined behaviour, compiled by Mesa as x86-64's cvttsd2si (low 32
// bits of the 64-bit conversion, 0 past it or for NaN), and glGetPixelMapusv's CLAMP lets
// NaN through. Every power of two from 2^-24 to 2^80, its neighbours and their negatives,
// the values next to 2^31 and 2^32 (the product with 4294967295.0 meets 2^63 there),
// infinities and NaN, through the three forms.
TEST_F(StateRenderModes, IndexMapConvertsAsMesa) {
  std::vector<GLfloat> values;
  for (int e = -24; e <= 80; ++e) {
    const GLfloat p = std::ldexp(1.0f, e);
    for (GLfloat v : {p, std::nextafter(p, 0.0f), std::nextafter(p, 1e30f), p * 1.5f}) {
      values.push_back(v);
      values.push_back(-v);
    }
  }
  for (GLfloat v : {2147483520.0f, 2147483648.0f, 2147483904.0f, 4294967040.0f, 4294967296.0f, 0.0f, -0.0f,
                    std::numeric_limits<GLfloat>::infinity(), -std::numeric_limits<GLfloat>::infinity(),
                    std::numeric_limits<GLfloat>::quiet_NaN(), 123456.7f, 0.001f})
    values.push_back(v);
  for (size_t at = 0; at < values.size(); at += 256) {
    const GLsizei size = GLsizei(std::min<size_t>(256, values.size() - at));
    track->glPixelMapfv(GL_PIXEL_MAP_I_TO_I, size, values.data() + at);
    expect_same("glPixelMapfv(GL_PIXEL_MAP_I_TO_I) of values across the float range");
  }
}

TEST_F(StateRenderModes, PixelMapsThroughBuffersAreLeftToGl) {
  GLuint buffer = 0;
  gl->glGenBuffers(1, &buffer);
  track->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
  track->glBufferData(GL_PIXEL_UNPACK_BUFFER, 64, nullptr, GL_STATIC_DRAW);
  EXPECT_EQ(gl->glGetError(), t.get_error());
  track->glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, nullptr);  // the size first: the tracker's error
  EXPECT_EQ(gl->glGetError(), t.get_error());
  const uint64_t before = t.pixel_map_calls_left_to_gl();
  track->glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, nullptr);
  EXPECT_EQ(t.pixel_map_calls_left_to_gl(), before + 1);
  gl->glGetError();
  t.get_error();
  double size = 0;
  EXPECT_FALSE(t.legacy_query(GL_PIXEL_MAP_R_TO_R_SIZE, &size));  // left to GL
  GLfloat values[4];
  EXPECT_FALSE(t.get_pixel_mapfv(GL_PIXEL_MAP_R_TO_R, values));
  track->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  const GLfloat half[2] = {0.5f, 2.0f};
  track->glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, half);  // known again
  expect_same("glPixelMapfv without a buffer again");
  track->glBindBuffer(GL_PIXEL_PACK_BUFFER, buffer);  // a query into a pack buffer: GL's
  EXPECT_FALSE(t.get_pixel_mapfv(GL_PIXEL_MAP_R_TO_R, values));
  track->glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  gl->glDeleteBuffers(1, &buffer);
}

TEST_F(StateRenderModes, PushAndPopAttribLeaveThemAlone) {
  const GLfloat values[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  track->glSelectBuffer(8, selection);
  track->glPushAttrib(GL_ALL_ATTRIB_BITS);
  track->glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, values);
  track->glRenderMode(GL_SELECT);
  track->glPushName(4);
  track->glPopAttrib();
  t.take_inexact_pop();
  expect_same("glPopAttrib(GL_ALL_ATTRIB_BITS)");
  track->glRenderMode(GL_RENDER);
}

TEST_F(StateRenderModes, ClientArrayEnablesPerVertexArrayAndUnit) {
  track->glEnableClientState(GL_VERTEX_ARRAY);
  track->glEnable(GL_COLOR_ARRAY);  // Mesa takes the array caps in glEnable too
  track->glClientActiveTexture(GL_TEXTURE3);
  track->glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  expect_same("enables on unit 3");
  track->glClientActiveTexture(GL_TEXTURE0);
  expect_same("unit 0");
  track->glEnableClientState(GL_RED);
  expect_same("glEnableClientState(GL_RED)");
  track->glEnableClientState(GL_PRIMITIVE_RESTART_NV);
  expect_same("glEnableClientState(GL_PRIMITIVE_RESTART_NV)");
  EXPECT_EQ(compare_state(*gl, t), "");
  GLuint vao = 0;
  track->glGenVertexArrays(1, &vao);
  track->glBindVertexArray(vao);  // another VAO: its own enables
  expect_same("a generated VAO bound");
  track->glInterleavedArrays(GL_T2F_C4F_N3F_V3F, -1, nullptr);
  expect_same("glInterleavedArrays(stride -1)");
  track->glInterleavedArrays(GL_RED, 0, nullptr);
  expect_same("glInterleavedArrays(GL_RED)");
  track->glEnableClientState(GL_EDGE_FLAG_ARRAY);
  track->glEnableClientState(GL_FOG_COORD_ARRAY);
  track->glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, nullptr);
  expect_same("glInterleavedArrays(GL_T2F_C4F_N3F_V3F)");
  track->glInterleavedArrays(GL_V2F, 0, nullptr);
  expect_same("glInterleavedArrays(GL_V2F)");
  track->glInterleavedArrays(GL_V3F, 0, nullptr);  // no pointer past the first: no error
  expect_same("glInterleavedArrays(GL_V3F)");
  track->glBindVertexArray(0);
  expect_same("the default VAO again");
  track->glDisable(GL_VERTEX_ARRAY);
  track->glDisableClientState(GL_PRIMITIVE_RESTART_NV);
  expect_same("disabled");
  EXPECT_EQ(compare_state(*gl, t), "");
  reset_legacy_state(*gl);
}

}  // namespace
}  // namespace gls::state::test
