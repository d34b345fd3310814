// glstream: the command-line entry point. Parses with CLI11, runs the chosen subcommand.
#include <cstdio>

#include "commands.h"

#ifndef GLSTREAM_VERSION
#define GLSTREAM_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  using namespace gls::launcher;
  CLI::App app{"glstream: run OpenGL programs through chains of stream processing units (SPUs)", "glstream"};
  app.set_version_flag("--version", "glstream " GLSTREAM_VERSION);
  app.require_subcommand(1);
  Action action;
  add_run_command(app, action);
  add_spu_command(app, action);
  add_config_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(e.what());
    std::fprintf(stderr, "Run with --help for more information.\n");
    return kExitUsage;
  }
  return action ? action() : kExitUsage;
}
