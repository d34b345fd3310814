// Generic vertex attributes: the glGetVertexAttrib answers for their current values, as
// Mesa 22's varray.c gives them (index checks first, integer queries truncated), and for
// the bound vertex array object's arrays (vertex_arrays.cpp: one GLuint, converted).
#include "glstream/state/context.h"

namespace gls::state {
namespace {

template <typename T, typename Convert>
bool read_vertex_attrib(const Context& c, const Values& v, GLuint index, GLenum pname, T* out, Convert convert,
                        void (*record)(const Context&, GLenum)) {
  const int found = field_for_vertex_attrib_pname(pname);
  if (found < 0) return false;
  if (index == 0) {  // the compatibility profile's vertex position
    record(c, GL_INVALID_OPERATION);
    return true;
  }
  if (index >= c.unit_limit(kUnits_vertex_attrib)) {
    record(c, GL_INVALID_VALUE);
    return true;
  }
  for (int i = 0; i < 4; ++i) out[i] = convert(v.current_vertex_attrib[index][i]);
  return true;
}

}  // namespace

bool Context::get_vertex_attribfv(GLuint index, GLenum pname, GLfloat* out) const {
  GLuint array_value;
  if (vertex_attrib_array_value(bound_vertex_array(), index, pname, &array_value)) {
    out[0] = GLfloat(array_value);
    return true;
  }
  return read_vertex_attrib(*this, v, index, pname, out, [](GLfloat x) { return x; },
                            [](const Context& c, GLenum e) { c.error(e); });
}

bool Context::get_vertex_attribiv(GLuint index, GLenum pname, GLint* out) const {
  GLuint array_value;
  if (vertex_attrib_array_value(bound_vertex_array(), index, pname, &array_value)) {
    out[0] = GLint(array_value);
    return true;
  }
  return read_vertex_attrib(*this, v, index, pname, out, [](GLfloat x) { return to_int(x); },
                            [](const Context& c, GLenum e) { c.error(e); });
}

bool Context::get_vertex_attribdv(GLuint index, GLenum pname, GLdouble* out) const {
  GLuint array_value;
  if (vertex_attrib_array_value(bound_vertex_array(), index, pname, &array_value)) {
    out[0] = GLdouble(array_value);
    return true;
  }
  return read_vertex_attrib(*this, v, index, pname, out, [](GLfloat x) { return GLdouble(x); },
                            [](const Context& c, GLenum e) { c.error(e); });
}

}  // namespace gls::state
