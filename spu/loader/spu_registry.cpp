// Finding and opening SPU libraries (libglstream_spu_NAME.so) on the SPU search path.
#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "glstream/chain.h"
#include "loader_internal.h"

namespace fs = std::filesystem;

namespace gls {
namespace {

constexpr std::string_view kPrefix = "libglstream_spu_";
constexpr std::string_view kSuffix = ".so";

// The folder of the object (executable or shared library) this code was linked into.
fs::path own_object_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&own_object_dir), &info) && info.dli_fname && info.dli_fname[0] == '/')
    return fs::path(info.dli_fname).parent_path();
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec).parent_path();
}

std::string hex(uint64_t v) { return fmt::format("{:016x}", v); }

}  // namespace

std::vector<fs::path> default_spu_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("GLSTREAM_SPU_PATH")) {
    std::string_view s = env;
    while (!s.empty()) {
      auto colon = s.find(':');
      if (auto part = s.substr(0, colon); !part.empty()) dirs.emplace_back(part);
      if (colon == std::string_view::npos) break;
      s.remove_prefix(colon + 1);
    }
  }
  // bin/glstream -> lib/glstream/spu; lib/glstream/libX.so -> lib/glstream/spu.
  fs::path here = own_object_dir();
  dirs.push_back(here.filename() == "bin" ? here.parent_path() / "lib/glstream/spu" : here / "spu");
  return dirs;
}

SpuRegistry::SpuRegistry(std::vector<fs::path> dirs) : dirs_(std::move(dirs)) {}

SpuRegistry::~SpuRegistry() = default;  // libraries stay loaded: SPU code may run at exit

Result<const SpuLibrary*> SpuRegistry::open(const std::string& name) {
  for (const auto& lib : open_)
    if (lib->name == name) return lib.get();
  std::string file = fmt::format("{}{}{}", kPrefix, name, kSuffix);
  std::string searched;
  for (const auto& dir : dirs_) {
    fs::path path = dir / file;
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      searched += fmt::format("\n  {}", path.string());
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) return Error{fmt::format("SPU '{}': cannot load {}: {}", name, path.string(), dlerror())};
    auto entry = reinterpret_cast<GlsSpuEntryFn>(dlsym(handle, GLS_SPU_ENTRY_SYMBOL));
    if (!entry)
      return Error{fmt::format("SPU '{}': {} exports no {}() — not a glstream SPU", name, path.string(),
                               GLS_SPU_ENTRY_SYMBOL)};
    const GlsSpuDescriptor* d = entry();
    if (!d) return Error{fmt::format("SPU '{}': {} returned no descriptor", name, path.string())};
    if (d->abi_version != GLS_SPU_ABI_VERSION)
      return Error{fmt::format("SPU '{}' ({}) was built for SPU ABI version {}, this glstream has version {}; rebuild it",
                               name, path.string(), d->abi_version, GLS_SPU_ABI_VERSION)};
    if (d->api_hash != GLS_API_HASH)
      return Error{fmt::format("SPU '{}' ({}) was built against another GL API table (hash {}, ours {}); rebuild it",
                               name, path.string(), hex(d->api_hash), hex(GLS_API_HASH))};
    if (!d->name || name != d->name)
      return Error{fmt::format("SPU library {} calls itself '{}', expected '{}'", path.string(), d->name ? d->name : "",
                               name)};
    auto lib = std::make_unique<SpuLibrary>();
    lib->name = name;
    lib->path = path;
    lib->descriptor = d;
    lib->handle = handle;
    open_.push_back(std::move(lib));
    return open_.back().get();
  }
  std::string known;
  for (const auto& n : available()) known += (known.empty() ? "" : ", ") + n;
  return Error{fmt::format("no SPU named '{}' (looked for{}); available: {}", name, searched,
                           known.empty() ? "none" : known)};
}

std::vector<std::string> SpuRegistry::available() const {
  std::set<std::string> names;
  for (const auto& dir : dirs_) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      std::string f = entry.path().filename().string();
      if (f.size() > kPrefix.size() + kSuffix.size() && f.starts_with(kPrefix) && f.ends_with(kSuffix))
        names.insert(f.substr(kPrefix.size(), f.size() - kPrefix.size() - kSuffix.size()));
    }
  }
  return {names.begin(), names.end()};
}

}  // namespace gls
