// What the interposer's parts share. Everything here has hidden visibility; only the GL,
// GLX and dlsym entry points are exported (see README.md).
#pragma once
#include <cstddef>

#include "glstream/gl_api.h"

#define GLS_EXPORT extern "C" __attribute__((visibility("default")))

// The table every exported gl* entry point jumps through: the no-context stubs until the
// chain exists, then the chain's head. Written once (runtime.cpp), read on every GL call.
extern "C" __attribute__((visibility("hidden"))) const GlsDispatch* gls_head;
// The exported gl* entry points by GlsFunctionId (export_table.c); nullptr for the gls*
// protocol slots, which apps never see.
extern "C" __attribute__((visibility("hidden"))) void* const gls_interposer_export_by_id[GLS_FUNCTION_COUNT];

namespace gls::interposer {

// Stubs for every slot that report "called with no current context" once and return 0.
const GlsDispatch* no_context_table();
// After teardown the stubs stay silent: the app's late atexit handlers may still call GL.
void silence_no_context_reports();

// Builds the chain from the environment on first use (any thread, once). On failure it
// prints the error and exits(1): an app whose chain cannot be built must not run.
void ensure_chain();

// Our entry point for a GL (gl.xml or parallel API) or GLX (glx.xml) name, or nullptr.
void* find_export(const char* name);
// For a name in neither registry: a stub that reports once and returns 0.
void* unknown_name_stub(const char* name);


struct NamedEntry {
  const char* name;
  void* address;
};
// Every glx.xml command: ours where we implement it, else a stub that reports
// "not supported by glstream's GLX" once.
extern const NamedEntry glx_entries[];
extern const size_t glx_entry_count;

}  // namespace gls::interposer
