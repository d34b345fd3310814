#include "process_start.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

extern char** environ;

namespace gls::launcher {

Result<pid_t> start_process(const StartSpec& spec) {
  if (spec.argv.empty()) return Error{"no program to start"};
  std::vector<std::string> envs;
  for (char** e = environ; *e; ++e) {
    std::string_view entry(*e);
    if (!spec.env.count(std::string(entry.substr(0, entry.find('='))))) envs.emplace_back(entry);
  }
  for (const auto& [k, v] : spec.env) envs.push_back(k + "=" + v);
  std::vector<std::string> args = spec.argv;
  std::vector<char*> c_args, c_env;
  for (auto& a : args) c_args.push_back(a.data());
  for (auto& e : envs) c_env.push_back(e.data());
  c_args.push_back(nullptr);
  c_env.push_back(nullptr);

  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) return Error{fmt::format("cannot start {}: pipe: {}", spec.argv[0], std::strerror(errno))};
  pid_t pid = fork();
  if (pid < 0) {
    int err = errno;
    close(report[0]);
    close(report[1]);
    return Error{fmt::format("cannot start {}: fork: {}", spec.argv[0], std::strerror(err))};
  }
  if (pid == 0) {
    if (spec.own_process_group) setpgid(0, 0);
    if (spec.signal_mask) sigprocmask(SIG_SETMASK, spec.signal_mask, nullptr);
    if (spec.stdin_fd >= 0) dup2(spec.stdin_fd, 0);
    if (spec.stdout_fd >= 0) dup2(spec.stdout_fd, 1);
    if (spec.stderr_fd >= 0) dup2(spec.stderr_fd, 2);
    execvpe(c_args[0], c_args.data(), c_env.data());
    int err = errno;
    (void)!write(report[1], &err, sizeof err);
    _exit(127);
  }
  close(report[1]);
  int exec_errno = 0;
  ssize_t n;
  do n = read(report[0], &exec_errno, sizeof exec_errno);
  while (n < 0 && errno == EINTR);
  close(report[0]);
  if (n == static_cast<ssize_t>(sizeof exec_errno)) {
    int status;
    waitpid(pid, &status, 0);
    return Error{fmt::format("cannot run '{}': {}", spec.argv[0], std::strerror(exec_errno))};
  }
  return pid;
}

}  // namespace gls::launcher
