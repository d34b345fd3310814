// GL 1.x immediate mode with fixed-function lighting: glBegin/glEnd, normals, two
// lights (directional + positional with attenuation), materials and
// glColorMaterial, flat and smooth shading, depth test and the matrix stack.
#include <cmath>

#include "app_common.h"

namespace {

const char* kProgram = "immediate_lighting";

// A UV sphere as quad strips; smooth normals equal the unit position.
void sphere(float radius, int slices, int stacks) {
  for (int i = 0; i < stacks; ++i) {
    float lat0 = float(M_PI) * (-0.5f + float(i) / stacks);
    float lat1 = float(M_PI) * (-0.5f + float(i + 1) / stacks);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      float lng = 2.0f * float(M_PI) * float(j) / slices;
      float x = std::cos(lng), y = std::sin(lng);
      glNormal3f(x * std::cos(lat1), y * std::cos(lat1), std::sin(lat1));
      glVertex3f(radius * x * std::cos(lat1), radius * y * std::cos(lat1),
                 radius * std::sin(lat1));
      glNormal3f(x * std::cos(lat0), y * std::cos(lat0), std::sin(lat0));
      glVertex3f(radius * x * std::cos(lat0), radius * y * std::cos(lat0),
                 radius * std::sin(lat0));
    }
    glEnd();
  }
}

// A unit cube with one normal and one colour per face (used with flat shading and
// glColorMaterial).
void cube() {
  static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const float c[6][3] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.9f, 0.2f},
                                {0.2f, 0.2f, 0.9f}, {0.9f, 0.9f, 0.2f},
                                {0.2f, 0.9f, 0.9f}, {0.9f, 0.2f, 0.9f}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glColor3fv(c[f]);
    glNormal3fv(n[f]);
    int a = f / 2;            // axis of the normal
    float s = n[f][a];        // its sign
    int u = (a + 1) % 3, v = (a + 2) % 3;
    float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
      int kk = s > 0 ? k : 3 - k;  // keep counter-clockwise winding outward
      float p[3];
      p[a] = s * 0.5f;
      p[u] = corners[kk][0] * 0.5f;
      p[v] = corners[kk][1] * 0.5f;
      glVertex3fv(p);
    }
  }
  glEnd();
}

// A torus drawn as triangle strips with per-vertex normals.
void torus(float major, float minor, int rings, int sides) {
  for (int i = 0; i < rings; ++i) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= sides; ++j) {
      for (int k = 0; k <= 1; ++k) {
        float s = float(i + k) / rings * 2.0f * float(M_PI);
        float t = float(j) / sides * 2.0f * float(M_PI);
        float cx = std::cos(s), cy = std::sin(s);
        glNormal3f(cx * std::cos(t), cy * std::cos(t), std::sin(t));
        glVertex3f(cx * (major + minor * std::cos(t)), cy * (major + minor * std::cos(t)),
                   minor * std::sin(t));
      }
    }
    glEnd();
  }
}

void setup_lights(int frame) {
  glEnable(GL_LIGHTING);
  const float global_ambient[] = {0.15f, 0.15f, 0.2f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);

  // Light 0: white directional light from the upper left, set in eye space.
  const float dir0[] = {-0.5f, 0.7f, 1.0f, 0.0f};
  const float white[] = {0.8f, 0.8f, 0.8f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, dir0);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glEnable(GL_LIGHT0);

  // Light 1: orange positional light orbiting the scene with attenuation; its
  // position goes through the modelview matrix, so it uses the matrix stack.
  glPushMatrix();
  glRotatef(frame * 23.0f, 0, 1, 0);
  const float pos1[] = {2.0f, 1.0f, 1.5f, 1.0f};
  const float orange[] = {1.0f, 0.55f, 0.1f, 1.0f};
  glLightfv(GL_LIGHT1, GL_POSITION, pos1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, orange);
  glLightfv(GL_LIGHT1, GL_SPECULAR, orange);
  glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.6f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.15f);
  glEnable(GL_LIGHT1);
  glPopMatrix();
}

