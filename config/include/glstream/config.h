// The config file: nodes, their SPU chains with options, and edges (TOML).
//
//   [[nodes]]
//   name = "app"            # unique
//   kind = "app"            # "app" (runs the program) or "server"
//   count = 1               # parallel clients (app) / identical servers
//   start_ranks = "launcher" # app with count > 1: "launcher" (glstream run starts the ranks)
//                           # or "program" (the program is an mpirun/srun that starts them)
//   host = "localhost"      # where a server runs (network issue)
//     [[nodes.spus]]
//     spu = "wireframe"     # the SPU's name; every other key is one of its options
//     [[nodes.spus]]
//     spu = "render"
//     backend = "auto"
//
//   [[edges]]               # network issue: from a node's network SPU to a server
//   from = "app"
//   to = "server"
//
// Every value keeps the file and line it came from, so errors can name them.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "glstream/result.h"

namespace gls::config {

struct Location {
  std::string file;  // the config file; "--set" for overrides; "" for defaults
  int line = 0;
  std::string describe() const;  // "configs/x.toml:12", "--set", "default"
};

struct Value;
using ValueList = std::vector<Value>;
struct Value {
  std::variant<bool, int64_t, double, std::string, ValueList> data;
  Location where;
  std::string type_name() const;  // "boolean", "integer", "float", "string", "array"
  std::string to_string() const;  // config syntax
};

struct SpuSpec {
  std::string spu;                        // SPU name
  std::map<std::string, Value> options;   // every key but `spu`
  Location where;
};

enum class NodeKind { App, Server };

struct NodeSpec {
  std::string name;
  NodeKind kind = NodeKind::App;
  int count = 1;
  // Who starts an app node's `count` ranks: glstream run (count copies, GLSTREAM_RANK set),
  // or the program itself (`start_ranks = "program"`: an mpirun/srun started once, whose
  // ranks take their rank from the MPI environment; GLSTREAM_RANKS is set to count).
  bool ranks_started_by_program = false;
  std::string host = "localhost";
  std::vector<SpuSpec> chain;  // first receives the stream; last is the end (render)
  Location where;
};

struct EdgeSpec {
  std::string from, to;
  Location where;
};

struct Config {
  std::filesystem::path file;
  std::vector<NodeSpec> nodes;
  std::vector<EdgeSpec> edges;
  const NodeSpec* find_node(const std::string& name) const;
};

// Parses TOML text. Schema errors (unknown keys, wrong types, duplicate names, edges to
// unknown nodes) are returned with file:line. SPU options are not checked here: only the
// SPU knows them (see gls::Chain).
Result<Config> parse(const std::string& text, const std::string& file_name);
Result<Config> load(const std::filesystem::path& file);

// One value in config (TOML) syntax: "3", "true", "0.5", "\"text\"", "[1, 2]". Errors
// start with `what`.
Result<Value> parse_value_text(const std::string& text, const Location& where, const std::string& what);

// Applies "--set SPU.OPTION=VALUE" (VALUE in TOML syntax; a bare word is a string) to
// every SPU of that name in every node, or "NODE.SPU.OPTION=VALUE" to one node.
Result<void> apply_override(Config& config, const std::string& assignment);

}  // namespace gls::config
