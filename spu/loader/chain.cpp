// Building a chain back to front: each SPU gets its child's finished table and its
// super's, and overwrites only the slots it implements.
#include <fmt/format.h>

#include <cstring>

#include "glstream/chain.h"
#include "loader_internal.h"

namespace gls {
namespace {

constexpr int kMaxSuperDepth = 8;

std::string node_label(const config::NodeSpec& node) {
  return node.where.file.empty() ? fmt::format("node '{}'", node.name)
                                 : fmt::format("node '{}' ({})", node.name, node.where.describe());
}

}  // namespace

Result<std::unique_ptr<Chain>> Chain::build(const config::NodeSpec& node, SpuRegistry& registry,
                                            const ChainOptions& options) {
  if (node.chain.empty())
    return Error{fmt::format("{} has no SPUs: give it at least one, e.g. [[nodes.spus]] spu = \"render\"",
                             node_label(node))};
  std::unique_ptr<Chain> chain(new Chain);
  const GlsDispatch* child = nullptr;
  std::vector<const GlsDispatch*> heads;
  for (size_t i = node.chain.size(); i-- > 0;) {
    const config::SpuSpec& spec = node.chain[i];
    auto table = chain->instantiate(spec, spec.spu, child, registry, node, options, 0);
    if (!table) return table.error();
    child = table.value();
    chain->names_.insert(chain->names_.begin(), spec.spu);
  }
  // The head must be first in tables_: move it there.
  for (size_t i = 0; i < chain->tables_.size(); ++i) {
    if (chain->tables_[i].get() == child) {
      std::swap(chain->tables_[0], chain->tables_[i]);
      break;
    }
  }
  return chain;
}

Result<const GlsDispatch*> Chain::instantiate(const config::SpuSpec& spec, const std::string& spu_name,
                                              const GlsDispatch* child, SpuRegistry& registry,
                                              const config::NodeSpec& node, const ChainOptions& options, int depth) {
  std::string where = spec.where.file.empty() ? node_label(node) : fmt::format("{}: {}", spec.where.describe(), node_label(node));
  if (depth > kMaxSuperDepth)
    return Error{fmt::format("{}: SPU '{}': super SPUs nest deeper than {} (a cycle?)", where, spu_name, kMaxSuperDepth)};
  auto lib = registry.open(spu_name);
  if (!lib) return Error{fmt::format("{}: {}", where, lib.error().message)};
  const GlsSpuDescriptor* d = lib.value()->descriptor;

  if (!(d->flags & GLS_SPU_MULTI_INSTANCE)) {
    for (const auto* created : created_)
      if (created == d)
        return Error{fmt::format("{}: SPU '{}' appears twice in one process; it keeps global state, so only one "
                                 "instance is allowed",
                                 where, spu_name)};
  }

  const GlsDispatch* super = nullptr;
  if (d->super_name && *d->super_name) {
    config::SpuSpec super_spec;
    super_spec.spu = d->super_name;
    super_spec.where = spec.where;
    auto s = instantiate(super_spec, d->super_name, child, registry, node, options, depth + 1);
    if (!s) return s.error();
    super = s.value();
  }

  // Options: the chain element's own for the SPU named in the config; defaults for supers.
  static const std::map<std::string, config::Value> no_options;
  auto validated = validate_options(*d, depth == 0 ? spec.options : no_options, spec.where);
  if (!validated) return Error{fmt::format("{}: {}", where, validated.error().message)};

  auto table = std::make_unique<GlsDispatch>();
  if (super)
    std::memcpy(table.get(), super, sizeof(GlsDispatch));
  else
    std::memset(table.get(), 0, sizeof(GlsDispatch));

  GlsSpuCreateArgs args{};
  args.host = host_services();
  args.options = validated.value().get();
  args.child = child;
  args.super = super;
  args.self = table.get();
  args.node_name = node.name.c_str();
  args.in_app_process = options.in_app_process ? 1 : 0;
  char error[1024] = "";
  if (d->create && d->create(&args, error, sizeof error) != 0)
    return Error{fmt::format("{}: SPU '{}' failed to start: {}", where, spu_name, error[0] ? error : "no reason given")};
  fill_missing_slots(table.get(), spu_name);

  created_.push_back(d);
  options_.push_back(std::move(validated.value()));
  tables_.push_back(std::move(table));
  return tables_.back().get();
}

Chain::~Chain() {
  // created_ runs from the chain's end to its head; destroy the head first so each SPU
  // can still flush into its child.
  for (auto it = created_.rbegin(); it != created_.rend(); ++it)
    if ((*it)->destroy) (*it)->destroy();
  for (const auto& table : tables_) release_closures(table.get());
}

}  // namespace gls
