// Client-side vertex arrays (no buffer objects): an interleaved struct with a
// non-zero stride feeding glVertexPointer/glNormalPointer/glColorPointer/
// glTexCoordPointer, glDrawArrays, glDrawElements with GL_UNSIGNED_SHORT and
// GL_UNSIGNED_INT client index arrays, glDrawRangeElements, glMultiDrawArrays,
// glInterleavedArrays and glArrayElement inside glBegin/glEnd.
//
// The arrays live in client memory, so the stream must copy the referenced
// vertices at draw time; the arrays are rewritten every frame to catch stale copies.
#include <cmath>
#include <cstdint>
#include <vector>

#include "app_common.h"

namespace {

const char* kProgram = "vertex_arrays";

struct Vertex {
  float position[3];
  float normal[3];
  uint8_t colour[4];
  float uv[2];
  float padding;  // makes the stride differ from the tight sum of the attributes
};

// A (n+1)x(n+1) grid of a wavy surface in [-1,1]^2; the wave moves with the frame.
std::vector<Vertex> wavy_grid(int n, int frame) {
  std::vector<Vertex> v;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      float x = -1.0f + 2.0f * i / n, y = -1.0f + 2.0f * j / n;
      float phase = 3.0f * x + 2.0f * y + 0.6f * frame;
      float z = 0.12f * std::sin(phase);
      float dzdx = 0.36f * std::cos(phase), dzdy = 0.24f * std::cos(phase);
      float len = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1.0f);
      Vertex vertex{};
      vertex.position[0] = x;
      vertex.position[1] = y;
      vertex.position[2] = z;
      vertex.normal[0] = -dzdx / len;
      vertex.normal[1] = -dzdy / len;
      vertex.normal[2] = 1.0f / len;
      vertex.colour[0] = uint8_t(128 + 120 * x);
      vertex.colour[1] = uint8_t(128 + 120 * y);
      vertex.colour[2] = uint8_t(200);
      vertex.colour[3] = 255;
      vertex.uv[0] = 2.0f * i / n;
      vertex.uv[1] = 2.0f * j / n;
      v.push_back(vertex);
    }
  }
  return v;
}

void set_pointers(const std::vector<Vertex>& v) {
  const GLsizei stride = sizeof(Vertex);
  glVertexPointer(3, GL_FLOAT, stride, v[0].position);
  glNormalPointer(GL_FLOAT, stride, v[0].normal);
  glColorPointer(4, GL_UNSIGNED_BYTE, stride, v[0].colour);
  glTexCoordPointer(2, GL_FLOAT, stride, v[0].uv);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
}

void disable_arrays() {
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

GLuint make_checker_texture() {
  uint8_t texels[8 * 8 * 4];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      uint8_t value = ((x + y) & 1) ? 255 : 90;
      uint8_t* t = &texels[(y * 8 + x) * 4];
      t[0] = value, t[1] = value, t[2] = value, t[3] = 255;
    }
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  return texture;
}

// Places the next object in one cell of a 3x2 layout.
void cell(int column, int row, int frame, float spin) {
  glLoadIdentity();
  glTranslatef(-1.3f + 1.3f * column, 0.65f - 1.3f * row, -4.0f);
  glRotatef(-50.0f, 1, 0, 0);
  glRotatef(spin * frame, 0, 0, 1);
  glScalef(0.5f, 0.5f, 0.5f);
}

