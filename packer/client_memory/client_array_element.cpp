// glArrayElement(i): GL defines it as the immediate-mode calls that send element i of
// every enabled array (GL 2.1 §2.8), which is what travels. The server cannot take
// glsClientArrayData between glBegin and glEnd (setting a pointer there is an error).
#include <cstring>

#include "entries.h"

namespace gls::client_memory {

namespace {

// The typed immediate-mode entry for an array element; false when the combination of
// size and type has none (GL would raise an error at pointer time already).
bool vertex(const ArrayPointer& a, const void* p) {
  switch (a.size * 0x10000 + a.type) {
#define CASE(n, T, suffix, C) case n * 0x10000 + T: packed.glVertex##n##suffix##v(static_cast<const C*>(p)); return true;
    CASE(2, GL_SHORT, s, GLshort) CASE(2, GL_INT, i, GLint) CASE(2, GL_FLOAT, f, GLfloat) CASE(2, GL_DOUBLE, d, GLdouble)
    CASE(3, GL_SHORT, s, GLshort) CASE(3, GL_INT, i, GLint) CASE(3, GL_FLOAT, f, GLfloat) CASE(3, GL_DOUBLE, d, GLdouble)
    CASE(4, GL_SHORT, s, GLshort) CASE(4, GL_INT, i, GLint) CASE(4, GL_FLOAT, f, GLfloat) CASE(4, GL_DOUBLE, d, GLdouble)
#undef CASE
    default: return false;
  }
}

bool normal(const ArrayPointer& a, const void* p) {
  switch (a.type) {
    case GL_BYTE: packed.glNormal3bv(static_cast<const GLbyte*>(p)); return true;
    case GL_SHORT: packed.glNormal3sv(static_cast<const GLshort*>(p)); return true;
    case GL_INT: packed.glNormal3iv(static_cast<const GLint*>(p)); return true;
    case GL_FLOAT: packed.glNormal3fv(static_cast<const GLfloat*>(p)); return true;
    case GL_DOUBLE: packed.glNormal3dv(static_cast<const GLdouble*>(p)); return true;
    default: return false;
  }
}

#define COLOR_TYPES(CASE, n)                                                                                \
  CASE(n, GL_BYTE, b, GLbyte) CASE(n, GL_UNSIGNED_BYTE, ub, GLubyte) CASE(n, GL_SHORT, s, GLshort)          \
  CASE(n, GL_UNSIGNED_SHORT, us, GLushort) CASE(n, GL_INT, i, GLint) CASE(n, GL_UNSIGNED_INT, ui, GLuint)   \
  CASE(n, GL_FLOAT, f, GLfloat) CASE(n, GL_DOUBLE, d, GLdouble)

bool color(const ArrayPointer& a, const void* p) {
  switch (a.size * 0x10000 + a.type) {
#define CASE(n, T, suffix, C) case n * 0x10000 + T: packed.glColor##n##suffix##v(static_cast<const C*>(p)); return true;
    COLOR_TYPES(CASE, 3) COLOR_TYPES(CASE, 4)
#undef CASE
    default: return false;
  }
}

bool secondary_color(const ArrayPointer& a, const void* p) {
  switch (a.type) {
#define CASE(n, T, suffix, C) case T: packed.glSecondaryColor3##suffix##v(static_cast<const C*>(p)); return true;
    COLOR_TYPES(CASE, 3)
#undef CASE
    default: return false;
  }
}

bool tex_coord(const ArrayPointer& a, GLenum unit, const void* p) {
  switch (a.size * 0x10000 + a.type) {
#define CASE(n, T, suffix, C) \
  case n * 0x10000 + T: packed.glMultiTexCoord##n##suffix##v(unit, static_cast<const C*>(p)); return true;
#define SIZE(n) CASE(n, GL_SHORT, s, GLshort) CASE(n, GL_INT, i, GLint) CASE(n, GL_FLOAT, f, GLfloat) CASE(n, GL_DOUBLE, d, GLdouble)
    SIZE(1) SIZE(2) SIZE(3) SIZE(4)
#undef SIZE
#undef CASE
    default: return false;
  }
}

bool fog_coord(const ArrayPointer& a, const void* p) {
  if (a.type == GL_FLOAT) return packed.glFogCoordfv(static_cast<const GLfloat*>(p)), true;
  if (a.type == GL_DOUBLE) return packed.glFogCoorddv(static_cast<const GLdouble*>(p)), true;
  return false;
}

bool color_index(const ArrayPointer& a, const void* p) {
  switch (a.type) {
    case GL_UNSIGNED_BYTE: packed.glIndexubv(static_cast<const GLubyte*>(p)); return true;
    case GL_SHORT: packed.glIndexsv(static_cast<const GLshort*>(p)); return true;
    case GL_INT: packed.glIndexiv(static_cast<const GLint*>(p)); return true;
    case GL_FLOAT: packed.glIndexfv(static_cast<const GLfloat*>(p)); return true;
    case GL_DOUBLE: packed.glIndexdv(static_cast<const GLdouble*>(p)); return true;
    default: return false;
  }
}

bool generic(const ArrayPointer& a, GLuint index, const void* p) {
  if (a.array == GLS_GENERIC_INTEGER_ARRAY) {
    switch (a.size * 0x10000 + a.type) {
#define CASE(n, T, suffix, C) \
  case n * 0x10000 + T: packed.glVertexAttribI##n##suffix##v(index, static_cast<const C*>(p)); return true;
      CASE(1, GL_INT, i, GLint) CASE(2, GL_INT, i, GLint) CASE(3, GL_INT, i, GLint) CASE(4, GL_INT, i, GLint)
      CASE(1, GL_UNSIGNED_INT, ui, GLuint) CASE(2, GL_UNSIGNED_INT, ui, GLuint) CASE(3, GL_UNSIGNED_INT, ui, GLuint)
      CASE(4, GL_UNSIGNED_INT, ui, GLuint) CASE(4, GL_BYTE, b, GLbyte) CASE(4, GL_UNSIGNED_BYTE, ub, GLubyte)
      CASE(4, GL_SHORT, s, GLshort) CASE(4, GL_UNSIGNED_SHORT, us, GLushort)
#undef CASE
      default: return false;
    }
  }
  if (a.array == GLS_GENERIC_LONG_ARRAY) {
    if (a.type != GL_DOUBLE) return false;
    switch (a.size) {
      case 1: packed.glVertexAttribL1dv(index, static_cast<const GLdouble*>(p)); return true;
      case 2: packed.glVertexAttribL2dv(index, static_cast<const GLdouble*>(p)); return true;
      case 3: packed.glVertexAttribL3dv(index, static_cast<const GLdouble*>(p)); return true;
      case 4: packed.glVertexAttribL4dv(index, static_cast<const GLdouble*>(p)); return true;
      default: return false;
    }
  }
  if (a.normalized && a.size == 4) {
    switch (a.type) {
#define CASE(T, suffix, C) case T: packed.glVertexAttrib4N##suffix##v(index, static_cast<const C*>(p)); return true;
      CASE(GL_BYTE, b, GLbyte) CASE(GL_UNSIGNED_BYTE, ub, GLubyte) CASE(GL_SHORT, s, GLshort)
      CASE(GL_UNSIGNED_SHORT, us, GLushort) CASE(GL_INT, i, GLint) CASE(GL_UNSIGNED_INT, ui, GLuint)
#undef CASE
      default: break;
    }
  }
  if (a.normalized && a.type != GL_FLOAT && a.type != GL_DOUBLE) return false;
  switch (a.size * 0x10000 + a.type) {
#define CASE(n, T, suffix, C) \
  case n * 0x10000 + T: packed.glVertexAttrib##n##suffix##v(index, static_cast<const C*>(p)); return true;
#define SIZE(n) CASE(n, GL_SHORT, s, GLshort) CASE(n, GL_FLOAT, f, GLfloat) CASE(n, GL_DOUBLE, d, GLdouble)
    SIZE(1) SIZE(2) SIZE(3) SIZE(4)
    CASE(4, GL_BYTE, b, GLbyte) CASE(4, GL_UNSIGNED_BYTE, ub, GLubyte) CASE(4, GL_UNSIGNED_SHORT, us, GLushort)
    CASE(4, GL_INT, i, GLint) CASE(4, GL_UNSIGNED_INT, ui, GLuint)
#undef SIZE
#undef CASE
    default: return false;
  }
}

void GLAPIENTRY ArrayElement(GLint i) {
  ContextState& s = current_state();
  auto& arrays = s.current_vao->arrays;
  // Arrays in buffers cannot be read here: hand the call on (reported once).
  for (const ArrayPointer& a : arrays)
    if (a.enabled && a.buffer != 0) return cannot_pack(GLS_FN_glArrayElement).fallback->glArrayElement(i);
  if (i < 0) return;  // GL: undefined; nothing sensible to send
  auto at = [&](const ArrayPointer& a) {
    return static_cast<const uint8_t*>(a.pointer) + uint64_t(i) * element_stride(a);
  };
  bool ok = true;
  auto on = [](const ArrayPointer& a) { return a.enabled && a.pointer; };
  // The order of GL 2.1 §2.8: everything but the vertex, then the vertex (or attribute 0).
  if (on(arrays[kEdgeFlag])) packed.glEdgeFlagv(reinterpret_cast<const GLboolean*>(at(arrays[kEdgeFlag])));
  for (int u = 0; u < kTextureUnits; ++u)
    if (on(arrays[kTexCoord0 + u])) ok &= tex_coord(arrays[kTexCoord0 + u], GL_TEXTURE0 + u, at(arrays[kTexCoord0 + u]));
  if (on(arrays[kColor])) ok &= color(arrays[kColor], at(arrays[kColor]));
  if (on(arrays[kSecondaryColor])) ok &= secondary_color(arrays[kSecondaryColor], at(arrays[kSecondaryColor]));
  if (on(arrays[kFogCoord])) ok &= fog_coord(arrays[kFogCoord], at(arrays[kFogCoord]));
  if (on(arrays[kIndex])) ok &= color_index(arrays[kIndex], at(arrays[kIndex]));
  if (on(arrays[kNormal])) ok &= normal(arrays[kNormal], at(arrays[kNormal]));
  for (int g = 1; g < kGenericAttribs; ++g)
    if (on(arrays[kGeneric0 + g])) ok &= generic(arrays[kGeneric0 + g], GLuint(g), at(arrays[kGeneric0 + g]));
  if (on(arrays[kGeneric0])) ok &= generic(arrays[kGeneric0], 0, at(arrays[kGeneric0]));
  else if (on(arrays[kVertex])) ok &= vertex(arrays[kVertex], at(arrays[kVertex]));
  if (!ok) cannot_pack(GLS_FN_glArrayElement);  // an array type with no immediate-mode form: skipped
}

}  // namespace

void fill_array_element_entries(GlsDispatch* d) {
  d->glArrayElement = ArrayElement;
  d->glArrayElementEXT = ArrayElement;
}

}  // namespace gls::client_memory
