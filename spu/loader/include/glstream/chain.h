// Finding SPU libraries and building chains from a config node.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "glstream/config.h"
#include "glstream/result.h"
#include "glstream/spu.h"

namespace gls {

struct SpuLibrary {
  std::string name;
  std::filesystem::path path;
  const GlsSpuDescriptor* descriptor = nullptr;
  void* handle = nullptr;
};

// SPU search path: $GLSTREAM_SPU_PATH (':'-separated) first, then the spu folder next to
// the glstream libraries (<libdir>/glstream/spu, found from this library's own path).
std::vector<std::filesystem::path> default_spu_dirs();

// Loads SPU libraries by name (libglstream_spu_NAME.so) and keeps them loaded.
class SpuRegistry {
 public:
  explicit SpuRegistry(std::vector<std::filesystem::path> dirs = default_spu_dirs());
  ~SpuRegistry();
  SpuRegistry(const SpuRegistry&) = delete;
  SpuRegistry& operator=(const SpuRegistry&) = delete;

  // Refuses a library whose ABI version or API hash differs from ours, naming both.
  Result<const SpuLibrary*> open(const std::string& name);
  // Names of every SPU library found in the search path, sorted.
  std::vector<std::string> available() const;
  const std::vector<std::filesystem::path>& dirs() const { return dirs_; }

 private:
  std::vector<std::filesystem::path> dirs_;
  std::vector<std::unique_ptr<SpuLibrary>> open_;
};

// Checks `given` against a SPU's declarations and fills in defaults. Errors name the
// SPU, the option and the config location.
struct GlsOptionsDeleter {
  void operator()(GlsOptions* options) const;
};
using OptionsPtr = std::unique_ptr<GlsOptions, GlsOptionsDeleter>;
Result<OptionsPtr> validate_options(const GlsSpuDescriptor& spu,
                                    const std::map<std::string, config::Value>& given,
                                    const config::Location& spu_location);

// Human-readable value of an option ("true", "\"out/%05d.png\"", "[1, 2]").
std::string option_to_string(const GlsOptions* options, const std::string& name);

const GlsHost* host_services();

struct ChainOptions {
  bool in_app_process = true;
};

// A built chain: one table per SPU, the first one the head that receives calls.
class Chain {
 public:
  static Result<std::unique_ptr<Chain>> build(const config::NodeSpec& node, SpuRegistry& registry,
                                              const ChainOptions& options);
  ~Chain();  // calls each SPU's destroy(), last SPU first
  Chain(const Chain&) = delete;
  Chain& operator=(const Chain&) = delete;

  const GlsDispatch* head() const { return tables_.front().get(); }
  const std::vector<std::string>& spu_names() const { return names_; }

 private:
  Chain() = default;
  struct Instance;
  Result<const GlsDispatch*> instantiate(const config::SpuSpec& spec, const std::string& spu_name,
                                         const GlsDispatch* child, SpuRegistry& registry,
                                         const config::NodeSpec& node, const ChainOptions& options,
                                         int depth);
  std::vector<std::unique_ptr<GlsDispatch>> tables_;  // head first; supers kept too
  std::vector<std::string> names_;
  std::vector<const GlsSpuDescriptor*> created_;      // in creation order (last SPU first)
  std::vector<OptionsPtr> options_;
};

// The graph used when none is named: one app node whose chain is just `render`
// (everything local). `glstream run -- PROGRAM` and an app without GLSTREAM_CONFIG use it.
config::Config embedded_default_config();

// The chain an application process runs, from the environment the launcher sets:
//   GLSTREAM_CONFIG  the config file (unset: a chain of just `render`)
//   GLSTREAM_NODE    the node to run (unset: the first app node)
//   GLSTREAM_SET     newline-separated --set assignments
Result<std::unique_ptr<Chain>> build_chain_from_environment(SpuRegistry& registry);

}  // namespace gls
