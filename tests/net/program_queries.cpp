// program_queries: links programs with attribute arrays, matrices, uniform arrays,
// structs, arrays of arrays, named, anonymous and instanced uniform blocks, a failed link,
// a program never linked, a relinked, a validated and a separable program, and prints
// what the program queries answer (glIsProgram, glGetProgramiv, glGetProgramInfoLog,
// glGetActive{Attrib,Uniform}, glGetActiveUniformsiv, glGet{Attrib,Uniform}Location,
// glGetUniformBlockIndex, glGetActiveUniformBlockName; record version 3: glGetAttachedShaders,
// glGetActiveUniformBlockiv before and after glUniformBlockBinding, glGetUniformIndices,
// glGetActiveUniformName, glGetFragData{Location,Index} of plain and dual-source outputs,
// glGetTransformFeedbackVarying before and after glTransformFeedbackVaryings, the
// transform feedback, binary hint and atomic counter pnames, and for GL the geometry and
// compute pnames it refuses) and the shader queries (glIsShader, glGetShaderiv,
// glGetShaderInfoLog, glGetShaderSource) of compiled, failed and recompiled shaders, one
// line each. The oracle of net.send_answers_program_queries_locally (tests/net/net-scenario
// program-queries):
// - `--local` asks only what the send SPU's program cache answers: through
//   configs/send.toml the lines equal native ones and the SPU made exactly one round trip
//   per program or shader queried after a link or compile (the last line says how many);
// - without it every query, with names the cache leaves to GL (bad, out of range,
//   unusual), non-programs, shaders, deleted programs and glGetError after each group:
//   equal to native line for line.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app_common.h"
#include "gl_program.h"

namespace {

#define FUNCTIONS(X)                                                    \
  X(PFNGLCREATESHADERPROC, glCreateShader)                              \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                              \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                            \
  X(PFNGLDELETESHADERPROC, glDeleteShader)                              \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                            \
  X(PFNGLCREATESHADERPROGRAMVPROC, glCreateShaderProgramv)              \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                              \
  X(PFNGLBINDATTRIBLOCATIONPROC, glBindAttribLocation)                  \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                \
  X(PFNGLVALIDATEPROGRAMPROC, glValidateProgram)                        \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                                  \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                            \
  X(PFNGLPROGRAMPARAMETERIPROC, glProgramParameteri)                    \
  X(PFNGLISPROGRAMPROC, glIsProgram)                                    \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                              \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                    \
  X(PFNGLGETACTIVEATTRIBPROC, glGetActiveAttrib)                        \
  X(PFNGLGETACTIVEUNIFORMPROC, glGetActiveUniform)                      \
  X(PFNGLGETATTRIBLOCATIONPROC, glGetAttribLocation)                    \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)                  \
  X(PFNGLGETUNIFORMBLOCKINDEXPROC, glGetUniformBlockIndex)              \
  X(PFNGLGETACTIVEUNIFORMBLOCKNAMEPROC, glGetActiveUniformBlockName)    \
  X(PFNGLISSHADERPROC, glIsShader)                                      \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv)                                \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                      \
  X(PFNGLGETSHADERSOURCEPROC, glGetShaderSource)                        \
  X(PFNGLDETACHSHADERPROC, glDetachShader)                              \
  X(PFNGLGETACTIVEUNIFORMSIVPROC, glGetActiveUniformsiv)                \
  X(PFNGLGETATTACHEDSHADERSPROC, glGetAttachedShaders)                  \
  X(PFNGLGETACTIVEUNIFORMBLOCKIVPROC, glGetActiveUniformBlockiv)        \
  X(PFNGLUNIFORMBLOCKBINDINGPROC, glUniformBlockBinding)                \
  X(PFNGLGETUNIFORMINDICESPROC, glGetUniformIndices)                    \
  X(PFNGLGETACTIVEUNIFORMNAMEPROC, glGetActiveUniformName)              \
  X(PFNGLGETFRAGDATALOCATIONPROC, glGetFragDataLocation)                \
  X(PFNGLGETFRAGDATAINDEXPROC, glGetFragDataIndex)                      \
  X(PFNGLTRANSFORMFEEDBACKVARYINGSPROC, glTransformFeedbackVaryings)    \
  X(PFNGLGETTRANSFORMFEEDBACKVARYINGPROC, glGetTransformFeedbackVarying)
APPS_GL_TABLE(FUNCTIONS);
#undef FUNCTIONS
Gl gl;
bool local_only = false;  // --local: only what the program cache answers
int programs_queried = 0;  // programs and shaders queried after a link or compile (one fetch each)
GLuint last_shaders[2];    // program()'s vertex and fragment shaders

