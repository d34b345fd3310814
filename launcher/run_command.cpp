// glstream run CONFIG [--set ...] [--node NAME] -- PROGRAM ARGS...
//
// Checks the config and every SPU option first (so mistakes show with file:line before
// the app starts), then runs the program with the interposer preloaded and the chain
// described in the environment; the app's process builds the chain itself.
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "app_ranks.h"
#include "glstream/net/job_id.h"
#include "child_process.h"
#include "server_nodes.h"
#include <CLI/CLI.hpp>

#include "commands.h"
#include "xvfb.h"

namespace gls::launcher {

namespace {

struct RunArgs {
  std::string config;
  std::vector<std::string> sets;
  std::string node;
  std::vector<std::string> program;
  bool verbose = false;
};

std::string joined(const std::vector<std::string>& parts, const char* sep) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

// The app node the program runs as: --node, else the first app node. Server nodes are
// started by ServerNodes (server_nodes.h).
Result<const config::NodeSpec*> choose_node(const config::Config& cfg, const std::string& wanted) {
  if (!wanted.empty()) {
    if (const config::NodeSpec* n = cfg.find_node(wanted)) {
      if (n->kind == config::NodeKind::Server)
        return Error{fmt::format("--node {}: that is a server node ({}); name an app node", wanted, n->where.describe())};
      return n;
    }
    std::vector<std::string> names;
    for (const auto& n : cfg.nodes) names.push_back(n.name);
    return Error{fmt::format("--node {}: {} has no node of that name (its nodes: {})", wanted, cfg.file.string(),
                             joined(names, ", "))};
  }
  for (const auto& n : cfg.nodes)
    if (n.kind == config::NodeKind::App) return &n;
  return Error{fmt::format("{} has no app node (kind = \"app\") for the program", cfg.file.string())};
}

// The job id every process of this run gets (docs/network.md §7 "Jobs"): one inherited
// from the launcher's environment is kept (several runs forming one job); ranks set by
// hand without one get none (the id-less job of their rank count); else a fresh one.
// Returns the value to set, "" for none.
Result<std::string> job_for_run(int count) {
  const char* inherited = std::getenv(net::kJobEnvironmentVariable);
  if (inherited && *inherited) {
    auto id = net::parse_job_id(inherited);
    if (!id) return Error{fmt::format("{} in the environment: {}", net::kJobEnvironmentVariable, id.error().message)};
    return std::string(inherited);
  }
  const char* ranks_by_hand = std::getenv("GLSTREAM_RANKS");
  if (count <= 1 && ranks_by_hand && *ranks_by_hand) return std::string();
  auto fresh = net::new_job_id();
  if (!fresh) return fresh.error();
  return net::format_job_id(*fresh);
}

// In a sanitizer build the interposer needs ASan's runtime loaded before anything else
// in programs that were not built with it (the build system names the runtime).
std::string sanitizer_runtime_preload() {
  const std::string runtime = GLS_SANITIZER_PRELOAD;
  return runtime.empty() ? runtime : runtime + ":";
}

int run(const RunArgs& args) {
  if (args.program.empty()) {
    print_error("glstream run: no program given (glstream run CONFIG -- PROGRAM ARGS...)");
    return kExitUsage;
  }
  SpuRegistry registry;
  auto checked = load_checked_config(args.config, args.sets, registry);
  if (!checked) {
    print_error(checked.error().message);
    return kExitUsage;
  }
  auto node = choose_node(checked->config, args.node);
  if (!node) {
    print_error(node.error().message);
    return kExitUsage;
  }

  const Layout where = layout();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(where.interposer, ec)) {
    print_error(fmt::format("the interposer {} is missing (build the glstream_opengl target, or reinstall)",
                            where.interposer.string()));
    return kExitUsage;
  }

