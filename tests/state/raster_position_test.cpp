// The current raster position against Mesa bit for bit (raster_position.cpp): glWindowPos
// in every form, glRasterPos through random matrices, viewports, depth ranges and clip
// modes, glBitmap's move, the render modes, glPushAttrib/glPopAttrib, display lists, and
// the pipelines the tracker leaves to GL (lighting, texgen, clip planes, programs).
// GLS_RASTER_ROUNDS=N for a longer run of the random ones.
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

long rounds() {
  const char* s = std::getenv("GLS_RASTER_ROUNDS");
  return s ? std::atol(s) : 2000;
}

class StateRasterPosition : public TrackedMesaTest {
 protected:
  // Every raster pname through glGetFloatv and glGetDoublev, bit for bit, and the other
  // forms through the shared oracle (compare_state); "" if all agree.
  std::string raster_diff() {
    std::string out;
    for (size_t k = 0; k < kRasterPnameCount; ++k) {
      const GLenum pname = kRasterPnames[k].pname;
      GLfloat mf[4], rf[4];
      GLdouble md[4], rd[4];
      std::memset(mf, 0x5a, sizeof mf), std::memset(rf, 0x5a, sizeof rf);
      std::memset(md, 0x5a, sizeof md), std::memset(rd, 0x5a, sizeof rd);
      gl->glGetFloatv(pname, rf);
      gl->glGetDoublev(pname, rd);
      const bool answered = t.get_floatv(pname, mf) && t.get_doublev(pname, md);
      const GLenum real_error = gl->glGetError(), mine_error = t.get_error();
      if (!answered) {
        out += std::string(kRasterPnames[k].name) + ": not answered\n";
        continue;
      }
      if (std::memcmp(mf, rf, sizeof mf) != 0 || std::memcmp(md, rd, sizeof md) != 0) {
        char line[256];  // (%a: every bit)
        std::snprintf(line, sizeof line, "%s: mesa %a %a %a %a, tracker %a %a %a %a\n", kRasterPnames[k].name, rf[0],
                      rf[1], rf[2], rf[3], mf[0], mf[1], mf[2], mf[3]);
        out += line;
      }
      if (real_error != mine_error) out += std::string(kRasterPnames[k].name) + ": errors differ\n";
    }
    return out + compare_raster_position(*gl, t) + compare_state(*gl, t);
  }
  void expect_same(const std::string& step) {
    EXPECT_EQ(gl->glGetError(), t.get_error()) << step;
    EXPECT_TRUE(t.raster_position().known) << step;
    EXPECT_EQ(raster_diff(), "") << step;
  }
  // The tracker leaves the raster pnames to GL (GL_CURRENT_RASTER_INDEX, a constant, aside).
  void expect_left_to_gl(const std::string& step) {
    EXPECT_EQ(gl->glGetError(), t.get_error()) << step;
    EXPECT_FALSE(t.raster_position().known) << step;
    GLfloat p[4];
    EXPECT_FALSE(t.get_floatv(GL_CURRENT_RASTER_POSITION, p)) << step;
    EXPECT_FALSE(t.get_floatv(GL_CURRENT_RASTER_POSITION_VALID, p)) << step;
  }
  // Random current values the raster position copies.
  void random_current_values(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-2, 2);
    track->glColor4f(u(rng), u(rng), u(rng), u(rng));
    track->glSecondaryColor3f(u(rng), u(rng), u(rng));
    track->glFogCoordf(u(rng));
    for (GLenum unit = 0; unit < 8; ++unit) {
      const GLfloat tc[4] = {u(rng), u(rng), u(rng), u(rng)};
      track->glMultiTexCoord4fv(GL_TEXTURE0 + unit, tc);
    }
    track->glFogi(GL_FOG_COORD_SRC, rng() % 2 ? GL_FOG_COORD : GL_FRAGMENT_DEPTH);
  }
};

TEST_F(StateRasterPosition, DefaultsAreMesas) { expect_same("a fresh context"); }

