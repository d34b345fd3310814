// The readback commands (glReadPixels, glGetTexImage, glGetPolygonStipple, glGetPixelMap*,
// glGetCompressedTexImage, glGetMap*v, their robust glGetn* forms and the DSA
// glGetTexture(Sub)Image / glGetCompressedTexture(Sub)Image) as one value, shared by the
// client (packer/client_memory, which sizes them and calls its fallback table on
// loopback) and the server's layer (unpacker/client_memory, which checks the sizes a
// glsPixelReadback carries and makes the call): one size rule and one call per command.
#pragma once
#include <cstdint>

#include "glstream/gl_api.h"

namespace gls::client_memory {

// The arguments of any readback, named as glsPixelReadback / glsPixelPackOffset carry
// them: pixel maps pass the map in `target`, evaluator maps the query in `format`.
struct PixelRead {
  uint32_t opcode = 0;     // the application's command (a stable opcode)
  GLuint texture = 0;      // the DSA commands' texture, else 0
  // The DSA commands: the texture's target as the client knows it (a compatibility
  // context cannot be asked; a wrong one only makes the size wrong, which GL's bufSize
  // check of these robust commands refuses), 0 for a texture without one.
  GLenum target = 0;
  GLint level = 0, x = 0, y = 0, z = 0;
  GLsizei width = 0, height = 0, depth = 0;  // glReadPixels and the sub-image commands
  GLenum format = 0, type = 0;
  GLsizei buf_size = -1;   // the robust commands' bufSize, -1 for the others
};

bool is_readback(uint32_t opcode);
// Takes a bufSize (GL writes nothing and raises an error when the data does not fit).
bool is_robust_readback(uint32_t opcode);
// glGetMap*v: not a pixel transfer (no pack state, no pack buffer).
bool is_map_readback(uint32_t opcode);
// Reads a whole texture level, whose size is the texture's state.
bool is_level_readback(uint32_t opcode);
// Compressed data: taken as is, the pack store's pixel layout does not apply.
bool is_compressed_readback(uint32_t opcode);

// The size of the whole level a level readback reads, from `state`'s answers (the
// texture's level parameters; a DSA cube map reads its 6 faces as 6 images). Zeros when
// the level does not exist or a DSA texture has no target (GL then writes nothing).
void level_extent(const GlsDispatch& state, const PixelRead& r, GLsizei* width, GLsizei* height, GLsizei* depth);

// The bytes GL writes for `r` in the normal layout (default pack store), from `state`'s
// answers; 0 when GL writes nothing (an error it raises itself); -1 when `r` is not a
// readback or cannot be sized (an unknown format/type: never guessed).
int64_t readback_bytes(const GlsDispatch& state, const PixelRead& r);

// The bufSize to give GL for a normal-layout read of `need` bytes of a robust command:
// `need`, or when the application's buffer is too small (`fits` false) 0, so that GL
// raises the error and writes nothing, as natively.
GLsizei normal_buf_size(const PixelRead& r, int64_t need, bool fits);

// Makes the application's call on `gl`, writing to `p` (memory, or an offset into the
// bound GL_PIXEL_PACK_BUFFER); robust commands get `buf_size`. False (and no call) when
// `r.opcode` is not a readback.
bool call_readback(const GlsDispatch& gl, const PixelRead& r, GLsizei buf_size, void* p);

}  // namespace gls::client_memory
