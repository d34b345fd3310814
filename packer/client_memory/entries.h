// Internal to packer/client_memory: what the entry files share.
#pragma once
#include <cstdint>
#include <span>

#include "client_state.h"
#include "glstream/gl_api.h"
#include "glstream/multi_draw.h"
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

// The instances of one draw: `count` from `base` (baseinstance).
struct InstanceRange {
  uint64_t count, base;
};
// Sends the elements [first, first + count) of every enabled client array (and for
// arrays with a divisor the per-instance elements of every range in `instances`) as
// glsClientArrayData records.
void send_client_arrays(ContextState& s, uint64_t first, uint64_t count, std::span<const InstanceRange> instances);
inline void send_client_arrays(ContextState& s, uint64_t first, uint64_t count, uint64_t instances,
                               uint64_t base_instance) {
  const InstanceRange one{instances, base_instance};
  send_client_arrays(s, first, count, {&one, 1});
}
bool has_client_arrays(const ContextState& s);
// The vertices `count` indices of `type` at `p` (+ base_vertex) reference, restart
// indices excluded: [*first, *first + *vertices). False when they reference none.
bool indexed_vertex_range(const ContextState& s, GLenum type, const uint8_t* p, uint64_t count, GLint base_vertex,
                          uint64_t* first, uint64_t* vertices);

// Multi-draws as one glsMultiDraw (client_multi_draw.cpp): the client arrays the
// commands reference, then the record. `indices`: the client indices of every command
// (their `first` counts in them, `index_bytes` long) or null (`first` counts in the
// bound element buffer); array draws have `type` 0. False when it cannot travel (too many
// draws or indices): the caller hands the application's call to the fallback.
bool send_multi_draw(uint32_t opcode, GLenum mode, GLenum type, std::span<const MultiDrawCommand> commands,
                     const uint8_t* indices, uint64_t index_bytes);
// glMultiDrawElements(BaseVertex) (`base_vertex` null: without): sent as one record, or
// what the caller must do instead: hand the call to the fallback (arguments GL refuses,
// too many draws), or send one draw each (element-buffer offsets that are not whole
// indices, which a command cannot express).
enum class MultiDrawRoute { kSent, kFallback, kSplit };
MultiDrawRoute send_multi_draw_elements(uint32_t opcode, GLenum mode, const GLsizei* count, GLenum type,
                                        const void* const* indices, GLsizei drawcount, const GLint* base_vertex);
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
