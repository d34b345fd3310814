// Name and value lookups over the generated tables. Indexes are built once, on first use.
#include <algorithm>
#include <cstring>
#include <mutex>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "glstream/gl_api_info.h"

namespace {

struct Indexes {
  std::unordered_map<std::string_view, int> functions;
  std::unordered_map<std::string_view, int> glx_functions;
  std::unordered_map<std::string_view, uint64_t> enums;
};

const Indexes& indexes() {
  static const Indexes* built = [] {
    auto* ix = new Indexes;  // never freed: used until exit, also from atexit handlers
    ix->functions.reserve(GLS_FUNCTION_COUNT);
    for (int i = 0; i < GLS_FUNCTION_COUNT; ++i) ix->functions.emplace(gls_function_table[i].name, i);
    for (int i = 0; i < GLS_GLX_FUNCTION_COUNT; ++i) ix->glx_functions.emplace(gls_glx_function_table[i].name, i);
    ix->enums.reserve(gls_enum_count);
    for (size_t i = 0; i < gls_enum_count; ++i) ix->enums.emplace(gls_enum_table[i].name, gls_enum_table[i].value);
    return ix;
  }();
  return *built;
}

bool in_group(const char* groups, std::string_view group) {
  std::string_view s = groups;
  while (!s.empty()) {
    auto comma = s.find(',');
    if (s.substr(0, comma) == group) return true;
    if (comma == std::string_view::npos) break;
    s.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace

extern "C" int gls_function_lookup(const char* name) {
  if (!name) return -1;
  const auto& f = indexes().functions;
  auto it = f.find(name);
  return it == f.end() ? -1 : it->second;
}

extern "C" int gls_glx_function_lookup(const char* name) {
  if (!name) return -1;
  const auto& f = indexes().glx_functions;
  auto it = f.find(name);
  return it == f.end() ? -1 : it->second;
}

extern "C" const char* gls_enum_name(uint64_t value, const char* group) {
  const GlsEnumInfo* begin = gls_enum_table;
  const GlsEnumInfo* end = gls_enum_table + gls_enum_count;
  const GlsEnumInfo* first =
      std::lower_bound(begin, end, value, [](const GlsEnumInfo& e, uint64_t v) { return e.value < v; });
  if (first == end || first->value != value) return nullptr;
  if (group && *group) {
    for (const GlsEnumInfo* e = first; e != end && e->value == value; ++e)
      if (in_group(e->groups, group)) return e->name;
  }
  return first->name;
}

extern "C" uint64_t gls_enum_value(const char* name, int* found) {
  const auto& e = indexes().enums;
  auto it = name ? e.find(name) : e.end();
  if (found) *found = it != e.end();
  return it == e.end() ? 0 : it->second;
}
