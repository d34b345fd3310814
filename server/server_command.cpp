// glstream server [--config FILE --node NAME] [--set ...] [--listen ADDR] [options]
//
// Builds the node's SPU chain (default: [render]), listens, prints one line
//   glstream server: ready on ENDPOINT
// on stdout once it accepts connections (the launcher waits for it; a tcp port of 0 is
// replaced by the real one), serves until SIGINT/SIGTERM/SIGHUP (or, with --once, until
// its last client has gone), then tears the chain down (render writes its last frames).
#include "glstream/server_command.h"

#include <fcntl.h>
#include <malloc.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "glstream/chain.h"
#include "glstream/config.h"
#include "glstream/net/curve_keys.h"
#include "glstream/server.h"
#include "gl_constants_probe.h"

namespace gls::server {
namespace {

struct ServerArgs {
  std::string config, node, listen = "tcp://127.0.0.1:0", ready_file, curve_key, name, shared_memory = "auto";
  std::vector<std::string> sets, curve_allow;
  bool shared_window = false, once = false, stop_on_stdin_eof = false;
  int heartbeat_ms = 1000, heartbeat_timeout_ms = 5000;
  int rank_wait_ms = 10000;
};

int stop_pipe[2] = {-1, -1};
void on_stop_signal(int) {
  char c = 1;
  (void)!write(stop_pipe[1], &c, 1);
}

void error(const std::string& message) { std::fprintf(stderr, "glstream server: error: %s\n", message.c_str()); }

Result<config::NodeSpec> server_node(const ServerArgs& a) {
  config::Config cfg;
  if (a.config.empty()) {
    cfg = embedded_default_config();
  } else {
    auto loaded = config::load(a.config);
    if (!loaded) return loaded.error();
    cfg = std::move(loaded.value());
  }
  for (const auto& s : a.sets)
    if (auto ok = config::apply_override(cfg, s); !ok) return ok.error();
  if (a.node.empty()) {
    for (const auto& n : cfg.nodes)
      if (n.kind == config::NodeKind::Server || a.config.empty()) return n;
    return Error{fmt::format("{} has no node of kind \"server\" (name one with --node)", a.config)};
  }
  if (const auto* n = cfg.find_node(a.node)) return *n;
  return Error{fmt::format("{} has no node '{}'", a.config, a.node)};
}

Result<void> write_ready_file(const std::string& path, const std::string& endpoint) {
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << endpoint << "\n";
    if (!out) return Error{fmt::format("cannot write {}", tmp)};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Error{fmt::format("cannot rename {} to {}: {}", tmp, path, ec.message())};
  return {};
}

// Received parts are ZeroMQ messages of a fresh heap block each (libzmq has no receive
// allocator), and render's GL frees and allocates texture and buffer storage per upload.
// With glibc's defaults, freed blocks at the top of a heap (beyond twice the largest
// block freed so far) go back to the kernel and every byte of the next upload faults a
// page in again: bulk uploads ran at a fraction of the copy speed. The server keeps up
// to kKeepFreedBytes of freed memory mapped instead, and blocks up to 32 MiB (glibc's
// most) come from the heap, not from mmap per block.
void keep_freed_memory_mapped() {
  constexpr int kKeepFreedBytes = 256 << 20;
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, kKeepFreedBytes);
}

int serve(const ServerArgs& a) {
  keep_freed_memory_mapped();
  auto node = server_node(a);
  if (!node) {
    error(node.error().message);
    return 2;
  }
  ServerConfig config;
  config.shared_window = a.shared_window;
  config.exit_when_idle = a.once;
  config.net.address = a.listen;
  config.net.server_name = a.name.empty() ? fmt::format("{}[{}]", node->name, getpid()) : a.name;
  config.net.heartbeat.interval = std::chrono::milliseconds(a.heartbeat_ms);
  config.net.heartbeat.timeout = std::chrono::milliseconds(a.heartbeat_timeout_ms);
  config.rank_wait = std::chrono::milliseconds(a.rank_wait_ms);
  config.net.shared_memory = a.shared_memory == "auto";
  std::vector<std::filesystem::path> allowed(a.curve_allow.begin(), a.curve_allow.end());
  auto keys = net::load_server_keys(a.curve_key, allowed);
  if (!keys) {
    error(keys.error().message);
    return 2;
  }
  config.net.curve = *keys;

  if (pipe2(stop_pipe, O_CLOEXEC | O_NONBLOCK) != 0) {
    error("pipe failed");
    return 1;
  }
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);

