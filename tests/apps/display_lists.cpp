// Display lists: glGenLists, glNewList with GL_COMPILE and GL_COMPILE_AND_EXECUTE
// (re-defining an existing list every frame), nested glCallList, glCallLists
// with glListBase and GL_UNSIGNED_BYTE ids (a tiny stroke "font"), lists that
// carry state (colour, matrices, material), and glDeleteLists.
#include <cmath>
#include <cstdio>
#include <cstring>

#include "app_common.h"

namespace {

const char* kProgram = "display_lists";

// Seven-segment glyphs for the digits 0-9: bit k set = segment k drawn.
// Segments: 0 top, 1 upper right, 2 lower right, 3 bottom, 4 lower left,
// 5 upper left, 6 middle.
const unsigned char kSegments[10] = {0x3f, 0x06, 0x5b, 0x4f, 0x66,
                                     0x6d, 0x7d, 0x07, 0x7f, 0x6f};

void compile_glyph(GLuint list, int digit) {
  static const float seg[7][4] = {{0, 2, 1, 2}, {1, 2, 1, 1}, {1, 1, 1, 0}, {0, 0, 1, 0},
                                  {0, 0, 0, 1}, {0, 1, 0, 2}, {0, 1, 1, 1}};
  glNewList(list, GL_COMPILE);
  glBegin(GL_QUADS);
  for (int s = 0; s < 7; ++s) {
    if (!(kSegments[digit] & (1 << s))) continue;
    float x0 = seg[s][0], y0 = seg[s][1], x1 = seg[s][2], y1 = seg[s][3];
    const float h = 0.12f;  // half the stroke width
    if (y0 == y1) {  // horizontal segment
      glVertex2f(x0, y0 - h);
      glVertex2f(x1, y0 - h);
      glVertex2f(x1, y0 + h);
      glVertex2f(x0, y0 + h);
    } else {  // vertical segment (y0 > y1 or y0 < y1)
      glVertex2f(x0 - h, std::fmin(y0, y1));
      glVertex2f(x0 + h, std::fmin(y0, y1));
      glVertex2f(x0 + h, std::fmax(y0, y1));
      glVertex2f(x0 - h, std::fmax(y0, y1));
    }
  }
  glEnd();
  glTranslatef(1.5f, 0, 0);  // advance: lists may change the matrix on purpose
  glEndList();
}

// A petal: a smooth-shaded triangle fan, compiled once.
void compile_petal(GLuint list) {
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 0.9f, 0.6f);
  glVertex2f(0, 0);
  for (int k = 0; k <= 8; ++k) {
    float a = -0.35f + 0.7f * k / 8.0f;
    float r = 1.0f - 0.25f * std::fabs(a) * 2.0f;
    glColor3f(0.9f, 0.3f + 0.05f * k, 0.4f);
    glVertex2f(r * std::cos(a), r * std::sin(a));
  }
  glEnd();
  glEndList();
}

// A flower: calls the petal list 6 times (nested glCallList), with state
// (colour, matrix push/pop) inside the list.
void compile_flower(GLuint list, GLuint petal) {
  glNewList(list, GL_COMPILE);
  glPushMatrix();
  for (int k = 0; k < 6; ++k) {
    glCallList(petal);
    glRotatef(60.0f, 0, 0, 1);
  }
  glPopMatrix();
  glColor3f(1.0f, 0.85f, 0.1f);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(0, 0);
  for (int k = 0; k <= 12; ++k)
    glVertex2f(0.22f * std::cos(k * float(M_PI) / 6), 0.22f * std::sin(k * float(M_PI) / 6));
  glEnd();
  glEndList();
}

// A list two levels deep: a row of three flowers.
void compile_bouquet(GLuint list, GLuint flower) {
  glNewList(list, GL_COMPILE);
  for (int k = 0; k < 3; ++k) {
    glPushMatrix();
    glTranslatef(-0.6f + 0.6f * k, 0, 0);
    glScalef(0.25f, 0.25f, 1);
    glRotatef(15.0f * k, 0, 0, 1);
    glCallList(flower);
    glPopMatrix();
  }
  glEndList();
}

