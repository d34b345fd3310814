// The program queries of record version 3 (glstream/program_interface.h), answered from
// the send SPU's program cache as program_cache.cpp answers the others: attached
// shaders, uniform block parameters (the binding followed through glUniformBlockBinding),
// uniform indices and names, fragment data locations and indices, transform feedback
// varyings. What GL would refuse, and names the fetched lists cannot decide, go to GL.
#include <algorithm>
#include <cstring>
#include <optional>
#include <string_view>

#include "program_cache_detail.h"

namespace gls::send::program_cache_detail {
namespace {

// Mesa checks maxCount before the program; a NULL array is GL's (it would write there).
// The record's list holds the server's names (which differ where the server made objects
// of its own): the answer is the application's own list, in attach order, when it has as
// many shaders as GL lists (program_stages.h follows every attach and detach).
void GLAPIENTRY GetAttachedShaders(GLuint program, GLsizei max_count, GLsizei* count, GLuint* shaders) {
  const wire::ProgramInterface* p = max_count >= 0 && shaders ? interface_of(program) : nullptr;
  ProgramCache* c = p ? cache() : nullptr;
  const std::vector<GLuint>* mine = c ? c->stages().attached_shaders(program) : nullptr;
  if (!mine || mine->size() != p->attached_shaders.size())
    return server.glGetAttachedShaders(program, max_count, count, shaders);
  const size_t n = std::min(size_t(max_count), mine->size());
  std::copy_n(mine->begin(), n, shaders);
  if (count) *count = GLsizei(n);
  local_answers++;
}

// glGetActiveUniformBlockiv: a block index out of range, a pname not fetched and a NULL
// params are GL's.
void GLAPIENTRY GetActiveUniformBlockiv(GLuint program, GLuint block, GLenum pname, GLint* params) {
  const wire::ProgramInterface* p = params ? blocks_of(program) : nullptr;
  if (p && block < p->block_uniform_indices.size()) {
    if (pname == GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES && p->block_value(block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS)) {
      const std::vector<uint32_t>& indices = p->block_uniform_indices[block];
      std::copy(indices.begin(), indices.end(), params);
      local_answers++;
      return;
    }
    if (const int32_t* v = p->block_value(block, pname)) {
      *params = *v;
      local_answers++;
      return;
    }
  }
  server.glGetActiveUniformBlockiv(program, block, pname, params);
}

// The binding is the one block state the application sets after the link: followed here
// where GL accepts it (Mesa: the block index, then the binding against
// GL_MAX_UNIFORM_BUFFER_BINDINGS), so that the next query needs no fetch.
void GLAPIENTRY UniformBlockBinding(GLuint program, GLuint block, GLuint binding) {
  server.glUniformBlockBinding(program, block, binding);
  ProgramCache* c = cache();
  wire::ProgramInterface* p = c ? c->fetched_interface(program) : nullptr;
  if (!p || !p->linked || block >= p->uniform_blocks.size() || binding >= p->max_uniform_buffer_bindings) return;
  if (int32_t* v = p->block_value(block, GL_UNIFORM_BLOCK_BINDING)) *v = int32_t(binding);
}

// glGetUniformIndices: each name a uniform's exact name or one GL cannot find; any other
// name (an array's base, an element) sends the whole call to GL.
std::optional<GLuint> uniform_index(const wire::ProgramInterface& p, const GLchar* name) {
  if (!name) return std::nullopt;
  const std::string_view n(name);
  for (size_t i = 0; i < p.uniforms.size(); ++i)
    if (p.uniforms[i].name == n) return GLuint(i);
  if (absent_identifier(p.uniforms, n)) return GL_INVALID_INDEX;
  return std::nullopt;
}
void GLAPIENTRY GetUniformIndices(GLuint program, GLsizei count, const GLchar* const* names, GLuint* indices) {
  const wire::ProgramInterface* p = count > 0 && names && indices ? blocks_of(program) : nullptr;
  std::vector<GLuint> found;
  for (GLsizei i = 0; p && i < count; ++i) {
    std::optional<GLuint> index = uniform_index(*p, names[i]);
    if (!index) break;
    found.push_back(*index);
  }
  if (!p || found.size() != size_t(count)) return server.glGetUniformIndices(program, count, names, indices);
  std::copy(found.begin(), found.end(), indices);
  local_answers++;
}

void GLAPIENTRY GetActiveUniformName(GLuint program, GLuint index, GLsizei buf_size, GLsizei* length, GLchar* name) {
  const wire::ProgramInterface* p = blocks_of(program);
  if (!active_variable(p ? &p->uniforms : nullptr, index, buf_size, length, nullptr, nullptr, name))
    server.glGetActiveUniformName(program, index, buf_size, length, name);
}

// glGetFragDataLocation: the outputs' locations as the uniforms' (an element of a listed
// array counts from its location); glGetFragDataIndex: a listed name's, or -1 where GL
// finds no output. Other names are GL's.
const wire::ProgramInterface* outputs_of(GLuint program, const GLchar* name) {
  const wire::ProgramInterface* p = name ? linked_interface_of(program) : nullptr;
  return p && p->has_resources ? p : nullptr;
}
GLint GLAPIENTRY GetFragDataLocation(GLuint program, const GLchar* name) {
  const wire::ProgramInterface* p = outputs_of(program, name);
  const std::optional<GLint> l = p ? variable_location(p->outputs, name) : std::nullopt;
  if (!l) return server.glGetFragDataLocation(program, name);
  local_answers++;
  return *l;
}
GLint GLAPIENTRY GetFragDataIndex(GLuint program, const GLchar* name) {
  if (const wire::ProgramInterface* p = outputs_of(program, name)) {
    const std::string_view n(name);
    for (size_t i = 0; i < p->outputs.size(); ++i)
      if (p->outputs[i].name == n) {
        local_answers++;
        return p->output_indices[i];
      }
    if (absent_identifier(p->outputs, n)) {
      local_answers++;
      return -1;
    }
  }
  return server.glGetFragDataIndex(program, name);
}

void GLAPIENTRY GetTransformFeedbackVarying(GLuint program, GLuint index, GLsizei buf_size, GLsizei* length,
                                            GLsizei* size, GLenum* type, GLchar* name) {
  const wire::ProgramInterface* p = linked_interface_of(program);
  const std::vector<wire::ProgramVariable>* varyings = p && p->has_resources ? &p->feedback_varyings : nullptr;
  if (!active_variable(varyings, index, buf_size, length, size, type, name))
    server.glGetTransformFeedbackVarying(program, index, buf_size, length, size, type, name);
}

}  // namespace

void install_resource_queries(GlsDispatch* self) {
  self->glGetAttachedShaders = GetAttachedShaders;
  self->glGetActiveUniformBlockiv = GetActiveUniformBlockiv;
  self->glUniformBlockBinding = UniformBlockBinding;
  self->glGetUniformIndices = GetUniformIndices;
  self->glGetActiveUniformName = GetActiveUniformName;
  self->glGetFragDataLocation = GetFragDataLocation;
  self->glGetFragDataIndex = GetFragDataIndex;
  self->glGetTransformFeedbackVarying = GetTransformFeedbackVarying;
}

}  // namespace gls::send::program_cache_detail
