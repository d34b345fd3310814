// The server nodes of a config, started by `glstream run` before the app (docs/network.md
// §Launcher). Each runs `glstream server --config CONFIG --node NAME ...` on its host
// (remote_command.h), listening on a private ipc:// socket when local or on tcp://HOST:0
// when not; the launcher waits until each prints its ready line (with the real endpoint)
// and then points the app nodes' send SPUs at them. A server that fails to start is
// reported with its node's name, config line and the tail of its log.
//
// Teardown (destructor): each server's stdin is closed (servers started by the launcher
// stop when it closes, which also works through ssh), then SIGTERM to its process
// group, SIGKILL after 10 s.
#pragma once
#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "glstream/config.h"
#include "glstream/result.h"

namespace gls::launcher {

struct ServerLaunch {
  std::filesystem::path config_file;     // absolute
  std::vector<std::string> sets;         // --set assignments, passed on
  std::map<std::string, std::string> env;
  const sigset_t* signal_mask = nullptr;
  std::chrono::milliseconds ready_timeout{30000};
  std::filesystem::path glstream_binary;
};

class ServerNodes {
 public:
  static Result<std::unique_ptr<ServerNodes>> start(const config::Config& config, const ServerLaunch& launch);
  ~ServerNodes();
  ServerNodes(const ServerNodes&) = delete;
  ServerNodes& operator=(const ServerNodes&) = delete;

  // --set assignments that give each app node's send SPU its server's address and name.
  std::vector<std::string> app_assignments(const config::Config& config) const;
  bool empty() const { return servers_.empty(); }

 private:
  ServerNodes() = default;
  struct Running {
    std::string node;
    std::string where;  // config file:line
    pid_t pid = -1;
    int stdin_fd = -1;
    std::filesystem::path log;
    std::string endpoint;
  };
  Result<void> start_one(const config::NodeSpec& node, const config::Config& config, const ServerLaunch& launch);
  Result<void> wait_ready(Running& server, int stdout_fd, std::chrono::milliseconds timeout);
  std::vector<Running> servers_;
  std::filesystem::path run_dir_;
  bool keep_logs_ = false;
};

// The last `lines` lines of a file ("(no output)" when empty).
std::string log_tail(const std::filesystem::path& file, size_t lines);

}  // namespace gls::launcher