void draw_frame(const apps::Options& options, int frame, GLuint flower, GLuint bouquet,
                GLuint frame_list, GLuint glyphs) {
  glViewport(0, 0, options.width, options.height);
  glClearColor(0.08f, 0.15f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  apps::apply_polygon_mode(options);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  // A big flower that turns with the frame.
  glPushMatrix();
  glTranslatef(-0.45f, 0.4f, 0);
  glScalef(0.45f, 0.45f, 1);
  glRotatef(frame * 9.0f, 0, 0, 1);
  glCallList(flower);
  glPopMatrix();

  // The bouquet, nested two deep.
  glPushMatrix();
  glTranslatef(0.05f, -0.3f, 0);
  glCallList(bouquet);
  glPopMatrix();

  // Re-defined every frame with GL_COMPILE_AND_EXECUTE: draws now, and the
  // content depends on the frame (a rotating bar and a frame-sized square).
  glPushMatrix();
  glTranslatef(0.55f, 0.45f, 0);
  glNewList(frame_list, GL_COMPILE_AND_EXECUTE);
  glRotatef(frame * 13.0f, 0, 0, 1);
  glBegin(GL_QUADS);
  glColor3f(0.3f, 0.6f, 1.0f);
  glVertex2f(-0.3f, -0.05f);
  glVertex2f(0.3f, -0.05f);
  glColor3f(0.9f, 0.9f, 1.0f);
  glVertex2f(0.3f, 0.05f);
  glVertex2f(-0.3f, 0.05f);
  glEnd();
  float s = 0.02f * float(frame % 7 + 1);
  glColor3f(1.0f, 0.4f, 0.8f);
  glRectf(-s, -s, s, s);
  glEndList();
  glPopMatrix();
  // ... and called again, mirrored, to check the compiled copy equals what ran.
  glPushMatrix();
  glTranslatef(0.55f, 0.45f, 0);
  glScalef(-0.5f, 0.5f, 1);
  glTranslatef(0, -0.55f, 0);
  glCallList(frame_list);
  glPopMatrix();

  // A temporary list, used once and deleted the same frame.
  GLuint temporary = glGenLists(1);
  glNewList(temporary, GL_COMPILE);
  glColor3f(0.2f, 0.8f, 0.3f);
  glBegin(GL_TRIANGLES);
  glVertex2f(0.75f, -0.95f);
  glVertex2f(0.95f, -0.95f);
  glVertex2f(0.85f, -0.95f + 0.04f * (frame % 5 + 1));
  glEnd();
  glEndList();
  glCallList(temporary);
  glDeleteLists(temporary, 1);

  // Text with glCallLists: the GL_UNSIGNED_BYTE ids are digit values 0-9,
  // offset by glListBase to the first glyph list.
  char text[32];
  std::snprintf(text, sizeof text, "%03d%d", frame * 37 % 1000, frame % 10);
  const GLsizei length = GLsizei(std::strlen(text));
  for (GLsizei i = 0; i < length; ++i) text[i] = char(text[i] - '0');
  glPushMatrix();
  glTranslatef(-0.95f, -0.95f, 0);
  glScalef(0.1f, 0.1f, 1);
  glColor3f(0.95f, 0.95f, 0.95f);
  glListBase(glyphs);
  glCallLists(length, GL_UNSIGNED_BYTE, text);
  glListBase(0);
  glPopMatrix();
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, kProgram);
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, kProgram, window, error))
    return apps::fail(kProgram, error);

  GLuint glyphs = glGenLists(10);
  GLuint shapes = glGenLists(4);
  if (!glyphs || !shapes) return apps::fail(kProgram, "glGenLists returned 0");
  for (int d = 0; d < 10; ++d) compile_glyph(glyphs + d, d);
  GLuint petal = shapes, flower = shapes + 1, bouquet = shapes + 2, frame_list = shapes + 3;
  compile_petal(petal);
  compile_flower(flower, petal);
  compile_bouquet(bouquet, flower);
  if (!glIsList(bouquet)) return apps::fail(kProgram, "glIsList(bouquet) is false after compiling it");

  for (int frame = 0; frame < options.frames; ++frame) {
    draw_frame(options, frame, flower, bouquet, frame_list, glyphs);
    if (!apps::end_frame(options, window, frame, options.out, error))
      return apps::fail(kProgram, error);
  }
  glDeleteLists(glyphs, 10);
  glDeleteLists(shapes, 4);
  if (glIsList(petal) || glIsList(glyphs + 3))
    return apps::fail(kProgram, "glIsList is still true after glDeleteLists");
  if (!apps::check_gl_errors("the last frame", error)) return apps::fail(kProgram, error);
  apps::destroy_window(window);
  return 0;
}
