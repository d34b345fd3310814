// list_queries: a glxgears-style app whose display lists carry state (colour, normal,
// material, light, lighting enables, matrices, the list base), built at start with
// glGenLists and called every frame (nested lists, glCallLists through glListBase, a list
// defined again each frame with GL_COMPILE_AND_EXECUTE, one made and deleted per frame),
// and which prints, after every call, what the lists left: GL_CURRENT_COLOR,
// GL_CURRENT_NORMAL, the modelview matrix and depth, GL_LIGHTING, GL_LIGHT0, the front
// material, light 0's position, GL_LIST_BASE, GL_LIST_INDEX and GL_LIST_MODE (also while
// compiling), glIsList of the names. The oracle of net.send_answers_list_queries_locally:
// through configs/send.toml the lines and the last frame equal the native run's, and the
// send SPU reports 0 round trips. No glGetError, glFinish or readback while running (they
// ask the server by design); --out reads the last frame back (native runs only).
#include <cmath>
#include <cstdio>
#include <string>

#include "app_common.h"

namespace {

const char* kProgram = "list_queries";

void print_floats(const char* what, GLenum pname, int count) {
  GLfloat f[16] = {};
  glGetFloatv(pname, f);
  std::printf("  %s:", what);
  for (int k = 0; k < count; ++k) std::printf(" %.9g", f[k]);
  std::printf("\n");
}

void print_state(const char* after, GLuint base, GLuint last) {
  std::printf("after %s\n", after);
  print_floats("GL_CURRENT_COLOR", GL_CURRENT_COLOR, 4);
  print_floats("GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3);
  print_floats("GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16);
  GLint i[4] = {};
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, i);
  std::printf("  GL_MODELVIEW_STACK_DEPTH: %d\n", i[0]);
  std::printf("  glIsEnabled(GL_LIGHTING): %d glIsEnabled(GL_LIGHT0): %d\n", glIsEnabled(GL_LIGHTING),
              glIsEnabled(GL_LIGHT0));
  GLfloat m[4] = {};
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
  std::printf("  glGetMaterialfv(GL_FRONT, GL_DIFFUSE): %.9g %.9g %.9g %.9g\n", m[0], m[1], m[2], m[3]);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, m);
  std::printf("  glGetMaterialfv(GL_FRONT, GL_SHININESS): %.9g\n", m[0]);
  glGetLightfv(GL_LIGHT0, GL_POSITION, m);
  std::printf("  glGetLightfv(GL_LIGHT0, GL_POSITION): %.9g %.9g %.9g %.9g\n", m[0], m[1], m[2], m[3]);
  GLint list[3] = {};
  glGetIntegerv(GL_LIST_BASE, &list[0]);
  glGetIntegerv(GL_LIST_INDEX, &list[1]);
  glGetIntegerv(GL_LIST_MODE, &list[2]);
  // (Names relative to the first glGenLists name: the client allocates names through send.)
  std::printf("  GL_LIST_BASE: %d GL_LIST_INDEX: %d GL_LIST_MODE: %#x\n", list[0] ? list[0] - GLint(base) : -1,
              list[1] ? list[1] - GLint(base) : -1, list[2]);
  std::printf("  glIsList:");
  for (GLuint name = base; name <= last + 1; ++name) std::printf(" %d", glIsList(name));
  std::printf(" (0: %d)\n", glIsList(0));
}

// The material, the light and the lighting enables, as a list.
void compile_material(GLuint list) {
  glNewList(list, GL_COMPILE);
  const GLfloat diffuse[4] = {0.8f, 0.45f, 0.2f, 1.0f}, position[4] = {0.5f, 1.0f, 2.0f, 0.0f};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glNormal3f(0.0f, 0.6f, 0.8f);
  glEndList();
}

// A lit gear-like star: its triangles, then a translation it leaves behind (lists may
// change the matrix on purpose).
void compile_star(GLuint list) {
  glNewList(list, GL_COMPILE);
  glPushMatrix();
  glScalef(0.25f, 0.25f, 1.0f);
  glBegin(GL_TRIANGLES);
  for (int k = 0; k < 8; ++k) {
    const float a = float(k) * 0.785398163f, b = a + 0.392699082f;
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(std::cos(a), std::sin(a));
    glVertex2f(0.5f * std::cos(b), 0.5f * std::sin(b));
  }
  glEnd();
  glPopMatrix();
  glTranslatef(0.5f, 0.0f, 0.0f);
  glEndList();
}

// Nested: the material, three stars, the lighting off and a colour for what follows.
void compile_scene(GLuint list, GLuint material, GLuint star) {
  glNewList(list, GL_COMPILE);
  glCallList(material);
  glPushMatrix();
  glTranslatef(-0.5f, 0.5f, 0.0f);
  for (int k = 0; k < 3; ++k) glCallList(star);
  glPopMatrix();
  glDisable(GL_LIGHTING);
  glColor3f(0.25f, 0.75f, 0.5f);
  glEndList();
}

void draw_frame(const apps::Options& options, int frame, GLuint base, GLuint last) {
  const GLuint material = base, star = base + 1, scene = base + 2, spinner = base + 3;
  glViewport(0, 0, options.width, options.height);
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glCallList(scene);
  print_state("glCallList(scene)", base, last);
  // Defined again every frame, executed as it compiles; the queries inside see the
  // compilation (GL_LIST_INDEX, GL_LIST_MODE) and the state executed so far.
  glPushMatrix();
  glTranslatef(0.25f, -0.5f, 0.0f);
  glNewList(spinner, GL_COMPILE_AND_EXECUTE);
  glRotatef(float(frame) * 30.0f, 0.0f, 0.0f, 1.0f);
  glColor3f(0.9f, 0.9f, 0.2f + 0.1f * float(frame % 5));
  glRectf(-0.3f, -0.05f, 0.3f, 0.05f);
  glListBase(star);
  print_state("glNewList(spinner, GL_COMPILE_AND_EXECUTE)", base, last);
  glEndList();
  glPopMatrix();
  glListBase(0);
  glCallList(spinner);
  print_state("glCallList(spinner)", base, last);
  // glCallLists through the base the spinner set: star, star, material (offsets 0, 0, -1).
  glLoadIdentity();
  glTranslatef(-0.75f, -0.75f, 0.0f);
  const GLbyte offsets[3] = {0, 0, -1};
  glCallLists(3, GL_BYTE, offsets);
  print_state("glCallLists", base, last);
  // A list made, called and deleted within the frame.
  const GLuint temporary = glGenLists(1);
  glNewList(temporary, GL_COMPILE);
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 0.3f, 0.3f);
  glBegin(GL_TRIANGLES);
  glVertex2f(0.6f, 0.6f);
  glVertex2f(0.9f, 0.6f);
  glVertex2f(0.75f, 0.9f);
  glEnd();
  glEndList();
  glCallList(temporary);
  print_state("glCallList(temporary)", base, temporary);
  glDeleteLists(temporary, 1);
  std::printf("  glIsList(temporary) after glDeleteLists: %d\n", glIsList(temporary));
  glListBase(0);
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, kProgram);
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, kProgram, window, error)) return apps::fail(kProgram, error);
  const GLuint base = glGenLists(4);
  if (!base) return apps::fail(kProgram, "glGenLists returned 0");
  print_state("glGenLists(4)", base, base + 3);  // generated, not yet defined
  compile_material(base);
  compile_star(base + 1);
  compile_scene(base + 2, base, base + 1);
  print_state("compiling", base, base + 3);
  for (int frame = 0; frame < options.frames; ++frame) {
    draw_frame(options, frame, base, base + 3);
    if (!apps::end_frame(options, window, frame, options.out, error)) return apps::fail(kProgram, error);
  }
  glDeleteLists(base, 4);
  print_state("glDeleteLists", base, base + 3);
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