void draw_frame(const apps::Options& options, int frame, GLuint texture,
                PFNGLMULTIDRAWARRAYSPROC multi_draw_arrays) {
  glViewport(0, 0, options.width, options.height);
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  apps::apply_polygon_mode(options);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  float aspect = float(options.width) / float(options.height);
  glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float light[] = {0.3f, 0.5f, 1.0f, 0.0f};
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glShadeModel(GL_SMOOTH);

  const int n = 12;
  const int row = n + 1;
  std::vector<Vertex> grid = wavy_grid(n, frame);
  set_pointers(grid);

  // 1. glDrawArrays: the grid's first rows as points, then a triangle list built
  //    from an expanded copy (same stride) drawn as GL_TRIANGLES.
  std::vector<Vertex> triangles;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vertex& a = grid[j * row + i];
      const Vertex& b = grid[j * row + i + 1];
      const Vertex& c = grid[(j + 1) * row + i];
      const Vertex& d = grid[(j + 1) * row + i + 1];
      triangles.insert(triangles.end(), {a, b, d, a, d, c});
    }
  cell(0, 0, frame, 9.0f);
  set_pointers(triangles);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(triangles.size()));

  // 2. glDrawElements with GL_UNSIGNED_SHORT indices, textured (modulate).
  set_pointers(grid);
  std::vector<uint16_t> short_indices;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      uint16_t a = uint16_t(j * row + i), b = uint16_t(a + 1);
      uint16_t c = uint16_t(a + row), d = uint16_t(c + 1);
      short_indices.insert(short_indices.end(), {a, b, d, a, d, c});
    }
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  cell(1, 0, frame, -7.0f);
  glDrawElements(GL_TRIANGLES, GLsizei(short_indices.size()), GL_UNSIGNED_SHORT,
                 short_indices.data());
  glDisable(GL_TEXTURE_2D);

  // 3. glDrawElements with GL_UNSIGNED_INT indices: one triangle strip per row
  //    pair, only every other row pair.
  std::vector<uint32_t> int_indices;
  cell(2, 0, frame, 5.0f);
  for (int j = 0; j < n; j += 2) {
    int_indices.clear();
    for (int i = 0; i <= n; ++i) {
      int_indices.push_back(uint32_t((j + 1) * row + i));
      int_indices.push_back(uint32_t(j * row + i));
    }
    glDrawElements(GL_TRIANGLE_STRIP, GLsizei(int_indices.size()), GL_UNSIGNED_INT,
                   int_indices.data());
  }

  // 4. glDrawRangeElements (GL 1.2, declared in gl.h) over the lower half only.
  cell(0, 1, frame, -11.0f);
  std::vector<uint16_t> lower;
  for (int j = 0; j < n / 2; ++j)
    for (int i = 0; i < n; ++i) {
      uint16_t a = uint16_t(j * row + i), b = uint16_t(a + 1);
      uint16_t c = uint16_t(a + row), d = uint16_t(c + 1);
      lower.insert(lower.end(), {a, b, c, b, d, c});
    }
  glDrawRangeElements(GL_TRIANGLES, 0, GLuint((n / 2 + 1) * row - 1),
                      GLsizei(lower.size()), GL_UNSIGNED_SHORT, lower.data());

  // 5. glMultiDrawArrays (GL 1.4, through glXGetProcAddressARB): several line
  //    strips out of one array; ranges depend on the frame.
  cell(1, 1, frame, 13.0f);
  glDisable(GL_LIGHTING);
  glDisableClientState(GL_NORMAL_ARRAY);
  GLint firsts[4];
  GLsizei counts[4];
  for (int k = 0; k < 4; ++k) {
    firsts[k] = (3 * k) * row + (frame % 3);
    counts[k] = row - (frame % 3) - k;
  }
  multi_draw_arrays(GL_LINE_STRIP, firsts, counts, 4);
  glEnable(GL_LIGHTING);
  disable_arrays();

  // 6. glInterleavedArrays (GL_C4UB_V3F) drawn with glDrawArrays, plus
  //    glArrayElement inside glBegin/glEnd (GL_T2F_C4F_N3F_V3F) for a fan.
  cell(2, 1, frame, -9.0f);
  glDisable(GL_LIGHTING);
  struct C4ubV3f {
    uint8_t c[4];
    float v[3];
  };
  std::vector<C4ubV3f> quads;
  for (int k = 0; k < 4; ++k) {
    float x0 = -1.0f + 0.5f * k, x1 = x0 + 0.4f;
    uint8_t r = uint8_t(60 * k + 40), g = uint8_t(220 - 40 * k);
    quads.push_back({{r, g, 40, 255}, {x0, -1.0f, 0}});
    quads.push_back({{r, g, 40, 255}, {x1, -1.0f, 0}});
    quads.push_back({{40, g, r, 255}, {x1, -0.2f, 0.2f}});
    quads.push_back({{40, g, r, 255}, {x0, -0.2f, 0.2f}});
  }
  glInterleavedArrays(GL_C4UB_V3F, 0, quads.data());
  glDrawArrays(GL_QUADS, 0, GLsizei(quads.size()));

  struct T2fC4fN3fV3f {
    float t[2], c[4], n[3], v[3];
  };
  std::vector<T2fC4fN3fV3f> fan;
  fan.push_back({{0.5f, 0.5f}, {1, 1, 1, 1}, {0, 0, 1}, {0, 0.5f, 0}});
  for (int k = 0; k <= 10; ++k) {
    float a = float(M_PI) * k / 10.0f;
    float s = 0.5f + 0.5f * std::sin(a + 0.3f * frame);
    fan.push_back({{0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a)},
                   {s, 0.4f, 1.0f - s, 1},
                   {0, 0, 1},
                   {0.8f * std::cos(a), 0.2f + 0.8f * std::sin(a), 0}});
  }
  glInterleavedArrays(GL_T2F_C4F_N3F_V3F, sizeof(T2fC4fN3fV3f), fan.data());
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);  // textures are off anyway
  glBegin(GL_TRIANGLE_FAN);
  for (int k = 0; k < int(fan.size()); ++k) glArrayElement(k);
  glEnd();
  disable_arrays();
  glEnable(GL_LIGHTING);
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, kProgram);
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, kProgram, window, error))
    return apps::fail(kProgram, error);
  auto multi_draw_arrays = apps::proc<PFNGLMULTIDRAWARRAYSPROC>("glMultiDrawArrays");
  GLuint texture = make_checker_texture();
  for (int frame = 0; frame < options.frames; ++frame) {
    draw_frame(options, frame, texture, multi_draw_arrays);
    if (!apps::end_frame(options, window, frame, options.out, error))
      return apps::fail(kProgram, error);
  }
  if (!apps::check_gl_errors("the last frame", error)) return apps::fail(kProgram, error);
  glDeleteTextures(1, &texture);
  apps::destroy_window(window);
  return 0;
}
