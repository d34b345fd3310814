// What the program cache follows for ARB_shader_subroutine (subroutine_queries.cpp): which
// programs may give their subroutines explicit indices (then a subroutine's position in
// Mesa's list, which GL_COMPATIBLE_SUBROUTINES reports, need not be its index, and the
// selections are GL's to answer), and the context's selections: glUniformSubroutinesuiv's
// index for every subroutine uniform location of each stage of the program glUseProgram
// installed, Mesa's defaults after each glUseProgram (shaderapi.c,
// _mesa_program_init_subroutine_defaults: the first compatible subroutine).
#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "glstream/gl_api.h"

namespace gls::send {

struct SubroutineState {
  // Shaders whose source may name a subroutine's index (`layout(index = N)`) or is not
  // known (a binary, SPIR-V), and programs linked with one of them (or with a shader of
  // another context: its source is not known).
  std::set<GLuint> indexed_shaders;
  std::set<GLuint> indexed_programs;
  // The selections: exact while `known` (no program pipeline call, no glUseProgram while
  // transform feedback is active); `program` is glUseProgram's, `generation` the cache's
  // generation of it then (a link since leaves GL's answers to GL).
  bool known = true;
  bool pipeline_seen = false;  // glUseProgram(0) may then install a pipeline's programs
  bool feedback_active = false;
  GLuint program = 0;
  uint64_t generation = 0;
  std::map<GLenum, std::vector<GLuint>> chosen;  // per shader type, by location (made at the first ask)
};

}  // namespace gls::send
