#include "server_nodes.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <fstream>

#include <fmt/format.h>

#include "process_start.h"
#include "remote_command.h"
#include "xvfb.h"

namespace gls::launcher {
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kReadyPrefix = "glstream server: ready on ";

std::string option_string(const config::SpuSpec& spu, const std::string& name) {
  auto it = spu.options.find(name);
  if (it == spu.options.end()) return "";
  if (const auto* s = std::get_if<std::string>(&it->second.data)) return *s;
  return "";
}

// The app nodes whose edges lead to `server`.
std::vector<const config::NodeSpec*> clients_of(const config::Config& config, const std::string& server) {
  std::vector<const config::NodeSpec*> out;
  for (const auto& e : config.edges)
    if (e.to == server)
      if (const auto* n = config.find_node(e.from); n && n->kind == config::NodeKind::App) out.push_back(n);
  return out;
}

std::string replace_suffix(const std::string& path, const std::string& from, const std::string& to) {
  if (path.size() >= from.size() && path.compare(path.size() - from.size(), from.size(), from) == 0)
    return path.substr(0, path.size() - from.size()) + to;
  return path;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return fmt::format("exited with status {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("was killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return "stopped";
}

}  // namespace

std::string log_tail(const std::filesystem::path& file, size_t lines) {
  std::ifstream in(file);
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (last.size() > lines) last.pop_front();
  }
  if (last.empty()) return "  (no output)";
  std::string out;
  for (const auto& l : last) out += (out.empty() ? "  " : "\n  ") + l;
  return out;
}

Result<std::unique_ptr<ServerNodes>> ServerNodes::start(const config::Config& config, const ServerLaunch& launch) {
  std::unique_ptr<ServerNodes> nodes(new ServerNodes());
  bool any = false;
  for (const auto& n : config.nodes) any |= n.kind == config::NodeKind::Server;
  if (!any) return nodes;
  char dir[] = "/tmp/glstream-run-XXXXXX";
  if (!mkdtemp(dir)) return Error{fmt::format("cannot make a folder for the servers' sockets and logs: {}", std::strerror(errno))};
  nodes->run_dir_ = dir;
  for (const auto& n : config.nodes) {
    if (n.kind != config::NodeKind::Server) continue;
    if (n.count > 1)
      return Error{fmt::format("server node '{}' ({}): count > 1 is not supported yet; write one node per server", n.name,
                               n.where.describe())};
    if (auto ok = nodes->start_one(n, config, launch); !ok) {
      nodes->keep_logs_ = true;  // the error names a log in it
      return ok.error();
    }
  }
  return nodes;
}