const char* kVertex = R"(#version 430
in vec4 position;
in vec3 normal;
in vec2 uv[2];
in mat3 basis;
in mat2 pair[2];
uniform mat4 mvp;
uniform float weights[4];
struct Light { vec3 position; float intensity[2]; };
uniform Light lights[2];
uniform vec4 aa[2][3];
layout(std140) uniform Block { vec4 color; float scales[3]; } block;
layout(std140) uniform Plain { vec4 tint; };
layout(std140) uniform Inst { vec4 v; } inst[2];
out vec4 c;
void main() {
  vec4 sum = vec4(normal, 1.0) + vec4(uv[0], uv[1]) + vec4(basis[2], 0.0) + aa[1][2] + aa[0][1] +
             vec4(pair[0][1], pair[1][0]);
  for (int i = 0; i < 4; ++i) sum += vec4(weights[i]);
  for (int i = 0; i < 2; ++i) sum += vec4(lights[i].position, lights[i].intensity[0] + lights[i].intensity[1]);
  sum += block.color + vec4(block.scales[2]) + tint + inst[1].v + inst[0].v;
  c = sum;
  gl_Position = mvp * position;
})";
const char* kFragment = R"(#version 430
in vec4 c;
uniform sampler2D tex[2];
uniform vec3 unused_uniform;
out vec4 color;
layout(location = 2) out vec4 extra[2];
void main() {
  color = c * texture(tex[0], vec2(0.0)) + texture(tex[1], vec2(1.0));
  extra[0] = c;
  extra[1] = -c;
})";
// Dual-source outputs: glGetFragDataIndex 0 and 1.
const char* kDualSource = R"(#version 430
layout(location = 0, index = 0) out vec4 first;
layout(location = 0, index = 1) out vec4 second;
void main() { first = vec4(1.0); second = vec4(0.5); })";
// Links (both compile) but fails: the fragment shader reads an input nothing writes.
const char* kBadFragment = R"(#version 430
in vec4 c;
in vec4 never_written;
out vec4 color;
void main() { color = c + never_written; })";
const char* kSeparable = R"(#version 430
uniform vec4 offsets[3];
out vec4 color;
void main() { color = offsets[2] + offsets[0]; })";

void print_error(const char* what) {
  if (!local_only) std::printf("  glGetError after %s: 0x%x\n", what, glGetError());
}

GLuint shader(GLenum kind, const char* source) {
  GLuint s = gl.glCreateShader(kind);
  gl.glShaderSource(s, 1, &source, nullptr);
  gl.glCompileShader(s);
  return s;
}

// `feedback`: the varyings captured (glTransformFeedbackVaryings before the link).
GLuint program(const char* vertex, const char* fragment, const std::vector<const char*>& feedback = {}) {
  GLuint p = gl.glCreateProgram();
  GLuint vs = shader(GL_VERTEX_SHADER, vertex), fs = shader(GL_FRAGMENT_SHADER, fragment);
  last_shaders[0] = vs, last_shaders[1] = fs;
  gl.glAttachShader(p, vs);
  gl.glAttachShader(p, fs);
  gl.glBindAttribLocation(p, 3, "uv");
  if (!feedback.empty())
    gl.glTransformFeedbackVaryings(p, GLsizei(feedback.size()), feedback.data(), GL_INTERLEAVED_ATTRIBS);
  gl.glLinkProgram(p);
  return p;
}

// glGetAttachedShaders: the count and which slots GL wrote. (Not the names: GL writes the
// server's, which differ from the application's once the server made a shader of its own;
// names GL returns are not translated back yet, spu/send/README.md.)
void print_attached(GLuint p) {
  GLuint attached[4] = {7, 7, 7, 7};
  GLsizei count = -7;
  gl.glGetAttachedShaders(p, 4, &count, attached);
  std::printf("  attached shaders (%d):", count);
  for (GLuint s : attached) std::printf(" %s", s == 7 ? "untouched" : s == 0 ? "zero" : "written");
  std::printf("\n");
  attached[0] = 7;
  gl.glGetAttachedShaders(p, 1, nullptr, attached);
  std::printf("  attached shaders in 1 without count: %s\n", attached[0] == 7 ? "untouched" : "written");
  gl.glGetAttachedShaders(p, 0, &count, attached);
  std::printf("  attached shaders in 0: %d\n", count);
  if (!local_only) {
    count = -7;
    gl.glGetAttachedShaders(p, -1, &count, attached);
    std::printf("  attached shaders in -1: %d\n", count);
  }
  print_error("glGetAttachedShaders");
}

