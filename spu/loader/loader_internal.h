// Pieces of the loader shared between its files; not part of the public API.
#pragma once
#include <string>
#include <vector>

#include "glstream/config.h"
#include "glstream/spu.h"

struct GlsOptions {
  struct Entry {
    const GlsOptionDecl* decl;
    gls::config::Value value;
  };
  std::string spu_name;
  std::vector<Entry> entries;
};

namespace gls {

int options_bool(const GlsOptions*, const char* name);
int64_t options_int(const GlsOptions*, const char* name);
double options_float(const GlsOptions*, const char* name);
const char* options_string(const GlsOptions*, const char* name);
size_t options_ints(const GlsOptions*, const char* name, int64_t* out, size_t max);
size_t options_floats(const GlsOptions*, const char* name, double* out, size_t max);

long intercept_slots(GlsDispatch* table, const char* const* functions, GlsCallHandler handler,
                     void* user_data, GlsDispatch* forward_to);
void forward_call(const GlsDispatch* table, const GlsCall* call);

// Points every NULL slot at a closure that reports, once per function, that `spu_name`
// left it empty, instead of crashing on a NULL call.
void fill_missing_slots(GlsDispatch* table, const std::string& spu_name);
// Frees the closures intercept_slots and fill_missing_slots made for `table`.
void release_closures(const GlsDispatch* table);

void log_message(GlsLogLevel level, const std::string& message);

// Slot i of a dispatch table, as an untyped function pointer.
inline void** dispatch_slots(GlsDispatch* table) { return reinterpret_cast<void**>(table); }
inline void* const* dispatch_slots(const GlsDispatch* table) { return reinterpret_cast<void* const*>(table); }
static_assert(sizeof(GlsDispatch) == GLS_FUNCTION_COUNT * sizeof(void*),
              "GlsDispatch must be exactly one pointer per function id");

}  // namespace gls
