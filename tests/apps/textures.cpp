// Texturing with unusual pixel-store state: a 2D texture whose mip levels are
// uploaded one by one out of a larger client image (GL_UNPACK_ROW_LENGTH,
// GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS), RGB textures with odd widths under
// GL_UNPACK_ALIGNMENT 1, glTexSubImage2D (once at start, and every frame),
// GL_LUMINANCE and GL_RGBA formats, GL_LINEAR_MIPMAP_LINEAR on a receding floor,
// glTexEnv modulate/replace, and blending with an alpha texture.
//
// It also reads a region of the last frame back with GL_RGB and non-default pack
// state (alignment 1, row length, skips) and checks it against the RGBA readback,
// so a stream that drops pack state fails even if the PNG happens to match.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "app_common.h"

namespace {

const char* kProgram = "textures";

// Mip level colours, so the chosen level is visible in the picture.
const uint8_t kLevelTint[7][3] = {{255, 255, 255}, {255, 120, 120}, {120, 255, 120},
                                  {120, 120, 255}, {255, 255, 100}, {100, 255, 255},
                                  {255, 100, 255}};

GLuint make_mipmapped_floor() {
  // All levels come out of one 80x80 RGBA client image; each level sits at a
  // different (skip_pixels, skip_rows) offset inside it.
  const int source_size = 80;
  std::vector<uint8_t> source(source_size * source_size * 4, 0);
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, source_size);
  for (int level = 0, size = 64; size >= 1; ++level, size /= 2) {
    int skip_pixels = 5 + level, skip_rows = 3 + 2 * level;
    int cell = size >= 8 ? size / 8 : 1;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        bool dark = ((x / cell) + (y / cell)) & 1;
        uint8_t* p = &source[((y + skip_rows) * source_size + x + skip_pixels) * 4];
        for (int c = 0; c < 3; ++c)
          p[c] = uint8_t(kLevelTint[level][c] * (dark ? 3 : 10) / 10);
        p[3] = 255;
      }
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, skip_pixels);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, skip_rows);
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 source.data());
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return texture;
}

// 37x21 RGB, tightly packed rows of 111 bytes (alignment 1), then a 13x7 patch
// written with glTexSubImage2D out of a 17-pixel-wide client image.
GLuint make_odd_rgb() {
  const int w = 37, h = 21;
  std::vector<uint8_t> texels(w * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &texels[(y * w + x) * 3];
      p[0] = uint8_t(x * 7), p[1] = uint8_t(y * 12), p[2] = uint8_t(255 - x * 6);
    }
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());

  const int pw = 13, ph = 7, row_length = 17;
  std::vector<uint8_t> patch(row_length * (ph + 1) * 3, 0);
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      uint8_t* p = &patch[((y + 1) * row_length + x + 2) * 3];
      bool ring = x == 0 || y == 0 || x == pw - 1 || y == ph - 1;
      p[0] = ring ? 255 : 20, p[1] = ring ? 230 : 20, p[2] = ring ? 0 : 20;
    }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, row_length);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 5, 3, pw, ph, GL_RGB, GL_UNSIGNED_BYTE, patch.data());
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

// 33x17 GL_LUMINANCE (odd row length of 33 bytes, alignment 1), nearest filtering.
GLuint make_luminance() {
  const int w = 33, h = 17;
  std::vector<uint8_t> texels(w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      texels[y * w + x] = uint8_t(((x / 3 + y / 3) & 1) ? 255 : 40 + 5 * x);
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, w, h, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
               texels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return texture;
}

// 16x16 RGBA with a radial alpha ramp; its centre is rewritten every frame with
// glTexSubImage2D, so per-frame uploads must reach the renderer.
GLuint make_alpha_sprite() {
  std::vector<uint8_t> texels(16 * 16 * 4);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      int dx = x - 8, dy = y - 8, d2 = dx * dx + dy * dy;
      uint8_t* p = &texels[(y * 16 + x) * 4];
      p[0] = 255, p[1] = uint8_t(100 + 9 * y), p[2] = uint8_t(50 + 12 * x);
      p[3] = uint8_t(d2 >= 64 ? 0 : 255 - d2 * 4);
    }
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

void update_alpha_sprite(GLuint texture, int frame) {
  uint8_t patch[4 * 4 * 4];
  for (int i = 0; i < 16; ++i) {
    patch[i * 4 + 0] = uint8_t(40 * (frame % 6));
    patch[i * 4 + 1] = uint8_t(255 - 30 * (frame % 8));
    patch[i * 4 + 2] = 255;
    patch[i * 4 + 3] = 255;
  }
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, patch);
}

void quad(float x0, float y0, float x1, float y1, float s1 = 1.0f, float t1 = 1.0f) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(x0, y0);
  glTexCoord2f(s1, 0);
  glVertex2f(x1, y0);
  glTexCoord2f(s1, t1);
  glVertex2f(x1, y1);
  glTexCoord2f(0, t1);
  glVertex2f(x0, y1);
  glEnd();
}

struct Textures {
  GLuint floor, odd_rgb, luminance, sprite;
};