void print_parameters(GLuint p) {
  // cached: answered by the program cache once linked; status: even when not linked.
  struct Pname { GLenum pname; const char* name; bool cached, status; };
#define P(pname, cached, status) {pname, #pname, cached, status}
  const Pname pnames[] = {P(GL_LINK_STATUS, true, true), P(GL_INFO_LOG_LENGTH, true, true),
                          P(GL_ACTIVE_ATTRIBUTES, true, false), P(GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, true, false),
                          P(GL_ACTIVE_UNIFORMS, true, false), P(GL_ACTIVE_UNIFORM_MAX_LENGTH, true, false),
                          P(GL_ACTIVE_UNIFORM_BLOCKS, true, false),
                          P(GL_ACTIVE_UNIFORM_BLOCK_MAX_NAME_LENGTH, true, false), P(GL_ATTACHED_SHADERS, true, true),
                          P(GL_DELETE_STATUS, true, true), P(GL_PROGRAM_SEPARABLE, true, true),
                          P(GL_VALIDATE_STATUS, true, true), P(GL_PROGRAM_BINARY_RETRIEVABLE_HINT, true, false),
                          P(GL_TRANSFORM_FEEDBACK_VARYINGS, true, false),
                          P(GL_TRANSFORM_FEEDBACK_BUFFER_MODE, true, false),
                          P(GL_TRANSFORM_FEEDBACK_VARYING_MAX_LENGTH, true, false),
                          P(GL_ACTIVE_ATOMIC_COUNTER_BUFFERS, true, false), P(GL_PROGRAM_BINARY_LENGTH, false, false),
                          P(GL_GEOMETRY_VERTICES_OUT, false, false), P(GL_GEOMETRY_INPUT_TYPE, false, false),
                          P(GL_COMPUTE_WORK_GROUP_SIZE, false, false)};
#undef P
  std::printf("  glIsProgram: %d\n", gl.glIsProgram(p));
  GLint linked = 0;
  gl.glGetProgramiv(p, GL_LINK_STATUS, &linked);
  for (const Pname& n : pnames) {
    // An unlinked program's interface is GL's (the cache keeps its status and log only).
    if (local_only && (!n.cached || (!linked && !n.status))) continue;
    GLint v[3] = {-12345, -12345, -12345};
    gl.glGetProgramiv(p, n.pname, v);
    std::printf("  glGetProgramiv %s: %d %d %d\n", n.name, v[0], v[1], v[2]);
    print_error(n.name);
  }
  print_error("glGetProgramiv");
  char log[4096];
  std::memset(log, '#', sizeof log);
  GLsizei length = -7;
  gl.glGetProgramInfoLog(p, sizeof log, &length, log);
  std::printf("  info log (%d): %.*s|\n", length, int(std::min<GLsizei>(std::max(length, 0), 200)), log);
  std::memset(log, '#', 8);
  gl.glGetProgramInfoLog(p, 4, &length, log);
  std::printf("  info log in 4 (%d): %.8s|\n", length, log);
  gl.glGetProgramInfoLog(p, 0, &length, log);
  std::printf("  info log in 0 (%d): %.8s|\n", length, log);
  gl.glGetProgramInfoLog(p, 1, nullptr, log);
  std::printf("  info log in 1 without length: %.8s|\n", log);
  print_error("glGetProgramInfoLog");
}

void print_variables(GLuint p, bool uniforms) {
  GLint count = 0;
  gl.glGetProgramiv(p, uniforms ? GL_ACTIVE_UNIFORMS : GL_ACTIVE_ATTRIBUTES, &count);
  const char* what = uniforms ? "uniform" : "attribute";
  for (GLint i = 0; i < count + (local_only ? 0 : 1); ++i) {
    char name[256];
    std::memset(name, '#', sizeof name);
    GLsizei length = -7;
    GLint size = -7;
    GLenum type = 0;
    (uniforms ? gl.glGetActiveUniform : gl.glGetActiveAttrib)(p, GLuint(i), sizeof name, &length, &size, &type, name);
    const std::string n(name, size_t(std::clamp<GLsizei>(length, 0, 200)));
    const GLint location = (uniforms ? gl.glGetUniformLocation : gl.glGetAttribLocation)(p, n.c_str());
    std::printf("  active %s %d: %s (%d) size %d type 0x%x location %d\n", what, i, n.c_str(), length, size, type,
                location);
    std::memset(name, '#', 8);
    (uniforms ? gl.glGetActiveUniform : gl.glGetActiveAttrib)(p, GLuint(i), 3, &length, nullptr, nullptr, name);
    std::printf("  active %s %d in 3: %.8s (%d)\n", what, i, name, length);
  }
  print_error(uniforms ? "glGetActiveUniform" : "glGetActiveAttrib");
}

// Mesa 22.3 reads a name past its NUL where it is the base of a resource listed as
// "B[0]" (shader_query.cpp, _mesa_program_resource_find_name: name[strlen("B[0]")]), so
// uniform "aa" of aa[2][3] is found or not by the bytes that follow it: names are asked
// from zero-filled memory here, as the server's GL reads them from a record's zero
// padding (spu/send/README.md), so that the native answer is defined.
struct PaddedName {
  char bytes[512] = {};
  explicit PaddedName(const char* name) { std::strncpy(bytes, name, sizeof bytes - 1); }
};

