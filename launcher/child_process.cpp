#include "child_process.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include <fmt/format.h>

extern char** environ;

namespace gls::launcher {

ForwardedSignals::ForwardedSignals() {
  sigemptyset(&set_);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGCHLD}) sigaddset(&set_, s);
  sigprocmask(SIG_BLOCK, &set_, &previous_);
}

ForwardedSignals::~ForwardedSignals() {
  timespec zero{0, 0};
  while (sigtimedwait(&set_, nullptr, &zero) > 0) {
  }
  sigprocmask(SIG_SETMASK, &previous_, nullptr);
}

int ForwardedSignals::take_pending_termination() {
  timespec zero{0, 0};
  int found = 0;
  for (int s; (s = sigtimedwait(&set_, nullptr, &zero)) > 0;)
    if (s != SIGCHLD) found = s;
  return found;
}

namespace {

std::vector<std::string> merged_environment(const std::map<std::string, std::string>& env) {
  std::vector<std::string> out;
  for (char** e = environ; *e; ++e) {
    std::string_view entry(*e);
    auto eq = entry.find('=');
    if (env.count(std::string(entry.substr(0, eq)))) continue;
    out.emplace_back(entry);
  }
  for (const auto& [k, v] : env) out.push_back(k + "=" + v);
  return out;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

ChildEnd describe_end(const std::string& program, int status) {
  ChildEnd end;
  if (WIFEXITED(status)) {
    end.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    int sig = WTERMSIG(status);
    end.exit_code = 128 + sig;
    const char* name = sigabbrev_np(sig);
    end.message = fmt::format("{} was killed by signal {} (SIG{}: {}){}", program, sig, name ? name : "?",
                              strsignal(sig), WCOREDUMP(status) ? ", core dumped" : "");
  }
  return end;
}

}  // namespace

Result<ChildEnd> run_program(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                             ForwardedSignals& signals) {
  if (argv.empty()) return Error{"no program to run"};
  if (int s = signals.take_pending_termination())
    return Error{fmt::format("interrupted by signal {} before {} started", s, argv[0])};

  std::vector<std::string> args = argv;
  std::vector<std::string> envs = merged_environment(env);
  std::vector<char*> c_args = c_strings(args);
  std::vector<char*> c_env = c_strings(envs);

  // exec failures come back through a close-on-exec pipe: EOF means exec succeeded.
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) return Error{fmt::format("cannot run {}: pipe: {}", argv[0], std::strerror(errno))};
  pid_t pid = fork();
  if (pid < 0) {
    int err = errno;
    close(report[0]);
    close(report[1]);
    return Error{fmt::format("cannot run {}: fork: {}", argv[0], std::strerror(err))};
  }
  if (pid == 0) {
    sigprocmask(SIG_SETMASK, &signals.previous_mask(), nullptr);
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
    waitpid(pid, &status, 0);  // it has already called _exit
    return Error{fmt::format("cannot run '{}': {}", argv[0], std::strerror(exec_errno))};
  }

  // Wait for the child, forwarding termination signals. A signal the terminal sent
  // (si_code SI_KERNEL) already reached the child, which shares our process group, so
  // passing it on would deliver it twice. The 1 s timeout re-checks the child in case
  // SIGCHLD was consumed elsewhere.
  for (;;) {
    int status = 0;
    pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return describe_end(argv[0], status);
    if (r < 0 && errno != EINTR) return Error{fmt::format("waiting for {}: {}", argv[0], std::strerror(errno))};
    siginfo_t info{};
    timespec second{1, 0};
    int s = sigtimedwait(&signals.set(), &info, &second);
    if (s > 0 && s != SIGCHLD && info.si_code != SI_KERNEL) kill(pid, s);
  }
}

}  // namespace gls::launcher
