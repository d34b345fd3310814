// The ARB_shader_subroutine queries answered from record version 4's subroutine and
// subroutine uniform tables (the ARB_program_interface_query interfaces
// GL_*_SUBROUTINE{,_UNIFORM}: names by index, GL_ARRAY_SIZE, GL_LOCATION and
// GL_COMPATIBLE_SUBROUTINES), as Mesa 22.3's shaderapi.c derives them from the same lists:
// glGetProgramStageiv, glGetSubroutineIndex, glGetSubroutineUniformLocation,
// glGetActiveSubroutineName, glGetActiveSubroutineUniformName and
// glGetActiveSubroutineUniformiv of a linked program's stage that its last link linked
// (program_stages.h), and the context's selections: glGetUniformSubroutineuiv after
// glUseProgram (Mesa's defaults: the first compatible subroutine) and
// glUniformSubroutinesuiv (followed with Mesa's validation, which stores each index up to
// the first refused one). GL's errors (a shader type GL refuses, a stage the program
// lacks, an index or location out of range, a pname GL refuses) go to GL, as do programs
// whose subroutines may have explicit indices (Mesa lists a subroutine's position in
// GL_COMPATIBLE_SUBROUTINES, its index elsewhere), subroutine uniforms at explicit
// locations with gaps (Mesa leaves the gaps' selections as they were), and the selections
// after program pipeline calls (subroutine_state.h).
#include <algorithm>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "program_cache_detail.h"