Result<void> ServerNodes::start_one(const config::NodeSpec& node, const config::Config& config, const ServerLaunch& launch) {
  const bool local = is_local_host(node.host);
  std::vector<std::string> argv = {launch.glstream_binary.string(), "server", "--config", launch.config_file.string(),
                                   "--node", node.name, "--stop-on-stdin-eof", "--name", fmt::format("server '{}'", node.name)};
  argv.push_back("--listen");
  argv.push_back(local ? fmt::format("ipc://{}/{}.sock", run_dir_.string(), node.name) : fmt::format("tcp://{}:0", node.host));
  for (const auto& s : launch.sets) argv.insert(argv.end(), {"--set", s});
  bool shared_window = false;
  std::vector<std::string> curve_keys, curve_allowed;
  for (const auto* client : clients_of(config, node.name)) {
    shared_window |= client->count > 1;
    for (const auto& spu : client->chain) {
      if (spu.spu != "send") continue;
      std::string server_key = option_string(spu, "curve_server_key"), client_key = option_string(spu, "curve_client_key");
      if (server_key.empty()) continue;
      // The convention of glstream keygen: NAME.pub is given to clients, NAME.key kept.
      curve_keys.push_back(replace_suffix(server_key, ".pub", ".key"));
      curve_allowed.push_back(replace_suffix(client_key, ".key", ".pub"));
    }
  }
  if (shared_window) argv.push_back("--shared-window");
  if (!curve_keys.empty()) {
    argv.insert(argv.end(), {"--curve-key", curve_keys.front()});
    for (const auto& k : curve_allowed) argv.insert(argv.end(), {"--curve-allow", k});
  }
  if (!local) {
    auto remote = remote_argv(node.host, argv, "");
    if (!remote) return Error{fmt::format("server node '{}' ({}): {}", node.name, node.where.describe(), remote.error().message)};
    argv = *remote;
  }

  Running r;
  r.node = node.name;
  r.where = node.where.describe();
  r.log = run_dir_ / (node.name + ".log");
  int log_fd = ::open(r.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  int in[2], out[2];
  if (log_fd < 0 || pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0)
    return Error{fmt::format("server node '{}': cannot make its log or pipes: {}", node.name, std::strerror(errno))};
  StartSpec spec;
  spec.argv = argv;
  spec.env = launch.env;
  spec.stdin_fd = in[0];
  spec.stdout_fd = out[1];
  spec.stderr_fd = log_fd;
  spec.own_process_group = true;
  spec.signal_mask = launch.signal_mask;
  auto pid = start_process(spec);
  close(in[0]);
  close(out[1]);
  close(log_fd);
  if (!pid) {
    close(in[1]);
    close(out[0]);
    return Error{fmt::format("server node '{}' ({}): {}", node.name, r.where, pid.error().message)};
  }
  r.pid = *pid;
  r.stdin_fd = in[1];
  servers_.push_back(r);
  auto ready = wait_ready(servers_.back(), out[0], launch.ready_timeout);
  close(out[0]);
  return ready;
}

Result<void> ServerNodes::wait_ready(Running& server, int stdout_fd, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  std::string text;
  for (;;) {
    size_t nl;
    while ((nl = text.find('\n')) != std::string::npos) {
      std::string line = text.substr(0, nl);
      text.erase(0, nl + 1);
      if (line.rfind(kReadyPrefix, 0) == 0) {
        server.endpoint = line.substr(std::strlen(kReadyPrefix));
        return {};
      }
    }
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    std::string failure;
    if (left <= 0) {
      failure = fmt::format("did not report ready within {} ms", timeout.count());
    } else {
      pollfd p{stdout_fd, POLLIN, 0};
      int n = ::poll(&p, 1, static_cast<int>(left));
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        char buffer[4096];
        ssize_t got = read(stdout_fd, buffer, sizeof buffer);
        if (got > 0) {
          text.append(buffer, static_cast<size_t>(got));
          if (text.size() > 65536) text.erase(0, text.size() - 65536);
          continue;
        }
        int status = 0;
        failure = wait_for_exit(server.pid, std::chrono::seconds(5), &status)
                      ? describe_status(status) + " before it was ready"
                      : "closed its output before it was ready";
        if (WIFEXITED(status) || WIFSIGNALED(status)) server.pid = -1;
      }
    }
    if (!failure.empty())
      return Error{fmt::format("server node '{}' ({}) {}; the end of its log ({}):\n{}", server.node, server.where, failure,
                               server.log.string(), log_tail(server.log, 15))};
  }
}

std::vector<std::string> ServerNodes::app_assignments(const config::Config& config) const {
  std::vector<std::string> out;
  for (const auto& s : servers_)
    for (const auto* client : clients_of(config, s.node)) {
      bool has_send = false;
      for (const auto& spu : client->chain) has_send |= spu.spu == "send";
      if (!has_send) continue;
      out.push_back(fmt::format("{}.send.server=\"{}\"", client->name, s.endpoint));
      out.push_back(fmt::format("{}.send.server_name=\"server '{}'\"", client->name, s.node));
    }
  return out;
}

ServerNodes::~ServerNodes() {
  bool failed = keep_logs_;
  for (auto& s : servers_) {
    if (s.stdin_fd >= 0) close(s.stdin_fd);
  }
  for (auto& s : servers_) {
    if (s.pid < 0) continue;
    int status = 0;
    // Closing stdin asks it to stop; SIGTERM to the group covers ssh/srun wrappers.
    if (!wait_for_exit(s.pid, std::chrono::milliseconds(2000), &status)) {
      kill(-s.pid, SIGTERM);
      if (!wait_for_exit(s.pid, std::chrono::seconds(10), &status)) {
        kill(-s.pid, SIGKILL);
        wait_for_exit(s.pid, std::chrono::seconds(5), &status);
        std::fprintf(stderr, "glstream: server node '%s' did not stop within 12 s and was killed\n", s.node.c_str());
      }
    }
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
      failed = true;
      std::fprintf(stderr, "glstream: server node '%s' %s; the end of its log (%s):\n%s\n", s.node.c_str(),
                   describe_status(status).c_str(), s.log.c_str(), log_tail(s.log, 15).c_str());
    }
  }
  std::error_code ec;
  if (!failed && !run_dir_.empty() && !std::getenv("GLSTREAM_KEEP_SERVER_LOGS")) std::filesystem::remove_all(run_dir_, ec);
  else if (!run_dir_.empty()) std::fprintf(stderr, "glstream: the servers' logs are in %s\n", run_dir_.c_str());
}

}  // namespace gls::launcher