  std::map<std::string, std::string> env;
  const char* preload = std::getenv("LD_PRELOAD");
  env["LD_PRELOAD"] = sanitizer_runtime_preload() + where.interposer.string() +
                      (preload && *preload ? std::string(":") + preload : "");
  // No GLSTREAM_CONFIG: the interposer's chain is then the embedded default too.
  if (args.config != kEmbeddedDefaultConfig)
    env["GLSTREAM_CONFIG"] = std::filesystem::absolute(args.config).lexically_normal().string();
  env["GLSTREAM_NODE"] = node.value()->name;
  // One job per run: its ranks (or what an mpirun/srun in the command starts, which pass
  // the environment on) share the id, so a server keeps this job's barriers apart from
  // another job's of the same size (net/job_id.h).
  auto job = job_for_run(node.value()->count);
  if (!job) {
    print_error(job.error().message);
    return kExitUsage;
  }
  if (!job->empty()) env[net::kJobEnvironmentVariable] = *job;
  env["GLSTREAM_SET"] = joined(args.sets, "\n");
  std::vector<std::string> dirs;
  for (const auto& d : registry.dirs()) dirs.push_back(d.string());
  env["GLSTREAM_SPU_PATH"] = joined(dirs, ":");  // what we validated against, in order

  // Signals are blocked before the X server starts, so a Ctrl-C can never leave it behind;
  // the server is declared after them and so stops before they are unblocked.
  ForwardedSignals signals;
  auto started = start_unless_display_set();
  if (!started) {
    print_error(started.error().message);
    return kExitCannotRun;
  }
  std::unique_ptr<PrivateXServer> xserver = std::move(started.value());
  if (xserver) env["DISPLAY"] = xserver->display();

  // Servers first (with the display, so a server's render can open it); declared after
  // the X server, so they stop before it.
  std::unique_ptr<ServerNodes> servers;
  if (args.config != kEmbeddedDefaultConfig) {
    ServerLaunch launch;
    launch.config_file = std::filesystem::absolute(args.config).lexically_normal();
    launch.sets = args.sets;
    launch.env = {{"GLSTREAM_SPU_PATH", env["GLSTREAM_SPU_PATH"]}};
    if (xserver) launch.env["DISPLAY"] = xserver->display();
    launch.signal_mask = &signals.previous_mask();
    launch.glstream_binary = where.bin_dir / "glstream";
    auto started = ServerNodes::start(checked->config, launch);
    if (!started) {
      print_error(started.error().message);
      return kExitCannotRun;
    }
    servers = std::move(started.value());
    std::vector<std::string> sets = args.sets;
    for (auto& a : servers->app_assignments(checked->config)) sets.push_back(a);
    env["GLSTREAM_SET"] = joined(sets, "\n");
  }

  if (args.verbose)
    for (const auto& [k, v] : env) print_note(fmt::format("{}={}", k, k == "GLSTREAM_SET" ? joined(args.sets, "\\n") : v));

  // A program that starts the ranks itself (mpirun, srun) runs once; its ranks find their
  // rank in the MPI environment and the rank count here (the send SPU's read_rank).
  const bool program_starts_ranks = node.value()->count > 1 && node.value()->ranks_started_by_program;
  if (program_starts_ranks) env["GLSTREAM_RANKS"] = std::to_string(node.value()->count);
  auto end = node.value()->count > 1 && !program_starts_ranks ? run_ranks(args.program, env, node.value()->count, signals)
                                                              : run_program(args.program, env, signals);
  if (!end) {
    print_error(end.error().message);
    return kExitCannotRun;
  }
  if (!end->message.empty()) print_note(end->message);
  return end->exit_code;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run PROGRAM with its GL stream going through CONFIG's SPU chain");
  cmd->add_option("config", args->config,
                  "The config file (TOML); omitted, the embedded default: everything local, [render]")
      ->required();
  cmd->add_option("--set", args->sets, "Override an SPU option: SPU.OPTION=VALUE or NODE.SPU.OPTION=VALUE (VALUE in TOML syntax; a bare word is a string)")
      ->type_name("ASSIGNMENT")
      ->allow_extra_args(false);  // one assignment per --set, so CONFIG is never taken for one
  cmd->add_option("--node", args->node, "The app node to run (default: the first)");
  cmd->add_flag("-v,--verbose", args->verbose, "Print the environment set for the program");
  cmd->add_option("program", args->program, "The program and its arguments, after --")->expected(-1);
  cmd->footer("Examples:\n  glstream run configs/wireframe.toml -- glxgears\n  glstream run -- glxgears        (the embedded default graph)");
  cmd->callback([args, &action] { action = [args] { return run(*args); }; });
}

}  // namespace gls::launcher
