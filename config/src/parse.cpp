// The config schema: TOML text -> Config, every problem reported with file:line.
// All schema errors of a file are collected (sorted by line), so `glstream config
// check` shows them at once instead of one per run.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "glstream/config.h"
#include "toml_value.h"

namespace gls::config {

namespace {

using detail::location_of;
using detail::a_type;

class SchemaReader {
 public:
  explicit SchemaReader(std::string file) : file_(std::move(file)) {}

  Result<Config> read(const toml::table& root) {
    Config config;
    config.file = file_;
    for (auto&& [key, node] : root) {
      const std::string k(key.str());
      if (k == "nodes") {
        read_nodes(node, config);
      } else if (k == "edges") {
        read_edges(node, config);
      } else {
        fail(location_of(key, file_), fmt::format("unknown top-level key '{}' (expected nodes, edges)", k));
      }
    }
    if (config.nodes.empty() && !root.contains("nodes"))
      fail(Location{file_, 1}, "no [[nodes]]: a config needs at least one node");
    check_edges(config);
    if (!errors_.empty()) return Error{joined_errors()};
    return config;
  }

 private:
  struct Problem {
    int line;
    std::string text;
  };

  void fail(const Location& where, const std::string& message) {
    errors_.push_back({where.line, fmt::format("{}: {}", where.describe(), message)});
  }

  std::string joined_errors() {
    std::stable_sort(errors_.begin(), errors_.end(),
                     [](const Problem& a, const Problem& b) { return a.line < b.line; });
    std::string out;
    for (const Problem& p : errors_) {
      if (!out.empty()) out += '\n';
      out += p.text;
    }
    return out;
  }

  // An array of tables ([[name]] or name = [{...}]); reports anything else.
  const toml::array* table_array(const toml::node& node, const std::string& what) {
    const toml::array* array = node.as_array();
    if (!array) {
      fail(location_of(node, file_),
           fmt::format("'{}' must be an array of tables ([[{}]]), not {}", what, what, a_type(node)));
      return nullptr;
    }
    bool all_tables = true;
    for (const toml::node& element : *array) {
      if (!element.is_table()) {
        fail(location_of(element, file_),
             fmt::format("each entry of '{}' must be a table, not {}", what, a_type(element)));
        all_tables = false;
      }
    }
    return all_tables ? array : nullptr;
  }

  const toml::value<std::string>* string_field(const toml::node& node, const std::string& what) {
    const toml::value<std::string>* s = node.as_string();
    if (!s) fail(location_of(node, file_), fmt::format("{} must be a string, not {}", what, a_type(node)));
    return s;
  }

  static bool is_valid_name(const std::string& name) {
    if (name.empty()) return false;
    return std::all_of(name.begin(), name.end(), [](unsigned char c) {
      return std::isalnum(c) || c == '_' || c == '-';
    });
  }

  void read_nodes(const toml::node& node, Config& config) {
    const toml::array* array = table_array(node, "nodes");
    if (!array) return;
    if (array->empty()) fail(location_of(node, file_), "'nodes' is empty: a config needs at least one node");
    std::map<std::string, Location> seen;
    for (const toml::node& element : *array) {
      NodeSpec spec;
      if (!read_node(*element.as_table(), spec)) continue;
      auto [it, inserted] = seen.emplace(spec.name, spec.where);
      if (!inserted) {
        fail(spec.where, fmt::format("duplicate node name '{}' (first defined at {})", spec.name,
                                     it->second.describe()));
        continue;
      }
      config.nodes.push_back(std::move(spec));
    }
  }

  // Returns false when the node is unusable (no name); other problems are recorded but
  // the node is still kept so that edges naming it do not report spurious errors.
  bool read_node(const toml::table& table, NodeSpec& spec) {
    spec.where = location_of(table, file_);
    bool has_name = false;
    bool has_spus = false;
    for (auto&& [key, value] : table) {
      const std::string k(key.str());
      if (k == "name") {
        if (auto s = string_field(value, "node 'name'")) {
          spec.name = s->get();
          has_name = true;
          if (!is_valid_name(spec.name)) {
            fail(location_of(value, file_),
                 fmt::format("node name '{}' must be letters, digits, '_' or '-' (it is used in "
                             "--set NODE.SPU.OPTION=VALUE)", spec.name));
          }
        }
      } else if (k == "kind") {
        if (auto s = string_field(value, "node 'kind'")) {
          if (s->get() == "app") spec.kind = NodeKind::App;
          else if (s->get() == "server") spec.kind = NodeKind::Server;
          else fail(location_of(value, file_), fmt::format("node kind '{}' is not app or server", s->get()));
        }
      } else if (k == "count") {
        if (auto i = value.as_integer()) {
          if (i->get() < 1 || i->get() > INT_MAX)
            fail(location_of(value, file_), fmt::format("node count {} must be at least 1", i->get()));
          else spec.count = static_cast<int>(i->get());
        } else {
          fail(location_of(value, file_), fmt::format("node 'count' must be an integer, not {}", a_type(value)));
        }
      } else if (k == "start_ranks") {
        if (auto s = string_field(value, "node 'start_ranks'")) {
          if (s->get() == "launcher") spec.ranks_started_by_program = false;
          else if (s->get() == "program") spec.ranks_started_by_program = true;
          else
            fail(location_of(value, file_),
                 fmt::format("node start_ranks '{}' is not launcher or program (an mpirun/srun that starts the ranks)",
                             s->get()));
        }
      } else if (k == "host") {
        if (auto s = string_field(value, "node 'host'")) spec.host = s->get();
      } else if (k == "spus") {
        has_spus = true;
        read_spus(value, spec);
      } else {
        fail(location_of(key, file_),
             fmt::format("unknown node key '{}' (expected name, kind, count, start_ranks, host, spus)", k));
      }
    }
    if (!has_name) {
      fail(spec.where, "node without a 'name'");
      return false;
    }
    if (!has_spus)
      fail(spec.where, fmt::format("node '{}' has no SPU chain (add [[nodes.spus]] entries)", spec.name));
    return true;
  }

