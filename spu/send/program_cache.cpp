#include "program_cache.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <string>

#include "program_cache_detail.h"

namespace gls::send {
namespace program_cache_detail {

GlsDispatch server{};  // the SPU's table before this layer (the program calls as sent)
std::atomic<uint64_t> local_answers{0};

namespace {
std::function<ProgramCache*()> cache_of_thread;
}  // namespace

// Mesa's _mesa_copy_string: at most bufSize - 1 characters and a NUL; `length` gets the
// characters written.
void copy_string(const std::string& s, GLsizei buf_size, GLsizei* length, GLchar* out) {
  GLsizei n = 0;
  for (; n + 1 < buf_size && size_t(n) < s.size(); ++n) out[n] = s[size_t(n)];
  if (buf_size > 0) out[n] = '\0';
  if (length) *length = n;
}

// Identifiers with member selections and array indices (no leading zeros, no blanks):
// the only names answered without GL; anything else may parse differently there.
bool plain_name(std::string_view name) {
  size_t i = 0;
  auto identifier = [&] {
    if (i >= name.size() || !(std::isalpha(uint8_t(name[i])) || name[i] == '_')) return false;
    while (i < name.size() && (std::isalnum(uint8_t(name[i])) || name[i] == '_')) ++i;
    return true;
  };
  if (!identifier()) return false;
  while (i < name.size()) {
    if (name[i] == '.') {
      ++i;
      if (!identifier()) return false;
    } else if (name[i] == '[') {
      const size_t digits = ++i;
      while (i < name.size() && std::isdigit(uint8_t(name[i]))) ++i;
      if (i == digits || i >= name.size() || name[i] != ']' || (name[digits] == '0' && i - digits > 1)) return false;
      ++i;
    } else {
      return false;
    }
  }
  return true;
}

ProgramCache* cache() { return cache_of_thread ? cache_of_thread() : nullptr; }
const wire::ProgramInterface* interface_of(GLuint program) {
  ProgramCache* c = cache();
  return c ? c->find(program, server) : nullptr;
}
const wire::ProgramInterface* linked_interface_of(GLuint program) {
  const wire::ProgramInterface* p = interface_of(program);
  return p && p->linked ? p : nullptr;
}
// Uniform blocks: only where the server fetched them (its GL has them).
const wire::ProgramInterface* blocks_of(GLuint program) {
  const wire::ProgramInterface* p = linked_interface_of(program);
  return p && p->parameter(GL_ACTIVE_UNIFORM_BLOCKS) ? p : nullptr;
}

// glGetActiveUniform / glGetActiveAttrib (and the other queries of a listed name by
// index): GL's errors (a negative bufSize, an index out of range) and a NULL name are
// GL's to answer.
bool active_variable(const std::vector<wire::ProgramVariable>* variables, GLuint index, GLsizei buf_size,
                     GLsizei* length, GLint* size, GLenum* type, GLchar* name) {
  // (bufSize 0 too: Mesa may still write the NUL of an array's "[0]" there, untested.)
  if (!variables || !name || buf_size <= 0 || index >= variables->size()) return false;
  const wire::ProgramVariable& v = (*variables)[index];
  copy_string(v.name, buf_size, length, name);
  if (size) *size = v.size;
  if (type) *type = v.type;
  local_answers++;
  return true;
}

// A plain identifier (no '.', '[' or "gl_") that no variable is, nor begins at '[' or
// '.' (a struct, an array): GL finds nothing for it.
bool absent_identifier(const std::vector<std::string_view>& names, std::string_view name) {
  if (!plain_name(name) || name.rfind("gl_", 0) == 0 || name.find_first_of(".[") != name.npos) return false;
  for (std::string_view v : names)
    if (v == name ||
        (v.size() > name.size() && v.compare(0, name.size(), name) == 0 && (v[name.size()] == '[' || v[name.size()] == '.')))
      return false;
  return true;
}
bool absent_identifier(const std::vector<wire::ProgramVariable>& variables, std::string_view name) {
  std::vector<std::string_view> names;
  for (const wire::ProgramVariable& v : variables) names.push_back(v.name);
  return absent_identifier(names, name);
}

}  // namespace program_cache_detail

namespace {
using namespace program_cache_detail;

constexpr GLsizei kFirstAsk = 16384;  // most programs' interfaces (resource tables included) fit: one round trip

// --- the setters that make a program's cached answers stale ---
GLuint GLAPIENTRY CreateProgram() {
  GLuint p = server.glCreateProgram();
  if (ProgramCache* c = cache()) {
    c->created(p);
    c->stages().program_created(p);
  }
  return p;
}
// GL makes the program, attaches a shader of `type`, links it and detaches the shader.
GLuint GLAPIENTRY CreateShaderProgramv(GLenum type, GLsizei count, const GLchar* const* strings) {
  GLuint p = server.glCreateShaderProgramv(type, count, strings);
  if (ProgramCache* c = cache()) {
    c->created(p);
    c->stages().linked_as(p, ProgramStages::stage_bit(type));
  }
  return p;
}
#define GLS_CHANGES(Name, Params, Args, program, effect)  \
  void GLAPIENTRY Name Params {                           \
    server.gl##Name Args;                                 \
    if (ProgramCache* c = cache()) c->effect(program);    \
  }
// The stages followed (program_stages.h): what is attached at the link, the shaders made.
#define GLS_STAGES(Name, Params, Args, effect)  \
  void GLAPIENTRY Name Params {                 \
    server.gl##Name Args;                       \
    if (ProgramCache* c = cache()) effect;      \
  }
GLS_STAGES(LinkProgram, (GLuint p), (p), (c->stages().linking(p), c->changed(p)))
GLS_STAGES(LinkProgramARB, (GLhandleARB p), (p), (c->stages().linking(p), c->changed(p)))
GLS_STAGES(ProgramBinary, (GLuint p, GLenum f, const void* b, GLsizei n), (p, f, b, n),
           (c->stages().linked_as(p, 0), c->changed(p)))
GLS_STAGES(AttachShader, (GLuint p, GLuint s), (p, s), (c->stages().attached(p, s), c->changed(p)))
GLS_STAGES(AttachObjectARB, (GLhandleARB p, GLhandleARB s), (p, s), (c->stages().attached(p, s), c->changed(p)))
GLS_STAGES(DetachShader, (GLuint p, GLuint s), (p, s), (c->stages().detached(p, s), c->changed(p)))
GLS_STAGES(DetachObjectARB, (GLhandleARB p, GLhandleARB s), (p, s), (c->stages().detached(p, s), c->changed(p)))
GLS_STAGES(DeleteProgram, (GLuint p), (p), (c->stages().program_deleted(p), c->deleted(p)))
#undef GLS_STAGES
GLS_CHANGES(ValidateProgram, (GLuint p), (p), p, changed)  // may rewrite the info log
GLS_CHANGES(ValidateProgramARB, (GLhandleARB p), (p), p, changed)
GLS_CHANGES(ProgramParameteri, (GLuint p, GLenum n, GLint v), (p, n, v), p, changed)
GLS_CHANGES(ProgramParameteriARB, (GLuint p, GLenum n, GLint v), (p, n, v), p, changed)
GLS_CHANGES(ProgramParameteriEXT, (GLuint p, GLenum n, GLint v), (p, n, v), p, changed)
// GL_TRANSFORM_FEEDBACK_* and the varyings, which GL answers from the calls since the link.
GLS_CHANGES(TransformFeedbackVaryings, (GLuint p, GLsizei n, const GLchar* const* v, GLenum m), (p, n, v, m), p,
            changed)
GLS_CHANGES(TransformFeedbackVaryingsEXT, (GLuint p, GLsizei n, const GLchar* const* v, GLenum m), (p, n, v, m), p,
            changed)
GLS_CHANGES(TransformFeedbackVaryingsNV, (GLuint p, GLsizei n, const GLint* l, GLenum m), (p, n, l, m), p, changed)
GLS_CHANGES(DeleteObjectARB, (GLhandleARB p), (p), p, deleted)
// GL_ATTACHED_SHADERS.
// Shaders: a source (GL_SHADER_SOURCE_LENGTH), a compile or specialization (status, log).
GLS_CHANGES(ShaderSource, (GLuint s, GLsizei n, const GLchar* const* t, const GLint* l), (s, n, t, l), s, changed)
GLS_CHANGES(ShaderSourceARB, (GLhandleARB s, GLsizei n, const GLcharARB** t, const GLint* l), (s, n, t, l), s, changed)
GLS_CHANGES(CompileShader, (GLuint s), (s), s, changed)
GLS_CHANGES(CompileShaderARB, (GLhandleARB s), (s), s, changed)
GLS_CHANGES(CompileShaderIncludeARB, (GLuint s, GLsizei n, const GLchar* const* p, const GLint* l), (s, n, p, l), s,
            changed)
GLS_CHANGES(SpecializeShader, (GLuint s, const GLchar* e, GLuint n, const GLuint* i, const GLuint* v),
            (s, e, n, i, v), s, changed)
GLS_CHANGES(SpecializeShaderARB, (GLuint s, const GLchar* e, GLuint n, const GLuint* i, const GLuint* v),
            (s, e, n, i, v), s, changed)
GLS_CHANGES(DeleteShader, (GLuint s), (s), s, deleted)
#undef GLS_CHANGES
GLuint GLAPIENTRY CreateShader(GLenum type) {
  GLuint s = server.glCreateShader(type);
  if (ProgramCache* c = cache()) {
    c->created(s);
    c->stages().shader_created(s, type);
  }
  return s;
}
void GLAPIENTRY ShaderBinary(GLsizei count, const GLuint* shaders, GLenum format, const void* binary, GLsizei length) {
  server.glShaderBinary(count, shaders, format, binary, length);
  if (ProgramCache* c = cache())
    for (GLsizei i = 0; shaders && i < count; ++i) c->changed(shaders[i]);
}

// --- the queries: answered from `p` (a program's or shader's interface, nullptr: GL's) ---
// glGetProgramiv / glGetShaderiv: a pname the interface carries.
bool cached_parameter(const wire::ProgramInterface* p, GLenum pname, GLint* params) {
  const int32_t* v = p && params ? p->parameter(pname) : nullptr;
  if (!v) return false;
  *params = *v;
  local_answers++;
  return true;
}
// glIsProgram / glIsShader: true where the interface says so (false is GL's to say).
bool cached_is(const wire::ProgramInterface* p) {
  if (p) local_answers++;
  return p != nullptr;
}
// The info logs and glGetShaderSource, copied as Mesa does (a negative bufSize and a NULL
// buffer are GL's).
bool cached_string(const wire::ProgramInterface* p, std::string wire::ProgramInterface::*text, GLsizei buf_size,
                   GLsizei* length, GLchar* out) {
  if (!p || !out || buf_size < 0) return false;
  copy_string(p->*text, buf_size, length, out);
  local_answers++;
  return true;
}

// A stage's pname (or GL_COMPUTE_WORK_GROUP_SIZE's three values) where the record has
// it: the program's last link linked that stage. Without the stage GL raises an error.
bool cached_stage_parameter(const wire::ProgramInterface* p, GLenum pname, GLint* params) {
  const std::vector<int32_t>* values = p && params && p->linked ? p->stage_parameter(pname) : nullptr;
  if (!values) return false;
  std::copy(values->begin(), values->end(), params);
  local_answers++;
  return true;
}
void GLAPIENTRY GetProgramiv(GLuint program, GLenum pname, GLint* params) {
  const wire::ProgramInterface* p = params ? interface_of(program) : nullptr;
  if (!cached_parameter(p, pname, params) && !cached_stage_parameter(p, pname, params))
    server.glGetProgramiv(program, pname, params);
}
GLboolean GLAPIENTRY IsProgram(GLuint program) {
  return cached_is(interface_of(program)) ? GL_TRUE : server.glIsProgram(program);
}
void GLAPIENTRY GetProgramInfoLog(GLuint program, GLsizei buf_size, GLsizei* length, GLchar* log) {
  const wire::ProgramInterface* p = log && buf_size >= 0 ? interface_of(program) : nullptr;
  if (!cached_string(p, &wire::ProgramInterface::info_log, buf_size, length, log))
    server.glGetProgramInfoLog(program, buf_size, length, log);
}

// glGetUniformLocation / glGetAttribLocation of `variables` (the uniforms or attributes):
// the cached location, or nullopt where GL must answer.
std::optional<GLint> cached_location(GLuint program, const GLchar* name,
                                     std::vector<wire::ProgramVariable> wire::ProgramInterface::*variables) {
  const wire::ProgramInterface* p = name ? linked_interface_of(program) : nullptr;
  const ElementLocations elements = variables == &wire::ProgramInterface::attributes ? ElementLocations::matrix_columns
                                                                                     : ElementLocations::one;
  std::optional<GLint> l = p ? variable_location(p->*variables, name, elements) : std::nullopt;
  if (l) local_answers++;
  return l;
}
GLint GLAPIENTRY GetUniformLocation(GLuint program, const GLchar* name) {
  std::optional<GLint> l = cached_location(program, name, &wire::ProgramInterface::uniforms);
  return l ? *l : server.glGetUniformLocation(program, name);
}
GLint GLAPIENTRY GetAttribLocation(GLuint program, const GLchar* name) {
  std::optional<GLint> l = cached_location(program, name, &wire::ProgramInterface::attributes);
  return l ? *l : server.glGetAttribLocation(program, name);
}

void GLAPIENTRY GetActiveUniform(GLuint program, GLuint index, GLsizei buf_size, GLsizei* length, GLint* size,
                                 GLenum* type, GLchar* name) {
  const wire::ProgramInterface* p = linked_interface_of(program);
  if (!active_variable(p ? &p->uniforms : nullptr, index, buf_size, length, size, type, name))
    server.glGetActiveUniform(program, index, buf_size, length, size, type, name);
}
void GLAPIENTRY GetActiveAttrib(GLuint program, GLuint index, GLsizei buf_size, GLsizei* length, GLint* size,
                                GLenum* type, GLchar* name) {
  const wire::ProgramInterface* p = linked_interface_of(program);
  if (!active_variable(p ? &p->attributes : nullptr, index, buf_size, length, size, type, name))
    server.glGetActiveAttrib(program, index, buf_size, length, size, type, name);
}

GLuint GLAPIENTRY GetUniformBlockIndex(GLuint program, const GLchar* name) {
  if (const wire::ProgramInterface* p = name ? blocks_of(program) : nullptr) {
    const std::string_view n(name);
    bool decided = plain_name(n) && n.find('[') == n.npos && n.rfind("gl_", 0) != 0;
    for (size_t i = 0; i < p->uniform_blocks.size(); ++i) {
      const std::string& b = p->uniform_blocks[i];
      if (b == n) {
        local_answers++;
        return GLuint(i);
      }
      // An instance array's blocks ("B[1]") or a name GL might find by a prefix.
      if (b.size() > n.size() && b.compare(0, n.size(), n) == 0 && (b[n.size()] == '[' || b[n.size()] == '.'))
        decided = false;
    }
    if (decided) {
      local_answers++;
      return GL_INVALID_INDEX;
    }
  }
  return server.glGetUniformBlockIndex(program, name);
}
void GLAPIENTRY GetActiveUniformBlockName(GLuint program, GLuint index, GLsizei buf_size, GLsizei* length,
                                          GLchar* name) {
  const wire::ProgramInterface* p = name && buf_size > 0 ? blocks_of(program) : nullptr;
  if (p && index < p->uniform_blocks.size()) {
    copy_string(p->uniform_blocks[index], buf_size, length, name);
    local_answers++;
    return;
  }
  server.glGetActiveUniformBlockName(program, index, buf_size, length, name);
}

// glGetActiveUniformsiv: Mesa checks every index before it writes any value, and a pname
// the server did not fetch (or one GL refuses) is GL's; so are a count of 0 or less and
// NULL arrays.
void GLAPIENTRY GetActiveUniformsiv(GLuint program, GLsizei count, const GLuint* indices, GLenum pname,
                                    GLint* params) {
  const wire::ProgramInterface* p = count > 0 && indices && params ? linked_interface_of(program) : nullptr;
  const size_t column =
      p ? size_t(std::find(p->uniform_pnames.begin(), p->uniform_pnames.end(), pname) - p->uniform_pnames.begin()) : 0;
  const bool cached = p && column < p->uniform_pnames.size() &&
                      std::all_of(indices, indices + count, [&](GLuint i) { return i < p->uniform_values.size(); });
  if (!cached) return server.glGetActiveUniformsiv(program, count, indices, pname, params);
  for (GLsizei i = 0; i < count; ++i) params[i] = p->uniform_values[indices[i]][column];
  local_answers++;
}

// --- shaders (created by this context, not deleted) ---
const wire::ProgramInterface* shader_of(GLuint shader) {
  ProgramCache* c = cache();
  return c ? c->find_shader(shader, server) : nullptr;
}
GLboolean GLAPIENTRY IsShader(GLuint shader) {
  return cached_is(shader_of(shader)) ? GL_TRUE : server.glIsShader(shader);
}
void GLAPIENTRY GetShaderiv(GLuint shader, GLenum pname, GLint* params) {
  if (!cached_parameter(params ? shader_of(shader) : nullptr, pname, params))
    server.glGetShaderiv(shader, pname, params);
}
void GLAPIENTRY GetShaderInfoLog(GLuint shader, GLsizei buf_size, GLsizei* length, GLchar* log) {
  const wire::ProgramInterface* s = log && buf_size >= 0 ? shader_of(shader) : nullptr;
  if (!cached_string(s, &wire::ProgramInterface::info_log, buf_size, length, log))
    server.glGetShaderInfoLog(shader, buf_size, length, log);
}
void GLAPIENTRY GetShaderSource(GLuint shader, GLsizei buf_size, GLsizei* length, GLchar* source) {
  const wire::ProgramInterface* s = source && buf_size >= 0 ? shader_of(shader) : nullptr;
  if (!cached_string(s, &wire::ProgramInterface::source, buf_size, length, source))
    server.glGetShaderSource(shader, buf_size, length, source);
}

// The interface from the server: one round trip, two for one over kFirstAsk bytes.
std::optional<wire::ProgramInterface> fetch(GLuint program, GLbitfield stages, const GlsDispatch& gl) {
  std::vector<uint8_t> reply(static_cast<size_t>(kFirstAsk), 0);
  GLsizei written = 0;
  gl.glsGetProgramInterface(program, stages, GLsizei(reply.size()), &written, reply.data());
  if (written > kFirstAsk && uint32_t(written) <= wire::kMaxProgramInterfaceBytes) {
    reply.assign(size_t(written), 0);
    gl.glsGetProgramInterface(program, stages, written, &written, reply.data());
  }
  Result<wire::ProgramInterface> p =
      written >= 0 && size_t(written) <= reply.size()
          ? wire::decode_program_interface(std::span<const uint8_t>(reply.data(), size_t(written)))
          : Result<wire::ProgramInterface>(Error{"glsGetProgramInterface reply: an interface of " +
                                                 std::to_string(written) + " bytes did not fit the reply"});
  if (!p) {
    // A failed transport has ended the application already; this is a server whose
    // answer is wrong: its program queries go to it, and it is named once.
    static std::atomic<bool> said{false};
    if (!said.exchange(true))
      std::fprintf(stderr, "glstream send: warning: %s; program queries of this program go to the server\n",
                   p.error().message.c_str());
    return std::nullopt;
  }
  return std::move(*p);
}

}  // namespace

void ProgramCache::created(GLuint program) {
  if (program) programs_[program] = Entry{.generation = ++generations_};
}
void ProgramCache::changed(GLuint program) {
  if (auto it = programs_.find(program); it != programs_.end()) it->second = Entry{.generation = ++generations_};
}
uint64_t ProgramCache::generation(GLuint program) const {
  auto it = programs_.find(program);
  return it == programs_.end() ? 0 : it->second.generation;
}
void ProgramCache::deleted(GLuint program) { programs_.erase(program); }
wire::ProgramInterface* ProgramCache::fetched_interface(GLuint program) {
  auto it = programs_.find(program);
  return it != programs_.end() && it->second.interface && it->second.interface->is_program ? &*it->second.interface
                                                                                           : nullptr;
}

const wire::ProgramInterface* ProgramCache::fetched(GLuint name, const GlsDispatch& gl) {
  auto it = programs_.find(name);
  if (it == programs_.end()) return nullptr;
  Entry& e = it->second;
  if (!e.fetched) {
    e.fetched = true;
    e.interface = fetch(name, stages_.linked(name), gl);
  }
  return e.interface ? &*e.interface : nullptr;
}
// A name the server does not know as a program or shader (its creation failed there)
// is GL's.
const wire::ProgramInterface* ProgramCache::find(GLuint program, const GlsDispatch& gl) {
  const wire::ProgramInterface* p = fetched(program, gl);
  return p && p->is_program ? p : nullptr;
}
const wire::ProgramInterface* ProgramCache::find_shader(GLuint shader, const GlsDispatch& gl) {
  const wire::ProgramInterface* s = fetched(shader, gl);
  return s && s->is_shader ? s : nullptr;
}

namespace {
// The locations one element of an array of `type` takes as an attribute (Mesa's
// program_resource_location: its matrix columns; every other type one).
GLint attribute_columns(uint32_t type) {
  switch (type) {
    case GL_FLOAT_MAT2: case GL_FLOAT_MAT2x3: case GL_FLOAT_MAT2x4:
    case GL_DOUBLE_MAT2: case GL_DOUBLE_MAT2x3: case GL_DOUBLE_MAT2x4:
      return 2;
    case GL_FLOAT_MAT3: case GL_FLOAT_MAT3x2: case GL_FLOAT_MAT3x4:
    case GL_DOUBLE_MAT3: case GL_DOUBLE_MAT3x2: case GL_DOUBLE_MAT3x4:
      return 3;
    case GL_FLOAT_MAT4: case GL_FLOAT_MAT4x2: case GL_FLOAT_MAT4x3:
    case GL_DOUBLE_MAT4: case GL_DOUBLE_MAT4x2: case GL_DOUBLE_MAT4x3:
      return 4;
    default:
      return 1;
  }
}
}  // namespace

// Mesa 22.3 (tested: tests/net/program_queries.cpp) finds an array's element k < size as
// "B[k]" whether the variable is listed as "B[0]" (uniforms) or as "B" (attributes, and
// non-arrays as their element 0), an attribute's element k at k times its matrix
// columns; and it matches names by prefix at '.' and '['
// ("mvp.x" finds "mvp"), so a name with either is -1 only where GL says so.
std::optional<GLint> variable_location(const std::vector<wire::ProgramVariable>& variables, std::string_view name,
                                       ElementLocations elements) {
  for (const wire::ProgramVariable& v : variables)
    if (v.name == name) return v.location;
  if (!plain_name(name) || name.rfind("gl_", 0) == 0) return std::nullopt;
  std::string_view base = name;
  uint64_t k = 0;
  const bool indexed = name.back() == ']';
  if (indexed) {
    const size_t open = name.rfind('[');
    base = name.substr(0, open);
    for (char ch : name.substr(open + 1, name.size() - open - 2)) k = std::min<uint64_t>(k * 10 + uint64_t(ch - '0'), 1u << 31);
  }
  auto element = [&](const wire::ProgramVariable& v) -> std::optional<GLint> {
    if (k >= uint64_t(std::max(v.size, 1))) return std::nullopt;  // past its end: GL's to say
    const int64_t per_element = elements == ElementLocations::matrix_columns ? attribute_columns(v.type) : 1;
    return v.location < 0 ? -1 : GLint(v.location + int64_t(k) * per_element);
  };
  for (const wire::ProgramVariable& v : variables) {
    const bool listed_with_index = v.name.size() == base.size() + 3 && v.name.compare(0, base.size(), base) == 0 &&
                                   v.name.compare(base.size(), 3, "[0]") == 0;
    if (listed_with_index || (indexed && v.name == base && v.name.back() != ']')) return element(v);
  }
  // An identifier no active variable has, nor begins (a struct, an array of arrays): -1.
  return absent_identifier(variables, name) ? std::optional<GLint>(-1) : std::nullopt;
}

void install_program_cache(GlsDispatch* self, std::function<ProgramCache*()> cache) {
  server = *self;
  cache_of_thread = std::move(cache);
  self->glCreateProgram = CreateProgram;
  self->glCreateShaderProgramv = CreateShaderProgramv;
  self->glLinkProgram = LinkProgram;
  self->glLinkProgramARB = LinkProgramARB;
  self->glValidateProgram = ValidateProgram;
  self->glValidateProgramARB = ValidateProgramARB;
  self->glProgramBinary = ProgramBinary;
  self->glProgramParameteri = ProgramParameteri;
  self->glProgramParameteriARB = ProgramParameteriARB;
  self->glProgramParameteriEXT = ProgramParameteriEXT;
  self->glDeleteProgram = DeleteProgram;
  self->glDeleteObjectARB = DeleteObjectARB;
  self->glAttachShader = AttachShader;
  self->glAttachObjectARB = AttachObjectARB;
  self->glDetachShader = DetachShader;
  self->glDetachObjectARB = DetachObjectARB;
  self->glCreateShader = CreateShader;
  self->glShaderSource = ShaderSource;
  self->glShaderSourceARB = ShaderSourceARB;
  self->glCompileShader = CompileShader;
  self->glCompileShaderARB = CompileShaderARB;
  self->glCompileShaderIncludeARB = CompileShaderIncludeARB;
  self->glSpecializeShader = SpecializeShader;
  self->glSpecializeShaderARB = SpecializeShaderARB;
  self->glShaderBinary = ShaderBinary;
  self->glDeleteShader = DeleteShader;
  self->glIsProgram = IsProgram;
  self->glIsShader = IsShader;
  self->glGetShaderiv = GetShaderiv;
  self->glGetShaderInfoLog = GetShaderInfoLog;
  self->glGetShaderSource = GetShaderSource;
  self->glGetProgramiv = GetProgramiv;
  self->glGetProgramInfoLog = GetProgramInfoLog;
  self->glGetUniformLocation = GetUniformLocation;
  self->glGetAttribLocation = GetAttribLocation;
  self->glGetActiveUniform = GetActiveUniform;
  self->glGetActiveAttrib = GetActiveAttrib;
  self->glGetUniformBlockIndex = GetUniformBlockIndex;
  self->glGetActiveUniformsiv = GetActiveUniformsiv;
  self->glGetActiveUniformBlockName = GetActiveUniformBlockName;
  self->glTransformFeedbackVaryings = TransformFeedbackVaryings;
  self->glTransformFeedbackVaryingsEXT = TransformFeedbackVaryingsEXT;
  self->glTransformFeedbackVaryingsNV = TransformFeedbackVaryingsNV;
  install_resource_queries(self);
  install_interface_queries(self);
  install_subroutine_queries(self);
}

uint64_t program_cache_local_answers() { return local_answers.load(); }

}  // namespace gls::send
