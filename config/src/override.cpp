// --set SPU.OPTION=VALUE and --set NODE.SPU.OPTION=VALUE.
#include <fmt/format.h>

#include "glstream/config.h"
#include "toml_value.h"

namespace gls::config {

Result<Value> parse_value_text(const std::string& text, const Location& where, const std::string& what) {
  if (text.find('\n') == std::string::npos) {
    try {
      toml::table t = toml::parse(std::string_view("x = " + text), std::string_view(where.file));
      if (t.size() == 1 && t.contains("x")) {
        auto v = detail::to_value(*t.get("x"), where, what);
        if (!v) return Error{fmt::format("{}: the value is a {}; use a boolean, integer, float, string or array", what,
                                         detail::toml_type_name(*t.get("x")))};
        return v;
      }
    } catch (const toml::parse_error&) {
    }
  }
  return Error{fmt::format("{}: '{}' is not a single value in config (TOML) syntax", what, text)};
}


namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    size_t at = s.find(sep, start);
    parts.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

// VALUE in TOML syntax ("3", "true", "[1, 2]", "\"text\""); anything that is not a single
// TOML value is taken as a bare string, so `--set print.file=out.txt` just works.
Result<Value> parse_value(const std::string& text, const std::string& assignment) {
  const Location where{"--set", 0};
  auto strict = parse_value_text(text, where, fmt::format("--set {}", assignment));
  if (strict || strict.error().message.find("is not a single value") == std::string::npos) return strict;
  Value v;
  v.data = text;
  v.where = where;
  return v;
}

}  // namespace

Result<void> apply_override(Config& config, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos)
    return Error{fmt::format("--set {}: expected SPU.OPTION=VALUE or NODE.SPU.OPTION=VALUE", assignment)};
  const std::string target = assignment.substr(0, eq);
  const std::vector<std::string> path = split(target, '.');
  bool bad_path = path.size() < 2 || path.size() > 3;
  for (const std::string& p : path) bad_path = bad_path || p.empty();
  if (bad_path)
    return Error{fmt::format("--set {}: expected SPU.OPTION=VALUE or NODE.SPU.OPTION=VALUE", assignment)};

  const std::string* node_name = path.size() == 3 ? &path[0] : nullptr;
  const std::string& spu_name = path[path.size() - 2];
  const std::string& option = path.back();
  if (option == "spu")
    return Error{fmt::format("--set {}: 'spu' is the SPU's name, not an option", assignment)};

  auto value = parse_value(assignment.substr(eq + 1), assignment);
  if (!value) return value.error();

  if (node_name && !config.find_node(*node_name))
    return Error{fmt::format("--set {}: no node '{}' in {}", assignment, *node_name, config.file.string())};
  int applied = 0;
  for (NodeSpec& node : config.nodes) {
    if (node_name && node.name != *node_name) continue;
    for (SpuSpec& spu : node.chain) {
      if (spu.spu != spu_name) continue;
      spu.options.insert_or_assign(option, value.value());
      ++applied;
    }
  }
  if (applied == 0) {
    if (node_name)
      return Error{fmt::format("--set {}: node '{}' has no SPU '{}'", assignment, *node_name, spu_name)};
    return Error{fmt::format("--set {}: no SPU '{}' in {}", assignment, spu_name, config.file.string())};
  }
  return {};
}

}  // namespace gls::config
