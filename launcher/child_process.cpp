#include "child_process.h"

#include "process_start.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include <fmt/format.h>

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

  StartSpec spec{.argv = argv, .env = env, .signal_mask = &signals.previous_mask()};
  auto started = start_process(spec);
  if (!started) return started.error();
  pid_t pid = started.value();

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
