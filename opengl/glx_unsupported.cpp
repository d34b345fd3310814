// Every glx.xml command as an exported weak stub that reports once "not supported by
// glstream's GLX" and returns 0. The commands we implement (glx_*.cpp) are strong
// definitions and replace these at link time, so glx_entries below always holds our
// answer for every glX name: the real GLX must never be reached (the app never gets a
// real context).
//
// The stubs ignore their arguments: under the x86-64 System V ABI the caller owns the
// argument registers and stack, so a callee that reads none of them and returns 0 in
// rax is safe for any signature returning an integer or pointer (every GLX command
// does). This file therefore does not include <GL/glx.h>: its prototypes would clash.
#include <atomic>
#include <cstdio>

#include "interposer.h"

namespace {
enum GlxIndex {
#define GLS_GLX_FUNCTION(ret, name, params, args) glx_index_##name,
#include "glstream/glx_functions.inc"
#undef GLS_GLX_FUNCTION
  glx_index_count
};

const char* const glx_names[] = {
#define GLS_GLX_FUNCTION(ret, name, params, args) #name,
#include "glstream/glx_functions.inc"
#undef GLS_GLX_FUNCTION
};

std::atomic<bool> reported[glx_index_count];

void report_unsupported(GlxIndex i) {
  if (!reported[i].exchange(true, std::memory_order_relaxed))
    std::fprintf(stderr, "glstream: %s is not supported by glstream's GLX; call ignored\n", glx_names[i]);
}
}  // namespace

#define GLS_GLX_FUNCTION(ret, name, params, args)                          \
  extern "C" __attribute__((weak, visibility("default"))) long name() { \
    report_unsupported(glx_index_##name);                                  \
    return 0;                                                              \
  }
#include "glstream/glx_functions.inc"
#undef GLS_GLX_FUNCTION

namespace gls::interposer {
const NamedEntry glx_entries[] = {
#define GLS_GLX_FUNCTION(ret, name, params, args) {#name, reinterpret_cast<void*>(&name)},
#include "glstream/glx_functions.inc"
#undef GLS_GLX_FUNCTION
};
const size_t glx_entry_count = sizeof(glx_entries) / sizeof(glx_entries[0]);
}  // namespace gls::interposer
