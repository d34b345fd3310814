// Client-side memory for the wire protocol (docs/wire-protocol.md §7, issue 3): the
// packer entries for everything whose arguments point into application memory that GL
// reads later or writes back, or that is client state:
//   - client vertex arrays (gl*Pointer, glInterleavedArrays, enables): tracked per
//     context and vertex array object; the referenced elements travel at each draw
//     (glsClientArrayData), pointers into buffers as offsets (glsClientArrayOffset);
//   - draws with indices (glDraw*Elements*, multi-draws): glsDrawElements;
//   - glArrayElement: turned into the immediate-mode calls GL defines it as;
//   - pixel transfers: glPixelStore is tracked, never sent as is; uploads travel in the
//     normal layout (glsPixelUpload), readbacks come back in it and the pack state is
//     applied here; pixel-buffer offsets travel as numbers (pixel_layout.h);
//   - buffer maps: a client shadow, fetched for reads, sent on flush/unmap;
//   - the queries whose answer is that client state (pixel-store pnames of glGet*,
//     glGetPointerv / glGetVertexAttribPointerv, buffer map state, the debug callback);
//   - pointers that may be buffer offsets or whose answer's size is server state
//     (docs/wire-protocol.md §5c): glGetQueryObject*v, indirect draws, glGetUniform*v,
//     glGetPolygonStipple / glGetPixelMap* / glGetCompressedTexImage / glGetMap*v,
//     feedback and selection buffers, glObjectPtrLabel.
//
// fill_client_memory_dispatch() must run AFTER fill_pack_dispatch() on the same table:
// it keeps a copy of the table as it finds it and packs through those entries
// (queries included: they use the PackContext's round_trip when it has one, and
// readbacks without one read from ctx.fallback, which is right only when records are
// executed as they are packed, as in the loopback SPU).
//
// The server side is unpacker/client_memory (make_client_memory_layer), which turns the
// gls* records back into the application's GL calls.
#pragma once
#include <cstddef>

#include "glstream/gl_api.h"

namespace gls::client_memory {

// Sets the slots described above; returns how many.
size_t fill_client_memory_dispatch(GlsDispatch* table);

// True for every function fill_client_memory_dispatch sets, so a SPU does not route
// them elsewhere (the loopback SPU intercepts only what nobody packs).
bool handles_function(GlsFunctionId fn);

}  // namespace gls::client_memory