// glGetActiveUniformsiv of every uniform, in reverse order (and, for GL, with an index out
// of range, a pname it refuses, a count of 0).
void print_uniform_parameters(GLuint p) {
  GLint count = 0;
  gl.glGetProgramiv(p, GL_ACTIVE_UNIFORMS, &count);
  std::vector<GLuint> indices;
  for (GLint i = count - 1; i >= 0; --i) indices.push_back(GLuint(i));
  struct Pname { GLenum pname; const char* name; };
#define P(pname) {pname, #pname}
  const Pname pnames[] = {P(GL_UNIFORM_TYPE), P(GL_UNIFORM_SIZE), P(GL_UNIFORM_NAME_LENGTH), P(GL_UNIFORM_BLOCK_INDEX),
                          P(GL_UNIFORM_OFFSET), P(GL_UNIFORM_ARRAY_STRIDE), P(GL_UNIFORM_MATRIX_STRIDE),
                          P(GL_UNIFORM_IS_ROW_MAJOR), P(GL_UNIFORM_ATOMIC_COUNTER_BUFFER_INDEX)};
#undef P
  std::vector<GLint> values(indices.size() + 1, -7);
  for (const Pname& n : pnames) {
    if (indices.empty()) break;
    std::fill(values.begin(), values.end(), -7);
    gl.glGetActiveUniformsiv(p, GLsizei(indices.size()), indices.data(), n.pname, values.data());
    std::printf("  glGetActiveUniformsiv %s:", n.name);
    for (GLint v : values) std::printf(" %d", v);
    std::printf("\n");
  }
  if (!local_only) {
    std::vector<GLuint> bad = indices;
    bad.push_back(GLuint(count));
    std::fill(values.begin(), values.end(), -7);
    gl.glGetActiveUniformsiv(p, GLsizei(bad.size()), bad.data(), GL_UNIFORM_TYPE, values.data());
    std::printf("  glGetActiveUniformsiv with index %d: %d %d\n", count, values[0], values.back());
    print_error("glGetActiveUniformsiv(an index out of range)");
    gl.glGetActiveUniformsiv(p, GLsizei(indices.size()), indices.data(), GL_TEXTURE_2D, values.data());
    std::printf("  glGetActiveUniformsiv GL_TEXTURE_2D: %d\n", values[0]);
    print_error("glGetActiveUniformsiv(GL_TEXTURE_2D)");
    gl.glGetActiveUniformsiv(p, 0, indices.data(), GL_UNIFORM_TYPE, values.data());
    print_error("glGetActiveUniformsiv(count 0)");
  }
}

// `query(program, name)` of each name (asked from zero-filled memory), one line each.
template <class Query>
void print_by_name(const char* what, GLuint p, const std::vector<const char*>& names, Query query) {
  for (const char* name : names)
    std::printf("  %s \"%s\": %lld\n", what, name, static_cast<long long>(query(p, PaddedName(name).bytes)));
}

void print_locations(GLuint p, bool uniforms, const std::vector<const char*>& names) {
  print_by_name(uniforms ? "uniform location" : "attribute location", p, names,
                uniforms ? gl.glGetUniformLocation : gl.glGetAttribLocation);
  print_error(uniforms ? "glGetUniformLocation" : "glGetAttribLocation");
}

// A name queried by index (`get(bufSize, length, name)`) into 64 bytes, into `small` and,
// without a length, into `small_without_length` (0: not asked).
template <class Get>
void print_indexed_name(const char* what, GLint i, GLsizei small, GLsizei small_without_length, Get get) {
  char name[64];
  std::memset(name, '#', sizeof name);
  GLsizei length = -7;
  get(GLsizei(sizeof name), &length, name);
  std::printf("  %s %d: %.*s (%d)\n", what, i, int(std::clamp<GLsizei>(length, 0, 60)), name, length);
  std::memset(name, '#', 16);
  get(small, &length, name);
  std::printf("  %s %d in %d: %.*s (%d)\n", what, i, small, int(small) + 2, name, length);
  if (small_without_length) {
    std::memset(name, '#', 16);
    get(small_without_length, nullptr, name);
    std::printf("  %s %d in %d without length: %.16s\n", what, i, small_without_length, name);
  }
}

void print_blocks(GLuint p, const std::vector<const char*>& names) {
  GLint count = 0;
  gl.glGetProgramiv(p, GL_ACTIVE_UNIFORM_BLOCKS, &count);
  for (GLint i = 0; i < count + (local_only ? 0 : 1); ++i)
    print_indexed_name("uniform block", i, 2, 0, [&](GLsizei n, GLsizei* l, GLchar* name) {
      gl.glGetActiveUniformBlockName(p, GLuint(i), n, l, name);
    });
  print_by_name("uniform block index", p, names, gl.glGetUniformBlockIndex);
  print_error("the uniform block queries");
}

