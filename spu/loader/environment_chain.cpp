// The chain of an application process, as the launcher describes it in the environment.
#include <fmt/format.h>

#include <cstdlib>
#include <sstream>

#include "glstream/chain.h"

namespace gls {

config::Config embedded_default_config() {
  config::Config cfg;
  cfg.file = "(embedded default)";
  config::NodeSpec node;
  node.name = "app";
  node.chain.push_back(config::SpuSpec{"render", {}, {}});
  cfg.nodes.push_back(std::move(node));
  return cfg;
}

Result<std::unique_ptr<Chain>> build_chain_from_environment(SpuRegistry& registry) {
  const char* config_file = std::getenv("GLSTREAM_CONFIG");
  config::Config cfg;
  if (config_file && *config_file) {
    auto loaded = config::load(config_file);
    if (!loaded) return loaded.error();
    cfg = std::move(loaded.value());
  } else {
    cfg = embedded_default_config();
  }
  if (const char* sets = std::getenv("GLSTREAM_SET")) {
    std::istringstream lines(sets);
    for (std::string line; std::getline(lines, line);) {
      if (line.empty()) continue;
      if (auto applied = config::apply_override(cfg, line); !applied) return applied.error();
    }
  }
  const config::NodeSpec* node = nullptr;
  const char* wanted = std::getenv("GLSTREAM_NODE");
  for (const auto& n : cfg.nodes) {
    if (wanted && *wanted ? n.name == wanted : n.kind == config::NodeKind::App) {
      node = &n;
      break;
    }
  }
  if (!node)
    return Error{wanted && *wanted ? fmt::format("{}: no node named '{}'", cfg.file.string(), wanted)
                                   : fmt::format("{}: no node of kind \"app\"", cfg.file.string())};
  return Chain::build(*node, registry, ChainOptions{true});
}

}  // namespace gls