  if (a.stop_on_stdin_eof) {
    // The launcher keeps our stdin open while it wants us (through ssh too): its end
    // closing means stop. The thread blocks in read() and is never joined.
    std::thread([] {
      char buffer[256];
      for (;;) {
        ssize_t n = read(0, buffer, sizeof buffer);
        if (n == 0 || (n < 0 && errno != EINTR)) break;
      }
      on_stop_signal(0);
    }).detach();
  }

  SpuRegistry registry;
  auto chain = Chain::build(*node, registry, ChainOptions{false});
  if (!chain) {
    error(fmt::format("node '{}': {}", node->name, chain.error().message));
    return 2;
  }
  // Clients answer constant queries (strings, limits) from the handshake: ask our GL once.
  std::string no_constants;
  config.net.constants = probe_gl_constants(*chain.value()->head(), &no_constants);
  if (!config.net.constants.present)
    std::fprintf(stderr, "glstream server: node '%s': no constant GL state for clients (%s): their glGetString and limit queries round-trip\n",
                 node->name.c_str(), no_constants.c_str());
  int status = 0;
  {
    auto server = Server::start(config, *chain.value()->head());
    if (!server) {
      error(server.error().message);
      return 1;
    }
    const std::string endpoint = server.value()->endpoint();
    if (!a.ready_file.empty())
      if (auto ok = write_ready_file(a.ready_file, endpoint); !ok) {
        error(ok.error().message);
        return 1;
      }
    std::printf("glstream server: ready on %s\n", endpoint.c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "glstream server: node '%s' [%s] listening on %s%s\n", node->name.c_str(),
                 fmt::format("{}", fmt::join(chain.value()->spu_names(), ", ")).c_str(), endpoint.c_str(),
                 config.net.curve.enabled() ? " (CURVE)" : "");
    server.value()->run(stop_pipe[0]);
  }
  chain.value().reset();  // render writes the frames it keeps ("last") here
  return status;
}

}  // namespace

void add_server_command(CLI::App& app, std::function<int()>& action) {
  auto a = std::make_shared<ServerArgs>();
  CLI::App* cmd = app.add_subcommand("server", "Serve GL streams from send SPUs into a SPU chain (started by `glstream run`, or by hand)");
  cmd->add_option("--config", a->config, "Config file; the server runs one of its server nodes (default: a chain of just render)");
  cmd->add_option("--node", a->node, "The node to run (default: the config's first server node)");
  cmd->add_option("--set", a->sets, "Override an SPU option: SPU.OPTION=VALUE or NODE.SPU.OPTION=VALUE")->type_name("ASSIGNMENT")->allow_extra_args(false);
  cmd->add_option("--listen", a->listen, "Address to listen on: tcp://HOST:PORT (port 0: any free port), ipc://PATH, inproc://NAME (default tcp://127.0.0.1:0: loopback only)");
  cmd->add_flag("--shared-window", a->shared_window, "Every client's window is the server's one window (parallel clients drawing parts of one picture)");
  cmd->add_flag("--once", a->once, "Exit when the last client has gone");
  cmd->add_flag("--stop-on-stdin-eof", a->stop_on_stdin_eof, "Stop when standard input reaches its end (the launcher's way to stop servers, through ssh too)");
  cmd->add_option("--ready-file", a->ready_file, "Also write the bound endpoint to this file once ready");
  cmd->add_option("--curve-key", a->curve_key, "CURVE: this server's key file (NAME.key from glstream keygen); turns CURVE on");
  cmd->add_option("--curve-allow", a->curve_allow, "CURVE: an accepted client's public key file (NAME.pub); repeat for more")->allow_extra_args(false);
  cmd->add_option("--heartbeat-ms", a->heartbeat_ms, "Heartbeat interval")->check(CLI::Range(10, 600000));
  cmd->add_option("--heartbeat-timeout-ms", a->heartbeat_timeout_ms, "A client silent for this long is dropped")->check(CLI::Range(10, 3600000));
  cmd->add_option("--rank-wait-ms", a->rank_wait_ms,
                  "How long after a parallel job's first rank connected a rank still missing is taken for dead "
                  "(until then a deadlock is not broken: the rank may only be late)")
      ->check(CLI::Range(1, 3600000));
  cmd->add_option("--shared-memory", a->shared_memory,
                  "auto: map the shared memory a client on this host offers (large arrays without the socket); "
                  "off: refuse it (clients fall back to the socket)")
      ->check(CLI::IsMember({"auto", "off"}));
  cmd->add_option("--name", a->name, "The name clients see in messages (default NODE[pid])");
  cmd->callback([a, &action] { action = [a] { return serve(*a); }; });
}

}  // namespace gls::server
