// SPU options: checking config values against a SPU's declarations, defaults, and the
// typed accessors SPUs call through GlsHost.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <string_view>

#include "glstream/chain.h"
#include "loader_internal.h"

namespace gls {
namespace {

const char* type_name(GlsOptionType type) {
  switch (type) {
    case GLS_OPTION_BOOL: return "boolean";
    case GLS_OPTION_INT: return "integer";
    case GLS_OPTION_FLOAT: return "float";
    case GLS_OPTION_STRING: return "string";
    case GLS_OPTION_ENUM: return "enum";
    case GLS_OPTION_INT_VECTOR: return "integer array";
    case GLS_OPTION_FLOAT_VECTOR: return "float array";
  }
  return "?";
}

std::vector<std::string> split_choices(const char* choices) {
  std::vector<std::string> out;
  std::string_view s = choices ? choices : "";
  while (!s.empty()) {
    auto bar = s.find('|');
    out.emplace_back(s.substr(0, bar));
    if (bar == std::string_view::npos) break;
    s.remove_prefix(bar + 1);
  }
  return out;
}

// Defaults are written in config syntax by the SPU author.
Result<config::Value> parse_default(const GlsOptionDecl& decl) {
  return config::parse_value_text(decl.default_value ? decl.default_value : "", config::Location{"", 0},
                                  fmt::format("default of option '{}'", decl.name));
}

bool is_number(const config::Value& v) {
  return std::holds_alternative<int64_t>(v.data) || std::holds_alternative<double>(v.data);
}
double as_double(const config::Value& v) {
  if (auto i = std::get_if<int64_t>(&v.data)) return static_cast<double>(*i);
  return std::get<double>(v.data);
}

std::string check_range(const GlsOptionDecl& decl, double x) {
  if (decl.min_value < decl.max_value && (x < decl.min_value || x > decl.max_value))
    return fmt::format("{} is out of range [{}, {}]", x, decl.min_value, decl.max_value);
  return {};
}

// Returns "" when `value` suits `decl`, else why not. Normalises ints given for floats.
std::string check_value(const GlsOptionDecl& decl, config::Value& value) {
  auto wrong = [&] { return fmt::format("expected {}, got {} {}", type_name(decl.type), value.type_name(), value.to_string()); };
  switch (decl.type) {
    case GLS_OPTION_BOOL:
      return std::holds_alternative<bool>(value.data) ? "" : wrong();
    case GLS_OPTION_INT:
      if (!std::holds_alternative<int64_t>(value.data)) return wrong();
      return check_range(decl, as_double(value));
    case GLS_OPTION_FLOAT:
      if (!is_number(value)) return wrong();
      value.data = as_double(value);
      return check_range(decl, std::get<double>(value.data));
    case GLS_OPTION_STRING:
      return std::holds_alternative<std::string>(value.data) ? "" : wrong();
    case GLS_OPTION_ENUM: {
      auto s = std::get_if<std::string>(&value.data);
      if (!s) return wrong();
      for (const auto& choice : split_choices(decl.choices))
        if (choice == *s) return "";
      return fmt::format("'{}' is not one of {}", *s, decl.choices ? decl.choices : "");
    }
    case GLS_OPTION_INT_VECTOR:
    case GLS_OPTION_FLOAT_VECTOR: {
      auto list = std::get_if<config::ValueList>(&value.data);
      if (!list) return wrong();
      if (decl.count && list->size() != decl.count)
        return fmt::format("expected {} values, got {}", decl.count, list->size());
      for (auto& element : *list) {
        bool ok = decl.type == GLS_OPTION_INT_VECTOR ? std::holds_alternative<int64_t>(element.data) : is_number(element);
        if (!ok) return fmt::format("element {} is not a number of the right kind", element.to_string());
        if (decl.type == GLS_OPTION_FLOAT_VECTOR) element.data = as_double(element);
        if (auto why = check_range(decl, as_double(element)); !why.empty()) return why;
      }
      return "";
    }
  }
  return "unknown option type";
}

[[noreturn]] void misuse(const GlsOptions* options, const char* name, const char* wanted) {
  std::fprintf(stderr, "glstream: internal error: SPU %s asked for option '%s' as %s, which it does not declare so\n",
               options ? options->spu_name.c_str() : "?", name, wanted);
  std::abort();
}

const config::Value& find(const GlsOptions* options, const char* name, std::initializer_list<GlsOptionType> types,
                          const char* wanted) {
  for (const auto& entry : options->entries) {
    if (std::string_view(entry.decl->name) != name) continue;
    for (auto t : types)
      if (entry.decl->type == t) return entry.value;
    misuse(options, name, wanted);
  }
  misuse(options, name, wanted);
}

}  // namespace

void GlsOptionsDeleter::operator()(GlsOptions* options) const { delete options; }

Result<OptionsPtr> validate_options(const GlsSpuDescriptor& spu, const std::map<std::string, config::Value>& given,
                                    const config::Location& spu_location) {
  OptionsPtr options(new GlsOptions);
  options->spu_name = spu.name;
  for (const auto& [name, value] : given) {
    bool known = false;
    for (size_t i = 0; i < spu.option_count; ++i) known |= name == spu.options[i].name;
    if (!known) {
      std::string names;
      for (size_t i = 0; i < spu.option_count; ++i) names += fmt::format("{}{}", i ? ", " : "", spu.options[i].name);
      return Error{fmt::format("{}: SPU '{}' has no option '{}' (its options: {})", value.where.describe(), spu.name,
                               name, names.empty() ? "none" : names)};
    }
  }
  for (size_t i = 0; i < spu.option_count; ++i) {
    const GlsOptionDecl& decl = spu.options[i];
    config::Value value;
    if (auto it = given.find(decl.name); it != given.end()) {
      value = it->second;
    } else {
      auto parsed = parse_default(decl);
      if (!parsed) return Error{fmt::format("SPU '{}' option '{}': {}", spu.name, decl.name, parsed.error().message)};
      value = std::move(parsed.value());
    }
    if (auto why = check_value(decl, value); !why.empty()) {
      std::string where = value.where.file.empty() && value.where.line == 0 ? spu_location.describe() : value.where.describe();
      return Error{fmt::format("{}: SPU '{}' option '{}': {}", where, spu.name, decl.name, why)};
    }
    options->entries.push_back({&decl, std::move(value)});
  }
  return options;
}

std::string option_to_string(const GlsOptions* options, const std::string& name) {
  for (const auto& entry : options->entries)
    if (entry.decl->name == name) return entry.value.to_string();
  return {};
}

int options_bool(const GlsOptions* o, const char* name) {
  return std::get<bool>(find(o, name, {GLS_OPTION_BOOL}, "bool").data) ? 1 : 0;
}
int64_t options_int(const GlsOptions* o, const char* name) {
  return std::get<int64_t>(find(o, name, {GLS_OPTION_INT}, "int").data);
}
double options_float(const GlsOptions* o, const char* name) {
  return std::get<double>(find(o, name, {GLS_OPTION_FLOAT}, "float").data);
}
const char* options_string(const GlsOptions* o, const char* name) {
  return std::get<std::string>(find(o, name, {GLS_OPTION_STRING, GLS_OPTION_ENUM}, "string").data).c_str();
}
size_t options_ints(const GlsOptions* o, const char* name, int64_t* out, size_t max) {
  const auto& list = std::get<config::ValueList>(find(o, name, {GLS_OPTION_INT_VECTOR}, "int vector").data);
  for (size_t i = 0; i < list.size() && i < max; ++i) out[i] = std::get<int64_t>(list[i].data);
  return list.size();
}
size_t options_floats(const GlsOptions* o, const char* name, double* out, size_t max) {
  const auto& list = std::get<config::ValueList>(find(o, name, {GLS_OPTION_FLOAT_VECTOR}, "float vector").data);
  for (size_t i = 0; i < list.size() && i < max; ++i) out[i] = std::get<double>(list[i].data);
  return list.size();
}

}  // namespace gls
