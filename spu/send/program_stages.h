// Which stages each program's last link linked, followed from this context's own calls
// (glCreateShader's type, glAttachShader, glDetachShader, glLinkProgram): Mesa links one
// stage for every stage with a shader attached (linker.cpp, link_shaders), and GL has no
// query that tells the stages without raising an error for the missing ones. The server
// is told them with glsGetProgramInterface and fetches those stages' glGetProgramiv pnames
// only. A program with a shader this context did not create attached, or made by
// glProgramBinary, has stages not known (0): its stage pnames go to GL.
#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "glstream/gl_api.h"

namespace gls::send {

class ProgramStages {
 public:
  void shader_created(GLuint shader, GLenum type);
  void program_created(GLuint program);  // no shader attached yet
  void attached(GLuint program, GLuint shader);
  void detached(GLuint program, GLuint shader);
  void linking(GLuint program);                      // glLinkProgram: the attached shaders' stages
  void linked_as(GLuint program, uint32_t stages);  // glCreateShaderProgramv, glProgramBinary (0)
  void program_deleted(GLuint program);
  uint32_t linked(GLuint program) const;  // GL_*_SHADER_BIT of the last link; 0: not known
  // The shaders attached now, in the order GL lists them (attach order), by the
  // application's names; nullptr when one was not this context's (then GL answers).
  const std::vector<GLuint>* attached_shaders(GLuint program) const;

  // GL_*_SHADER_BIT of a shader type, 0 for a type GL has no stage of.
  static uint32_t stage_bit(GLenum type);

 private:
  struct Program {
    std::set<GLuint> shaders;  // attached, every one's type known
    std::vector<GLuint> attach_order;  // the same, as GL lists them
    bool known = true;         // false once a shader of unknown type was attached
    uint32_t linked = 0;
  };
  std::map<GLuint, GLenum> shader_types_;  // kept after glDeleteShader: it may stay attached
  std::map<GLuint, Program> programs_;
};

}  // namespace gls::send