void draw_frame(const apps::Options& options, int frame, const Textures& t) {
  glViewport(0, 0, options.width, options.height);
  glClearColor(0.2f, 0.25f, 0.35f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  apps::apply_polygon_mode(options);
  glEnable(GL_TEXTURE_2D);
  glColor4f(1, 1, 1, 1);

  // Receding floor: perspective, repeated texture, trilinear filtering; the
  // texture coordinates scroll with the frame.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  float aspect = float(options.width) / float(options.height);
  glFrustum(-0.1 * aspect, 0.1 * aspect, -0.1, 0.1, 0.1, 100.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBindTexture(GL_TEXTURE_2D, t.floor);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  float scroll = 0.125f * frame;
  glBegin(GL_QUADS);
  glColor3f(1.0f, 1.0f, 1.0f);
  glTexCoord2f(0, scroll);
  glVertex3f(-4, -1, -0.5f);
  glTexCoord2f(8, scroll);
  glVertex3f(4, -1, -0.5f);
  glColor3f(0.6f, 0.7f, 1.0f);  // modulated: the far end is tinted
  glTexCoord2f(8, 40 + scroll);
  glVertex3f(4, -1, -40);
  glTexCoord2f(0, 40 + scroll);
  glVertex3f(-4, -1, -40);
  glEnd();

  // Flat quads in the upper half, in window-like coordinates.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 1, 0, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  glBindTexture(GL_TEXTURE_2D, t.odd_rgb);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  quad(0.04f, 0.62f, 0.34f, 0.95f);

  glBindTexture(GL_TEXTURE_2D, t.luminance);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.3f, 0.3f);
  glTexCoord2f(0, 0);
  glVertex2f(0.37f, 0.62f);
  glColor3f(0.3f, 1.0f, 0.3f);
  glTexCoord2f(1, 0);
  glVertex2f(0.67f, 0.62f);
  glColor3f(0.3f, 0.3f, 1.0f);
  glTexCoord2f(1, 1);
  glVertex2f(0.67f, 0.95f);
  glColor3f(1.0f, 1.0f, 0.3f);
  glTexCoord2f(0, 1);
  glVertex2f(0.37f, 0.95f);
  glEnd();

  // Alpha-blended sprites. Alpha writes are masked so the framebuffer's alpha
  // stays 1 whether or not the visual stores alpha.
  update_alpha_sprite(t.sprite, frame);
  glBindTexture(GL_TEXTURE_2D, t.sprite);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glColor4f(1, 1, 1, 1);
  for (int k = 0; k < 3; ++k) {
    float x = 0.70f + 0.05f * k + 0.01f * (frame % 4), y = 0.62f + 0.07f * k;
    quad(x, y, x + 0.2f, y + 0.2f);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_TEXTURE_2D);
}

// Reads a 31x17 region at (10,7) as GL_RGB with pack alignment 1, row length 40,
// skip pixels 3 and skip rows 2, and checks it against the RGBA readback (which
// is top-down). Restores the default pack state.
bool check_packed_region(const std::vector<uint8_t>& rgba, int width, int height,
                         std::string& error) {
  const int x0 = 10, y0 = 7, w = 31, h = 17, row_length = 40, skip_pixels = 3, skip_rows = 2;
  if (width < x0 + w || height < y0 + h) return true;  // too small to check
  const uint8_t guard = 0xA5;
  std::vector<uint8_t> packed(row_length * (h + skip_rows) * 3 + 16, guard);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, row_length);
  glPixelStorei(GL_PACK_SKIP_PIXELS, skip_pixels);
  glPixelStorei(GL_PACK_SKIP_ROWS, skip_rows);
  glReadPixels(x0, y0, w, h, GL_RGB, GL_UNSIGNED_BYTE, packed.data());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  if (!apps::check_gl_errors("the packed glReadPixels", error)) return false;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        uint8_t got = packed[((y + skip_rows) * row_length + x + skip_pixels) * 3 + c];
        uint8_t want = rgba[((height - 1 - (y0 + y)) * width + x0 + x) * 4 + c];
        if (got != want) {
          char text[200];
          std::snprintf(text, sizeof text,
                        "GL_RGB readback with pack row length/skips differs from the RGBA "
                        "readback at GL (%d,%d) channel %d: %d vs %d",
                        x0 + x, y0 + y, c, got, want);
          error = text;
          return false;
        }
      }
  // Bytes before the first skipped row must be untouched.
  for (int i = 0; i < skip_rows * row_length * 3; ++i)
    if (packed[i] != guard) {
      error = "glReadPixels wrote into the GL_PACK_SKIP_ROWS area at byte " + std::to_string(i);
      return false;
    }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, kProgram);
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, kProgram, window, error))
    return apps::fail(kProgram, error);
  Textures t{make_mipmapped_floor(), make_odd_rgb(), make_luminance(), make_alpha_sprite()};
  if (!apps::check_gl_errors("creating the textures", error)) return apps::fail(kProgram, error);
  for (int frame = 0; frame < options.frames; ++frame) {
    draw_frame(options, frame, t);
    if (frame == options.frames - 1) {
      auto pixels = apps::read_back_buffer(window.width, window.height);
      if (!apps::check_gl_errors("reading back the last frame", error) ||
          !check_packed_region(pixels, window.width, window.height, error) ||
          (!options.out.empty() &&
           !apps::write_png(options.out, window.width, window.height, pixels, error)))
        return apps::fail(kProgram, error);
    }
    glXSwapBuffers(window.display, window.window);
  }
  if (!apps::check_gl_errors("the last frame", error)) return apps::fail(kProgram, error);
  GLuint names[] = {t.floor, t.odd_rgb, t.luminance, t.sprite};
  glDeleteTextures(4, names);
  apps::destroy_window(window);
  return 0;
}
