// Running the application: fork + execvp with a given environment, forwarding
// SIGINT/SIGTERM/SIGHUP to it, and turning its end into an exit code.
#pragma once
#include <signal.h>

#include <map>
#include <string>
#include <vector>

#include "glstream/result.h"

namespace gls::launcher {

// Blocks SIGINT, SIGTERM, SIGHUP and SIGCHLD for its lifetime, so that the launcher
// receives them only through wait_forwarding_signals() and never dies half-way while
// it still owns an X server. On destruction, drops whatever is still pending.
class ForwardedSignals {
 public:
  ForwardedSignals();
  ~ForwardedSignals();
  ForwardedSignals(const ForwardedSignals&) = delete;
  ForwardedSignals& operator=(const ForwardedSignals&) = delete;
  const sigset_t& set() const { return set_; }
  const sigset_t& previous_mask() const { return previous_; }
  // A SIGINT/SIGTERM/SIGHUP that arrived before there was a child to pass it to, or 0.
  int take_pending_termination();

 private:
  sigset_t set_;
  sigset_t previous_;
};

struct ChildEnd {
  int exit_code = 0;     // the program's, or 128+signal when a signal killed it
  std::string message;   // non-empty when a signal killed it
};

// Runs argv[0] (looked up in PATH) with the current environment plus `env` (which
// replaces variables of the same name) and waits for it. Errors only when it could not
// be started (the message names the program and the reason).
Result<ChildEnd> run_program(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                             ForwardedSignals& signals);

}  // namespace gls::launcher
