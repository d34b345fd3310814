// parallel_parts: a parallel GL client in the style of Chromium's parallel apps. Each of
// N ranks draws its part of one picture; the parts overlap and are blended, so the
// picture depends on the order they are drawn in. Ordering comes from Chromium's
// parallel API, executed by the glstream server (not by the app):
//   --sync semaphores (default): rank r waits on semaphore 100+r, draws, posts 100+r+1;
//                                rank 0 clears first; a barrier ends the frame
//   --sync barriers: barrier, rank 0 clears, barrier, all draw (parts do not overlap),
//                    barrier; rank 0 swaps
// Only sink commands are used (no queries), so it runs through any wire stream.
//
//   parallel_parts --all-ranks --ranks N   one process draws every part in order, no
//                                          parallel API: the native reference picture
//                                          (--reverse-order: last part first, to show
//                                          that the order matters)
//   parallel_parts                         rank and ranks from GLSTREAM_RANK/GLSTREAM_RANKS
//                                          (or OMPI_COMM_WORLD_RANK/_SIZE, PMI_RANK/PMI_SIZE)
// Other options: --frames N, --size WxH, --out PATH.png (native runs only: reading back
// is a query), --print-frames (prints "frame N" after each frame, for tests),
// --die-at connect|start|N (kills itself with SIGKILL before its first GL call, so it never
// connects; before its first barrier; or when frame N begins: a client that dies at a
// known point, for the server's robustness tests).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "app_common.h"

namespace {

const char* kProgram = "parallel_parts";

int env_int(std::initializer_list<const char*> names, int fallback) {
  for (const char* n : names)
    if (const char* v = std::getenv(n); v && *v) return std::atoi(v);
  return fallback;
}

using PFNBARRIERCREATE = void(APIENTRY*)(GLuint, GLuint);
using PFNNAME = void(APIENTRY*)(GLuint);

struct Parallel {
  PFNBARRIERCREATE barrier_create, semaphore_create;
  PFNNAME barrier_exec, semaphore_p, semaphore_v;
};

// Part r of N: a band of the picture, shifted by the frame, overlapping the next band
// (semaphore mode) or exactly its own band (barrier mode).
void draw_part(int r, int n, int frame, bool overlap) {
  float band = 2.0f / n;
  float y0 = -1.0f + r * band, y1 = y0 + band * (overlap ? 1.6f : 1.0f);
  float shift = 0.05f * static_cast<float>(frame % 7);
  float red = (r % 3 == 0) ? 0.9f : 0.2f, green = (r % 3 == 1) ? 0.9f : 0.3f, blue = (r % 3 == 2) ? 0.9f : 0.1f;
  glBegin(GL_QUADS);
  glColor4f(red, green, blue, overlap ? 0.6f : 1.0f);
  glVertex2f(-0.9f + shift, y0);
  glColor4f(blue, red, green, overlap ? 0.6f : 1.0f);
  glVertex2f(0.7f + shift, y0);
  glColor4f(green, blue, red, overlap ? 0.6f : 1.0f);
  glVertex2f(0.9f - shift, y1);
  glVertex2f(-0.7f - shift, y1);
  glEnd();
  glBegin(GL_TRIANGLES);
  glColor4f(1.0f, 1.0f, 1.0f, overlap ? 0.5f : 1.0f);
  glVertex2f(-0.2f + 0.1f * r, y0 + 0.02f);
  glVertex2f(0.0f + 0.1f * r, y0 + 0.02f);
  glVertex2f(-0.1f + 0.1f * r, y0 + band * 0.8f);
  glEnd();
}

void setup_state(bool blend) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_SMOOTH);
  if (blend) {
    glEnable(GL_BLEND);
    // Destination alpha stays at the clear value: a window with alpha bits (a server's
    // own window) then reads back like a native visual without them (alpha 1).
    auto blend_separate = apps::proc<PFNGLBLENDFUNCSEPARATEPROC>("glBlendFuncSeparate");
    blend_separate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  }
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
}

}  // namespace

int main(int argc, char** argv) {
  bool all_ranks = false, print_frames = false, semaphores = true, reverse = false;
  int ranks = env_int({"GLSTREAM_RANKS", "OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}, 1);
  int rank = env_int({"GLSTREAM_RANK", "OMPI_COMM_WORLD_RANK", "PMI_RANK"}, 0);
  int die_at = -2;  // -3: before any GL call; -1: before the first barrier; N: when frame N begins; -2: never
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--all-ranks") all_ranks = true;
    else if (a == "--print-frames") print_frames = true;
    else if (a == "--reverse-order") reverse = true;
    else if (a == "--ranks" && i + 1 < argc) ranks = std::atoi(argv[++i]);
    else if (a == "--die-at" && i + 1 < argc) {
      std::string at = argv[++i];
      die_at = at == "connect" ? -3 : at == "start" ? -1 : std::atoi(at.c_str());
    }
    else if (a == "--sync" && i + 1 < argc) {
      std::string mode = argv[++i];
      if (mode != "semaphores" && mode != "barriers") return apps::fail(kProgram, "--sync wants semaphores or barriers");
      semaphores = mode == "semaphores";
    } else rest.push_back(argv[i]);
  }
  if (ranks < 1 || rank < 0 || rank >= ranks) return apps::fail(kProgram, "rank must be in 0..ranks-1");
  apps::Options options = apps::parse_options(static_cast<int>(rest.size()), rest.data(), kProgram);

  if (die_at == -3) raise(SIGKILL);
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, kProgram, window, error)) return apps::fail(kProgram, error);
  setup_state(semaphores);

  Parallel p{};
  const bool parallel = !all_ranks;
  if (parallel) {
    p.barrier_create = apps::proc<PFNBARRIERCREATE>("glBarrierCreateCR");
    p.barrier_exec = apps::proc<PFNNAME>("glBarrierExecCR");
    p.semaphore_create = apps::proc<PFNBARRIERCREATE>("glSemaphoreCreateCR");
    p.semaphore_p = apps::proc<PFNNAME>("glSemaphorePCR");
    p.semaphore_v = apps::proc<PFNNAME>("glSemaphoreVCR");
    p.barrier_create(1, ranks);
    p.semaphore_create(100 + rank, rank == 0 ? 1 : 0);
    if (die_at == -1) raise(SIGKILL);
    p.barrier_exec(1);  // every rank's semaphore exists after this
  }
  for (int frame = 0; frame < options.frames; ++frame) {
    if (frame == die_at) raise(SIGKILL);
    if (!parallel) {
      glClear(GL_COLOR_BUFFER_BIT);
      for (int i = 0; i < ranks; ++i) draw_part(reverse ? ranks - 1 - i : i, ranks, frame, semaphores);
    } else if (semaphores) {
      p.semaphore_p(100 + rank);
      if (rank == 0) glClear(GL_COLOR_BUFFER_BIT);
      draw_part(rank, ranks, frame, true);
      p.semaphore_v(100 + (rank + 1) % ranks);
      p.barrier_exec(1);
    } else {
      p.barrier_exec(1);
      if (rank == 0) glClear(GL_COLOR_BUFFER_BIT);
      p.barrier_exec(1);
      draw_part(rank, ranks, frame, false);
      p.barrier_exec(1);
    }
    // Only rank 0 ends frames: the server's window shows the finished picture once.
    if (rank == 0 && !apps::end_frame(options, window, frame, options.out, error)) return apps::fail(kProgram, error);
    if (print_frames) {
      std::printf("frame %d\n", frame);
      std::fflush(stdout);
    }
  }
  apps::destroy_window(window);
  return 0;
}
