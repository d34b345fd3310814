// Vertex array objects in the state oracles: every covered attribute and binding pname
// of the bound VAO, the default one and the pool VAOs, compared between Mesa and the
// tracker (values, whether each side wrote, errors).
#include <string>
#include <vector>

#include "state_oracle.h"

namespace gls::state::test {
namespace {

constexpr GLint64 kUnwritten = 0x5a5a5a5a5a5aLL;

// One query of one value through both sides; `real` and `mine` write into a GLint64
// (the caller's getter converts); `answered` false: the tracker left it to GL (a defect
// for the pnames asked here).
template <typename Real, typename Mine>
void compare_value(const GlsDispatch& gl, const Context& t, const std::string& what, Real real, Mine mine,
                   std::string& out) {
  compare_answer<double>(gl, t, what, double(kUnwritten), real, mine, out);
}

// A getter of type T as a function writing one double (T's sentinel: unwritten).
template <typename T, typename Get>
auto as_double(Get get) {
  return [get](double* out) {
    T v[4] = {T(kUnwritten), T(kUnwritten), T(kUnwritten), T(kUnwritten)};
    const bool answered = get(v);
    *out = v[0] == T(kUnwritten) ? double(kUnwritten) : double(v[0]);
    return answered;
  };
}

std::string name_of(GLenum e) {
  const char* n = gls_enum_name(e, nullptr);
  return n ? n : std::to_string(e);
}

// The bound VAO through glGetVertexAttrib{i,f,d}v for every attribute (and the first
// past GL_MAX_VERTEX_ATTRIBS), {Ii,Iui,Ld}v for three, glGetVertexAttribPointerv, and
// glGet*i_v of every binding.
void compare_bound(const GlsDispatch& gl, const Context& t, std::string& out) {
  const GLuint attribs = t.limits().max_vertex_attribs;
  for (GLuint i = 0; i <= attribs; ++i) {
    const bool all_forms = i == 1 || i == attribs - 1 || i == attribs;
    for (size_t k = 0; k < kVertexAttribArrayPnameCount; ++k) {
      const GLenum p = kVertexAttribArrayPnames[k].pname;
      const std::string at = std::to_string(i) + ", " + kVertexAttribArrayPnames[k].name + ")";
      compare_value(gl, t, "glGetVertexAttribiv(" + at,
                    as_double<GLint>([&](GLint* v) { gl.glGetVertexAttribiv(i, p, v); return true; }),
                    as_double<GLint>([&](GLint* v) { return t.get_vertex_attribiv(i, p, v); }), out);
      compare_value(gl, t, "glGetVertexAttribfv(" + at,
                    as_double<GLfloat>([&](GLfloat* v) { gl.glGetVertexAttribfv(i, p, v); return true; }),
                    as_double<GLfloat>([&](GLfloat* v) { return t.get_vertex_attribfv(i, p, v); }), out);
      compare_value(gl, t, "glGetVertexAttribdv(" + at,
                    as_double<GLdouble>([&](GLdouble* v) { gl.glGetVertexAttribdv(i, p, v); return true; }),
                    as_double<GLdouble>([&](GLdouble* v) { return t.get_vertex_attribdv(i, p, v); }), out);
      if (!all_forms) continue;
      compare_value(gl, t, "glGetVertexAttribIiv(" + at,
                    as_double<GLint>([&](GLint* v) { gl.glGetVertexAttribIiv(i, p, v); return true; }),
                    as_double<GLint>([&](GLint* v) { return t.get_vertex_attrib_iiv(i, p, v); }), out);
      compare_value(gl, t, "glGetVertexAttribIuiv(" + at,
                    as_double<GLuint>([&](GLuint* v) { gl.glGetVertexAttribIuiv(i, p, v); return true; }),
                    as_double<GLuint>([&](GLuint* v) { return t.get_vertex_attrib_iuiv(i, p, v); }), out);
      compare_value(gl, t, "glGetVertexAttribLdv(" + at,
                    as_double<GLdouble>([&](GLdouble* v) { gl.glGetVertexAttribLdv(i, p, v); return true; }),
                    as_double<GLdouble>([&](GLdouble* v) { return t.get_vertex_attrib_ldv(i, p, v); }), out);
    }
    for (GLenum p : {GLenum(GL_VERTEX_ATTRIB_ARRAY_POINTER), GLenum(GL_VERTEX_ATTRIB_ARRAY_SIZE)}) {
      if (p != GL_VERTEX_ATTRIB_ARRAY_POINTER && !all_forms) continue;
      compare_value(gl, t, "glGetVertexAttribPointerv(" + std::to_string(i) + ", " + name_of(p) + ")",
                    [&](double* out_value) {
                      void* v = reinterpret_cast<void*>(uintptr_t(kUnwritten));
                      gl.glGetVertexAttribPointerv(i, p, &v);
                      *out_value = double(reinterpret_cast<uintptr_t>(v));
                      return true;
                    },
                    [&](double* out_value) {
                      void* v = reinterpret_cast<void*>(uintptr_t(kUnwritten));
                      const bool answered = t.get_vertex_attrib_pointerv(i, p, &v);
                      *out_value = double(reinterpret_cast<uintptr_t>(v));
                      return answered;
                    },
                    out);
    }
  }
  compare_value(gl, t, "glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING)",
                as_double<GLint>([&](GLint* v) { gl.glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, v); return true; }),
                as_double<GLint>([&](GLint* v) { return t.get_integerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, v); }), out);
  compare_value(gl, t, "glGetFloatv(GL_ELEMENT_ARRAY_BUFFER_BINDING)",
                as_double<GLfloat>([&](GLfloat* v) { gl.glGetFloatv(GL_ELEMENT_ARRAY_BUFFER_BINDING, v); return true; }),
                as_double<GLfloat>([&](GLfloat* v) { return t.get_floatv(GL_ELEMENT_ARRAY_BUFFER_BINDING, v); }), out);
  const GLuint bindings = t.limits().max_vertex_attrib_bindings;
  for (GLuint i = 0; i <= bindings; ++i) {
    for (size_t k = 0; k < kVertexBindingPnameCount; ++k) {
      const GLenum p = kVertexBindingPnames[k].pname;
      const std::string at = std::string(kVertexBindingPnames[k].name) + ", " + std::to_string(i) + ")";
      compare_value(gl, t, "glGetIntegeri_v(" + at,
                    as_double<GLint>([&](GLint* v) { gl.glGetIntegeri_v(p, i, v); return true; }),
                    as_double<GLint>([&](GLint* v) { return t.get_integeri_v(p, i, v); }), out);
      compare_value(gl, t, "glGetInteger64i_v(" + at,
                    as_double<GLint64>([&](GLint64* v) { gl.glGetInteger64i_v(p, i, v); return true; }),
                    as_double<GLint64>([&](GLint64* v) { return t.get_integer64i_v(p, i, v); }), out);
      compare_value(gl, t, "glGetFloati_v(" + at,
                    as_double<GLfloat>([&](GLfloat* v) { gl.glGetFloati_v(p, i, v); return true; }),
                    as_double<GLfloat>([&](GLfloat* v) { return t.get_floati_v(p, i, v); }), out);
      compare_value(gl, t, "glGetDoublei_v(" + at,
                    as_double<GLdouble>([&](GLdouble* v) { gl.glGetDoublei_v(p, i, v); return true; }),
                    as_double<GLdouble>([&](GLdouble* v) { return t.get_doublei_v(p, i, v); }), out);
      compare_value(gl, t, "glGetBooleani_v(" + at,
                    as_double<GLboolean>([&](GLboolean* v) { gl.glGetBooleani_v(p, i, v); return true; }),
                    as_double<GLboolean>([&](GLboolean* v) { return t.get_booleani_v(p, i, v); }), out);
    }
  }
}

