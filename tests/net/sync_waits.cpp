// sync_waits: fence syncs waited for with timeouts (glClientWaitSync with and without
// GL_SYNC_FLUSH_COMMANDS_BIT, a zero timeout on a signaled fence, glWaitSync), their
// queries (glGetSynciv, glIsSync) and the calls GL refuses (unknown flags, a name that is
// no sync, a deleted sync), each followed by glGetError. One line per answer. The oracle
// of net.send_waits_for_syncs_as_native: through configs/send.toml the lines equal the
// native run's, so the server waited with the app's timeout and answered.
#include <cstdint>
#include <cstdio>
#include <string>

#include "app_common.h"

namespace {

using FenceSync = GLsync (*)(GLenum, GLbitfield);
using ClientWaitSync = GLenum (*)(GLsync, GLbitfield, GLuint64);
using WaitSync = void (*)(GLsync, GLbitfield, GLuint64);
using GetSynciv = void (*)(GLsync, GLenum, GLsizei, GLsizei*, GLint*);
using IsSync = GLboolean (*)(GLsync);
using DeleteSync = void (*)(GLsync);

constexpr GLuint64 kTwoSeconds = 2000000000ull;

// A wait on a fence after real work: when it returns depends on the renderer, not on
// GL's rules, so both "already signaled" and "satisfied" count as signaled.
const char* wait_result(GLenum r) {
  switch (r) {
    case GL_ALREADY_SIGNALED:
    case GL_CONDITION_SATISFIED:
      return "signaled";
    case GL_TIMEOUT_EXPIRED:
      return "GL_TIMEOUT_EXPIRED";
    case GL_WAIT_FAILED:
      return "GL_WAIT_FAILED";
    default:
      return "unknown";
  }
}

void print_error(const char* what) { std::printf("%s: glGetError %#x\n", what, glGetError()); }

void draw_work(int width, int height) {
  glViewport(0, 0, width, height);
  glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 2000; ++i) {
    const float x = float(i % 40) / 20.0f - 1.0f, y = float(i / 40) / 25.0f - 1.0f;
    glColor3f(x * 0.5f + 0.5f, y * 0.5f + 0.5f, 0.5f);
    glVertex2f(x, y);
    glVertex2f(x + 0.3f, y);
    glVertex2f(x, y + 0.3f);
  }
  glEnd();
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, "sync_waits");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "sync_waits", window, error)) {
    std::fprintf(stderr, "sync_waits: %s\n", error.c_str());
    return 1;
  }
  auto fence_sync = apps::proc<FenceSync>("glFenceSync");
  auto client_wait = apps::proc<ClientWaitSync>("glClientWaitSync");
  auto wait_sync = apps::proc<WaitSync>("glWaitSync");
  auto get_synciv = apps::proc<GetSynciv>("glGetSynciv");
  auto is_sync = apps::proc<IsSync>("glIsSync");
  auto delete_sync = apps::proc<DeleteSync>("glDeleteSync");

  draw_work(options.width, options.height);
  GLsync first = fence_sync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  print_error("glFenceSync");
  std::printf("glIsSync(first): %d\n", is_sync(first));
  std::printf("glClientWaitSync(first, GL_SYNC_FLUSH_COMMANDS_BIT, 2 s): %s\n",
              wait_result(client_wait(first, GL_SYNC_FLUSH_COMMANDS_BIT, kTwoSeconds)));
  print_error("glClientWaitSync");
  // Signaled now: a zero timeout answers at once, and the same every time.
  std::printf("glClientWaitSync(first, 0, 0): %#x\n", client_wait(first, 0, 0));
  for (GLenum pname : {GL_OBJECT_TYPE, GL_SYNC_STATUS, GL_SYNC_CONDITION, GL_SYNC_FLAGS}) {
    GLint value = -1;
    GLsizei length = -1;
    get_synciv(first, pname, 1, &length, &value);
    std::printf("glGetSynciv(first, %#x): %#x (length %d)\n", pname, value, length);
  }
  print_error("glGetSynciv");

  draw_work(options.width, options.height);
  GLsync second = fence_sync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  wait_sync(second, 0, GL_TIMEOUT_IGNORED);
  print_error("glWaitSync(second, 0, GL_TIMEOUT_IGNORED)");
  std::printf("glClientWaitSync(second, 0, 2 s): %s\n", wait_result(client_wait(second, 0, kTwoSeconds)));

  // What GL refuses.
  std::printf("glClientWaitSync(second, 0x2, 0): %#x\n", client_wait(second, 0x2, 0));
  print_error("glClientWaitSync with unknown flags");
  wait_sync(second, GL_SYNC_FLUSH_COMMANDS_BIT, GL_TIMEOUT_IGNORED);
  print_error("glWaitSync with flags");
  wait_sync(second, 0, 5);
  print_error("glWaitSync with a timeout other than GL_TIMEOUT_IGNORED");
  GLsync not_a_sync = reinterpret_cast<GLsync>(uintptr_t(0x1234));
  std::printf("glIsSync(not a sync): %d\n", is_sync(not_a_sync));
  std::printf("glClientWaitSync(not a sync, 0, 0): %#x\n", client_wait(not_a_sync, 0, 0));
  print_error("glClientWaitSync of a name that is no sync");
  fence_sync(GL_SYNC_GPU_COMMANDS_COMPLETE, 1);
  print_error("glFenceSync with flags");
  fence_sync(GL_NONE, 0);
  print_error("glFenceSync with another condition");

  delete_sync(first);
  print_error("glDeleteSync(first)");
  std::printf("glIsSync(first) after glDeleteSync: %d\n", is_sync(first));
  std::printf("glClientWaitSync(first, 0, 0) after glDeleteSync: %#x\n", client_wait(first, 0, 0));
  print_error("glClientWaitSync of a deleted sync");
  delete_sync(second);
  delete_sync(nullptr);  // no error: GL ignores the null sync
  print_error("glDeleteSync(0)");
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
