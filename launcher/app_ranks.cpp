#include "app_ranks.h"

#include <sys/wait.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "process_start.h"

namespace gls::launcher {

Result<ChildEnd> run_ranks(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env, int count,
                           ForwardedSignals& signals) {
  if (int s = signals.take_pending_termination())
    return Error{fmt::format("interrupted by signal {} before {} started", s, argv[0])};
  std::vector<pid_t> pids;
  std::vector<int> status(count, 0);
  for (int rank = 0; rank < count; ++rank) {
    StartSpec spec;
    spec.argv = argv;
    spec.env = env;
    spec.env["GLSTREAM_RANK"] = std::to_string(rank);
    spec.env["GLSTREAM_RANKS"] = std::to_string(count);
    spec.signal_mask = &signals.previous_mask();
    auto pid = start_process(spec);
    if (!pid) {
      for (pid_t p : pids) kill(p, SIGTERM);
      for (pid_t p : pids) waitpid(p, nullptr, 0);
      return Error{fmt::format("rank {}: {}", rank, pid.error().message)};
    }
    pids.push_back(*pid);
  }
  int running = count;
  while (running > 0) {
    for (int rank = 0; rank < count; ++rank) {
      if (pids[rank] < 0) continue;
      pid_t r = waitpid(pids[rank], &status[rank], WNOHANG);
      if (r == pids[rank]) {
        pids[rank] = -1;
        --running;
      }
    }
    if (running == 0) break;
    siginfo_t info{};
    timespec second{1, 0};
    int s = sigtimedwait(&signals.set(), &info, &second);
    if (s > 0 && s != SIGCHLD && info.si_code != SI_KERNEL)
      for (pid_t p : pids)
        if (p > 0) kill(p, s);
  }
  for (int rank = 0; rank < count; ++rank) {
    int st = status[rank];
    ChildEnd end;
    if (WIFEXITED(st) && WEXITSTATUS(st) == 0) continue;
    if (WIFEXITED(st)) {
      end.exit_code = WEXITSTATUS(st);
      end.message = fmt::format("rank {} of {} ({}) exited with status {}", rank, count, argv[0], end.exit_code);
    } else if (WIFSIGNALED(st)) {
      end.exit_code = 128 + WTERMSIG(st);
      end.message = fmt::format("rank {} of {} ({}) was killed by signal {} ({})", rank, count, argv[0], WTERMSIG(st),
                                strsignal(WTERMSIG(st)));
    }
    return end;
  }
  return ChildEnd{};
}

}  // namespace gls::launcher
