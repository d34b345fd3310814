// Vertex array objects as the tracker keeps them: per VAO (the default one, name 0, of
// the compatibility profile too) the generic attribute arrays (format, enable, binding,
// stride, pointer) and the vertex buffer bindings (buffer, offset, stride, divisor), and
// the element array buffer. Hand-written, like texture objects (VAOs are made and
// deleted at run time); validation and conversions are Mesa 22.3's varray.c/arrayobj.c
// (vertex_arrays.cpp). VAOs are container objects: one context's, never shared.
// The legacy client arrays (glVertexPointer...) are other attributes of the same VAO in
// Mesa; they are not kept (their queries go to GL) and do not touch the generic ones.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>

#include "glstream/gl_api.h"

namespace gls::state {

// Generic attributes and vertex buffer bindings (GL_MAX_VERTEX_ATTRIBS and
// GL_MAX_VERTEX_ATTRIB_BINDINGS: 16 each on llvmpipe, and Mesa's storage bound).
constexpr unsigned kVertexAttribArrays = 16;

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
  // The legacy client arrays' enables (glEnableClientState..., client_arrays.cpp), a bit
  // each in Mesa's VERT_BIT_* order: position, normal, color, secondary color, fog
  // coordinate, color index, edge flag, texture coordinates 0-7. Their formats and
  // pointers are not kept (GL answers).
  uint16_t client_arrays_enabled = 0;
  VertexArrayObject() {
    for (unsigned i = 0; i < kVertexAttribArrays; ++i) attribs[i].binding = i;
  }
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

// Emits the calls that give the generic attributes and bindings of the VAO bound in the
// destination (whose state is `from`'s) those of `to`, and its element array buffer.
// Needs GL_ARRAY_BUFFER_BINDING 0 in the destination (a pointer is restored through
// glVertexAttribPointer of the binding's offset, then the binding itself).
void emit_vertex_array(const VertexArrayObject& from, const VertexArrayObject& to, const GlsDispatch* d);

}  // namespace gls::state