// glGetActiveUniformBlockiv of every block and pname (and, for GL, a block out of range,
// a pname it refuses); glUniformBlockBinding's effect is printed by the caller.
void print_block_parameters(GLuint p) {
  GLint count = 0;
  gl.glGetProgramiv(p, GL_ACTIVE_UNIFORM_BLOCKS, &count);
  struct Pname { GLenum pname; const char* name; };
#define P(pname) {pname, #pname}
  const Pname pnames[] = {P(GL_UNIFORM_BLOCK_BINDING), P(GL_UNIFORM_BLOCK_DATA_SIZE), P(GL_UNIFORM_BLOCK_NAME_LENGTH),
                          P(GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS), P(GL_UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER),
                          P(GL_UNIFORM_BLOCK_REFERENCED_BY_TESS_CONTROL_SHADER),
                          P(GL_UNIFORM_BLOCK_REFERENCED_BY_TESS_EVALUATION_SHADER),
                          P(GL_UNIFORM_BLOCK_REFERENCED_BY_GEOMETRY_SHADER),
                          P(GL_UNIFORM_BLOCK_REFERENCED_BY_FRAGMENT_SHADER),
                          P(GL_UNIFORM_BLOCK_REFERENCED_BY_COMPUTE_SHADER)};
#undef P
  for (GLint b = 0; b < count + (local_only ? 0 : 1); ++b) {
    std::printf("  uniform block %d:", b);
    for (const Pname& n : pnames) {
      GLint v = -7;
      gl.glGetActiveUniformBlockiv(p, GLuint(b), n.pname, &v);
      std::printf(" %d", v);
    }
    GLint active = 0;
    gl.glGetActiveUniformBlockiv(p, GLuint(b), GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &active);
    std::vector<GLint> indices(size_t(std::max(active, 0)) + 1, -7);
    gl.glGetActiveUniformBlockiv(p, GLuint(b), GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES, indices.data());
    std::printf(" indices:");
    for (GLint i : indices) std::printf(" %d", i);
    std::printf("\n");
  }
  if (!local_only) {
    GLint v = -7;
    gl.glGetActiveUniformBlockiv(p, 0, GL_TEXTURE_2D, &v);
    std::printf("  uniform block 0 GL_TEXTURE_2D: %d\n", v);
  }
  print_error("glGetActiveUniformBlockiv");
}

// glGetActiveUniformName of every uniform, and glGetUniformIndices of `names` one by one
// and all at once.
void print_uniform_names(GLuint p, const std::vector<const char*>& names) {
  GLint count = 0;
  gl.glGetProgramiv(p, GL_ACTIVE_UNIFORMS, &count);
  for (GLint i = 0; i < count + (local_only ? 0 : 1); ++i)
    print_indexed_name("uniform name", i, 3, 9, [&](GLsizei n, GLsizei* l, GLchar* name) {
      gl.glGetActiveUniformName(p, GLuint(i), n, l, name);
    });
  print_error("glGetActiveUniformName");
  std::vector<PaddedName> padded;
  for (const char* n : names) padded.emplace_back(n);
  std::vector<const GLchar*> all;
  for (const PaddedName& n : padded) {
    const GLchar* one = n.bytes;
    GLuint index = 12345;
    gl.glGetUniformIndices(p, 1, &one, &index);
    std::printf("  uniform index \"%s\": %u\n", n.bytes, index);
    all.push_back(n.bytes);
  }
  std::vector<GLuint> indices(all.size() + 1, 12345);
  if (!all.empty()) gl.glGetUniformIndices(p, GLsizei(all.size()), all.data(), indices.data());
  std::printf("  uniform indices of all:");
  for (GLuint i : indices) std::printf(" %u", i);
  std::printf("\n");
  print_error("glGetUniformIndices");
}

// glGetFragDataLocation of `locations`, glGetFragDataIndex of `indices`.
void print_fragment_data(GLuint p, const std::vector<const char*>& locations, const std::vector<const char*>& indices) {
  print_by_name("fragment data location", p, locations, gl.glGetFragDataLocation);
  print_by_name("fragment data index", p, indices, gl.glGetFragDataIndex);
  print_error("glGetFragData{Location,Index}");
}

// glGetTransformFeedbackVarying of every varying (and, for GL, one past the last).
void print_feedback_varyings(GLuint p) {
  GLint count = 0;
  gl.glGetProgramiv(p, GL_TRANSFORM_FEEDBACK_VARYINGS, &count);
  for (GLint i = 0; i < count + (local_only ? 0 : 1); ++i) {
    char name[64];
    std::memset(name, '#', sizeof name);
    GLsizei length = -7, size = -7;
    GLenum type = 0;
    gl.glGetTransformFeedbackVarying(p, GLuint(i), sizeof name, &length, &size, &type, name);
    std::printf("  feedback varying %d: %.*s (%d) size %d type 0x%x", i, int(std::clamp<GLsizei>(length, 0, 60)), name,
                length, size, type);
    std::memset(name, '#', 8);
    gl.glGetTransformFeedbackVarying(p, GLuint(i), 3, &length, nullptr, nullptr, name);
    std::printf(" in 3: %.8s (%d)\n", name, length);
  }
  print_error("glGetTransformFeedbackVarying");
}

