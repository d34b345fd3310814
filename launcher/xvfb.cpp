#include "xvfb.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "commands.h"

namespace gls::launcher {

namespace {

using Clock = std::chrono::steady_clock;

std::string read_log(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "(no output)" : s;
}

void stop(pid_t pid) {
  int status = 0;
  if (wait_for_exit(pid, std::chrono::milliseconds(0), &status)) return;
  kill(pid, SIGTERM);
  if (wait_for_exit(pid, std::chrono::seconds(5), &status)) return;
  kill(pid, SIGKILL);
  wait_for_exit(pid, std::chrono::seconds(5), &status);
}

}  // namespace

bool wait_for_exit(pid_t pid, std::chrono::milliseconds timeout, int* status) {
  // Polling with a short, growing interval: a child's exit has no fd to wait on, and
  // SIGCHLD belongs to the caller's signal loop.
  const auto deadline = Clock::now() + timeout;
  auto interval = std::chrono::milliseconds(1);
  for (;;) {
    pid_t r = waitpid(pid, status, WNOHANG);
    if (r == pid || (r < 0 && errno == ECHILD)) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(interval);
    interval = std::min(interval * 2, std::chrono::milliseconds(50));
  }
}

Result<std::unique_ptr<PrivateXServer>> PrivateXServer::start(std::chrono::milliseconds timeout) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return Error{fmt::format("cannot start Xvfb: pipe: {}", std::strerror(errno))};
  char log_template[] = "/tmp/glstream-xvfb-XXXXXX";
  int log_fd = mkostemp(log_template, O_CLOEXEC);
  if (log_fd < 0) {
    close(fds[0]);
    close(fds[1]);
    return Error{fmt::format("cannot start Xvfb: log file: {}", std::strerror(errno))};
  }
  const std::string log_path = log_template;
  const std::string displayfd = std::to_string(fds[1]);

  pid_t pid = fork();
  if (pid < 0) {
    int err = errno;
    close(fds[0]);
    close(fds[1]);
    close(log_fd);
    unlink(log_path.c_str());
    return Error{fmt::format("cannot start Xvfb: fork: {}", std::strerror(err))};
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    setpgid(0, 0);
    fcntl(fds[1], F_SETFD, 0);  // the displayfd must survive exec
    int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    execlp("Xvfb", "Xvfb", "-displayfd", displayfd.c_str(), "-noreset", "+extension", "GLX", "-screen", "0",
           "1920x1200x24", static_cast<char*>(nullptr));
    const char* why = std::strerror(errno);
    (void)!write(STDERR_FILENO, "cannot execute Xvfb: ", 21);
    (void)!write(STDERR_FILENO, why, std::strlen(why));
    _exit(127);
  }
  setpgid(pid, pid);  // also here: whichever of parent and child runs first
  close(fds[1]);
  close(log_fd);

  // Read the display number: digits then a newline, or EOF if Xvfb died.
  std::string number;
  bool done = false;
  std::string failure;
  const auto deadline = Clock::now() + timeout;
  while (!done) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      failure = fmt::format("Xvfb did not report a display within {} s", timeout.count() / 1000.0);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    int r = poll(&p, 1, static_cast<int>(left));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;  // timeout: re-check the deadline
    char buf[32];
    ssize_t n = read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failure = "Xvfb exited before reporting a display";
      break;
    }
    for (ssize_t i = 0; i < n && !done; ++i) {
      if (buf[i] == '\n') done = true;
      else number += buf[i];
    }
  }
  close(fds[0]);
  if (done && (number.empty() || number.find_first_not_of("0123456789") != std::string::npos)) {
    done = false;
    failure = fmt::format("Xvfb reported a strange display '{}'", number);
  }
  if (!done) {
    stop(pid);
    std::string log = read_log(log_path);
    unlink(log_path.c_str());
    return Error{fmt::format("cannot start a private X server: {}; its output:\n{}", failure, log)};
  }
  return std::unique_ptr<PrivateXServer>(new PrivateXServer(pid, ":" + number, log_path));
}

PrivateXServer::~PrivateXServer() {
  stop(pid_);
  unlink(log_path_.c_str());
}

Result<std::unique_ptr<PrivateXServer>> start_unless_display_set() {
  const char* display = std::getenv("DISPLAY");
  if (display && *display) return std::unique_ptr<PrivateXServer>();
  auto started = PrivateXServer::start();
  if (started) print_note(fmt::format("no $DISPLAY; started Xvfb on {}", started.value()->display()));
  return started;
}

}  // namespace gls::launcher
