// Display lists in the random oracles (mixed in by random_call): glNewList around the
// other random calls (GL_COMPILE and GL_COMPILE_AND_EXECUTE, and the errors: list 0, a
// bad mode, a nested glNewList, glEndList outside a list), glCallList and glCallLists of
// the pool lists (nested ones included: a list may call lists, itself too, up to Mesa's
// nesting limit), unknown and deleted names, every glCallLists type, glDeleteLists and
// glGenLists; glIsList compared after each sequence.
#include <vector>

#include "state_oracle.h"

namespace gls::state::test {

namespace {

// While list N compiles, calls name only lists below N: a list calling itself (or one
// that calls it back) k times executes k^64 lists at Mesa's nesting limit, here as there.
GLuint random_list_name(RandomArgs& r) {
  const int roll = r.below(20);
  if (roll == 0) return 0;
  const GLuint never_compiled = kPoolLists + 1 + GLuint(r.below(3));
  if (roll == 1) return never_compiled;
  const Context* c = current_tracking().context;
  const GLuint compiled = c ? c->compiled_list() : 0;
  if (compiled == 1) return never_compiled;
  const GLuint below = compiled ? compiled - 1 : kPoolLists;
  return 1 + GLuint(r.below(int(below)));
}

}  // namespace

void random_list_call(RandomArgs& r, const GlsDispatch* table) {
  switch (r.below(12)) {
    case 0: case 1: case 2: {
      const GLuint name = r.below(30) == 0 ? 0 : 1 + GLuint(r.below(int(kPoolLists)));
      const GLenum mode = r.enum_of({GL_COMPILE, GL_COMPILE_AND_EXECUTE});
      r.log("glNewList", {r.show(name), r.show(mode)});
      table->glNewList(name, mode);
      return;
    }
    case 3: case 4:
      r.log("glEndList", {});
      table->glEndList();
      return;
    case 5: case 6: case 7: {
      const GLuint name = random_list_name(r);
      r.log("glCallList", {r.show(name)});
      table->glCallList(name);
      return;
    }
    case 8: case 9: {
      // Not while compiling: the names are relative to the list base at execution, so
      // they could name the list itself (see random_list_name).
      if (const Context* c = current_tracking().context; c && c->compiled_list()) return;
      // Names relative to the list base (the random glListBase reaches any value: most
      // bases then call nothing), in every type glCallLists takes, and a refused one.
      static const GLenum kTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                                      GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES};
      const GLenum type = r.below(12) == 0 ? (r.below(2) ? GL_DOUBLE : GLenum(r.below(0x10000)))
                                           : kTypes[r.below(int(std::size(kTypes)))];
      const GLsizei n = GLsizei(r.integer(-1, 4));
      uint8_t bytes[64] = {};
      for (int i = 0; i < (n > 0 ? n : 0); ++i) {
        const GLint name = GLint(random_list_name(r)) - (r.below(4) == 0 ? 1 : 0);
        switch (type) {
          case GL_BYTE: case GL_UNSIGNED_BYTE: bytes[i] = uint8_t(name); break;
          case GL_SHORT: case GL_UNSIGNED_SHORT: reinterpret_cast<GLushort*>(bytes)[i] = GLushort(name); break;
          case GL_FLOAT: reinterpret_cast<GLfloat*>(bytes)[i] = GLfloat(name) + GLfloat(r.real(0, 0.99)); break;
          case GL_2_BYTES: bytes[2 * i + 1] = uint8_t(name); break;
          case GL_3_BYTES: bytes[3 * i + 2] = uint8_t(name); break;
          case GL_4_BYTES: bytes[4 * i + 3] = uint8_t(name); break;
          default: reinterpret_cast<GLint*>(bytes)[i] = name; break;
        }
      }
      r.log("glCallLists", {r.show(n), r.show(type), r.show(GLuint(bytes[0])), r.show(GLuint(bytes[3]))});
      // NULL now and then (never while compiling, see above: Mesa's save_CallLists copies
      // the names at once and crashes on NULL).
      table->glCallLists(n, type, r.below(20) == 0 ? nullptr : bytes);
      return;
    }
    case 10:
      if (r.below(3) == 0) {
        // glGenLists: Mesa's names (above the largest it ever held, never reused), empty
        // lists for glIsList; a negative range GL_INVALID_VALUE, 0 nothing.
        const GLsizei range = GLsizei(r.integer(-1, 3));
        r.log("glGenLists", {r.show(range)});
        table->glGenLists(range);
        return;
      }
      [[fallthrough]];
    default: {
      const GLuint first = GLuint(r.below(int(kPoolLists) + 2));
      const GLsizei range = GLsizei(r.integer(-1, 3));
      r.log("glDeleteLists", {r.show(first), r.show(range)});
      table->glDeleteLists(first, range);
      return;
    }
  }
}

void delete_all_lists(const GlsDispatch* table, const Context& t) {
  table->glDeleteLists(1, kPoolLists);
  std::vector<GLuint> names;
  t.display_lists().for_each([&](GLuint name) { names.push_back(name); });
  for (GLuint name : names) table->glDeleteLists(name, 1);
}

std::string compare_lists(const GlsDispatch& gl, const Context& t) {
  std::vector<GLuint> names;
  for (GLuint name = 0; name <= kPoolLists + 3; ++name) names.push_back(name);
  t.display_lists().for_each([&](GLuint name) {
    names.push_back(name);
    names.push_back(name + 1);  // (a list Mesa made past the tracker's)
  });
  std::string out;
  for (GLuint name : names) {
    compare_answer<GLboolean>(gl, t, "glIsList(" + std::to_string(name) + ")", GLboolean(7),
                              [&](GLboolean* v) { *v = gl.glIsList(name); },
                              [&](GLboolean* v) { return t.is_list(name, v); }, out);
  }
  return out;
}

std::string end_list_compilation(const GlsDispatch& gl, Context& t, RandomArgs& r) {
  GLint compiling = 0;
  gl.glGetIntegerv(GL_LIST_INDEX, &compiling);
  if (!compiling) return "";
  r.log("glEndList", {});
  current_tracking() = {&t, &gl};
  tracking_table()->glEndList();
  current_tracking() = {};
  const GLenum real_error = gl.glGetError(), mine = t.get_error();
  if (real_error != mine)
    return "glGetError after the sequence's glEndList: mesa " + std::to_string(real_error) + ", tracker " +
           std::to_string(mine) + "\n";
  return "";
}

}  // namespace gls::state::test
