// Internal to packer/client_memory: what the entry files share.
#pragma once
#include <cstdint>

#include "client_state.h"
#include "glstream/gl_api.h"
#include "glstream/wire_pack.h"

namespace gls::client_memory {

// The table as it was before the client-memory entries replaced slots in it: the
// generated packing entries (sinks, queries with their round trip) and whatever the
// SPU had left in the other slots. The client-memory entries pack through it.
extern GlsDispatch packed;
// The table with the client-memory entries installed: entries that turn one call into
// others the client-memory entries handle (indirect draws) call through it.
extern GlsDispatch client_memory_entries;

// Tells the SPU that `fn` could not be packed (ctx.unpackable reports it once, by name)
// and returns the thread's context: like the generated entries, the caller then hands
// the call to ctx.fallback, so nothing is dropped silently.
gls::wire::PackContext& cannot_pack(GlsFunctionId fn);

void fill_state_entries(GlsDispatch* d);
void fill_array_entries(GlsDispatch* d);
void fill_pixel_entries(GlsDispatch* d);
void fill_map_entries(GlsDispatch* d);
void fill_readback_entries(GlsDispatch* d);
void fill_get_entries(GlsDispatch* d);       // after the query entries (it wraps glGetPointerv)
void fill_indirect_entries(GlsDispatch* d);
void fill_render_mode_entries(GlsDispatch* d);

// Sends the elements [first, first + count) of every enabled client array (and the
// per-instance elements of arrays with a divisor) as glsClientArrayData records.
void send_client_arrays(ContextState& s, uint64_t first, uint64_t count, uint64_t instances,
                        uint64_t base_instance);
bool has_client_arrays(const ContextState& s);
// Makes the server's pack (or unpack) pixel store `want`, sending glPixelStorei records
// for what differs (client_pixels.cpp).
void sync_server_store(bool pack, const PixelStore& want);
// The store as GL applies it to a transfer of `dimensions` (GL ignores the image height
// and image skips below 3D).
inline PixelStore for_dimensions(PixelStore s, int dimensions) {
  if (dimensions < 3) s.skip_images = 0, s.image_height = 0;
  return s;
}
// gl(En|Dis)ableClientState as the application's call would do it (tracked and packed).
void enable_client_state(GLenum array, bool enable);

}  // namespace gls::client_memory