TEST_F(StateRasterPosition, WindowPosInEveryFormIsExact) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-0.5f, 1.5f);
  for (int round = 0; round < 40; ++round) {
    random_current_values(rng);
    track->glDepthRange(u(rng), u(rng));
    const GLfloat f[4] = {u(rng) * 60, u(rng) * 40, u(rng), u(rng)};
    const GLdouble d[4] = {f[0], f[1], f[2], f[3]};
    const GLint i[4] = {GLint(f[0]), GLint(f[1]), round % 2, 1};
    const GLshort s[4] = {GLshort(i[0]), GLshort(i[1]), GLshort(i[2]), 1};
    const std::string at = " round " + std::to_string(round);
    switch (round % 12) {
      case 0: track->glWindowPos2s(s[0], s[1]), track->glWindowPos3sv(s); break;
      case 1: track->glWindowPos2i(i[0], i[1]), track->glWindowPos3iv(i); break;
      case 2: track->glWindowPos2f(f[0], f[1]), track->glWindowPos3fv(f); break;
      case 3: track->glWindowPos2d(d[0], d[1]), track->glWindowPos3dv(d); break;
      case 4: track->glWindowPos2sv(s), track->glWindowPos3s(s[0], s[1], s[2]); break;
      case 5: track->glWindowPos2iv(i), track->glWindowPos3i(i[0], i[1], i[2]); break;
      case 6: track->glWindowPos2fv(f), track->glWindowPos3f(f[0], f[1], f[2]); break;
      case 7: track->glWindowPos2dv(d), track->glWindowPos3d(d[0], d[1], d[2]); break;
      case 8: track->glWindowPos4sMESA(s[0], s[1], s[2], s[3]), track->glWindowPos4svMESA(s); break;
      case 9: track->glWindowPos4iMESA(i[0], i[1], i[2], i[3]), track->glWindowPos4ivMESA(i); break;
      case 10: track->glWindowPos4fMESA(f[0], f[1], f[2], f[3]), track->glWindowPos4fvMESA(f); break;
      default: track->glWindowPos4dMESA(d[0], d[1], d[2], d[3]), track->glWindowPos4dvMESA(d); break;
    }
    expect_same("glWindowPos" + at);
    // The ARB and MESA aliases reach the same setter (gl.xml aliases are followed).
    track->glWindowPos3fARB(f[1], f[0], f[2]);
    expect_same("glWindowPos3fARB" + at);
    track->glWindowPos2dMESA(d[2], d[3]);
    expect_same("glWindowPos2dMESA" + at);
  }
}

