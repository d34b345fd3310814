// glXGetProcAddress(ARB) and the name index the dlsym hook shares. Every gl.xml name
// and the parallel API map to our export, every glx.xml name to our GLX (or its
// "not supported" stub), anything else to a reporting stub. The real GLX is never asked.
#include <algorithm>
#include <cstring>
#include <mutex>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glx_common.h"

namespace gls::interposer {
namespace {

struct Index {
  std::vector<NamedEntry> gl;   // sorted by name
  std::vector<NamedEntry> glx;  // sorted by name
};

bool by_name(const NamedEntry& a, const NamedEntry& b) { return std::strcmp(a.name, b.name) < 0; }

const Index& index() {
  static std::once_flag once;
  static Index idx;
  std::call_once(once, [] {
    for (size_t i = 0; i < GLS_FUNCTION_COUNT; ++i)
      if (void* address = gls_interposer_export_by_id[i])
        idx.gl.push_back({gls_function_table[i].name, address});
    idx.glx.assign(glx_entries, glx_entries + glx_entry_count);
    std::sort(idx.gl.begin(), idx.gl.end(), by_name);
    std::sort(idx.glx.begin(), idx.glx.end(), by_name);
  });
  return idx;
}

void* find_in(const std::vector<NamedEntry>& table, const char* name) {
  NamedEntry key{name, nullptr};
  auto it = std::lower_bound(table.begin(), table.end(), key, by_name);
  return it != table.end() && std::strcmp(it->name, name) == 0 ? it->address : nullptr;
}

void* proc_address(const GLubyte* proc_name) {
  const char* name = reinterpret_cast<const char*>(proc_name);
  if (!name) return nullptr;
  if (void* ours = find_export(name)) return ours;
  return unknown_name_stub(name);
}

}  // namespace

void* find_export(const char* name) {
  if (std::strncmp(name, "gl", 2) != 0) return nullptr;
  const Index& idx = index();
  return std::strncmp(name, "glX", 3) == 0 ? find_in(idx.glx, name) : find_in(idx.gl, name);
}

}  // namespace gls::interposer

GLS_EXPORT __GLXextFuncPtr glXGetProcAddressARB(const GLubyte* name) {
  return reinterpret_cast<__GLXextFuncPtr>(gls::interposer::proc_address(name));
}

GLS_EXPORT void (*glXGetProcAddress(const GLubyte* name))(void) {
  return reinterpret_cast<void (*)(void)>(gls::interposer::proc_address(name));
}
