// Two threads, each with its own X connection, window and GLX context, drawing
// different deterministic scenes at the same time. Thread k writes the PNG at
// PATH with "-k" inserted before ".png". Exercises per-thread current contexts
// in the interposer and concurrent streams in the chain.
#include <X11/Xlib.h>

#include <cmath>
#include <mutex>
#include <string>
#include <thread>

#include "app_common.h"

namespace {

const char* kProgram = "two_threads";

// Scene 0: a rotating ring of smooth-coloured triangles on dark blue.
void scene_rings(const apps::Options& options, int frame) {
  glClearColor(0.05f, 0.05f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glLoadIdentity();
  glRotatef(frame * 12.0f, 0, 0, 1);
  glBegin(GL_TRIANGLES);
  for (int k = 0; k < 10; ++k) {
    float a = k * 2.0f * float(M_PI) / 10.0f, b = a + 0.4f;
    glColor3f(1.0f, 0.1f * k, 0.2f);
    glVertex2f(0.3f * std::cos(a), 0.3f * std::sin(a));
    glColor3f(0.2f, 1.0f - 0.08f * k, 0.4f);
    glVertex2f(0.9f * std::cos(a), 0.9f * std::sin(a));
    glColor3f(0.9f, 0.9f, 0.1f * k);
    glVertex2f(0.9f * std::cos(b), 0.9f * std::sin(b));
  }
  glEnd();
}

// Scene 1: a depth-tested stack of overlapping quads on dark red, with a
// scissored band that changes with the frame.
void scene_stack(const apps::Options& options, int frame) {
  glClearColor(0.25f, 0.05f, 0.05f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glLoadIdentity();
  for (int k = 0; k < 6; ++k) {
    float z = ((k * 3 + frame) % 6) / 6.0f - 0.5f;
    float x = -0.8f + 0.25f * k;
    glColor3f(0.2f + 0.15f * k, 0.8f - 0.1f * k, 0.5f);
    glBegin(GL_QUADS);
    glVertex3f(x, -0.6f, z);
    glVertex3f(x + 0.5f, -0.6f, z);
    glVertex3f(x + 0.5f, 0.6f, z);
    glVertex3f(x, 0.6f, z);
    glEnd();
  }
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, (frame * 17) % (options.height / 2), options.width, options.height / 10 + 1);
  glClearColor(0.9f, 0.9f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

struct Result {
  int status = 1;
  std::string error;
};

// Window and context creation and teardown, one thread at a time. A native run (no
// glstream in the process) once aborted in CI with heap corruption
// ("malloc_consolidate(): unaligned fastbin chunk"); the suspect is Mesa 22.3's GLX/DRI
// set-up running on two displays at once. Drawing, the part under test, stays concurrent.
std::mutex window_setup;

void render_thread(const apps::Options& options, int index, Result& result) {
  apps::Window window;
  std::string title = std::string(kProgram) + "-" + std::to_string(index);
  {
    std::lock_guard<std::mutex> one_at_a_time(window_setup);
    if (!apps::create_legacy_window(options, title.c_str(), window, result.error)) return;
  }
  std::string out = options.out.empty() ? "" : apps::with_suffix(options.out, "-" + std::to_string(index));
  glViewport(0, 0, options.width, options.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  for (int frame = 0; frame < options.frames; ++frame) {
    apps::apply_polygon_mode(options);
    if (index == 0) scene_rings(options, frame);
    else scene_stack(options, frame);
    if (!apps::end_frame(options, window, frame, out, result.error)) return;
  }
  if (!apps::check_gl_errors(title.c_str(), result.error)) return;
  std::lock_guard<std::mutex> one_at_a_time(window_setup);
  apps::destroy_window(window);
  result.status = 0;
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, kProgram);
  if (!XInitThreads()) return apps::fail(kProgram, "XInitThreads failed");
  Result results[2];
  std::thread threads[2];
  for (int k = 0; k < 2; ++k)
    threads[k] = std::thread(render_thread, std::cref(options), k, std::ref(results[k]));
  for (auto& t : threads) t.join();
  int status = 0;
  for (int k = 0; k < 2; ++k)
    if (results[k].status != 0) {
      apps::fail(kProgram, "thread " + std::to_string(k) + ": " + results[k].error);
      status = 1;
    }
  return status;
}
