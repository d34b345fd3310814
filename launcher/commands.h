// The `glstream` subcommands and what they share. Each subcommand lives in its own file
// and registers itself on the CLI11 app; its callback returns the process exit code.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "glstream/chain.h"
#include "glstream/config.h"
#include "glstream/result.h"

// Only the files that define a subcommand include CLI11: its header alone costs about 6 s of
// compile time per file (namespace-scope validators), with or without a precompiled header.
namespace CLI {
class App;
}

namespace gls::launcher {

// Exit codes of the launcher itself (the app's own code passes through `run`).
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;     // `config check` found errors
constexpr int kExitUsage = 2;       // bad command line or config, nothing was run
constexpr int kExitCannotRun = 127; // the program could not be started (as in sh)

// A subcommand stores its action here; main() runs the one CLI11 selected.
using Action = std::function<int()>;

void add_run_command(CLI::App& app, Action& action);
void add_spu_command(CLI::App& app, Action& action);
void add_config_command(CLI::App& app, Action& action);
void add_api_command(CLI::App& app, Action& action);
void add_replay_command(CLI::App& app, Action& action);  // replay_command.cpp
void add_keygen_command(CLI::App& app, Action& action);  // keygen_command.cpp
// `api coverage --state` (api_state_coverage.cpp).
int state_coverage(bool summary_only);

// "glstream: error: MESSAGE" on stderr (each line of a multi-line message prefixed).
void print_error(const std::string& message);
void print_note(const std::string& message);  // "glstream: MESSAGE"

// The install layout, found from the running binary: <prefix>/bin/glstream.
struct Layout {
  std::filesystem::path bin_dir;     // <prefix>/bin
  std::filesystem::path lib_dir;     // <prefix>/lib/glstream
  std::filesystem::path interposer;  // <lib_dir>/libglstream_opengl.so
  std::filesystem::path spu_dir;     // <lib_dir>/spu
};
Layout layout();

// A config read and checked as `run` and `config check` need it: schema (file:line),
// --set overrides, and every SPU's name and options through the loader, so that a bad
// option is reported before any program starts. All problems are reported together.
struct CheckedConfig {
  config::Config config;
  int spu_count = 0;  // SPU entries over all nodes
};
Result<CheckedConfig> load_checked_config(const std::filesystem::path& file, const std::vector<std::string>& sets,
                                          SpuRegistry& registry);

// The name `run` uses for the embedded default graph (gls::embedded_default_config())
// when the command line names no config.
inline constexpr const char* kEmbeddedDefaultConfig = "(embedded default)";

}  // namespace gls::launcher
