// Vertex array objects as the tracker keeps them: per VAO (the default one, name 0, of
// the compatibility profile too) the generic attribute arrays (format, enable, binding,
// stride, pointer) and the vertex buffer bindings (buffer, offset, stride, divisor), and
// the element array buffer. Hand-written, like texture objects (VAOs are made and
// deleted at run time); validation and conversions are Mesa 22.3's varray.c/arrayobj.c
// (vertex_arrays.cpp). VAOs are container objects: one context's, never shared.
// The legacy client arrays (glVertexPointer..., legacy_arrays.cpp) are other attributes of
// the same VAO, as in Mesa: the same records, in slots of their own (glapi's
// legacy_array_slot), each with its own buffer binding; they never alias the generic ones.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>

#include "glstream/gl_api.h"
#include "glstream/legacy_arrays.h"

namespace gls::state {

// Generic attributes and vertex buffer bindings (GL_MAX_VERTEX_ATTRIBS and
// GL_MAX_VERTEX_ATTRIB_BINDINGS: 16 each on llvmpipe, and Mesa's storage bound).
constexpr unsigned kVertexAttribArrays = 16;
// The legacy arrays: position ... edge flag, texture coordinates 0-7 (Mesa's
// MAX_TEXTURE_COORD_UNITS; GL_MAX_TEXTURE_COORDS, Limits::max_texture_coords, the count).
constexpr unsigned kLegacyTexCoordSets = 8;
constexpr unsigned kLegacyArrays = unsigned(kLegacyArrayTexCoord0) + kLegacyTexCoordSets;

struct VertexAttribArray {
  bool enabled = false;
  GLint size = 4;
  bool bgra = false;  // size GL_BGRA (answered as GL_BGRA)
  GLenum type = GL_FLOAT;
  bool normalized = false, integer = false, doubles = false;
  int16_t stride = 0;  // as given to gl*Pointer (Mesa keeps a GLshort)
  GLuint relative_offset = 0;
  GLuint binding = 0;      // the vertex buffer binding it reads
  uintptr_t pointer = 0;   // glGetVertexAttribPointerv
  uint8_t element_size = 16;  // Mesa's _ElementSize: the stride a zero stride stands for
  bool operator==(const VertexAttribArray&) const = default;
};

struct VertexBufferBinding {
  GLuint buffer = 0;
  GLint64 offset = 0;
  GLsizei stride = 16;
  GLuint divisor = 0;
  bool operator==(const VertexBufferBinding&) const = default;
};

struct VertexArrayObject {
  // glGenVertexArrays makes names whose objects exist unbound: glIsVertexArray and the
  // DSA functions refuse them until the first glBindVertexArray (glCreateVertexArrays
  // makes them bound at once). The default VAO is never "bound" in this sense.
  bool ever_bound = false;
  std::array<VertexAttribArray, kVertexAttribArrays> attribs;
  std::array<VertexBufferBinding, kVertexAttribArrays> bindings;
  GLuint element_array_buffer = 0;
  // A multi-bind or glVertexArrayElementBuffer named buffers while buffer objects were
  // left to GL (a share group): which bindings took them is GL's, and so are the queries.
  bool opaque = false;
  // The legacy client arrays by slot (legacy_array_slot): enables (glEnableClientState...,
  // client_arrays.cpp), formats, strides, pointers and the buffer bound at their pointer
  // call (legacy_arrays.cpp); binding i is array i's, as Mesa's VERT_ATTRIB_* bindings.
  std::array<VertexAttribArray, kLegacyArrays> legacy;
  std::array<VertexBufferBinding, kLegacyArrays> legacy_bindings;
  VertexArrayObject();
  bool operator==(const VertexArrayObject&) const = default;
};

// One context's VAOs: the default object and the named ones.
class VertexArrays {
 public:
  VertexArrayObject* find(GLuint name) {
    if (name == 0) return &default_;
    auto it = named_.find(name);
    return it == named_.end() ? nullptr : &it->second;
  }
  const VertexArrayObject* find(GLuint name) const { return const_cast<VertexArrays*>(this)->find(name); }
  VertexArrayObject& create(GLuint name) { return named_[name]; }
  void erase(GLuint name) { named_.erase(name); }
  const std::map<GLuint, VertexArrayObject>& named() const { return named_; }
  // Mesa 22's ctx->Array.LastLookedUpVAO: the DSA lookup takes the object it names
  // without its "ever bound" check (see Context::vertex_array_for_dsa).
  mutable GLuint last_looked_up = 0;

 private:
  std::map<GLuint, VertexArrayObject> named_;
  VertexArrayObject default_;
};

// The glGetVertexAttrib{f,i,d,Iiv,Iuiv,Ldv}v / glGetVertexArrayIndexediv pnames answered
// (all but GL_CURRENT_VERTEX_ATTRIB, see vertex_attribs.cpp), and the per-binding pnames
// of glGet*i_v and glGetVertexArrayIndexed{,64}iv; for the oracles and the coverage list.
struct VertexArrayPname {
  GLenum pname;
  const char* name;
};
extern const VertexArrayPname kVertexAttribArrayPnames[];
extern const size_t kVertexAttribArrayPnameCount;
extern const VertexArrayPname kVertexBindingPnames[];
extern const size_t kVertexBindingPnameCount;

// Mesa's _mesa_bytes_per_vertex_attrib (sizes and types already validated).
uint8_t vertex_element_size(GLint size, GLenum type);
// Mesa's varray.c type classes (*_BIT): the bit of a type, 0 for one no array takes
// (GL_BOOL, GL_UNSIGNED_INT64_ARB).
enum VertexTypeBits : unsigned {
  kByte = 1u << 1, kUnsignedByte = 1u << 2, kShort = 1u << 3, kUnsignedShort = 1u << 4, kInt = 1u << 5,
  kUnsignedInt = 1u << 6, kHalf = 1u << 7, kFloat = 1u << 8, kDouble = 1u << 9, kFixed = 1u << 11,
  kUint2101010 = 1u << 12, kInt2101010 = 1u << 13, kUint10f11f11f = 1u << 14,
};
unsigned vertex_type_bit(GLenum type);
// What an array's pointer (or format) call takes: Mesa's legalTypes, sizeMin, sizeMax.
struct ArrayFormatRule {
  unsigned legal_types;  // VertexTypeBits
  GLint size_min, size_max;
  bool bgra;  // GL_BGRA is a size too (Mesa's BGRA_OR_4)
};

// Emits the calls that give the generic attributes and bindings of the VAO bound in the
// destination (whose state is `from`'s) those of `to`, and its element array buffer.
// Needs GL_ARRAY_BUFFER_BINDING 0 in the destination (a pointer is restored through
// glVertexAttribPointer of the binding's offset, then the binding itself).
void emit_vertex_array(const VertexArrayObject& from, const VertexArrayObject& to, const GlsDispatch* d);
// Its legacy arrays' part (legacy_arrays.cpp): the texture coordinates through the
// EXT_direct_state_access forms (GL_CLIENT_ACTIVE_TEXTURE stays).
void emit_legacy_arrays(const VertexArrayObject& from, const VertexArrayObject& to, const GlsDispatch* d);

}  // namespace gls::state
