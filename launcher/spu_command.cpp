// glstream spu list / glstream spu info NAME: what SPUs exist and what they take.
#include <algorithm>
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "commands.h"

namespace gls::launcher {

namespace {

const char* type_name(GlsOptionType t) {
  switch (t) {
    case GLS_OPTION_BOOL: return "bool";
    case GLS_OPTION_INT: return "int";
    case GLS_OPTION_FLOAT: return "float";
    case GLS_OPTION_STRING: return "string";
    case GLS_OPTION_ENUM: return "enum";
    case GLS_OPTION_INT_VECTOR: return "int vector";
    case GLS_OPTION_FLOAT_VECTOR: return "float vector";
  }
  return "?";
}

std::string option_type(const GlsOptionDecl& o) {
  std::string t = type_name(o.type);
  if ((o.type == GLS_OPTION_INT_VECTOR || o.type == GLS_OPTION_FLOAT_VECTOR) && o.count > 0)
    t += fmt::format("[{}]", o.count);
  if ((o.type == GLS_OPTION_INT || o.type == GLS_OPTION_FLOAT || o.type == GLS_OPTION_INT_VECTOR ||
       o.type == GLS_OPTION_FLOAT_VECTOR) &&
      o.min_value < o.max_value)
    t += fmt::format(" in [{}, {}]", o.min_value, o.max_value);
  return t;
}

int list() {
  SpuRegistry registry;
  std::vector<std::string> names = registry.available();
  if (names.empty()) {
    std::string dirs;
    for (const auto& d : registry.dirs()) dirs += "\n  " + d.string();
    print_error("no SPUs found; searched:" + dirs);
    return kExitFailure;
  }
  size_t width = 0;
  for (const auto& n : names) width = std::max(width, n.size());
  int status = kExitOk;
  for (const auto& n : names) {
    auto lib = registry.open(n);
    if (!lib) {
      // Still list it, so a stale or foreign library is visible rather than hidden.
      std::printf("%-*s  (cannot load: %s)\n", static_cast<int>(width), n.c_str(), lib.error().message.c_str());
      status = kExitFailure;
      continue;
    }
    const GlsSpuDescriptor& d = *lib.value()->descriptor;
    std::printf("%-*s  %s\n%*s  %s\n", static_cast<int>(width), n.c_str(), d.summary ? d.summary : "",
                static_cast<int>(width), "", lib.value()->path.c_str());
  }
  return status;
}

int info(const std::string& name) {
  SpuRegistry registry;
  auto lib = registry.open(name);
  if (!lib) {
    print_error(lib.error().message);
    return kExitUsage;
  }
  const GlsSpuDescriptor& d = *lib.value()->descriptor;
  std::printf("name:    %s\n", d.name);
  std::printf("summary: %s\n", d.summary ? d.summary : "");
  std::printf("super:   %s\n", d.super_name ? d.super_name : "(none)");
  std::printf("file:    %s\n", lib.value()->path.c_str());
  if (d.option_count == 0) {
    std::printf("options: none\n");
  } else {
    std::printf("options:\n");
    for (size_t i = 0; i < d.option_count; ++i) {
      const GlsOptionDecl& o = d.options[i];
      std::printf("  %s (%s, default %s)\n", o.name, option_type(o).c_str(),
                  o.default_value && *o.default_value ? o.default_value : "none");
      if (o.type == GLS_OPTION_ENUM && o.choices) std::printf("      choices: %s\n", o.choices);
      if (o.help && *o.help) std::printf("      %s\n", o.help);
    }
  }
  // Which slots a SPU implements is only known after its create() ran on a chain, and
  // create() may open real GL (render); the loader offers no side-effect-free count, so
  // only passthrough, which by definition covers every slot, gets numbers.
  if (std::string_view(d.name) == "passthrough") {
    std::printf("slots:   all %d dispatch slots passed to the child: %d GL commands (%d core, %d extension), "
                "%d glstream commands\n",
                GLS_FUNCTION_COUNT, GLS_GL_FUNCTION_COUNT, GLS_GL_CORE_FUNCTION_COUNT,
                GLS_GL_FUNCTION_COUNT - GLS_GL_CORE_FUNCTION_COUNT, GLS_FUNCTION_COUNT - GLS_GL_FUNCTION_COUNT);
  } else {
    std::printf("slots:   not counted (implemented vs. inherited is only known once a chain is built)\n");
  }
  return kExitOk;
}

}  // namespace

void add_spu_command(CLI::App& app, Action& action) {
  CLI::App* spu = app.add_subcommand("spu", "List SPUs and show their options");
  spu->require_subcommand(1);
  CLI::App* list_cmd = spu->add_subcommand("list", "Every SPU found: name, summary, file");
  list_cmd->callback([&action] { action = list; });
  auto name = std::make_shared<std::string>();
  CLI::App* info_cmd = spu->add_subcommand("info", "A SPU's summary, super SPU, file and options");
  info_cmd->add_option("name", *name, "The SPU's name")->required();
  info_cmd->callback([name, &action] { action = [name] { return info(*name); }; });
}

}  // namespace gls::launcher