// Names the cache answers, and (without --local) names it leaves to GL.
const std::vector<const char*> kUniformNames = {"mvp", "weights", "weights[0]", "weights[3]", "lights[1].position",
                                                "lights[1].intensity[1]", "lights[0].intensity", "aa[1][2]",
                                                "aa[0][0]", "Block.color", "Block.scales[2]", "Block.scales", "mvp[0]", "lights[0].position[0]",
                                                "tint", "Inst.v", "tex", "tex[1]", "nothere", "unused_uniform"};
const std::vector<const char*> kUniformNamesForGl = {
    "weights[4]", "lights", "lights[0]", "lights[2].position", "aa", "aa[1]", "aa[1][3]", "", "weights[01]", " mvp",
    "weights[ 1]", "weights[]", "mvp[1]", "mvp.x", "gl_ModelViewMatrix", "block.color", "tex[2]", "Inst[1].v",
    "weights[0][0]", "weights[0][1]", "tex[0][1]", "lights[1].position.x", "nothere.x", "nothere[0]"};
const std::vector<const char*> kAttributeNames = {"position", "normal", "uv", "uv[0]", "uv[1]", "basis", "nothere",
                                                  "basis[0]", "position[0]", "pair", "pair[0]", "pair[1]"};
const std::vector<const char*> kAttributeNamesForGl = {"uv[2]", "gl_Vertex", "", "normal ", "uv[0][0]", "position.x"};
const std::vector<const char*> kBlockNames = {"Block", "Plain", "Inst[0]", "Inst[1]", "Nope"};
const std::vector<const char*> kBlockNamesForGl = {"Inst", "Inst[2]", "block", "Block[0]", ""};

std::vector<const char*> names(const std::vector<const char*>& cached, const std::vector<const char*>& for_gl) {
  std::vector<const char*> all = cached;
  if (!local_only) all.insert(all.end(), for_gl.begin(), for_gl.end());
  return all;
}

// glGetUniformIndices: exact names and names no uniform begins (an array's base is GL's).
const std::vector<const char*> kIndexNames = {"mvp", "weights[0]", "lights[1].position", "Block.color", "tint",
                                              "tex[0]", "nothere", "unused_uniform", "Inst.v"};
// (Not "aa": Mesa reads past its NUL there, PaddedName, and glGetUniformIndices' names
// reach the server's GL without zero padding.)
const std::vector<const char*> kIndexNamesForGl = {"weights", "weights[2]", "tex", "lights", "", "gl_Color",
                                                   "mvp.x", "aa[1][2]"};
// glGetFragDataLocation answers elements too; glGetFragDataIndex exact names and absent ones.
const std::vector<const char*> kOutputNames = {"color", "extra", "extra[0]", "extra[1]", "nothere", "first", "second"};
const std::vector<const char*> kOutputIndexNames = {"color", "extra[0]", "nothere", "first", "second"};
const std::vector<const char*> kOutputNamesForGl = {"extra[2]", "color[0]", "color[1]", "extra.x", "gl_FragColor", "",
                                                    "extra[01]", "gl_FragData"};

struct Names {
  const std::vector<const char*>& attributes;
  const std::vector<const char*>& uniforms;
  const std::vector<const char*>& blocks;
  const std::vector<const char*>& uniform_indices = kIndexNames;
  const std::vector<const char*>& outputs = kOutputNames;
  const std::vector<const char*>& output_indices = kOutputIndexNames;
};
const Names kFullNames{kAttributeNames, kUniformNames, kBlockNames};
// The separable program's own names; the full program's have '.' or '[' and are not
// its variables: GL's to decide (Mesa matches names by prefix).
const std::vector<const char*> kSeparableUniformNames = {"offsets", "offsets[0]", "offsets[2]", "nothere", "mvp"};
const std::vector<const char*> kSeparableAttributeNames = {"position", "nothere"};
const std::vector<const char*> kSeparableBlockNames = {"Block", "Nope"};
const std::vector<const char*> kSeparableIndexNames = {"offsets[0]", "nothere", "mvp"};
const std::vector<const char*> kSeparableOutputNames = {"color", "first", "second", "nothere"};
const Names kSeparableNames{kSeparableAttributeNames, kSeparableUniformNames, kSeparableBlockNames,
                            kSeparableIndexNames,     kSeparableOutputNames,  kSeparableOutputNames};
// The dual-source program has no uniforms: "offsets[0]" is GL's to decide there.
const std::vector<const char*> kDualSourceUniformNames = {"nothere", "mvp", "offsets"};
const Names kDualSourceNames{kSeparableAttributeNames, kDualSourceUniformNames, kSeparableBlockNames,
                             kDualSourceUniformNames,  kSeparableOutputNames,   kSeparableOutputNames};