// One VAO by name through glGetVertexArrayiv/Indexediv/Indexed64iv (a name GL refuses:
// one query of each for the error).
void compare_named(const GlsDispatch& gl, const Context& t, GLuint vaobj, std::string& out) {
  const std::string name = std::to_string(vaobj);
  for (GLenum p : {GLenum(GL_ELEMENT_ARRAY_BUFFER_BINDING), GLenum(GL_VERTEX_ATTRIB_ARRAY_SIZE)})
    compare_value(gl, t, "glGetVertexArrayiv(" + name + ", " + name_of(p) + ")",
                  as_double<GLint>([&](GLint* v) { gl.glGetVertexArrayiv(vaobj, p, v); return true; }),
                  as_double<GLint>([&](GLint* v) { return t.get_vertex_arrayiv(vaobj, p, v); }), out);
  const GLuint attribs = t.limits().max_vertex_attribs;
  for (GLuint i = 0; i <= attribs; ++i) {
    std::vector<GLenum> pnames;
    for (size_t k = 0; k < kVertexAttribArrayPnameCount; ++k) pnames.push_back(kVertexAttribArrayPnames[k].pname);
    // Mesa checks no index for the binding pnames (it reads past its bindings): asked
    // for the bindings that exist.
    if (i < attribs)
      for (size_t k = 0; k < kVertexBindingPnameCount; ++k) pnames.push_back(kVertexBindingPnames[k].pname);
    for (GLenum p : pnames) {
      const std::string at = name + ", " + std::to_string(i) + ", " + name_of(p) + ")";
      compare_value(gl, t, "glGetVertexArrayIndexediv(" + at,
                    as_double<GLint>([&](GLint* v) { gl.glGetVertexArrayIndexediv(vaobj, i, p, v); return true; }),
                    as_double<GLint>([&](GLint* v) { return t.get_vertex_array_indexediv(vaobj, i, p, v); }), out);
    }
    for (GLenum p : {GLenum(GL_VERTEX_BINDING_OFFSET), GLenum(GL_VERTEX_BINDING_STRIDE)}) {
      const std::string at = name + ", " + std::to_string(i) + ", " + name_of(p) + ")";
      compare_value(
          gl, t, "glGetVertexArrayIndexed64iv(" + at,
          as_double<GLint64>([&](GLint64* v) { gl.glGetVertexArrayIndexed64iv(vaobj, i, p, v); return true; }),
          as_double<GLint64>([&](GLint64* v) { return t.get_vertex_array_indexed64iv(vaobj, i, p, v); }), out);
    }
  }
}

}  // namespace

