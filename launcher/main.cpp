// glstream: the command-line entry point. Parses with CLI11, runs the chosen subcommand.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "glstream/server_command.h"

#ifndef GLSTREAM_VERSION
#define GLSTREAM_VERSION "unknown"
#endif

namespace {

// `glstream run [--set ...] -- PROGRAM` names no config: the embedded default is meant.
// CLI11 would take PROGRAM for CONFIG, so the default's name is put in CONFIG's place.
std::vector<std::string> with_default_config(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] != "run") return {args.rbegin(), args.rend()};
  size_t i = 1;
  bool config_given = false;
  for (; i < args.size() && args[i] != "--"; ++i) {
    const std::string& a = args[i];
    if (a == "--set" || a == "--node") ++i;  // skip the value
    else if (!a.starts_with("-")) config_given = true;
  }
  if (!config_given && i < args.size()) args.insert(args.begin() + i, gls::launcher::kEmbeddedDefaultConfig);
  return {args.rbegin(), args.rend()};  // CLI11 takes a vector in reverse order
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gls::launcher;
  CLI::App app{"glstream: run OpenGL programs through chains of stream processing units (SPUs)", "glstream"};
  app.set_version_flag("--version", "glstream " GLSTREAM_VERSION);
  app.require_subcommand(1);
  Action action;
  add_run_command(app, action);
  add_spu_command(app, action);
  add_config_command(app, action);
  add_api_command(app, action);
  add_replay_command(app, action);
  add_keygen_command(app, action);
  gls::server::add_server_command(app, action);
  try {
    app.parse(with_default_config(argc, argv));
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(e.what());
    if (dynamic_cast<const CLI::ExtrasError*>(&e) && app.got_subcommand("run"))
      std::fprintf(stderr, "glstream: the program and its arguments go after --: glstream run CONFIG -- PROGRAM ARGS...\n");
    std::fprintf(stderr, "Run with --help for more information.\n");
    return kExitUsage;
  }
  return action ? action() : kExitUsage;
}
