// net_upload: bulk uploads and glFinish round trips as an application makes them, for
// bench/net_send_bench.sh (docs/performance.md §Network). Run through
// `glstream run configs/send.toml` it measures app -> send -> server (the server's
// render SPU executes every upload in its own GL); run natively it measures Mesa alone.
//   net_upload [--mib N] [--finishes N]
// Prints "upload: N MiB in S s = X MiB/s (...)" (half glBufferData of 2 MiB, half
// glTexImage2D of 1024x1024 RGBA8, each half ending with a glFinish) and
// "finish: N x, U us each".
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "app_common.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

int main(int argc, char** argv) {
  int mib = 256, finishes = 2000;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--mib" && i + 1 < argc) mib = std::atoi(argv[++i]);
    else if (a == "--finishes" && i + 1 < argc) finishes = std::atoi(argv[++i]);
    else rest.push_back(argv[i]);
  }
  if (mib < 8 || finishes < 1) return apps::fail("net_upload", "--mib wants at least 8, --finishes at least 1");
  apps::Options options = apps::parse_options(static_cast<int>(rest.size()), rest.data(), "net_upload");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "net_upload", window, error)) return apps::fail("net_upload", error);

  auto gen_buffers = apps::proc<PFNGLGENBUFFERSPROC>("glGenBuffers");
  auto bind_buffer = apps::proc<PFNGLBINDBUFFERPROC>("glBindBuffer");
  auto buffer_data = apps::proc<PFNGLBUFFERDATAPROC>("glBufferData");
  constexpr size_t kBufferBytes = 2u << 20;
  constexpr int kTextureSide = 1024;  // 4 MiB of RGBA8
  std::vector<uint8_t> data(4u << 20);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i * 2654435761u >> 24);
  GLuint buffer = 0, texture = 0;
  gen_buffers(1, &buffer);
  bind_buffer(GL_ARRAY_BUFFER, buffer);
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glFinish();  // connection open, objects made: only the uploads are timed

  size_t half = size_t(mib) << 19;
  auto start = Clock::now();
  for (size_t done = 0; done < half; done += kBufferBytes)
    buffer_data(GL_ARRAY_BUFFER, kBufferBytes, data.data(), GL_STREAM_DRAW);
  glFinish();
  double buffers = seconds_since(start);
  auto textures_start = Clock::now();
  for (size_t done = 0; done < half; done += data.size())
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kTextureSide, kTextureSide, 0, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  glFinish();
  double textures = seconds_since(textures_start), upload = seconds_since(start);
  double half_mib = double(half >> 20);
  std::printf("upload: %.0f MiB in %.3f s = %.1f MiB/s (glBufferData %.1f MiB/s, glTexImage2D %.1f MiB/s)\n", 2 * half_mib,
              upload, 2 * half_mib / upload, half_mib / buffers, half_mib / textures);

  start = Clock::now();
  for (int i = 0; i < finishes; ++i) glFinish();
  double finish = seconds_since(start);
  std::printf("finish: %d x, %.1f us each\n", finishes, finish * 1e6 / finishes);
  std::fflush(stdout);
  glDeleteTextures(1, &texture);
  apps::destroy_window(window);
  return 0;
}