// The fixed-function path of st_RasterPos (_mesa_RasterPos), mirrored operation for
// operation: every component bit for bit, through random matrices (loaded and built by
// every matrix operation), viewports with fractions, depth ranges, clip control,
// GL_RASTER_POSITION_UNCLIPPED_IBM, GL_DEPTH_CLAMP, the fog coordinate source and
// texture matrices on every coordinate set.
TEST_F(StateRasterPosition, RasterPosMatchesMesaBitForBit) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-2, 2);
  const long n = rounds();
  long valid = 0;
  for (long round = 0; round < n; ++round) {
    const std::string at = " round " + std::to_string(round);
    for (GLenum mode : {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE}) {
      track->glMatrixMode(mode);
      if (mode == GL_TEXTURE) track->glActiveTexture(GL_TEXTURE0 + rng() % 8);
      GLfloat m[16];
      for (GLfloat& x : m) x = u(rng);
      if (rng() % 4) {  // near the identity: more positions inside the volume
        for (int i = 0; i < 16; ++i) m[i] = i % 5 == 0 ? 1.0f : 0.1f * m[i];
      }
      switch (rng() % 7) {
        case 0: track->glLoadMatrixf(m); break;
        case 1: track->glLoadIdentity(), track->glRotatef(u(rng) * 180, u(rng), u(rng), u(rng)); break;
        case 2:
          track->glLoadIdentity(), track->glFrustum(-1 - u(rng) * 0.4, 1, -1, 1 + u(rng) * 0.4, 0.5, 8);
          if (mode == GL_PROJECTION) track->glTranslatef(0, 0, -2 + u(rng) * 0.1f);  // in front of the near plane
          break;
        case 3: track->glLoadIdentity(), track->glOrtho(-2, 1 + u(rng), -1.5, 2, -3 + u(rng), 4); break;
        case 4: track->glLoadMatrixf(m), track->glTranslatef(u(rng), u(rng), u(rng)); break;
        case 5: track->glLoadMatrixf(m), track->glScalef(u(rng), u(rng), u(rng)); break;
        default: track->glLoadMatrixf(m), track->glMultMatrixf(m), track->glRotatef(u(rng) * 90, 0, 0, 1); break;
      }
    }
    track->glActiveTexture(GL_TEXTURE0);
    track->glViewportIndexedf(0, u(rng) * 20, u(rng) * 20, 1 + std::abs(u(rng)) * 30, 1 + std::abs(u(rng)) * 30);
    track->glDepthRange(u(rng), u(rng));
    track->glClipControl(rng() % 2 ? GL_UPPER_LEFT : GL_LOWER_LEFT,
                         rng() % 2 ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
    (rng() % 2 ? track->glEnable : track->glDisable)(GL_RASTER_POSITION_UNCLIPPED_IBM);
    (rng() % 2 ? track->glEnable : track->glDisable)(GL_DEPTH_CLAMP);
    random_current_values(rng);
    track->glWindowPos2f(-1000, -1000);  // (an invalid position leaves the rest as it was)
    const GLfloat v[4] = {u(rng), u(rng), u(rng), rng() % 4 ? 1.0f : u(rng)};
    switch (round % 4) {
      case 0: track->glRasterPos4fv(v); break;
      case 1: track->glRasterPos3f(v[0], v[1], v[2]); break;
      case 2: track->glRasterPos2d(v[0], v[1]); break;
      default: track->glRasterPos4d(v[0], v[1], v[2], v[3]); break;
    }
    valid += t.raster_position().valid;
    const Values& w = t.values();
    char state[160];
    std::snprintf(state, sizeof state, " (depth range %a %a, clamp %d, unclipped %d, clip depth %#x, origin %#x)",
                  w.depth_range[0][0], w.depth_range[0][1], w.depth_clamp[0], w.raster_position_unclipped_ibm[0],
                  w.clip_depth_mode[0], w.clip_origin[0]);
    ASSERT_NO_FATAL_FAILURE(expect_same("glRasterPos" + at + state));
    if (HasFailure()) break;
  }
  std::printf("%ld glRasterPos calls, %ld valid, every component equal to Mesa's bit for bit\n", n, valid);
  EXPECT_GT(valid * 10, n);  // both outcomes reached
  EXPECT_LT(valid * 10, n * 9);
}