void draw_frame(const apps::Options& options, int frame) {
  glViewport(0, 0, options.width, options.height);
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  apps::apply_polygon_mode(options);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_NORMALIZE);  // the cube is scaled

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  float aspect = float(options.width) / float(options.height);
  glFrustum(-0.6 * aspect, 0.6 * aspect, -0.6, 0.6, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  setup_lights(frame);
  glTranslatef(0, 0, -5.0f);
  glRotatef(20.0f, 1, 0, 0);

  // Smooth-shaded shiny sphere with an explicit material.
  glShadeModel(GL_SMOOTH);
  glDisable(GL_COLOR_MATERIAL);
  const float blue_diffuse[] = {0.2f, 0.4f, 0.9f, 1.0f};
  const float specular[] = {0.9f, 0.9f, 0.9f, 1.0f};
  const float dark[] = {0.05f, 0.05f, 0.1f, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT, dark);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue_diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glPushMatrix();
  glTranslatef(-1.1f, 0.3f, 0);
  glRotatef(frame * 11.0f, 0, 0, 1);
  sphere(0.8f, 24, 16);
  glPopMatrix();

  // Flat-shaded, scaled, spinning cube coloured through glColorMaterial.
  glShadeModel(GL_FLAT);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  const float no_specular[] = {0, 0, 0, 1};
  glMaterialfv(GL_FRONT, GL_SPECULAR, no_specular);
  glPushMatrix();
  glTranslatef(1.1f, 0.4f, 0);
  glRotatef(frame * 17.0f, 1, 1, 0);
  glScalef(1.1f, 0.9f, 1.0f);
  cube();
  glPopMatrix();
  glDisable(GL_COLOR_MATERIAL);

  // Smooth torus with emissive tint, two-sided lighting for its inner faces.
  glShadeModel(GL_SMOOTH);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const float gold[] = {0.8f, 0.65f, 0.2f, 1.0f};
  const float back_red[] = {0.7f, 0.1f, 0.1f, 1.0f};
  const float emission[] = {0.05f, 0.02f, 0.0f, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back_red);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
  glPushMatrix();
  glTranslatef(0, -1.1f, -0.5f);
  glRotatef(70.0f + frame * 5.0f, 1, 0, 0);
  torus(0.7f, 0.22f, 32, 12);
  glPopMatrix();
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  const float no_emission[] = {0, 0, 0, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, no_emission);

  // Unlit overlay: a smooth-coloured triangle fan, lines and points.
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, 1, 0, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex2f(0.12f, 0.88f);
  for (int k = 0; k <= 8; ++k) {
    float a = (k + frame) * float(M_PI) / 4.0f;
    glColor3f(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), 0.3f);
    glVertex2f(0.12f + 0.08f * std::cos(k * float(M_PI) / 4.0f),
               0.88f + 0.08f * std::sin(k * float(M_PI) / 4.0f));
  }
  glEnd();
  glBegin(GL_LINES);
  glColor3f(0.9f, 0.9f, 0.3f);
  for (int k = 0; k < 5; ++k) {
    glVertex2f(0.75f + 0.04f * k, 0.78f);
    glVertex2f(0.75f + 0.04f * k, 0.95f - 0.01f * ((frame + k) % 5));
  }
  glEnd();
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  for (int k = 0; k < 12; ++k) {
    glColor3ub(GLubyte(40 + 18 * k), 255, GLubyte(200 - 15 * k));
    glVertex2f(0.05f + 0.075f * k, 0.05f + 0.01f * ((k * 7 + frame) % 6));
  }
  glEnd();
  glPointSize(1.0f);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, kProgram);
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, kProgram, window, error))
    return apps::fail(kProgram, error);
  for (int frame = 0; frame < options.frames; ++frame) {
    draw_frame(options, frame);
    if (!apps::end_frame(options, window, frame, options.out, error))
      return apps::fail(kProgram, error);
  }
  if (!apps::check_gl_errors("the last frame", error)) return apps::fail(kProgram, error);
  apps::destroy_window(window);
  return 0;
}
