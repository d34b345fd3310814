// Converting toml++ nodes into config::Value, keeping where each value came from.
// Private to glstream_config: toml++ never appears in the public header.
#pragma once
#include <string>

#include <toml++/toml.h>

#include "glstream/config.h"

namespace gls::config::detail {

// The file:line of a toml++ node, as the user wrote it.
Location location_of(const toml::node& node, const std::string& file);
Location location_of(const toml::key& key, const std::string& file);

// "string", "integer", ... for a toml++ node, in the words Value::type_name() uses.
std::string toml_type_name(const toml::node& node);
// The same with its article: "a string", "an integer", "an array".
std::string a_type(const toml::node& node);

// Booleans, integers (int64), floats (double), strings and arrays of those. Tables and
// dates have no Value form: the error names the option and its location.
Result<Value> to_value(const toml::node& node, const Location& where, const std::string& what);

}  // namespace gls::config::detail