TEST_F(StateRasterPosition, UnmirroredPipelinesAreLeftToGl) {
  track->glEnable(GL_LIGHTING);
  track->glRasterPos2f(0, 0);
  expect_left_to_gl("glRasterPos with lighting");
  track->glBitmap(0, 0, 0, 0, 1, 1, nullptr);
  expect_left_to_gl("glBitmap after it");
  track->glBitmap(-1, 0, 0, 0, 1, 1, nullptr);  // its size error is still the tracker's
  expect_left_to_gl("glBitmap(-1) after it");
  track->glWindowPos2f(3, 4);  // sets every component again
  expect_same("glWindowPos after it");
  track->glDisable(GL_LIGHTING);
  track->glActiveTexture(GL_TEXTURE5);
  track->glEnable(GL_TEXTURE_GEN_T);
  track->glRasterPos2f(0, 0);
  expect_left_to_gl("glRasterPos with texgen on coordinate set 5");
  track->glDisable(GL_TEXTURE_GEN_T);
  track->glActiveTexture(GL_TEXTURE0);
  track->glRasterPos2f(0.25f, 0.5f);
  expect_same("glRasterPos without texgen");
  track->glEnable(GL_CLIP_PLANE3);
  track->glRasterPos2f(0.25f, 0.5f);
  expect_left_to_gl("glRasterPos with a clip plane");
  track->glDisable(GL_CLIP_PLANE3);
  track->glRasterPos2f(0.25f, 0.5f);
  track->glUseProgram(real.pools.at("program").at(0)[0]);
  track->glRasterPos2f(0.5f, 0.5f);
  expect_left_to_gl("glRasterPos with a program");
  track->glUseProgram(0);
  track->glRasterPos2f(0.5f, 0.5f);
  expect_same("glRasterPos without one");
  track->glUseProgram(real.pools.at("program").at(0)[0]);
  track->glBitmap(0, 0, 0, 0, 1, 1, nullptr);  // _mesa_valid_to_render: the program's validity
  expect_left_to_gl("glBitmap with a program");
}

TEST_F(StateRasterPosition, BitmapMovesAValidPosition) {
  track->glWindowPos2f(10.5f, 3.25f);
  track->glBitmap(0, 0, 1, 1, 1.125f, -2.5f, nullptr);
  expect_same("glBitmap(0, 0)");
  track->glBitmap(-1, 0, 1, 1, 1, 1, nullptr);
  expect_same("glBitmap(-1, 0): GL_INVALID_VALUE, no move");
  track->glBitmap(0, -1, 1, 1, 1, 1, nullptr);
  expect_same("glBitmap(0, -1)");
  const GLubyte bits[8] = {0xff, 0x81, 0x81, 0xff, 0xff, 0x81, 0x81, 0xff};
  track->glBitmap(8, 8, 0, 0, 8.0f, 0.0f, bits);
  expect_same("glBitmap(8, 8) drawn");
  track->glRasterPos2f(5, 5);  // outside the volume: invalid
  expect_same("an invalid position");
  track->glBitmap(0, 0, 0, 0, 100, 100, nullptr);
  expect_same("glBitmap at an invalid position: no move");
  // Neither moves it (not tracked: into Mesa alone).
  gl->glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, bits);
  track->glWindowPos2f(1, 2);
  gl->glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bits);
  gl->glCopyPixels(0, 0, 1, 1, GL_COLOR);
  expect_same("glDrawPixels/glCopyPixels");
  // A framebuffer object bound: its completeness decides (GL_INVALID_FRAMEBUFFER_OPERATION).
  track->glBindFramebuffer(GL_FRAMEBUFFER, real.pools.at("framebuffer").at(0)[0]);
  track->glBitmap(0, 0, 0, 0, 1, 1, nullptr);
  gl->glGetError(), t.get_error();
  expect_left_to_gl("glBitmap with a framebuffer object bound");
  track->glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// Feedback and selection: Mesa's glRasterPos and glWindowPos set the position in every
// mode (selection also records a hit, feedback writes nothing); glBitmap moves it.
TEST_F(StateRasterPosition, RenderModesSetItAsRender) {
  GLuint selection[16] = {};
  GLfloat feedback[64] = {};
  track->glSelectBuffer(16, selection);
  track->glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, feedback);
  for (GLenum mode : {GL_SELECT, GL_FEEDBACK}) {
    const std::string in = mode == GL_SELECT ? " in GL_SELECT" : " in GL_FEEDBACK";
    track->glRenderMode(mode);
    track->glColor4f(0.25f, 0.5f, 2, -1);
    track->glRasterPos3f(0.25f, -0.5f, 0.125f);
    expect_same("glRasterPos" + in);
    track->glBitmap(0, 0, 0, 0, 2, 3, nullptr);
    expect_same("glBitmap" + in);
    track->glBitmap(4, 4, 0, 0, 2, 3, nullptr);
    expect_same("glBitmap(4, 4)" + in);
    track->glRasterPos3f(3, 0, 0);
    expect_same("an invalid glRasterPos" + in);
    track->glWindowPos3f(7, 8, 0.5f);
    expect_same("glWindowPos" + in);
    track->glRenderMode(GL_RENDER);
    expect_same("back to GL_RENDER");
  }
}