void print_program(const char* what, GLuint p, const Names& cached = kFullNames) {
  std::printf("program %s:\n", what);
  ++programs_queried;
  print_parameters(p);
  print_attached(p);
  GLint linked = 0;
  gl.glGetProgramiv(p, GL_LINK_STATUS, &linked);
  if (!linked && local_only) return;
  print_variables(p, false);
  print_variables(p, true);
  print_uniform_parameters(p);
  print_locations(p, false, names(cached.attributes, kAttributeNamesForGl));
  print_locations(p, true, names(cached.uniforms, kUniformNamesForGl));
  print_blocks(p, names(cached.blocks, kBlockNamesForGl));
  print_block_parameters(p);
  print_uniform_names(p, names(cached.uniform_indices, kIndexNamesForGl));
  print_fragment_data(p, names(cached.outputs, kOutputNamesForGl), names(cached.output_indices, kOutputNamesForGl));
  print_feedback_varyings(p);
  if (&cached != &kFullNames && !local_only) {  // the full program's names, all GL's here
    print_locations(p, false, kAttributeNames);
    print_locations(p, true, kUniformNames);
    print_blocks(p, kBlockNames);
  }
}

// A shader's queries: all cached once it is compiled (errors are GL's).
void print_shader(const char* what, GLuint s) {
  std::printf("shader %s:\n", what);
  ++programs_queried;
  std::printf("  glIsShader: %d\n", gl.glIsShader(s));
  struct Pname { GLenum pname; const char* name; };
#define P(pname) {pname, #pname}
  const Pname pnames[] = {P(GL_SHADER_TYPE), P(GL_DELETE_STATUS), P(GL_COMPILE_STATUS), P(GL_INFO_LOG_LENGTH),
                          P(GL_SHADER_SOURCE_LENGTH)};
#undef P
  for (const Pname& n : pnames) {
    GLint v = -12345;
    gl.glGetShaderiv(s, n.pname, &v);
    std::printf("  glGetShaderiv %s: %d\n", n.name, v);
  }
  if (!local_only) {
    GLint v = -12345;
    gl.glGetShaderiv(s, GL_LINK_STATUS, &v);
    std::printf("  glGetShaderiv GL_LINK_STATUS: %d\n", v);
  }
  print_error("glGetShaderiv");
  char text[4096];
  for (bool source : {false, true}) {
    auto get = source ? gl.glGetShaderSource : gl.glGetShaderInfoLog;
    const char* name = source ? "source" : "info log";
    std::memset(text, '#', sizeof text);
    GLsizei length = -7;
    get(s, sizeof text, &length, text);
    std::printf("  %s (%d): %.*s|\n", name, length, int(std::min<GLsizei>(std::max(length, 0), 120)), text);
    std::memset(text, '#', 8);
    get(s, 4, &length, text);
    std::printf("  %s in 4 (%d): %.8s|\n", name, length, text);
    get(s, 0, &length, text);
    std::printf("  %s in 0 (%d): %.8s|\n", name, length, text);
    get(s, 1, nullptr, text);
    std::printf("  %s in 1 without length: %.8s|\n", name, text);
    if (!local_only) {
      std::memset(text, '#', 8);
      get(s, -1, &length, text);
      std::printf("  %s in -1 (%d): %.8s|\n", name, length, text);
    }
    print_error(name);
  }
}

// Queries of names that are not linked programs: all GL's (errors included).
void print_not_programs(GLuint unlinked, GLuint shader_name) {
  const GLuint not_names[] = {unlinked, shader_name, 4711, 0};
  for (GLuint p : not_names) {
    // Labels, not the names: after deletes Mesa reuses the lowest free name and the
    // client never does (docs/decisions.md "Object names on the wire").
    std::printf("name %s:\n", p == unlinked ? "of the unlinked program" : p == shader_name ? "of a shader" : p ? "4711" : "0");
    GLint v = -12345;
    gl.glGetProgramiv(p, GL_LINK_STATUS, &v);
    std::printf("  glGetProgramiv GL_LINK_STATUS: %d\n", v);
    print_error("glGetProgramiv");
    std::printf("  glIsProgram: %d\n", gl.glIsProgram(p));
    std::printf("  uniform location \"mvp\": %d\n", gl.glGetUniformLocation(p, "mvp"));
    print_error("glGetUniformLocation");
    std::printf("  attribute location \"position\": %d\n", gl.glGetAttribLocation(p, "position"));
    print_error("glGetAttribLocation");
    char name[16] = "untouched";
    GLsizei length = -7;
    gl.glGetActiveUniform(p, 0, sizeof name, &length, nullptr, nullptr, name);
    std::printf("  active uniform 0: %s (%d)\n", name, length);
    print_error("glGetActiveUniform");
    std::printf("  uniform block index \"Block\": %u\n", gl.glGetUniformBlockIndex(p, "Block"));
    print_error("glGetUniformBlockIndex");
  }
}

