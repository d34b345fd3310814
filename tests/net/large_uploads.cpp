// large_uploads: every frame uploads a 512x512 RGBA texture (1 MiB, glTexImage2D) and a
// 768 KiB vertex buffer (glBufferData), both new contents per frame, and overwrites the
// application's arrays right after each call (GL lets it: the data was taken when the
// call returned); then draws the texture on the left half and the buffer's 65536 points
// on the right. Arrays this large are blobs that travel through shared memory (the send
// SPU's default on the launcher's ipc socket) or the socket (shared_memory=off): the
// oracle of net.send_large_uploads*, compared pixel for pixel with the native run.
#include <cstddef>
#include <cstring>
#include <vector>

#include "app_common.h"

namespace {

constexpr const char* kProgram = "large_uploads";
constexpr int kTextureSide = 512;
constexpr int kPointSide = 256;  // a grid of 256 x 256 points

struct Point {
  float x, y;
  uint8_t rgba[4];
};

void fill_texture(std::vector<uint8_t>& texels, int frame) {
  for (int y = 0; y < kTextureSide; ++y)
    for (int x = 0; x < kTextureSide; ++x) {
      uint8_t* p = &texels[(size_t(y) * kTextureSide + x) * 4];
      p[0] = uint8_t(x * 3 + frame * 40), p[1] = uint8_t(y * 5), p[2] = uint8_t((x ^ y) + frame * 17), p[3] = 255;
    }
}

void fill_points(std::vector<Point>& points, int frame) {
  for (int y = 0; y < kPointSide; ++y)
    for (int x = 0; x < kPointSide; ++x) {
      Point& p = points[size_t(y) * kPointSide + x];
      p.x = (x + 0.5f) / kPointSide;
      p.y = (y + 0.5f) / kPointSide * 2.0f - 1.0f;
      p.rgba[0] = uint8_t(x + frame * 30), p.rgba[1] = uint8_t(255 - y), p.rgba[2] = uint8_t(x * y + frame), p.rgba[3] = 255;
    }
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, kProgram);
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, kProgram, window, error)) return apps::fail(kProgram, error);
  auto gen_buffers = apps::proc<PFNGLGENBUFFERSPROC>("glGenBuffers");
  auto bind_buffer = apps::proc<PFNGLBINDBUFFERPROC>("glBindBuffer");
  auto buffer_data = apps::proc<PFNGLBUFFERDATAPROC>("glBufferData");
  auto delete_buffers = apps::proc<PFNGLDELETEBUFFERSPROC>("glDeleteBuffers");
  std::vector<uint8_t> texels(size_t(kTextureSide) * kTextureSide * 4);
  std::vector<Point> points(size_t(kPointSide) * kPointSide);
  GLuint texture = 0, buffer = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gen_buffers(1, &buffer);
  bind_buffer(GL_ARRAY_BUFFER, buffer);
  glViewport(0, 0, window.width, window.height);
  for (int frame = 0; frame < options.frames; ++frame) {
    fill_texture(texels, frame);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kTextureSide, kTextureSide, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    std::memset(texels.data(), 0xEE, texels.size());  // the app's memory is its own again
    fill_points(points, frame);
    buffer_data(GL_ARRAY_BUFFER, GLsizeiptr(points.size() * sizeof(Point)), points.data(), GL_STREAM_DRAW);
    std::memset(points.data(), 0xEE, points.size() * sizeof(Point));

    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0), glVertex2f(-1, -1);
    glTexCoord2f(1, 0), glVertex2f(0, -1);
    glTexCoord2f(1, 1), glVertex2f(0, 1);
    glTexCoord2f(0, 1), glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(Point), reinterpret_cast<const void*>(offsetof(Point, x)));
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Point), reinterpret_cast<const void*>(offsetof(Point, rgba)));
    glDrawArrays(GL_POINTS, 0, GLsizei(points.size()));
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    if (!apps::end_frame(options, window, frame, options.out, error)) return apps::fail(kProgram, error);
  }
  if (!apps::check_gl_errors("the last frame", error)) return apps::fail(kProgram, error);
  delete_buffers(1, &buffer);
  glDeleteTextures(1, &texture);
  apps::destroy_window(window);
  return 0;
}
