// Program queries answered from a per-context cache of each program's interface
// (README.md "Local answers"; docs/decisions.md): at the first program query after a
// link, one glsGetProgramInterface round trip fetches what glGetProgramiv,
// glGetProgramInfoLog, glGet{Uniform,Attrib}Location, glGetActive{Uniform,Attrib},
// glGetUniformBlockIndex and glGetActiveUniformBlockName answer; the answers are the
// server's GL's until the program is linked, validated, given a parameter or deleted.
// Only what is exact is answered: calls GL would answer with an error, names the
// fetched lists cannot decide, unlinked programs' interfaces, and programs this context
// did not create go to the server.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/program_interface.h"
#include "program_stages.h"
#include "subroutine_state.h"

namespace gls::send {

// One application context's programs (used by the thread it is current on).
class ProgramCache {
 public:
  // Programs and shaders (one namespace in GL, one record: glsGetProgramInterface).
  void created(GLuint program);  // made by this context: its queries may be cached
  // A program linked, validated, given a parameter or a shader attached or detached; a
  // shader given a source, compiled or specialized: fetch anew.
  void changed(GLuint program);
  void deleted(GLuint program);  // its queries go to GL (it may live on while in use)
  // `program`'s interface, fetched through `server` at the first ask since it changed;
  // nullptr when GL must answer (not created here, not a program, or the fetch failed).
  const wire::ProgramInterface* find(GLuint program, const GlsDispatch& server);
  // The same for a shader.
  const wire::ProgramInterface* find_shader(GLuint shader, const GlsDispatch& server);
  // `program`'s interface if it was fetched already (never fetches): for setters whose
  // effect the cache follows (glUniformBlockBinding).
  wire::ProgramInterface* fetched_interface(GLuint program);
  // The stages each program's last link linked (told to the server at the fetch).
  ProgramStages& stages() { return stages_; }
  // Bumped whenever `program` is created or changed: 0 for a name not cached.
  uint64_t generation(GLuint program) const;
  // ARB_shader_subroutine's explicit indices and selections (subroutine_queries.cpp).
  SubroutineState& subroutines() { return subroutines_; }

 private:
  struct Entry {
    bool fetched = false;
    uint64_t generation = 0;
    std::optional<wire::ProgramInterface> interface;  // empty after a failed fetch
  };
  const wire::ProgramInterface* fetched(GLuint name, const GlsDispatch& server);
  std::map<GLuint, Entry> programs_;  // and shaders
  ProgramStages stages_;
  SubroutineState subroutines_;
  uint64_t generations_ = 0;
};

// The location glGetUniformLocation / glGetAttribLocation answers for `name`, derived
// from the active variables' names and locations (GL 4.6 §7.3.1), or nullopt where the
// list cannot decide it exactly (the server is asked then).
// Elements of an array count one location each (uniforms, outputs), or as many as their
// matrix columns (attributes: `in mat2 m[2]`'s m[1] is two past m[0]).
enum class ElementLocations { one, matrix_columns };
std::optional<GLint> variable_location(const std::vector<wire::ProgramVariable>& variables, std::string_view name,
                                       ElementLocations elements = ElementLocations::one);

// Wraps the program setters and queries of `self` (the SPU's table with local state
// answers installed): `cache` gives the calling thread's current context's cache, or
// nullptr where every program query must go to the server (no context, shared objects).
void install_program_cache(GlsDispatch* self, std::function<ProgramCache*()> cache);
uint64_t program_cache_local_answers();

}  // namespace gls::send
