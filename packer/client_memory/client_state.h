// The client state the client-memory entries keep per client context: pixel store,
// client arrays (per vertex array object), buffer bindings, buffer sizes and map shadows
// (per share group), glBegin/glEnd nesting, the client attribute stack. Internal to
// packer/client_memory.
//
// A context's state is found through the glsMakeCurrent record packed on this thread
// (client context ids, as the interposer allocates them); share groups come from
// glsContextCreate(context, shareContext, ...).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/pixel_layout.h"

namespace gls::client_memory {

constexpr int kTextureUnits = 8;      // Mesa's GL_MAX_TEXTURE_COORDS
constexpr int kGenericAttribs = 32;   // above any GL_MAX_VERTEX_ATTRIBS we meet

// Array slots: the fixed-function arrays, one per texture unit, one per generic attribute.
enum Slot : int {
  kVertex, kNormal, kColor, kSecondaryColor, kFogCoord, kIndex, kEdgeFlag,
  kTexCoord0, kGeneric0 = kTexCoord0 + kTextureUnits, kSlotCount = kGeneric0 + kGenericAttribs
};

struct ArrayPointer {
  GLenum array = 0;        // GL_VERTEX_ARRAY, ... or GLS_GENERIC_[INTEGER_|LONG_]ARRAY
  bool enabled = false;
  GLint size = 4;          // components (GL_BGRA counts 4)
  GLenum type = GL_FLOAT;
  GLboolean normalized = GL_FALSE;
  GLsizei stride = 0;      // as the application gave it (0: tight)
  const void* pointer = nullptr;
  GLuint buffer = 0;       // GL_ARRAY_BUFFER when the pointer was set: nonzero means offset
  GLuint divisor = 0;
};

// Bytes of one element of the array, or 0 for a type this code does not know.
uint64_t element_bytes(const ArrayPointer& a);
// Bytes from one element to the next.
uint64_t element_stride(const ArrayPointer& a);

struct VertexArrayState {
  std::array<ArrayPointer, kSlotCount> arrays{};
  GLuint element_buffer = 0;
  VertexArrayState();
};

struct Mapping {
  std::unique_ptr<uint8_t[]> shadow;
  uint64_t offset = 0, length = 0;
  GLbitfield access = 0;   // GL_MAP_*_BIT
  GLenum target = 0;       // 0 for a named map
};

struct BufferInfo {
  int64_t size = 0;
  std::unique_ptr<Mapping> mapping;
};

// Buffers are shared across a share group: their sizes and maps live here.
struct ShareGroup {
  std::mutex mutex;
  std::unordered_map<GLuint, BufferInfo> buffers;
  // A texture's target, fixed by its first glBindTexture or its glCreateTextures: the DSA
  // readbacks need it (their layout and a cube map's six faces depend on it), and a
  // compatibility context cannot be asked (GL_TEXTURE_TARGET is a core-profile query).
  std::unordered_map<GLuint, GLenum> texture_targets;
};

// The target of `texture` in the current context's share group; 0 when none is known (a
// texture never bound: GL refuses DSA calls on it).
GLenum texture_target(GLuint texture);

struct ClientAttribs {
  GLbitfield mask = 0;
  PixelStore pack, unpack, server_pack, server_unpack;
  VertexArrayState vao_state;
  GLuint vao = 0;
  GLenum client_active_texture = GL_TEXTURE0;
  GLuint array_buffer = 0;
};

struct ContextState {
  uint32_t id = 0;
  PixelStore pack, unpack;
  // What the server's pixel store holds: the defaults, except around transfers from or
  // to a bound pixel buffer, which need the application's state on the server.
  PixelStore server_pack, server_unpack;
  GLenum client_active_texture = GL_TEXTURE0;
  std::unordered_map<GLuint, VertexArrayState> vaos;  // 0: the default vertex array
  GLuint vao = 0;
  VertexArrayState* current_vao = nullptr;
  std::unordered_map<GLenum, GLuint> buffer_bindings;  // per target (not the element array)
  int begin_depth = 0;                                  // inside glBegin/glEnd
  bool primitive_restart = false, primitive_restart_fixed = false;
  GLuint restart_index = 0;
  std::vector<ClientAttribs> attrib_stack;
  std::shared_ptr<ShareGroup> share;

  ContextState();
  GLuint binding(GLenum target) const;
  void bind_vertex_array(GLuint name);
};

// The state of the context current on this thread (a detached dummy when none is).
ContextState& current_state();
// glsContextCreate / glsMakeCurrent / glsContextDestroy, as packed on this thread.
void context_created(uint32_t context, uint32_t share_context);
void make_current(uint32_t context);
void context_destroyed(uint32_t context);

}  // namespace gls::client_memory