  void read_spus(const toml::node& node, NodeSpec& spec) {
    const toml::array* array = table_array(node, "nodes.spus");
    if (!array) return;
    if (array->empty()) fail(location_of(node, file_), fmt::format("node '{}' has an empty SPU chain", spec.name));
    for (const toml::node& element : *array) {
      const toml::table& table = *element.as_table();
      SpuSpec spu;
      spu.where = location_of(table, file_);
      bool has_spu = false;
      for (auto&& [key, value] : table) {
        const std::string k(key.str());
        if (k == "spu") {
          if (auto s = string_field(value, "'spu'")) {
            spu.spu = s->get();
            has_spu = !spu.spu.empty();
            if (!has_spu) fail(location_of(value, file_), "'spu' is empty");
          }
          continue;
        }
        auto converted = detail::to_value(value, location_of(value, file_), fmt::format("option '{}'", k));
        if (!converted) {
          errors_.push_back({location_of(value, file_).line, converted.error().message});
          continue;
        }
        spu.options.emplace(k, std::move(converted.value()));
      }
      if (!has_spu && !table.contains("spu")) {
        fail(spu.where, fmt::format("SPU entry of node '{}' without 'spu' (the SPU's name)",
                                    spec.name.empty() ? "?" : spec.name));
      }
      if (has_spu) spec.chain.push_back(std::move(spu));
    }
  }

  void read_edges(const toml::node& node, Config& config) {
    const toml::array* array = table_array(node, "edges");
    if (!array) return;
    for (const toml::node& element : *array) {
      const toml::table& table = *element.as_table();
      EdgeSpec edge;
      edge.where = location_of(table, file_);
      bool ok = true;
      for (auto&& [key, value] : table) {
        const std::string k(key.str());
        if (k == "from" || k == "to") {
          if (auto s = string_field(value, fmt::format("edge '{}'", k))) (k == "from" ? edge.from : edge.to) = s->get();
          else ok = false;
        } else {
          fail(location_of(key, file_), fmt::format("unknown edge key '{}' (expected from, to)", k));
        }
      }
      for (const char* k : {"from", "to"}) {
        if (!table.contains(k)) {
          fail(edge.where, fmt::format("edge without '{}'", k));
          ok = false;
        }
      }
      if (ok) config.edges.push_back(std::move(edge));
    }
  }

  void check_edges(const Config& config) {
    std::set<std::string> known;
    for (const NodeSpec& n : config.nodes) known.insert(n.name);
    for (const EdgeSpec& e : config.edges) {
      for (const std::string* end : {&e.from, &e.to}) {
        if (!known.count(*end)) fail(e.where, fmt::format("edge names unknown node '{}'", *end));
      }
      if (e.from == e.to && known.count(e.from))
        fail(e.where, fmt::format("edge from node '{}' to itself", e.from));
    }
    check_cycles(config);
  }

  // The graph must be a DAG: a cycle is reported once, at the edge that closes it.
  void check_cycles(const Config& config) {
    std::map<std::string, std::vector<const EdgeSpec*>> out;
    for (const EdgeSpec& e : config.edges)
      if (e.from != e.to) out[e.from].push_back(&e);
    enum Mark { kNew, kActive, kDone };
    std::map<std::string, Mark> mark;
    std::function<bool(const std::string&)> visit = [&](const std::string& n) -> bool {
      mark[n] = kActive;
      for (const EdgeSpec* e : out[n]) {
        Mark m = mark[e->to];
        if (m == kActive) {
          fail(e->where, fmt::format("edge {} -> {} closes a cycle (the node graph must be acyclic)", e->from, e->to));
          return false;
        }
        if (m == kNew && !visit(e->to)) return false;
      }
      mark[n] = kDone;
      return true;
    };
    for (const NodeSpec& n : config.nodes)
      if (mark[n.name] == kNew && !visit(n.name)) return;
  }

  std::string file_;
  std::vector<Problem> errors_;
};

}  // namespace

Result<Config> parse(const std::string& text, const std::string& file_name) {
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(file_name));
  } catch (const toml::parse_error& e) {
    return Error{fmt::format("{}:{}: {}", file_name, e.source().begin.line, e.description())};
  }
  return SchemaReader(file_name).read(root);
}

Result<Config> load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{fmt::format("cannot read config {}: {}", file.string(), std::strerror(errno))};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{fmt::format("cannot read config {}: {}", file.string(), std::strerror(errno))};
  return parse(text.str(), file.string());
}

}  // namespace gls::config
