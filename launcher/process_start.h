// Starting a child process with a given environment and file descriptors, in its own
// process group or not: the one fork+exec the launcher's server nodes and parallel app
// ranks share. exec failures are reported (a close-on-exec pipe), never silent.
#pragma once
#include <signal.h>
#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

#include "glstream/result.h"

namespace gls::launcher {

struct StartSpec {
  std::vector<std::string> argv;
  std::map<std::string, std::string> env;  // replaces variables of the same name
  int stdin_fd = -1, stdout_fd = -1, stderr_fd = -1;  // -1: inherit
  bool own_process_group = false;  // a terminal's Ctrl-C then does not reach it
  const sigset_t* signal_mask = nullptr;  // the mask the child starts with
};

Result<pid_t> start_process(const StartSpec& spec);

}  // namespace gls::launcher