TEST_F(StateRasterPosition, CurrentBitPushesAndPopsIt) {
  track->glWindowPos3f(1, 2, 0.5f);
  track->glPushAttrib(GL_CURRENT_BIT);
  track->glWindowPos3f(5, 6, 0.25f);
  track->glPopAttrib();
  expect_same("popped GL_CURRENT_BIT");
  track->glPushAttrib(GL_ENABLE_BIT);
  track->glRasterPos2f(0.5f, 0.25f);
  track->glPopAttrib();
  expect_same("popped GL_ENABLE_BIT: kept");
  track->glPushAttrib(GL_ALL_ATTRIB_BITS);
  track->glBitmap(0, 0, 0, 0, 3, 4, nullptr);
  track->glPopAttrib();
  expect_same("popped GL_ALL_ATTRIB_BITS after a glBitmap");
  track->glPushAttrib(GL_CURRENT_BIT);
  track->glEnable(GL_LIGHTING);
  track->glRasterPos2f(0, 0);  // unknown, then the pop brings back the pushed one
  track->glDisable(GL_LIGHTING);
  track->glPopAttrib();
  expect_same("popped GL_CURRENT_BIT over an unknown position");
  // A change under a nested push: its pop resets Mesa's "changed" bits to the outer
  // push's, so the outer pop keeps the position (Mesa 22.3's OldPopAttribStateMask).
  track->glPushAttrib(GL_CURRENT_BIT);
  track->glPushAttrib(GL_DEPTH_BUFFER_BIT);
  track->glWindowPos3f(9, 10, 0.75f);
  track->glPopAttrib();
  track->glPopAttrib();
  expect_same("popped GL_CURRENT_BIT after a nested push and pop");
}

TEST_F(StateRasterPosition, TextureCoordsOfAUnitPastTheCoordinateSets) {
  track->glMultiTexCoord4f(GL_TEXTURE7, 1, 2, 3, 4);
  track->glWindowPos2i(1, 1);
  track->glActiveTexture(GL_TEXTURE7);
  expect_same("unit 7");
  track->glActiveTexture(GL_TEXTURE8);  // GL_INVALID_OPERATION, nothing written
  expect_same("unit 8");
  track->glActiveTexture(GL_TEXTURE0);
}

TEST_F(StateRasterPosition, DisplayListsCompileThem) {
  const GLubyte bits[8] = {0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81};
  track->glNewList(1, GL_COMPILE);
  track->glWindowPos2f(4, 5);
  track->glBitmap(0, 0, 0, 0, 1, 1, bits);
  track->glBitmap(8, 8, 0, 0, 1, 1, bits);
  track->glRasterPos2f(0.5f, 0.5f);
  track->glEndList();
  expect_same("compiled, not executed");
  track->glCallList(1);
  expect_same("called");
  track->glNewList(2, GL_COMPILE_AND_EXECUTE);
  track->glWindowPos2f(7, 9);
  track->glBitmap(0, 0, 0, 0, 1, 1, bits);
  track->glEndList();
  expect_same("compiled and executed");
  // A null bitmap: Mesa's save_Bitmap raises GL_OUT_OF_MEMORY and keeps nothing; the
  // tracker gives the list up (the send SPU stops answering at its call).
  track->glNewList(3, GL_COMPILE);
  track->glBitmap(0, 0, 0, 0, 1, 1, nullptr);
  EXPECT_EQ(gl->glGetError(), GLenum(GL_OUT_OF_MEMORY));
  t.get_error();
  track->glEndList();
  EXPECT_TRUE(t.take_lost_list());
}

}  // namespace
}  // namespace gls::state::test
