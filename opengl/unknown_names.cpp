// GetProcAddress for a name in neither gl.xml nor glx.xml. Real implementations return a
// non-NULL stub for any name (platform-facts §1, pitfall 5), and apps rely on that; ours
// is a libffi closure per name, so the stub can say once which name the app called.
// It takes no arguments and returns 0: safe for any caller under the x86-64 System V
// ABI (the caller owns its argument registers and stack).
#include <ffi.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include "interposer.h"

namespace gls::interposer {
namespace {

struct UnknownName {
  std::string name;
  std::atomic<bool> reported{false};
  void* code = nullptr;
};

std::mutex mutex;
// Never freed: apps keep the pointers, and may call them while the process exits.
std::map<std::string, UnknownName*, std::less<>>& stubs() {
  static auto* t = new std::map<std::string, UnknownName*, std::less<>>;
  return *t;
}
ffi_cif cif;
bool cif_ready = false;

void on_call(ffi_cif*, void* result, void**, void* user_data) {
  auto* stub = static_cast<UnknownName*>(user_data);
  if (!stub->reported.exchange(true, std::memory_order_relaxed))
    std::fprintf(stderr, "glstream: %s is not in the GL registry; call ignored\n", stub->name.c_str());
  *static_cast<ffi_arg*>(result) = 0;
}

// Used only if libffi cannot make a closure (it cannot name the function).
extern "C" long gls_unknown_name_noop() { return 0; }

}  // namespace

void* unknown_name_stub(const char* name) {
  std::lock_guard lock(mutex);
  if (auto it = stubs().find(name); it != stubs().end()) return it->second->code;
  if (!cif_ready) {
    if (ffi_prep_cif(&cif, FFI_DEFAULT_ABI, 0, &ffi_type_sint64, nullptr) != FFI_OK)
      return reinterpret_cast<void*>(&gls_unknown_name_noop);
    cif_ready = true;
  }
  auto* stub = new UnknownName;
  stub->name = name;
  void* code = nullptr;
  auto* closure = static_cast<ffi_closure*>(ffi_closure_alloc(sizeof(ffi_closure), &code));
  if (!closure || ffi_prep_closure_loc(closure, &cif, on_call, stub, code) != FFI_OK) {
    std::fprintf(stderr, "glstream: cannot make a stub for %s (libffi); it will be a silent no-op\n", name);
    stub->code = reinterpret_cast<void*>(&gls_unknown_name_noop);
  } else {
    stub->code = code;
  }
  stubs().emplace(stub->name, stub);
  return stub->code;
}

}  // namespace gls::interposer