// Calls GL refuses on a linked program.
void print_errors(GLuint p) {
  std::printf("errors of a linked program:\n");
  GLint v = -12345;
  gl.glGetProgramiv(p, GL_TEXTURE_2D, &v);
  std::printf("  glGetProgramiv GL_TEXTURE_2D: %d\n", v);
  print_error("glGetProgramiv(GL_TEXTURE_2D)");
  char name[16] = "untouched";
  GLsizei length = -7;
  gl.glGetActiveUniform(p, 0, -1, &length, nullptr, nullptr, name);
  std::printf("  glGetActiveUniform bufSize -1: %s (%d)\n", name, length);
  print_error("glGetActiveUniform(bufSize -1)");
  gl.glGetProgramInfoLog(p, -1, &length, name);
  std::printf("  glGetProgramInfoLog bufSize -1: %s (%d)\n", name, length);
  print_error("glGetProgramInfoLog(bufSize -1)");
  gl.glGetActiveUniformBlockName(p, 99, sizeof name, &length, name);
  std::printf("  glGetActiveUniformBlockName 99: %s (%d)\n", name, length);
  print_error("glGetActiveUniformBlockName(99)");
}

}  // namespace

int main(int argc, char** argv) {
  local_only = apps::take_flag(argc, argv, "--local");
  apps::Options options = apps::parse_options(argc, argv, "program_queries");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "program_queries", window, error)) {
    std::fprintf(stderr, "program_queries: %s\n", error.c_str());
    return 1;
  }
  gl.load();
  const GLuint full = program(kVertex, kFragment);
  const GLuint full_shaders[2] = {last_shaders[0], last_shaders[1]};
  print_shader("vertex", full_shaders[0]);
  print_shader("fragment", full_shaders[1]);
  print_program("full", full);
  // Linked again with another attribute binding: the cache must fetch anew.
  gl.glBindAttribLocation(full, 5, "normal");
  gl.glLinkProgram(full);
  print_program("full, relinked with normal at 5", full);
  gl.glValidateProgram(full);
  print_program("full, validated", full);
  // Block bindings set after the link: followed without a fetch (GL refuses a block or a
  // binding out of range, which must leave the cached one).
  gl.glUniformBlockBinding(full, 1, 5);
  gl.glUniformBlockBinding(full, 2, 7);
  if (!local_only) {
    gl.glUniformBlockBinding(full, 0, 100000);
    print_error("glUniformBlockBinding(binding 100000)");
    gl.glUniformBlockBinding(full, 99, 1);
    print_error("glUniformBlockBinding(block 99)");
  }
  --programs_queried;  // the same interface, no fetch
  print_program("full, validated, blocks bound", full);
  const GLuint feedback = program(kVertex, kFragment, {"c", "gl_Position"});
  print_program("with transform feedback", feedback);
  // Varyings given after the link change GL_TRANSFORM_FEEDBACK_VARYINGS (not the linked
  // ones): the cache fetches anew.
  const char* kOneVarying[] = {"c"};
  gl.glTransformFeedbackVaryings(feedback, 1, kOneVarying, GL_SEPARATE_ATTRIBS);
  print_program("with transform feedback, given other varyings", feedback);
  print_program("dual source", gl.glCreateShaderProgramv(GL_FRAGMENT_SHADER, 1, &kDualSource), kDualSourceNames);
  print_program("failed link", program(kVertex, kBadFragment));
  const char* kBroken = "#version 430\nvoid main() { undefined_call(); }\n";
  const GLuint broken = shader(GL_FRAGMENT_SHADER, kBroken);
  print_shader("that fails to compile", broken);
  // Compiled again with another source: the cache must fetch anew.
  gl.glShaderSource(broken, 1, &kFragment, nullptr);
  print_shader("given a new source", broken);
  gl.glCompileShader(broken);
  print_shader("compiled again", broken);
  const GLuint never_linked = gl.glCreateProgram();
  print_program("never linked", never_linked);
  print_program("separable", gl.glCreateShaderProgramv(GL_FRAGMENT_SHADER, 1, &kSeparable), kSeparableNames);
  if (!local_only) {
    print_errors(full);
    print_not_programs(never_linked, shader(GL_VERTEX_SHADER, kVertex));
    // A program deleted while in use stays a program until it is no longer used.
    gl.glUseProgram(full);
    gl.glDeleteProgram(full);
    print_program("deleted while in use", full);
    gl.glUseProgram(0);
    print_program("deleted, no longer in use", full);
    // A shader deleted while attached stays a shader (GL_DELETE_STATUS) until detached.
    const GLuint attached = program(kVertex, kFragment);
    gl.glDeleteShader(last_shaders[0]);
    print_shader("deleted while attached", last_shaders[0]);
    gl.glDetachShader(attached, last_shaders[0]);
    print_shader("deleted, then detached", last_shaders[0]);
    print_shader("of the deleted program (not deleted itself)", full_shaders[0]);
  }
  std::printf("programs and shaders queried after a link or compile: %d\n", programs_queried);
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
