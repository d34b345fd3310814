// Readbacks whose size is server state, evaluators and feedback/selection through the
// client-memory loop, against real Mesa: natively and through the wire, every answer
// (and every byte GL leaves alone in the application's buffer) and every image must be
// equal: glGetPolygonStipple under a pack store, glGetPixelMap*, glGetCompressedTexImage
// (and their robust forms), glMap1/glMap2 (image and glGetMap*), feedback and select.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "client_memory_fixture.h"

namespace gls::client_memory::test {
namespace {

using ClientReadbacks = ClientMemoryTest;

TEST_F(ClientReadbacks, PolygonStippleUnderAPackStoreEqualsMesa) {
  expect_same([](const GlsDispatch& t) {
    GLubyte pattern[128];
    for (int i = 0; i < 128; ++i) pattern[i] = GLubyte(i * 37 + 11);
    t.glPolygonStipple(pattern);
    std::vector<uint8_t> out;
    GLubyte mask[400];
    std::memset(mask, 0xCC, sizeof mask);
    t.glGetPolygonStipple(mask);
    append(out, mask, sizeof mask);
    t.glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    t.glPixelStorei(GL_PACK_ROW_LENGTH, 48);
    t.glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    t.glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    std::memset(mask, 0xCC, sizeof mask);
    t.glGetPolygonStipple(mask);
    append(out, mask, sizeof mask);
    std::memset(mask, 0xCC, sizeof mask);
    t.glGetnPolygonStipple(sizeof mask, mask);
    append(out, mask, sizeof mask);
    t.glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    t.glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    t.glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    t.glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    return out;
  });
}

TEST_F(ClientReadbacks, PixelMapsEqualMesa) {
  expect_same([this](const GlsDispatch& t) {
    const GLfloat values[8] = {0, 0.125f, 0.25f, 0.5f, 0.6f, 0.7f, 0.9f, 1};
    t.glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, values);
    const GLushort indices[4] = {3, 1, 2, 0};
    t.glPixelMapusv(GL_PIXEL_MAP_I_TO_I, 4, indices);
    std::vector<uint8_t> out;
    GLfloat f[16];
    GLuint ui[16];
    GLushort us[16];
    std::memset(f, 0xAB, sizeof f), std::memset(ui, 0xAB, sizeof ui), std::memset(us, 0xAB, sizeof us);
    t.glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f);
    t.glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, ui);
    t.glGetPixelMapusv(GL_PIXEL_MAP_I_TO_I, us);
    append(out, f, 16), append(out, ui, 16), append(out, us, 16);
    std::memset(f, 0xAB, sizeof f);
    t.glGetnPixelMapfv(GL_PIXEL_MAP_R_TO_R, sizeof f, f);
    append(out, f, 16);
    std::memset(f, 0xAB, sizeof f);
    t.glGetnPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, f);  // too small: an error, nothing written
    EXPECT_EQ(gl->glGetError(), GLenum(GL_INVALID_OPERATION));
    append(out, f, 16);
    const GLfloat identity[1] = {0};
    t.glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, identity);
    const GLushort zero[1] = {0};
    t.glPixelMapusv(GL_PIXEL_MAP_I_TO_I, 1, zero);
    return out;
  });
}

TEST_F(ClientReadbacks, CompressedTexImageEqualsMesa) {
  expect_same([this](const GlsDispatch& t) {
    // 8x8 DXT1: four 8-byte blocks.
    GLubyte blocks[32];
    for (int i = 0; i < 32; ++i) blocks[i] = GLubyte(i * 29 + 5);
    GLuint tex = 0;
    t.glGenTextures(1, &tex);
    t.glBindTexture(GL_TEXTURE_2D, tex);
    t.glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 0, sizeof blocks, blocks);
    std::vector<uint8_t> out;
    GLubyte img[48];
    std::memset(img, 0x77, sizeof img);
    t.glGetCompressedTexImage(GL_TEXTURE_2D, 0, img);
    append(out, img, sizeof img);
    std::memset(img, 0x77, sizeof img);
    t.glGetnCompressedTexImage(GL_TEXTURE_2D, 0, sizeof img, img);
    append(out, img, sizeof img);
    std::memset(img, 0x77, sizeof img);
    t.glGetnCompressedTexImage(GL_TEXTURE_2D, 0, 16, img);  // too small
    EXPECT_EQ(gl->glGetError(), GLenum(GL_INVALID_OPERATION));
    append(out, img, sizeof img);
    std::memset(img, 0x77, sizeof img);
    t.glGetCompressedTextureImage(tex, 0, sizeof img, img);
    append(out, img, sizeof img);
    t.glBindTexture(GL_TEXTURE_2D, 0);
    t.glDeleteTextures(1, &tex);
    return out;
  });
}

// ---------------------------------------------------------------- evaluators