std::string compare_vertex_arrays(const GlsDispatch& gl, const Context& t, const NamePools& pools) {
  std::string out;
  compare_bound(gl, t, out);
  std::vector<GLuint> names = {0};
  for (const auto& [key, list] : pools.at("vertex_array")) names.insert(names.end(), list.begin(), list.end());
  for (GLuint name : names) compare_named(gl, t, name, out);
  // Last: Mesa's glIsVertexArray caches the object it looks up, which the DSA lookups
  // then take without their "ever bound" check (the tracker mirrors it).
  for (GLuint name : names) {
    GLboolean mine = GL_FALSE;
    t.is_vertex_array(name, &mine);
    if (gl.glIsVertexArray(name) != mine)
      out += "glIsVertexArray(" + std::to_string(name) + "): mesa " + std::to_string(!mine) + "\n";
  }
  return out;
}

void reset_default_vertex_array(const GlsDispatch* d) {
  // Every attribute and binding emitted (from a state unlike any).
  VertexArrayObject unlike;
  for (VertexAttribArray& a : unlike.attribs) {
    a.enabled = true;
    a.stride = -1;
  }
  for (VertexBufferBinding& b : unlike.bindings) b.buffer = ~0u;
  for (VertexAttribArray& a : unlike.legacy) {  // the legacy arrays too (emit_legacy_arrays)
    a.enabled = true;
    a.stride = -1;
  }
  unlike.element_array_buffer = ~0u;
  emit_vertex_array(unlike, VertexArrayObject{}, d);
}

bool remake_pool_vertex_arrays(const GlsDispatch* table, NamePools& pools, std::string& error) {
  std::vector<GLuint>& list = pools.at("vertex_array").begin()->second;
  table->glDeleteVertexArrays(GLsizei(list.size()), list.data());
  std::vector<GLuint> fresh(list.size());
  table->glGenVertexArrays(GLsizei(fresh.size()), fresh.data());
  for (GLuint name : fresh)
    if (name == 0) {
      error = "glGenVertexArrays made no names";
      return false;
    }
  list = fresh;
  return true;
}

}  // namespace gls::state::test
