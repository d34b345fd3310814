#include "toml_value.h"

#include <fmt/format.h>

namespace gls::config::detail {

namespace {
Location location_of_region(const toml::source_region& region, const std::string& file) {
  return Location{file, static_cast<int>(region.begin.line)};
}
}  // namespace

Location location_of(const toml::node& node, const std::string& file) {
  return location_of_region(node.source(), file);
}

Location location_of(const toml::key& key, const std::string& file) {
  return location_of_region(key.source(), file);
}

std::string toml_type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::boolean: return "boolean";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "float";
    case toml::node_type::string: return "string";
    case toml::node_type::array: return "array";
    case toml::node_type::table: return "table";
    case toml::node_type::date: return "date";
    case toml::node_type::time: return "time";
    case toml::node_type::date_time: return "date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

std::string a_type(const toml::node& node) {
  std::string name = toml_type_name(node);
  return (name[0] == 'a' || name[0] == 'i' ? "an " : "a ") + name;
}

Result<Value> to_value(const toml::node& node, const Location& where, const std::string& what) {
  Value v;
  v.where = where;
  if (auto b = node.as_boolean()) {
    v.data = b->get();
  } else if (auto i = node.as_integer()) {
    v.data = static_cast<int64_t>(i->get());
  } else if (auto f = node.as_floating_point()) {
    v.data = f->get();
  } else if (auto s = node.as_string()) {
    v.data = s->get();
  } else if (auto a = node.as_array()) {
    ValueList list;
    list.reserve(a->size());
    for (size_t k = 0; k < a->size(); ++k) {
      const toml::node& element = *a->get(k);
      // Array elements usually sit on the array's line; keep their own where known.
      Location element_where = where.file == "--set" ? where : location_of(element, where.file);
      auto converted = to_value(element, element_where, fmt::format("{}[{}]", what, k));
      if (!converted) return converted.error();
      list.push_back(std::move(converted.value()));
    }
    v.data = std::move(list);
  } else {
    return Error{fmt::format("{}: {} cannot be {} (use a boolean, integer, float, string or array)",
                             where.describe(), what, a_type(node))};
  }
  return v;
}

}  // namespace gls::config::detail
