// Config + overrides + SPU option validation, the checks shared by `run` and `config check`.
#include <fmt/format.h>

#include "commands.h"

namespace gls::launcher {

Result<CheckedConfig> load_checked_config(const std::filesystem::path& file, const std::vector<std::string>& sets,
                                          SpuRegistry& registry) {
  auto loaded = file == kEmbeddedDefaultConfig ? Result<config::Config>(embedded_default_config()) : config::load(file);
  if (!loaded) return loaded.error();
  CheckedConfig checked{std::move(loaded.value()), 0};

  std::vector<std::string> problems;
  for (const std::string& set : sets)
    if (auto applied = config::apply_override(checked.config, set); !applied) problems.push_back(applied.error().message);

  for (const config::NodeSpec& node : checked.config.nodes) {
    for (const config::SpuSpec& spu : node.chain) {
      ++checked.spu_count;
      auto library = registry.open(spu.spu);
      if (!library) {
        problems.push_back(fmt::format("{}: {}", spu.where.describe(), library.error().message));
        continue;
      }
      auto options = validate_options(*library.value()->descriptor, spu.options, spu.where);
      if (!options) problems.push_back(options.error().message);
    }
  }
  if (!problems.empty()) {
    std::string message;
    for (const std::string& p : problems) message += (message.empty() ? "" : "\n") + p;
    return Error{message};
  }
  return checked;
}

}  // namespace gls::launcher
