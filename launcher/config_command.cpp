// glstream config check FILE [--set ...]: the checks `run` does, without running.
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"

namespace gls::launcher {

namespace {

struct CheckArgs {
  std::string file;
  std::vector<std::string> sets;
};

int check(const CheckArgs& args) {
  SpuRegistry registry;
  auto checked = load_checked_config(args.file, args.sets, registry);
  if (!checked) {
    // The messages already start with file:line, as compilers do, so editors can jump.
    std::fprintf(stderr, "%s\n", checked.error().message.c_str());
    return kExitFailure;
  }
  std::printf("%s: ok (%zu node%s, %d SPU%s)\n", args.file.c_str(), checked->config.nodes.size(),
              checked->config.nodes.size() == 1 ? "" : "s", checked->spu_count, checked->spu_count == 1 ? "" : "s");
  return kExitOk;
}

}  // namespace

void add_config_command(CLI::App& app, Action& action) {
  CLI::App* config = app.add_subcommand("config", "Work with config files");
  config->require_subcommand(1);
  auto args = std::make_shared<CheckArgs>();
  CLI::App* check_cmd = config->add_subcommand("check", "Check a config's schema and every SPU option (file:line errors)");
  check_cmd->add_option("file", args->file, "The config file (TOML)")->required();
  check_cmd->add_option("--set", args->sets, "Override an SPU option: SPU.OPTION=VALUE or NODE.SPU.OPTION=VALUE")
      ->type_name("ASSIGNMENT")
      ->allow_extra_args(false);  // one assignment per --set, so CONFIG is never taken for one
  check_cmd->callback([args, &action] { action = [args] { return check(*args); }; });
}

}  // namespace gls::launcher