namespace gls::send::program_cache_detail {
namespace {

using Interface = wire::ProgramInterface::Interface;
GlsDispatch below{};  // the program cache's table under this layer

GLenum subroutine_interface(GLenum shader_type) {
  switch (shader_type) {
    case GL_VERTEX_SHADER: return GL_VERTEX_SUBROUTINE;
    case GL_TESS_CONTROL_SHADER: return GL_TESS_CONTROL_SUBROUTINE;
    case GL_TESS_EVALUATION_SHADER: return GL_TESS_EVALUATION_SUBROUTINE;
    case GL_GEOMETRY_SHADER: return GL_GEOMETRY_SUBROUTINE;
    case GL_FRAGMENT_SHADER: return GL_FRAGMENT_SUBROUTINE;
    case GL_COMPUTE_SHADER: return GL_COMPUTE_SUBROUTINE;
    default: return 0;
  }
}
GLenum uniform_interface(GLenum shader_type) {
  switch (shader_type) {
    case GL_VERTEX_SHADER: return GL_VERTEX_SUBROUTINE_UNIFORM;
    case GL_TESS_CONTROL_SHADER: return GL_TESS_CONTROL_SUBROUTINE_UNIFORM;
    case GL_TESS_EVALUATION_SHADER: return GL_TESS_EVALUATION_SUBROUTINE_UNIFORM;
    case GL_GEOMETRY_SHADER: return GL_GEOMETRY_SUBROUTINE_UNIFORM;
    case GL_FRAGMENT_SHADER: return GL_FRAGMENT_SUBROUTINE_UNIFORM;
    case GL_COMPUTE_SHADER: return GL_COMPUTE_SUBROUTINE_UNIFORM;
    default: return 0;
  }
}

// One subroutine uniform as Mesa's remap table holds it.
struct Uniform {
  GLint location = 0, size = 1;            // GL_LOCATION; GL_ARRAY_SIZE (1 for a non-array)
  const std::vector<int32_t>* compatible;  // GL_COMPATIBLE_SUBROUTINES: positions in Mesa's list
};
// A stage's tables, where they decide Mesa's answers: the stage was linked, the
// subroutines' indices are their positions (no explicit indices: every index below the
// count names one), and the uniforms' locations cover 0..locations-1 without a gap.
struct Stage {
  const Interface* subroutines = nullptr;
  const Interface* uniforms = nullptr;
  std::vector<Uniform> by_location;  // ascending
  GLint locations = 0;               // GL_ACTIVE_SUBROUTINE_UNIFORM_LOCATIONS
};

const std::vector<int32_t>* property(const Interface& t, size_t resource, GLenum property) {
  const auto column = std::find(t.properties.begin(), t.properties.end(), property);
  if (column == t.properties.end()) return nullptr;
  const auto& values = t.resources[resource].values;
  const size_t k = size_t(column - t.properties.begin());
  return k < values.size() ? &values[k] : nullptr;
}

std::optional<Stage> stage_of(GLuint program, GLenum shader_type) {
  const uint32_t bit = ProgramStages::stage_bit(shader_type);
  const wire::ProgramInterface* p = bit ? linked_interface_of(program) : nullptr;
  ProgramCache* c = cache();
  if (!p || !c || !(p->linked_stages & bit) || c->subroutines().indexed_programs.count(program)) return std::nullopt;
  Stage s;
  s.subroutines = resource_table(program, subroutine_interface(shader_type));
  s.uniforms = resource_table(program, uniform_interface(shader_type));
  if (!s.subroutines || !s.uniforms) return std::nullopt;
  for (const wire::ProgramInterface::Resource& r : s.subroutines->resources)
    if (r.name.empty()) return std::nullopt;  // an index the server found nothing at
  std::vector<bool> taken;
  for (size_t i = 0; i < s.uniforms->resources.size(); ++i) {
    const std::vector<int32_t>* location = property(*s.uniforms, i, GL_LOCATION);
    const std::vector<int32_t>* size = property(*s.uniforms, i, GL_ARRAY_SIZE);
    const std::vector<int32_t>* compatible = property(*s.uniforms, i, GL_COMPATIBLE_SUBROUTINES);
    if (!location || !size || !compatible || location->size() != 1 || size->size() != 1 || (*location)[0] < 0 ||
        (*size)[0] < 1 || int64_t((*location)[0]) + (*size)[0] > 4096 || s.uniforms->resources[i].name.empty())
      return std::nullopt;
    for (int32_t k : *compatible)
      if (k < 0 || size_t(k) >= s.subroutines->resources.size()) return std::nullopt;
    const Uniform u{(*location)[0], (*size)[0], compatible};
    if (taken.size() < size_t(u.location + u.size)) taken.resize(size_t(u.location + u.size), false);
    for (GLint l = u.location; l < u.location + u.size; ++l) {
      if (taken[size_t(l)]) return std::nullopt;
      taken[size_t(l)] = true;
    }
    s.by_location.push_back(u);
  }
  if (std::find(taken.begin(), taken.end(), false) != taken.end()) return std::nullopt;  // a gap
  std::sort(s.by_location.begin(), s.by_location.end(),
            [](const Uniform& a, const Uniform& b) { return a.location < b.location; });
  s.locations = GLint(taken.size());
  return s;
}

// The longest name and its NUL (Mesa: the name's length + 1, and "[0]" of an array, which
// glGetProgramResourceName's name has); 0 where there is none.
GLint longest_name(const Interface& t) {
  GLint most = 0;
  for (const wire::ProgramInterface::Resource& r : t.resources) most = std::max(most, GLint(r.name.size()) + 1);
  return most;
}

void GLAPIENTRY GetProgramStageiv(GLuint program, GLenum shader_type, GLenum pname, GLint* values) {
  const std::optional<Stage> s = values ? stage_of(program, shader_type) : std::nullopt;
  std::optional<GLint> v;
  if (s) switch (pname) {
      case GL_ACTIVE_SUBROUTINES: v = GLint(s->subroutines->resources.size()); break;
      case GL_ACTIVE_SUBROUTINE_UNIFORMS: v = GLint(s->uniforms->resources.size()); break;
      case GL_ACTIVE_SUBROUTINE_UNIFORM_LOCATIONS: v = s->locations; break;
      case GL_ACTIVE_SUBROUTINE_MAX_LENGTH: v = longest_name(*s->subroutines); break;
      case GL_ACTIVE_SUBROUTINE_UNIFORM_MAX_LENGTH: v = longest_name(*s->uniforms); break;
      default: break;
    }
  if (!v) return server.glGetProgramStageiv(program, shader_type, pname, values);
  *values = *v;
  local_answers++;
}

GLuint GLAPIENTRY GetSubroutineIndex(GLuint program, GLenum shader_type, const GLchar* name) {
  const std::optional<Stage> s = name ? stage_of(program, shader_type) : std::nullopt;
  const std::optional<GLuint> index = s ? resource_index_of(s->subroutines, name) : std::nullopt;
  if (!index) return server.glGetSubroutineIndex(program, shader_type, name);
  local_answers++;
  return *index;
}
GLint GLAPIENTRY GetSubroutineUniformLocation(GLuint program, GLenum shader_type, const GLchar* name) {
  const std::optional<Stage> s = name ? stage_of(program, shader_type) : std::nullopt;
  const std::optional<GLint> location = s ? resource_location_of(s->uniforms, name, GL_LOCATION) : std::nullopt;
  if (!location) return server.glGetSubroutineUniformLocation(program, shader_type, name);
  local_answers++;
  return *location;
}

// As glGetProgramResourceName (Mesa calls _mesa_get_program_resource_name for both).
void GLAPIENTRY GetActiveSubroutineName(GLuint program, GLenum shader_type, GLuint index, GLsizei buf_size,
                                        GLsizei* length, GLchar* name) {
  const std::optional<Stage> s = name && buf_size > 0 ? stage_of(program, shader_type) : std::nullopt;
  if (!resource_name(s ? s->subroutines : nullptr, index, buf_size, length, name))
    server.glGetActiveSubroutineName(program, shader_type, index, buf_size, length, name);
}
void GLAPIENTRY GetActiveSubroutineUniformName(GLuint program, GLenum shader_type, GLuint index, GLsizei buf_size,
                                               GLsizei* length, GLchar* name) {
  const std::optional<Stage> s = name && buf_size > 0 ? stage_of(program, shader_type) : std::nullopt;
  if (!resource_name(s ? s->uniforms : nullptr, index, buf_size, length, name))
    server.glGetActiveSubroutineUniformName(program, shader_type, index, buf_size, length, name);
}

void GLAPIENTRY GetActiveSubroutineUniformiv(GLuint program, GLenum shader_type, GLuint index, GLenum pname,
                                             GLint* values) {
  const std::optional<Stage> s = values ? stage_of(program, shader_type) : std::nullopt;
  std::optional<std::vector<int32_t>> v;
  if (s && index < s->uniforms->resources.size()) switch (pname) {
      case GL_NUM_COMPATIBLE_SUBROUTINES:
        v = {GLint(property(*s->uniforms, index, GL_COMPATIBLE_SUBROUTINES)->size())};
        break;
      case GL_COMPATIBLE_SUBROUTINES: v = *property(*s->uniforms, index, GL_COMPATIBLE_SUBROUTINES); break;
      case GL_UNIFORM_SIZE: v = *property(*s->uniforms, index, GL_ARRAY_SIZE); break;
      case GL_UNIFORM_NAME_LENGTH: v = {GLint(s->uniforms->resources[index].name.size()) + 1}; break;
      default: break;
    }
  if (!v) return server.glGetActiveSubroutineUniformiv(program, shader_type, index, pname, values);
  std::copy(v->begin(), v->end(), values);
  local_answers++;
}

// --- the selections (context state) ---
// The selections of `shader_type`'s stage of the program glUseProgram installed, made
// from Mesa's defaults at the first ask; nullptr where GL must answer.
std::vector<GLuint>* selections(GLenum shader_type, std::optional<Stage>* stage = nullptr) {
  ProgramCache* c = cache();
  if (!c) return nullptr;
  SubroutineState& st = c->subroutines();
  if (!st.known || !st.program || c->generation(st.program) != st.generation) return nullptr;
  std::optional<Stage> s = stage_of(st.program, shader_type);
  if (!s) return nullptr;
  auto [it, made] = st.chosen.try_emplace(shader_type);
  if (made)
    for (const Uniform& u : s->by_location)
      for (GLint l = 0; l < u.size; ++l) {
        if (it->second.size() < size_t(u.location + l + 1)) it->second.resize(size_t(u.location + l + 1), 0);
        it->second[size_t(u.location + l)] = u.compatible->empty() ? 0 : GLuint((*u.compatible)[0]);
      }
  if (stage) *stage = std::move(s);
  return &it->second;
}

void GLAPIENTRY GetUniformSubroutineuiv(GLenum shader_type, GLint location, GLuint* params) {
  std::vector<GLuint>* chosen = params && location >= 0 ? selections(shader_type) : nullptr;
  if (!chosen || size_t(location) >= chosen->size())
    return server.glGetUniformSubroutineuiv(shader_type, location, params);
  *params = (*chosen)[size_t(location)];
  local_answers++;
}

// Mesa's validation: `count` must be the stage's locations; then location by location an
// index past the last subroutine (GL_INVALID_VALUE) or one whose subroutine is not
// compatible with the uniform (GL_INVALID_OPERATION) stops the call, the indices before
// it stored.
void GLAPIENTRY UniformSubroutinesuiv(GLenum shader_type, GLsizei count, const GLuint* indices) {
  below.glUniformSubroutinesuiv(shader_type, count, indices);
  ProgramCache* c = cache();
  std::optional<Stage> s;
  std::vector<GLuint>* chosen = c ? selections(shader_type, &s) : nullptr;
  if (!chosen) return;
  if (count != GLsizei(chosen->size())) return;  // GL_INVALID_VALUE, nothing stored
  if (!indices || chosen->empty()) {
    c->subroutines().known = false;  // what Mesa does then is GL's to say
    return;
  }
  const size_t functions = s->subroutines->resources.size();
  for (const Uniform& u : s->by_location)
    for (GLint l = u.location; l < u.location + u.size; ++l) {
      const GLuint index = indices[l];
      if (index >= functions ||
          std::find(u.compatible->begin(), u.compatible->end(), int32_t(index)) == u.compatible->end())
        return;
      (*chosen)[size_t(l)] = index;
    }
}

// glUseProgram installs a program's stages with Mesa's default selections (even the same
// program again); a failed one (unlinked, transform feedback active) is seen at the ask:
// the program is not linked then, or the selections are not known.
void GLAPIENTRY UseProgram(GLuint program) {
  below.glUseProgram(program);
  ProgramCache* c = cache();
  if (!c) return;
  SubroutineState& st = c->subroutines();
  st.chosen.clear();
  st.program = program;
  st.generation = c->generation(program);
  st.known = !st.feedback_active && (program != 0 || !st.pipeline_seen);
}
// Program pipelines install programs (and Mesa gives each its defaults) where the cache
// does not follow them: the selections are GL's until the next glUseProgram.
void pipeline_call() {
  if (ProgramCache* c = cache()) {
    c->subroutines().pipeline_seen = true;
    c->subroutines().known = false;
  }
}
void GLAPIENTRY BindProgramPipeline(GLuint pipeline) {
  below.glBindProgramPipeline(pipeline);
  pipeline_call();
}
void GLAPIENTRY UseProgramStages(GLuint pipeline, GLbitfield stages, GLuint program) {
  below.glUseProgramStages(pipeline, stages, program);
  pipeline_call();
}
void GLAPIENTRY UseShaderProgramEXT(GLenum type, GLuint program) {
  below.glUseShaderProgramEXT(type, program);
  pipeline_call();
}
void GLAPIENTRY ActiveProgramEXT(GLuint program) {
  below.glActiveProgramEXT(program);
  pipeline_call();
}
// glUseProgram fails while transform feedback is active (and not paused: followed as active).
void GLAPIENTRY BeginTransformFeedback(GLenum mode) {
  below.glBeginTransformFeedback(mode);
  if (ProgramCache* c = cache()) c->subroutines().feedback_active = true;
}
void GLAPIENTRY EndTransformFeedback() {
  below.glEndTransformFeedback();
  if (ProgramCache* c = cache()) c->subroutines().feedback_active = false;
}

// --- explicit subroutine indices: seen in the sources given ---
bool may_index_subroutines(GLsizei count, const GLchar* const* strings, const GLint* lengths) {
  static const std::regex kIndexQualifier(R"(layout\s*\([^)]*\bindex\b)");
  std::string text;
  for (GLsizei i = 0; strings && i < count; ++i)
    if (strings[i]) text.append(strings[i], lengths && lengths[i] >= 0 ? size_t(lengths[i]) : std::char_traits<char>::length(strings[i]));
  return !strings || (text.find("subroutine") != text.npos && std::regex_search(text, kIndexQualifier));
}
void source_given(GLuint shader, bool indexed) {
  if (ProgramCache* c = cache()) {
    if (indexed) c->subroutines().indexed_shaders.insert(shader);
    else c->subroutines().indexed_shaders.erase(shader);
  }
}
void GLAPIENTRY ShaderSource(GLuint s, GLsizei n, const GLchar* const* t, const GLint* l) {
  below.glShaderSource(s, n, t, l);
  if (n >= 0) source_given(s, may_index_subroutines(n, t, l));  // (a negative count: GL refuses it)
}
void GLAPIENTRY ShaderSourceARB(GLhandleARB s, GLsizei n, const GLcharARB** t, const GLint* l) {
  below.glShaderSourceARB(s, n, t, l);
  if (n >= 0) source_given(s, may_index_subroutines(n, t, l));
}
void GLAPIENTRY SpecializeShader(GLuint s, const GLchar* e, GLuint n, const GLuint* i, const GLuint* v) {
  below.glSpecializeShader(s, e, n, i, v);
  source_given(s, true);
}
void GLAPIENTRY SpecializeShaderARB(GLuint s, const GLchar* e, GLuint n, const GLuint* i, const GLuint* v) {
  below.glSpecializeShaderARB(s, e, n, i, v);
  source_given(s, true);
}
void GLAPIENTRY ShaderBinary(GLsizei count, const GLuint* shaders, GLenum format, const void* binary, GLsizei length) {
  below.glShaderBinary(count, shaders, format, binary, length);
  for (GLsizei i = 0; shaders && i < count; ++i) source_given(shaders[i], true);
}
// A link takes the attached shaders' last sources (a source given after the compile marks
// the shader too: only more is forwarded).
void linked(GLuint program, bool indexed) {
  if (ProgramCache* c = cache()) {
    if (indexed) c->subroutines().indexed_programs.insert(program);
    else c->subroutines().indexed_programs.erase(program);
  }
}
bool attached_may_index(GLuint program) {
  ProgramCache* c = cache();
  const std::vector<GLuint>* shaders = c ? c->stages().attached_shaders(program) : nullptr;
  if (!shaders) return true;
  return std::any_of(shaders->begin(), shaders->end(),
                     [&](GLuint s) { return c->subroutines().indexed_shaders.count(s) > 0; });
}
void GLAPIENTRY LinkProgram(GLuint p) {
  const bool indexed = attached_may_index(p);
  below.glLinkProgram(p);
  linked(p, indexed);
}
void GLAPIENTRY LinkProgramARB(GLhandleARB p) {
  const bool indexed = attached_may_index(p);
  below.glLinkProgramARB(p);
  linked(p, indexed);
}
void GLAPIENTRY ProgramBinary(GLuint p, GLenum f, const void* b, GLsizei n) {
  below.glProgramBinary(p, f, b, n);
  linked(p, true);
}
GLuint GLAPIENTRY CreateShaderProgramv(GLenum type, GLsizei count, const GLchar* const* strings) {
  const GLuint p = below.glCreateShaderProgramv(type, count, strings);
  linked(p, may_index_subroutines(count, strings, nullptr));
  return p;
}

}  // namespace

void install_subroutine_queries(GlsDispatch* self) {
  below = *self;
  self->glGetProgramStageiv = GetProgramStageiv;
  self->glGetSubroutineIndex = GetSubroutineIndex;
  self->glGetSubroutineUniformLocation = GetSubroutineUniformLocation;
  self->glGetActiveSubroutineName = GetActiveSubroutineName;
  self->glGetActiveSubroutineUniformName = GetActiveSubroutineUniformName;
  self->glGetActiveSubroutineUniformiv = GetActiveSubroutineUniformiv;
  self->glGetUniformSubroutineuiv = GetUniformSubroutineuiv;
  self->glUniformSubroutinesuiv = UniformSubroutinesuiv;
  self->glUseProgram = UseProgram;
  self->glBindProgramPipeline = BindProgramPipeline;
  self->glUseProgramStages = UseProgramStages;
  self->glUseShaderProgramEXT = UseShaderProgramEXT;
  self->glActiveProgramEXT = ActiveProgramEXT;
  self->glBeginTransformFeedback = BeginTransformFeedback;
  self->glEndTransformFeedback = EndTransformFeedback;
  self->glShaderSource = ShaderSource;
  self->glShaderSourceARB = ShaderSourceARB;
  self->glSpecializeShader = SpecializeShader;
  self->glSpecializeShaderARB = SpecializeShaderARB;
  self->glShaderBinary = ShaderBinary;
  self->glLinkProgram = LinkProgram;
  self->glLinkProgramARB = LinkProgramARB;
  self->glProgramBinary = ProgramBinary;
  self->glCreateShaderProgramv = CreateShaderProgramv;
}

}  // namespace gls::send::program_cache_detail
