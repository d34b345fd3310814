#include "glstream/client_memory.h"

#include <array>
#include <cstring>

#include "entries.h"

namespace gls::client_memory {

GlsDispatch packed;
GlsDispatch client_memory_entries;

namespace {

std::array<bool, GLS_FUNCTION_COUNT> handled{};

}  // namespace

gls::wire::PackContext& cannot_pack(GlsFunctionId fn) {
  gls::wire::PackContext& ctx = gls::wire::current_pack_context();
  if (ctx.unpackable) ctx.unpackable(ctx, fn);
  return ctx;
}

void fill_array_element_entries(GlsDispatch* d);
void fill_query_entries(GlsDispatch* d);

size_t fill_client_memory_dispatch(GlsDispatch* table) {
  packed = *table;
  GlsDispatch mine = *table;
  fill_state_entries(&mine);
  fill_array_entries(&mine);
  fill_array_element_entries(&mine);
  fill_pixel_entries(&mine);
  fill_map_entries(&mine);
  fill_query_entries(&mine);
  fill_readback_entries(&mine);
  fill_get_entries(&mine);
  fill_indirect_entries(&mine);
  fill_render_mode_entries(&mine);
  client_memory_entries = mine;
  // Slots are function pointers: whichever differs from the original is ours.
  const auto* before = reinterpret_cast<void* const*>(table);
  const auto* after = reinterpret_cast<void* const*>(&mine);
  size_t n = 0;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    if (before[fn] != after[fn]) {
      handled[fn] = true;
      ++n;
    }
  }
  *table = mine;
  return n;
}

bool handles_function(GlsFunctionId fn) { return fn >= 0 && fn < GLS_FUNCTION_COUNT && handled[fn]; }

}  // namespace gls::client_memory
