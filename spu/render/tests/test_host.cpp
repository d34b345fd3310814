#include "test_host.h"

#include <dlfcn.h>
#include <poll.h>
#include <png.h>
#include <signal.h>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace render_test {
namespace {

void log(GlsLogLevel level, const char* spu, const char* message) {
  log_lines().push_back(std::string(spu) + ": " + message);
  fprintf(stderr, "[%s %d] %s\n", spu, int(level), message);
}
int option_bool(const GlsOptions* o, const char* name) { return int(o->ints.at(name)); }
int64_t option_int(const GlsOptions* o, const char* name) { return o->ints.at(name); }
double option_float(const GlsOptions*, const char* name) { abort(); }
const char* option_string(const GlsOptions* o, const char* name) { return o->strings.at(name).c_str(); }
size_t option_ints(const GlsOptions* o, const char* name, int64_t* out, size_t max) {
  if (std::string(name) != "window_geometry") abort();
  for (size_t i = 0; i < max && i < o->geometry.size(); ++i) out[i] = o->geometry[i];
  return o->geometry.size();
}
size_t option_floats(const GlsOptions*, const char*, double*, size_t) { abort(); }

const GlsHost k_host = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .log = log,
    .option_bool = option_bool,
    .option_int = option_int,
    .option_float = option_float,
    .option_string = option_string,
    .option_ints = option_ints,
    .option_floats = option_floats,
    .intercept = nullptr,
    .forward = nullptr,
    .data_dir = "",
};

}  // namespace

const GlsHost* test_host() { return &k_host; }
std::vector<std::string>& log_lines() {
  static std::vector<std::string> lines;
  return lines;
}

GlsOptions default_options() {
  GlsOptions o;
  o.strings = {{"backend", "auto"}, {"window_title", ""}, {"save_frames", ""}, {"save_which", "all"}};
  o.ints = {{"own_window", 0}, {"vsync", 0}, {"exit_after_frames", 0}};
  return o;
}

bool create_spu(const GlsOptions& options, LoadedSpu& spu) {
  spu.handle = dlopen(RENDER_SPU_PATH, RTLD_NOW | RTLD_LOCAL);
  if (!spu.handle) {
    spu.error = dlerror();
    return false;
  }
  auto entry = reinterpret_cast<GlsSpuEntryFn>(dlsym(spu.handle, GLS_SPU_ENTRY_SYMBOL));
  if (!entry) {
    spu.error = "no " GLS_SPU_ENTRY_SYMBOL;
    return false;
  }
  spu.descriptor = entry();
  // Every declared option must be one the test host knows (and vice versa below).
  for (size_t i = 0; i < spu.descriptor->option_count; ++i) {
    const std::string name = spu.descriptor->options[i].name;
    if (!options.strings.count(name) && !options.ints.count(name) && name != "window_geometry") {
      spu.error = "test host lacks option " + name;
      return false;
    }
  }
  GlsSpuCreateArgs args = {.host = &k_host, .options = &options, .child = nullptr, .super = nullptr,
                           .self = &spu.table, .node_name = "test", .in_app_process = 1};
  char error[512] = "";
  if (spu.descriptor->create(&args, error, sizeof error) != 0) {
    spu.error = error;
    return false;
  }
  return true;
}

std::string start_xvfb(int& pid, std::string& error) {
  int fds[2];
  if (pipe(fds) != 0) {
    error = "pipe failed";
    return "";
  }
  pid = fork();
  if (pid == 0) {
    close(fds[0]);
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // never outlive the test, even when it crashes
    int null_fd = open("/dev/null", O_WRONLY);
    dup2(null_fd, 1);
    dup2(null_fd, 2);
    std::string fd = std::to_string(fds[1]);
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-noreset", "-nolisten", "tcp", "-screen", "0",
           "1280x1024x24", "+extension", "GLX", (char*)nullptr);
    _exit(127);
  }
  close(fds[1]);
  std::string number;
  pollfd p = {fds[0], POLLIN, 0};
  while (true) {  // Xvfb writes "N\n" when ready
    if (poll(&p, 1, 20000) <= 0) {
      error = "Xvfb did not report a display within 20 s";
      break;
    }
    char c;
    if (read(fds[0], &c, 1) != 1) {
      error = "Xvfb exited before reporting a display";
      break;
    }
    if (c == '\n') break;
    number += c;
  }
  close(fds[0]);
  if (!error.empty()) {
    stop_xvfb(pid);
    pid = -1;
    return "";
  }
  return ":" + number;
}

void stop_xvfb(int pid) {
  if (pid <= 0) return;
  kill(pid, SIGTERM);
  for (int i = 0; i < 500; ++i) {  // up to 5 s, then force
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    usleep(10000);
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

bool read_png(const std::string& path, Png& out) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  image.format = PNG_FORMAT_RGBA;
  out.width = int(image.width);
  out.height = int(image.height);
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  return png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr) != 0;
}

}  // namespace render_test
