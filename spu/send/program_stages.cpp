#include "program_stages.h"

#include <algorithm>

namespace gls::send {

uint32_t ProgramStages::stage_bit(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER: return GL_VERTEX_SHADER_BIT;
    case GL_TESS_CONTROL_SHADER: return GL_TESS_CONTROL_SHADER_BIT;
    case GL_TESS_EVALUATION_SHADER: return GL_TESS_EVALUATION_SHADER_BIT;
    case GL_GEOMETRY_SHADER: return GL_GEOMETRY_SHADER_BIT;
    case GL_FRAGMENT_SHADER: return GL_FRAGMENT_SHADER_BIT;
    case GL_COMPUTE_SHADER: return GL_COMPUTE_SHADER_BIT;
    default: return 0;
  }
}

// Programs and shaders share one namespace: a name made anew is only what it is now.
void ProgramStages::shader_created(GLuint shader, GLenum type) {
  if (!shader) return;
  programs_.erase(shader);
  shader_types_[shader] = type;
}
void ProgramStages::program_created(GLuint program) {
  if (!program) return;
  shader_types_.erase(program);
  programs_[program] = Program{};
}

// GL refuses a shader attached twice or detached while not attached: the set is the same
// either way. A name that is not one of this context's shaders makes the stages unknown.
void ProgramStages::attached(GLuint program, GLuint shader) {
  auto p = programs_.find(program);
  if (p == programs_.end()) return;
  if (shader_types_.count(shader) && stage_bit(shader_types_[shader])) {
    if (p->second.shaders.insert(shader).second) p->second.attach_order.push_back(shader);
  } else {
    p->second.known = false;
  }
}
void ProgramStages::detached(GLuint program, GLuint shader) {
  auto p = programs_.find(program);
  if (p == programs_.end() || !p->second.shaders.erase(shader)) return;
  std::vector<GLuint>& order = p->second.attach_order;
  order.erase(std::find(order.begin(), order.end(), shader));  // Mesa keeps the others' order
}

void ProgramStages::linking(GLuint program) {
  auto p = programs_.find(program);
  if (p == programs_.end()) return;
  uint32_t stages = 0;
  for (GLuint s : p->second.shaders) stages |= stage_bit(shader_types_[s]);
  p->second.linked = p->second.known ? stages : 0;
}
void ProgramStages::linked_as(GLuint program, uint32_t stages) {
  if (!program) return;
  shader_types_.erase(program);
  programs_[program].linked = stages;
}
void ProgramStages::program_deleted(GLuint program) { programs_.erase(program); }

const std::vector<GLuint>* ProgramStages::attached_shaders(GLuint program) const {
  auto p = programs_.find(program);
  return p == programs_.end() || !p->second.known ? nullptr : &p->second.attach_order;
}

uint32_t ProgramStages::linked(GLuint program) const {
  auto p = programs_.find(program);
  return p == programs_.end() ? 0 : p->second.linked;
}

}  // namespace gls::send
