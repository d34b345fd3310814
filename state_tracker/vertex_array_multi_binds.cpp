// The VAO calls whose errors depend on which buffer names are objects: the multi-binds
// glBindVertexBuffers/glVertexArrayVertexBuffers (ARB_multi_bind) and
// glVertexArrayElementBuffer, as Mesa 22.3's varray.c/arrayobj.c (version 4.5, the
// compatibility profile). Unlike glBindVertexBuffer they make no buffer objects: a name
// that is none is GL_INVALID_OPERATION. Where buffer objects are left to GL (a share
// group) the tracker cannot tell: the VAO becomes opaque and its queries go to GL.
#include "glstream/state/context.h"

namespace gls::state {

// Whether `buffer` names a buffer object (Mesa's lookup, the dummy object of a
// glGenBuffers name that was never bound being none); false with the VAO made opaque
// where buffers are left to GL.
bool Context::buffer_exists_for(VertexArrayObject* o, GLuint buffer) {
  if (objects_left_to_gl_) {
    o->opaque = true;
    return false;
  }
  return objects_.buffers().find(buffer) != nullptr;
}

// Mesa's vertex_array_vertex_buffers_err and vertex_array_vertex_buffers: the count is
// checked as Mesa adds it (GLuint + GLsizei, unsigned); then each binding on its own (an
// invalid one raises its error and is skipped, the others are bound).
void Context::bind_vertex_buffers(VertexArrayObject* o, GLuint first, GLsizei count, const GLuint* buffers,
                                  const GLintptr* offsets, const GLsizei* strides) {
  if (!o) return;  // the DSA lookup failed (error recorded)
  if (first + GLuint(count) > GLuint(limits_.max_vertex_attrib_bindings)) return error(GL_INVALID_OPERATION);
  for (GLsizei i = 0; i < count; ++i) {
    VertexBufferBinding& b = o->bindings[first + GLuint(i)];
    if (!buffers) {  // every binding reset to no buffer, offset 0, stride 16
      b.buffer = 0;
      b.offset = 0;
      b.stride = 16;
      continue;
    }
    if (!offsets || !strides) return;  // (GL would read through a null pointer)
    if (offsets[i] < 0 || strides[i] < 0 || strides[i] > limits_.max_vertex_attrib_stride) {
      error(GL_INVALID_VALUE);
      continue;
    }
    // Mesa takes the object the binding holds when the name is the same (even one
    // deleted since: not looked up again).
    if (buffers[i] && buffers[i] != b.buffer && !buffer_exists_for(o, buffers[i])) {
      if (!o->opaque) error(GL_INVALID_OPERATION);
      continue;
    }
    b.buffer = buffers[i];
    b.offset = offsets[i];
    b.stride = strides[i];
  }
}

// Mesa's vertex_array_element_buffer: the VAO looked up first, then the buffer.
void Context::vertex_array_element_buffer(GLuint vaobj, GLuint buffer) {
  VertexArrayObject* o = vertex_array_for_dsa(vaobj);
  if (!o) return;
  if (buffer && !buffer_exists_for(o, buffer)) {
    if (!o->opaque) error(GL_INVALID_OPERATION);
    return;
  }
  o->element_array_buffer = buffer;
}

}  // namespace gls::state
