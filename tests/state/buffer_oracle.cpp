// Buffer objects in the state oracles: every covered glGetBufferParameter pname of the
// pool buffers and of every buffer binding, compared between Mesa and the tracker.
#include <string>
#include <vector>

#include "state_oracle.h"

namespace gls::state::test {
namespace {
#include "glstream/state/random_calls.inc"

// The random calls that touch buffer objects and their bindings.
void (*const kBufferCalls[])(RandomArgs&, const GlsDispatch*) = {
    random_glBindBuffer,      random_glBindBufferBase,      random_glBindBufferRange,   random_glDeleteBuffers,
    random_glBufferData,      random_glNamedBufferData,     random_glBufferStorage,     random_glNamedBufferStorage,
    random_glMapBuffer,       random_glMapNamedBuffer,      random_glMapBufferRange,    random_glMapNamedBufferRange,
    random_glUnmapBuffer,     random_glUnmapNamedBuffer,    random_glBindTransformFeedback};

// The targets the queries are asked for: those the tracker follows (the element array
// buffer: the bound vertex array's), and one that is none (GL_INVALID_ENUM).
const GLenum kQueryTargets[] = {
    GL_ELEMENT_ARRAY_BUFFER,
    GL_ARRAY_BUFFER,         GL_COPY_READ_BUFFER,    GL_COPY_WRITE_BUFFER,         GL_DISPATCH_INDIRECT_BUFFER,
    GL_DRAW_INDIRECT_BUFFER, GL_PIXEL_PACK_BUFFER,   GL_PIXEL_UNPACK_BUFFER,       GL_QUERY_BUFFER,
    GL_SHADER_STORAGE_BUFFER, GL_TEXTURE_BUFFER,     GL_TRANSFORM_FEEDBACK_BUFFER, GL_UNIFORM_BUFFER,
    GL_ATOMIC_COUNTER_BUFFER, GL_PARAMETER_BUFFER,   GL_TEXTURE_2D};

// One pname through the iv and i64v getters of one object (by target or by name):
// values, whether each side wrote, and the error. `*forwarded`: the tracker left it to GL.
// True if Mesa refused the query (an error).
template <typename Real, typename Mine>
bool compare_buffer_pname(const GlsDispatch& gl, const Context& t, const std::string& what, GLenum pname,
                          const char* pname_name, Real real, Mine mine, std::string& out, bool* forwarded) {
  bool refused = false;
  for (int form = 0; form < 2 && out.size() < 2000; ++form) {
    GLint64 r = 0x7f7f7f7f7f7fLL, m = 0x7f7f7f7f7f7fLL;
    GLint ri = 0x7f7f7f7f, mi = 0x7f7f7f7f;
    const bool answered = form == 0 ? mine(&mi) : mine(&m);
    if (form == 0) real(&ri);
    else real(&r);
    const GLenum real_error = gl.glGetError(), mine_error = t.get_error();
    refused = refused || real_error != GL_NO_ERROR;
    const std::string at = what + (form == 0 ? "iv(" : "i64v(") + pname_name + ")";
    if (!answered) {
      *forwarded = true;  // an opaque object: GL's own answer
      continue;
    }
    if (form == 0 ? ri != mi : r != m)
      out += at + ": mesa " + std::to_string(form == 0 ? ri : r) + " tracker " + std::to_string(form == 0 ? mi : m) +
             "\n";
    if (real_error != mine_error)
      out += at + ": mesa raised " + std::to_string(real_error) + ", tracker " + std::to_string(mine_error) + "\n";
  }
  return refused;
}

}  // namespace

std::string compare_buffer_objects(const GlsDispatch& gl, const Context& t, const NamePools& pools,
                                   BufferComparison* stats) {
  std::string out;
  std::vector<GLuint> names = {0};
  for (const auto& [key, list] : pools.at("buffer")) names.insert(names.end(), list.begin(), list.end());
  for (GLuint name : names) {
    GLboolean mine = GL_FALSE;
    if (!t.is_buffer(name, &mine)) {
      out += "glIsBuffer(" + std::to_string(name) + "): tracker does not answer\n";
      continue;
    }
    const GLboolean real = gl.glIsBuffer(name);
    if (real != mine) out += "glIsBuffer(" + std::to_string(name) + "): mesa " + std::to_string(real) + "\n";
    // A name that is no buffer: one pname, for the error.
    const size_t pnames = mine ? kBufferParameterPnameCount : 1;
    for (size_t k = 0; k < pnames; ++k) {
      const BufferParameterPname& p = kBufferParameterPnames[k];
      bool forwarded = false;
      compare_buffer_pname(
          gl, t, "glGetNamedBufferParameter" + std::string("[") + std::to_string(name) + "]", p.pname, p.name,
          [&](auto* v) {
            if constexpr (sizeof *v == 4) gl.glGetNamedBufferParameteriv(name, p.pname, v);
            else gl.glGetNamedBufferParameteri64v(name, p.pname, v);
          },
          [&](auto* v) {
            if constexpr (sizeof *v == 4) return t.get_named_buffer_parameteriv(name, p.pname, v);
            else return t.get_named_buffer_parameteri64v(name, p.pname, v);
          },
          out, &forwarded);
      if (stats) ++(forwarded ? stats->forwarded : stats->compared);
    }
  }
  for (GLenum target : kQueryTargets) {
    // Every pname while a buffer is bound; after an error (none bound, a bad target)
    // the first pname only.
    for (size_t k = 0; k < kBufferParameterPnameCount; ++k) {
      const BufferParameterPname& p = kBufferParameterPnames[k];
      bool forwarded = false;
      const bool refused = compare_buffer_pname(
          gl, t, "glGetBufferParameter[" + std::to_string(target) + "]", p.pname, p.name,
          [&](auto* v) {
            if constexpr (sizeof *v == 4) gl.glGetBufferParameteriv(target, p.pname, v);
            else gl.glGetBufferParameteri64v(target, p.pname, v);
          },
          [&](auto* v) {
            if constexpr (sizeof *v == 4) return t.get_buffer_parameteriv(target, p.pname, v);
            else return t.get_buffer_parameteri64v(target, p.pname, v);
          },
          out, &forwarded);
      if (stats) ++(forwarded ? stats->forwarded : stats->compared);
      if (refused) break;
    }
  }
  return out;
}

void random_buffer_call(RandomArgs& r, const GlsDispatch* table) {
  kBufferCalls[r.below(int(sizeof kBufferCalls / sizeof kBufferCalls[0]))](r, table);
}

void reset_buffer_objects(const GlsDispatch* table, const NamePools& pools) {
  for (const auto& [key, names] : pools.at("buffer")) table->glDeleteBuffers(GLsizei(names.size()), names.data());
}

}  // namespace gls::state::test
