// The table gls_head points at before the chain exists: one stub per slot that says once
// which function the app called too early, and returns a zero value.
#include <atomic>
#include <cstdio>
#include <type_traits>

#include "interposer.h"

namespace gls::interposer {
namespace {

std::atomic<bool> reported[GLS_FUNCTION_COUNT];
std::atomic<bool> silenced{false};

void report(GlsFunctionId id, const char* name) {
  if (silenced.load(std::memory_order_relaxed)) return;
  if (!reported[id].exchange(true, std::memory_order_relaxed))
    std::fprintf(stderr, "glstream: %s called with no current context\n", name);
}

template <class T>
T zero() {
  if constexpr (!std::is_void_v<T>) return T{};
}

#define GLS_FUNCTION(ret, name, params, args) \
  ret nc_##name params {                      \
    report(GLS_FN_##name, #name);             \
    return zero<ret>();                       \
  }
#include "glstream/gl_functions.inc"
#undef GLS_FUNCTION

// Designated initialisers in declaration order: the compiler checks the .inc list and
// the struct agree.
constexpr GlsDispatch no_context_dispatch = {
#define GLS_FUNCTION(ret, name, params, args) .name = nc_##name,
#include "glstream/gl_functions.inc"
#undef GLS_FUNCTION
};

}  // namespace
}  // namespace gls::interposer
namespace gls::interposer {

const GlsDispatch* no_context_table() { return &no_context_dispatch; }
void silence_no_context_reports() { silenced.store(true); }

}  // namespace gls::interposer

// Constant-initialised: valid before any constructor runs, so a GL call from another
// library's constructor is safe.
extern "C" {
const GlsDispatch* gls_head = &gls::interposer::no_context_dispatch;
}