// A curve and a coloured patch; the points carry gaps (strides above the components).
void evaluator_scene(const GlsDispatch& t) {
  const GLfloat curve[4][4] = {{-0.9f, -0.8f, 0, 99}, {-0.3f, 0.9f, 0, 99}, {0.3f, -0.9f, 0, 99}, {0.9f, 0.8f, 0, 99}};
  t.glMap1f(GL_MAP1_VERTEX_3, 0, 1, 4, 4, &curve[0][0]);
  t.glEnable(GL_MAP1_VERTEX_3);
  t.glColor3f(1, 1, 0.2f);
  t.glMapGrid1f(30, 0, 1);
  t.glEvalMesh1(GL_LINE, 0, 30);
  t.glDisable(GL_MAP1_VERTEX_3);
  GLdouble patch[3][3][3];
  GLfloat colours[3][3][5];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      patch[i][j][0] = -0.8 + 0.5 * j, patch[i][j][1] = -0.7 + 0.45 * i + 0.1 * (j == 1), patch[i][j][2] = 0;
      colours[i][j][0] = 0.2f + 0.3f * GLfloat(i), colours[i][j][1] = 0.9f - 0.3f * GLfloat(j);
      colours[i][j][2] = 0.5f, colours[i][j][3] = 1, colours[i][j][4] = -7;
    }
  t.glMap2d(GL_MAP2_VERTEX_3, 0, 1, 3, 3, 0, 1, 9, 3, &patch[0][0][0]);
  t.glMap2f(GL_MAP2_COLOR_4, 0, 1, 5, 3, 0, 1, 15, 3, &colours[0][0][0]);
  t.glEnable(GL_MAP2_VERTEX_3);
  t.glEnable(GL_MAP2_COLOR_4);
  t.glMapGrid2f(8, 0, 1, 8, 0, 1);
  t.glEvalMesh2(GL_FILL, 0, 8, 0, 8);
  t.glDisable(GL_MAP2_VERTEX_3);
  t.glDisable(GL_MAP2_COLOR_4);
}

TEST_F(ClientReadbacks, EvaluatorsDrawLikeMesaAndAnswerGetMap) {
  auto draw = [this](const GlsDispatch& t) {
    t.glClearColor(0.05f, 0.05f, 0.1f, 1);
    t.glClear(GL_COLOR_BUFFER_BIT);
    evaluator_scene(t);
    return frame();
  };
  auto native = draw(*gl), through = draw(loop->app());
  size_t lit = 0, differ = 0;
  for (size_t i = 0; i < native.size(); i += 4) {
    lit += native[i] > 20 || native[i + 1] > 20;
    differ += std::memcmp(&native[i], &through[i], 4) != 0;
  }
  EXPECT_GT(lit, 50u) << "the evaluators drew nothing: the comparison would prove nothing";
  EXPECT_EQ(differ, 0u) << "pixels differ from the native drawing";
  expect_same([](const GlsDispatch& t) {
    std::vector<uint8_t> out;
    for (GLenum target : {GLenum(GL_MAP1_VERTEX_3), GLenum(GL_MAP2_VERTEX_3), GLenum(GL_MAP2_COLOR_4)})
      for (GLenum query : {GLenum(GL_ORDER), GLenum(GL_DOMAIN), GLenum(GL_COEFF)}) {
        GLfloat f[48];
        GLdouble d[48];
        GLint i[48];
        std::memset(f, 0x3C, sizeof f), std::memset(d, 0x3C, sizeof d), std::memset(i, 0x3C, sizeof i);
        t.glGetMapfv(target, query, f);
        t.glGetMapdv(target, query, d);
        t.glGetMapiv(target, query, i);
        append(out, f, 48), append(out, d, 48), append(out, i, 48);
        std::memset(f, 0x3C, sizeof f);
        t.glGetnMapfv(target, query, sizeof f, f);
        append(out, f, 48);
      }
    return out;
  });
}

// ---------------------------------------------------------------- feedback and selection

void two_triangles(const GlsDispatch& t, bool names) {
  if (names) t.glLoadName(5);
  t.glBegin(GL_TRIANGLES);
  t.glColor3f(1, 0, 0);
  t.glVertex3f(-0.5f, -0.5f, 0.2f);
  t.glColor3f(0, 1, 0);
  t.glVertex3f(0.5f, -0.5f, -0.3f);
  t.glVertex3f(0, 0.5f, 0);
  t.glEnd();
  t.glPassThrough(7);
  if (names) t.glLoadName(6);
  t.glBegin(GL_LINES);
  t.glVertex2f(-0.9f, 0.9f);
  t.glVertex2f(0.9f, 0.8f);
  t.glEnd();
  if (names) t.glLoadName(7);
  t.glBegin(GL_POINTS);
  t.glVertex2f(3, 3);  // outside: no hit
  t.glEnd();
}

TEST_F(ClientReadbacks, FeedbackAndSelectEqualMesa) {
  expect_same([](const GlsDispatch& t) {
    std::vector<uint8_t> out;
    for (GLsizei size : {256, 9}) {  // 9: overflows
      GLfloat fb[256];
      std::memset(fb, 0x42, sizeof fb);
      t.glFeedbackBuffer(size, GL_3D_COLOR, fb);
      t.glRenderMode(GL_FEEDBACK);
      two_triangles(t, false);
      GLint ret = t.glRenderMode(GL_RENDER);
      append(out, &ret, 1), append(out, fb, 256);
    }
    for (GLsizei size : {64, 5}) {
      GLuint sel[64];
      std::memset(sel, 0x42, sizeof sel);
      t.glSelectBuffer(size, sel);
      t.glRenderMode(GL_SELECT);
      t.glInitNames();
      t.glPushName(1);
      two_triangles(t, true);
      t.glPopName();
      GLint ret = t.glRenderMode(GL_RENDER);
      append(out, &ret, 1), append(out, sel, 64);
    }
    return out;
  });
}

}  // namespace
}  // namespace gls::client_memory::test
