// The server side of client-side memory (packer/client_memory is the client side): a
// dispatch layer between the decoder and the chain that turns glstream's client-memory
// records back into the GL calls the application made:
//   glsClientArrayData    -> gl*Pointer / glVertexAttrib*Pointer at a copy of the bytes
//                            (rebased, so element i is where the application had it)
//   glsClientArrayOffset  -> the same call with the buffer offset
//   glsDrawElements       -> the application's glDraw*Elements* (indices in the record
//                            or an element-buffer offset)
//   glsPixelUpload        -> glTex(Sub)Image*, glCompressedTex*, glDrawPixels, glBitmap,
//                            glPolygonStipple, glPixelMap* (normal layout, or an offset)
//   glsPixelPackOffset    -> glReadPixels / glGetTexImage into a bound pack buffer
//   glsReadPixels, glsGetTexImage -> the readback in the normal layout (the reply)
// Every other slot is the next table's.
//
// Records come from the network, so each is checked before GL reads memory: a byte
// count must equal what the arguments need under the default pixel store (which the
// layer verifies the server has), and an offset is only passed on while a buffer is
// bound to the target (else GL would take it for an address). A record that fails is
// not executed; the first such error is kept for the caller (take_error), which treats
// it as a protocol error of that connection.
//
// GL entry points carry no instance pointer, so one layer exists per process at a time.
#pragma once
#include <memory>
#include <string>

#include "glstream/gl_api.h"
#include "glstream/result.h"

namespace gls::client_memory {

class ClientMemoryLayer {
 public:
  virtual ~ClientMemoryLayer() = default;
  virtual const GlsDispatch& dispatch() const = 0;
  // The first record refused since the last call ("" when none), e.g.
  // "glsPixelUpload(glTexImage2D): carries 100 bytes but 64x64 GL_RGBA/GL_UNSIGNED_BYTE needs 16384".
  virtual std::string take_error() = 0;
};

// `next` must outlive the layer. Fails when another layer exists in this process.
Result<std::unique_ptr<ClientMemoryLayer>> make_client_memory_layer(const GlsDispatch& next);

}  // namespace gls::client_memory
