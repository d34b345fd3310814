// program_resources: links a geometry program (with subroutines), a tessellation
// program, a compute program (shader storage blocks, buffer variables, atomic counters),
// a transform feedback program with two buffers, a separable geometry program and one
// given parameters after its link, and prints, one line each, every glGetProgramiv pname
// (the stage pnames of record version 4 among them) and the ARB_program_interface_query
// family of every interface: glGetProgramInterfaceiv, glGetProgramResourceName,
// glGetProgramResourceiv of every property, glGetProgramResourceIndex,
// glGetProgramResourceLocation and glGetProgramResourceLocationIndex. The oracle of
// net.send_answers_program_resource_queries_locally (tests/net/net-scenario
// program-resources), as tests/net/program_queries is:
// - `--local` asks only what the send SPU's program cache answers: the lines equal native
//   ones with exactly one round trip per program queried after a link;
// - without it also what GL refuses (a property or pname of another interface, an index
//   past the last, propCount 0, a negative bufSize, a stage pname of a stage the program
//   lacks, an unlinked program) with glGetError after each: equal to native line for line.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app_common.h"
#include "gl_program.h"

namespace {

#define FUNCTIONS(X)                                                      \
  X(PFNGLCREATESHADERPROC, glCreateShader)                                \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                                \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                              \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                              \
  X(PFNGLCREATESHADERPROGRAMVPROC, glCreateShaderProgramv)                \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                                \
  X(PFNGLDETACHSHADERPROC, glDetachShader)                                \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                  \
  X(PFNGLPROGRAMPARAMETERIPROC, glProgramParameteri)                      \
  X(PFNGLTRANSFORMFEEDBACKVARYINGSPROC, glTransformFeedbackVaryings)      \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                                \
  X(PFNGLGETPROGRAMINTERFACEIVPROC, glGetProgramInterfaceiv)              \
  X(PFNGLGETPROGRAMRESOURCENAMEPROC, glGetProgramResourceName)            \
  X(PFNGLGETPROGRAMRESOURCEIVPROC, glGetProgramResourceiv)                \
  X(PFNGLGETPROGRAMRESOURCEINDEXPROC, glGetProgramResourceIndex)          \
  X(PFNGLGETPROGRAMRESOURCELOCATIONPROC, glGetProgramResourceLocation)    \
  X(PFNGLGETPROGRAMRESOURCELOCATIONINDEXPROC, glGetProgramResourceLocationIndex)
APPS_GL_TABLE(FUNCTIONS);
#undef FUNCTIONS
Gl gl;
bool local_only = false;   // --local: only what the program cache answers
int programs_queried = 0;  // programs queried after a link (one fetch each)
bool ask_refused = true;   // without --local: properties GL refuses too (the first programs)

const char* kVertex = R"(#version 450
in vec4 position;
in vec2 uv[2];
out vec4 v_color;
void main() { v_color = position + vec4(uv[0], uv[1]); gl_Position = position; })";
// The vertex stage of a program without geometry: it writes what kFragment reads.
const char* kVertexToFragment = R"(#version 450
in vec4 position;
out vec4 g_color;
void main() { g_color = position; gl_Position = position; })";
const char* kGeometry = R"(#version 450
layout(triangles, invocations = 2) in;
layout(triangle_strip, max_vertices = 3) out;
in vec4 v_color[];
out vec4 g_color;
uniform float g_scale;
void main() {
  for (int i = 0; i < 3; ++i) {
    g_color = v_color[i] * g_scale;
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
})";
// Subroutines: two types, an array of subroutine uniforms.
const char* kSubroutineFragment = R"(#version 450
in vec4 g_color;
out vec4 color;
layout(location = 2) out vec4 extra[2];
subroutine vec4 Shade(vec4 c);
subroutine(Shade) vec4 plain(vec4 c) { return c; }
subroutine(Shade) vec4 inverted(vec4 c) { return 1.0 - c; }
subroutine vec4 Other(vec4 c);
subroutine(Other) vec4 other_one(vec4 c) { return c * 0.5; }
subroutine uniform Shade shade;
subroutine uniform Shade shades[2];
subroutine uniform Other other;
void main() {
  color = shade(g_color) + shades[1](g_color) + other(g_color);
  extra[0] = g_color;
  extra[1] = -g_color;
})";
const char* kTessControl = R"(#version 450
layout(vertices = 3) out;
in vec4 v_color[];
out vec4 tc_color[];
patch out vec4 patch_tint;
void main() {
  tc_color[gl_InvocationID] = v_color[gl_InvocationID];
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  patch_tint = vec4(1.0);
  gl_TessLevelOuter[0] = 1.0;
  gl_TessLevelOuter[1] = 1.0;
  gl_TessLevelOuter[2] = 1.0;
  gl_TessLevelInner[0] = 1.0;
})";
const char* kTessEvaluation = R"(#version 450
layout(triangles, fractional_odd_spacing, cw, point_mode) in;
in vec4 tc_color[];
patch in vec4 patch_tint;
out vec4 g_color;
void main() {
  g_color = tc_color[0] * gl_TessCoord.x + patch_tint;
  gl_Position = gl_in[0].gl_Position * gl_TessCoord.x + gl_in[1].gl_Position * gl_TessCoord.y +
                gl_in[2].gl_Position * gl_TessCoord.z;
})";
const char* kFragment = R"(#version 450
in vec4 g_color;
layout(location = 0, index = 0) out vec4 color;
layout(location = 0, index = 1) out vec4 second;
void main() { color = g_color; second = -g_color; })";
const char* kCompute = R"(#version 450
layout(local_size_x = 4, local_size_y = 2, local_size_z = 1) in;
struct Item { vec4 v; float w[2]; };
layout(std430, binding = 3) buffer Data { uint count; Item items[4]; float tail[]; } data;
layout(std430, binding = 5) buffer Other { mat4 m; } others[2];
layout(binding = 1, offset = 4) uniform atomic_uint hits;
layout(binding = 1) uniform atomic_uint more[2];
layout(binding = 2) uniform atomic_uint third;
layout(std140, binding = 4) uniform Params { uvec2 stride; } params;
uniform uint base;
void main() {
  uint i = atomicCounterIncrement(hits) + atomicCounterIncrement(more[1]) + atomicCounterIncrement(third);
  data.items[i % 4u].v = others[1].m[0] + vec4(data.tail[i] + data.items[0].w[1]);
  data.count = i + params.stride.x + base;
})";
// Transform feedback into two buffers (gl_NextBuffer), a uniform block, a matrix.
const char* kFeedbackVertex = R"(#version 450
in vec4 position;
in vec2 uv[2];
out vec4 a;
out float b[2];
out vec3 c;
layout(std140, binding = 2) uniform Block { vec4 tint; mat3 rot; } blk;
void main() {
  a = position + blk.tint;
  b[0] = uv[0].x;
  b[1] = uv[1].y;
  c = blk.rot[0];
  gl_Position = position;
})";
const char* kFeedbackFragment = R"(#version 450
in vec4 a;
in float b[2];
in vec3 c;
out vec4 color;
void main() { color = a + vec4(b[0], b[1], c.x, 1.0); })";
// Links (both compile) but fails: the fragment shader reads an input nothing writes.
const char* kBadFragment = R"(#version 450
in vec4 never_written;
out vec4 color;
void main() { color = never_written; })";

void print_error(const char* what) {
  if (!local_only) std::printf("  glGetError after %s: 0x%x\n", what, glGetError());
}

std::vector<GLuint> last_shaders;  // program()'s, in the order given

GLuint program(const std::vector<std::pair<GLenum, const char*>>& stages, const std::vector<const char*>& feedback = {}) {
  GLuint p = gl.glCreateProgram();
  last_shaders.clear();
  for (const auto& [kind, source] : stages) {
    GLuint s = gl.glCreateShader(kind);
    gl.glShaderSource(s, 1, &source, nullptr);
    gl.glCompileShader(s);
    gl.glAttachShader(p, s);
    last_shaders.push_back(s);
  }
  if (!feedback.empty())
    gl.glTransformFeedbackVaryings(p, GLsizei(feedback.size()), feedback.data(), GL_INTERLEAVED_ATTRIBS);
  gl.glLinkProgram(p);
  return p;
}

#define E(e) {e, #e}
struct Named { GLenum value; const char* name; };
constexpr uint32_t V = GL_VERTEX_SHADER_BIT, TC = GL_TESS_CONTROL_SHADER_BIT, TE = GL_TESS_EVALUATION_SHADER_BIT,
                   G = GL_GEOMETRY_SHADER_BIT, F = GL_FRAGMENT_SHADER_BIT, C = GL_COMPUTE_SHADER_BIT;

// Every glGetProgramiv pname, with the stage it needs (0: none).
struct ProgramPname { GLenum pname; const char* name; uint32_t stage; };
const ProgramPname kProgramPnames[] = {
    {GL_LINK_STATUS, "GL_LINK_STATUS", 0}, {GL_ACTIVE_UNIFORMS, "GL_ACTIVE_UNIFORMS", 0},
    {GL_ACTIVE_ATOMIC_COUNTER_BUFFERS, "GL_ACTIVE_ATOMIC_COUNTER_BUFFERS", 0},
    {GL_PROGRAM_SEPARABLE, "GL_PROGRAM_SEPARABLE", 0},
    {GL_PROGRAM_BINARY_RETRIEVABLE_HINT, "GL_PROGRAM_BINARY_RETRIEVABLE_HINT", 0},
    {GL_PROGRAM_BINARY_LENGTH, "GL_PROGRAM_BINARY_LENGTH", 0},
    {GL_TRANSFORM_FEEDBACK_VARYINGS, "GL_TRANSFORM_FEEDBACK_VARYINGS", 0},
    {GL_GEOMETRY_VERTICES_OUT, "GL_GEOMETRY_VERTICES_OUT", G}, {GL_GEOMETRY_INPUT_TYPE, "GL_GEOMETRY_INPUT_TYPE", G},
    {GL_GEOMETRY_OUTPUT_TYPE, "GL_GEOMETRY_OUTPUT_TYPE", G},
    {GL_GEOMETRY_SHADER_INVOCATIONS, "GL_GEOMETRY_SHADER_INVOCATIONS", G},
    {GL_TESS_CONTROL_OUTPUT_VERTICES, "GL_TESS_CONTROL_OUTPUT_VERTICES", TC},
    {GL_TESS_GEN_MODE, "GL_TESS_GEN_MODE", TE}, {GL_TESS_GEN_SPACING, "GL_TESS_GEN_SPACING", TE},
    {GL_TESS_GEN_VERTEX_ORDER, "GL_TESS_GEN_VERTEX_ORDER", TE},
    {GL_TESS_GEN_POINT_MODE, "GL_TESS_GEN_POINT_MODE", TE},
    {GL_COMPUTE_WORK_GROUP_SIZE, "GL_COMPUTE_WORK_GROUP_SIZE", C}};

// Every property; per interface the ones GL accepts there (the oracle's own list: GL
// refuses the others, which only the run without --local asks).
const Named kProperties[] = {
    E(GL_NAME_LENGTH), E(GL_TYPE), E(GL_ARRAY_SIZE), E(GL_OFFSET), E(GL_BLOCK_INDEX), E(GL_ARRAY_STRIDE),
    E(GL_MATRIX_STRIDE), E(GL_IS_ROW_MAJOR), E(GL_ATOMIC_COUNTER_BUFFER_INDEX), E(GL_BUFFER_BINDING),
    E(GL_BUFFER_DATA_SIZE), E(GL_NUM_ACTIVE_VARIABLES), E(GL_ACTIVE_VARIABLES), E(GL_REFERENCED_BY_VERTEX_SHADER),
    E(GL_REFERENCED_BY_TESS_CONTROL_SHADER), E(GL_REFERENCED_BY_TESS_EVALUATION_SHADER),
    E(GL_REFERENCED_BY_GEOMETRY_SHADER), E(GL_REFERENCED_BY_FRAGMENT_SHADER), E(GL_REFERENCED_BY_COMPUTE_SHADER),
    E(GL_TOP_LEVEL_ARRAY_SIZE), E(GL_TOP_LEVEL_ARRAY_STRIDE), E(GL_LOCATION), E(GL_LOCATION_INDEX),
    E(GL_LOCATION_COMPONENT), E(GL_IS_PER_PATCH), E(GL_NUM_COMPATIBLE_SUBROUTINES), E(GL_COMPATIBLE_SUBROUTINES),
    E(GL_TRANSFORM_FEEDBACK_BUFFER_INDEX), E(GL_TRANSFORM_FEEDBACK_BUFFER_STRIDE)};
const Named kInterfacePnames[] = {E(GL_ACTIVE_RESOURCES), E(GL_MAX_NAME_LENGTH), E(GL_MAX_NUM_ACTIVE_VARIABLES),
                                  E(GL_MAX_NUM_COMPATIBLE_SUBROUTINES)};
const std::vector<GLenum> kReferenced = {GL_REFERENCED_BY_VERTEX_SHADER, GL_REFERENCED_BY_TESS_CONTROL_SHADER,
                                         GL_REFERENCED_BY_TESS_EVALUATION_SHADER, GL_REFERENCED_BY_GEOMETRY_SHADER,
                                         GL_REFERENCED_BY_FRAGMENT_SHADER, GL_REFERENCED_BY_COMPUTE_SHADER};
struct InterfaceKind {
  Named interface;
  std::vector<GLenum> pnames;      // glGetProgramInterfaceiv's accepted pnames
  std::vector<GLenum> properties;  // glGetProgramResourceiv's accepted properties
  bool named, located, location_index;
};
std::vector<GLenum> with_referenced(std::vector<GLenum> v) {
  v.insert(v.end(), kReferenced.begin(), kReferenced.end());
  return v;
}
const std::vector<GLenum> kNamed = {GL_ACTIVE_RESOURCES, GL_MAX_NAME_LENGTH};
const std::vector<GLenum> kBlocks = {GL_ACTIVE_RESOURCES, GL_MAX_NAME_LENGTH, GL_MAX_NUM_ACTIVE_VARIABLES};
const std::vector<GLenum> kSubroutineUniformProps = {GL_NAME_LENGTH, GL_ARRAY_SIZE, GL_LOCATION,
                                                     GL_NUM_COMPATIBLE_SUBROUTINES, GL_COMPATIBLE_SUBROUTINES};
const std::vector<GLenum> kSubroutineUniformPnames = {GL_ACTIVE_RESOURCES, GL_MAX_NAME_LENGTH,
                                                      GL_MAX_NUM_COMPATIBLE_SUBROUTINES};
const std::vector<InterfaceKind>& interfaces() {
  static const std::vector<InterfaceKind> kinds = {
      {E(GL_UNIFORM), kNamed,
       with_referenced({GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_OFFSET, GL_BLOCK_INDEX, GL_ARRAY_STRIDE,
                        GL_MATRIX_STRIDE, GL_IS_ROW_MAJOR, GL_ATOMIC_COUNTER_BUFFER_INDEX, GL_LOCATION}),
       true, true, false},
      {E(GL_UNIFORM_BLOCK), kBlocks,
       with_referenced({GL_NAME_LENGTH, GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES,
                        GL_ACTIVE_VARIABLES}),
       true, false, false},
      {E(GL_PROGRAM_INPUT), kNamed,
       with_referenced({GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_LOCATION, GL_LOCATION_COMPONENT, GL_IS_PER_PATCH}),
       true, true, false},
      {E(GL_PROGRAM_OUTPUT), kNamed,
       with_referenced({GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_LOCATION, GL_LOCATION_COMPONENT, GL_IS_PER_PATCH,
                        GL_LOCATION_INDEX}),
       true, true, true},
      {E(GL_TRANSFORM_FEEDBACK_VARYING), kNamed,
       {GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_OFFSET, GL_TRANSFORM_FEEDBACK_BUFFER_INDEX}, true, false, false},
      {E(GL_TRANSFORM_FEEDBACK_BUFFER), {GL_ACTIVE_RESOURCES, GL_MAX_NUM_ACTIVE_VARIABLES},
       {GL_BUFFER_BINDING, GL_NUM_ACTIVE_VARIABLES, GL_ACTIVE_VARIABLES, GL_TRANSFORM_FEEDBACK_BUFFER_STRIDE}, false,
       false, false},
      {E(GL_BUFFER_VARIABLE), kNamed,
       with_referenced({GL_NAME_LENGTH, GL_TYPE, GL_ARRAY_SIZE, GL_OFFSET, GL_BLOCK_INDEX, GL_ARRAY_STRIDE,
                        GL_MATRIX_STRIDE, GL_IS_ROW_MAJOR, GL_TOP_LEVEL_ARRAY_SIZE, GL_TOP_LEVEL_ARRAY_STRIDE}),
       true, false, false},
      {E(GL_SHADER_STORAGE_BLOCK), kBlocks,
       with_referenced({GL_NAME_LENGTH, GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES,
                        GL_ACTIVE_VARIABLES}),
       true, false, false},
      {E(GL_ATOMIC_COUNTER_BUFFER), {GL_ACTIVE_RESOURCES, GL_MAX_NUM_ACTIVE_VARIABLES},
       with_referenced({GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE, GL_NUM_ACTIVE_VARIABLES, GL_ACTIVE_VARIABLES}), false,
       false, false},
      {E(GL_VERTEX_SUBROUTINE), kNamed, {GL_NAME_LENGTH}, true, false, false},
      {E(GL_GEOMETRY_SUBROUTINE), kNamed, {GL_NAME_LENGTH}, true, false, false},
      {E(GL_FRAGMENT_SUBROUTINE), kNamed, {GL_NAME_LENGTH}, true, false, false},
      {E(GL_COMPUTE_SUBROUTINE), kNamed, {GL_NAME_LENGTH}, true, false, false},
      {E(GL_FRAGMENT_SUBROUTINE_UNIFORM), kSubroutineUniformPnames, kSubroutineUniformProps, true, true, false},
      {E(GL_VERTEX_SUBROUTINE_UNIFORM), kSubroutineUniformPnames, kSubroutineUniformProps, true, true, false},
      {E(GL_TESS_EVALUATION_SUBROUTINE_UNIFORM), kSubroutineUniformPnames, kSubroutineUniformProps, true, true,
       false},
  };
  return kinds;
}
#undef E

bool has(const std::vector<GLenum>& v, GLenum e) { return std::find(v.begin(), v.end(), e) != v.end(); }

void print_values(const char* what, GLsizei length, const GLint* values, size_t shown) {
  std::printf("  %s (%d):", what, length);
  for (size_t i = 0; i < shown; ++i) std::printf(" %d", values[i]);
  std::printf("\n");
}

void print_parameters(GLuint p, uint32_t stages) {
  GLint linked = 0;
  gl.glGetProgramiv(p, GL_LINK_STATUS, &linked);
  for (const ProgramPname& n : kProgramPnames) {
    if (local_only && (!linked || (n.stage && !(stages & n.stage)))) continue;
    GLint v[4] = {-12345, -12345, -12345, -12345};
    gl.glGetProgramiv(p, n.pname, v);
    // (The binary's length is the driver's: whether it is 0 is what is compared.)
    if (n.pname == GL_PROGRAM_BINARY_LENGTH) std::printf("  glGetProgramiv %s: %s\n", n.name, v[0] ? "non-zero" : "0");
    else std::printf("  glGetProgramiv %s: %d %d %d %d\n", n.name, v[0], v[1], v[2], v[3]);
    print_error(n.name);
  }
}

// A name, asked from zero-filled memory (Mesa may read past a name's NUL:
// tests/net/program_queries.cpp, PaddedName).
struct PaddedName {
  char bytes[256] = {};
  explicit PaddedName(const std::string& name) { std::strncpy(bytes, name.c_str(), sizeof bytes - 1); }
};

void print_by_name(GLuint p, const InterfaceKind& kind, const std::string& name) {
  const PaddedName padded(name);
  if (local_only && name.rfind("gl_", 0) == 0) return;  // GL's to find
  if (kind.named || !local_only)
    std::printf("  index of \"%s\": %u\n", name.c_str(), gl.glGetProgramResourceIndex(p, kind.interface.value, padded.bytes));
  if (kind.located || !local_only)
    std::printf("  location of \"%s\": %d\n", name.c_str(),
                gl.glGetProgramResourceLocation(p, kind.interface.value, padded.bytes));
  if (kind.location_index || !local_only)
    std::printf("  location index of \"%s\": %d\n", name.c_str(),
                gl.glGetProgramResourceLocationIndex(p, kind.interface.value, padded.bytes));
  print_error("the queries by name");
}

void print_resource(GLuint p, const InterfaceKind& kind, GLuint index, GLuint count) {
  const GLenum interface = kind.interface.value;
  std::printf(" %s %u:\n", kind.interface.name, index);
  std::string name;
  if (kind.named || !local_only) {
    char text[128];
    std::memset(text, '#', sizeof text);
    GLsizei length = -7;
    gl.glGetProgramResourceName(p, interface, index, sizeof text, &length, text);
    name.assign(text, size_t(std::clamp<GLsizei>(length, 0, 120)));
    std::printf("  name (%d): %s\n", length, name.c_str());
    std::memset(text, '#', 8);
    gl.glGetProgramResourceName(p, interface, index, 3, &length, text);
    std::printf("  name in 3 (%d): %.5s\n", length, text);
    std::memset(text, '#', 8);
    gl.glGetProgramResourceName(p, interface, index, 2, nullptr, text);
    std::printf("  name in 2 without length: %.5s\n", text);
    print_error("glGetProgramResourceName");
  }
  for (const Named& prop : kProperties) {
    // (Properties GL refuses: of the first resource and the one past the last only.)
    if ((local_only || index > 0 || !ask_refused) && !has(kind.properties, prop.value)) continue;
    GLint values[16];
    std::fill(std::begin(values), std::end(values), -7);
    GLsizei length = -7;
    gl.glGetProgramResourceiv(p, interface, index, 1, &prop.value, 16, &length, values);
    print_values(prop.name, length, values, size_t(std::clamp<GLsizei>(length, 1, 16)));
    // (One glGetError for the accepted properties, one after each refused one.)
    if (!has(kind.properties, prop.value)) print_error(prop.name);
  }
  print_error("the accepted properties");
  // All accepted properties at once, and the first two into one value.
  GLint values[128];
  std::fill(std::begin(values), std::end(values), -7);
  GLsizei length = -7;
  gl.glGetProgramResourceiv(p, interface, index, GLsizei(kind.properties.size()), kind.properties.data(), 128, &length,
                            values);
  print_values("all properties", length, values, size_t(std::clamp<GLsizei>(length, 1, 120)));
  std::fill(std::begin(values), std::end(values), -7);
  gl.glGetProgramResourceiv(p, interface, index, GLsizei(std::min<size_t>(2, kind.properties.size())),
                            kind.properties.data(), 1, nullptr, values);
  print_values("two properties in 1", -1, values, 3);
  print_error("glGetProgramResourceiv");
  if (!local_only) {
    gl.glGetProgramResourceiv(p, interface, index, 0, kind.properties.data(), 16, &length, values);
    print_error("glGetProgramResourceiv(propCount 0)");
    gl.glGetProgramResourceiv(p, interface, index, 1, kind.properties.data(), -1, &length, values);
    print_error("glGetProgramResourceiv(bufSize -1)");
  }
  if (!name.empty()) print_by_name(p, kind, name);
}

void print_interfaces(GLuint p) {
  for (const InterfaceKind& kind : interfaces()) {
    GLint count = 0;
    for (const Named& pname : kInterfacePnames) {
      if (local_only && !has(kind.pnames, pname.value)) continue;
      GLint v = -7;
      gl.glGetProgramInterfaceiv(p, kind.interface.value, pname.value, &v);
      std::printf("  %s %s: %d\n", kind.interface.name, pname.name, v);
      print_error("glGetProgramInterfaceiv");
      if (pname.value == GL_ACTIVE_RESOURCES) count = std::max(v, 0);
    }
    for (GLint i = 0; i < count + (local_only ? 0 : 1); ++i) print_resource(p, kind, GLuint(i), GLuint(count));
    // Names no resource has (and, for GL, names it decides: empty, an array's base).
    const std::vector<std::string> absent = {"nothere", "also_absent"};
    const std::vector<std::string> for_gl = {"", "gl_Position", "nothere[0]"};
    for (const std::string& n : absent) print_by_name(p, kind, n);
    if (!local_only)
      for (const std::string& n : for_gl) print_by_name(p, kind, n);
  }
}

void print_program(const char* what, GLuint p, uint32_t stages) {
  std::printf("program %s:\n", what);
  ++programs_queried;
  print_parameters(p, stages);
  GLint linked = 0;
  gl.glGetProgramiv(p, GL_LINK_STATUS, &linked);
  if (linked || !local_only) print_interfaces(p);
}

}  // namespace

int main(int argc, char** argv) {
  local_only = apps::take_flag(argc, argv, "--local");
  apps::Options options = apps::parse_options(argc, argv, "program_resources");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "program_resources", window, error)) {
    std::fprintf(stderr, "program_resources: %s\n", error.c_str());
    return 1;
  }
  gl.load();
  std::printf("GL_VERSION: %s\n", reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  print_program("geometry", program({{GL_VERTEX_SHADER, kVertex}, {GL_GEOMETRY_SHADER, kGeometry},
                                     {GL_FRAGMENT_SHADER, kSubroutineFragment}}),
                V | G | F);
  print_program("tessellation", program({{GL_VERTEX_SHADER, kVertex}, {GL_TESS_CONTROL_SHADER, kTessControl},
                                         {GL_TESS_EVALUATION_SHADER, kTessEvaluation},
                                         {GL_FRAGMENT_SHADER, kFragment}}),
                V | TC | TE | F);
  print_program("compute", program({{GL_COMPUTE_SHADER, kCompute}}), C);
  const GLuint feedback = program({{GL_VERTEX_SHADER, kFeedbackVertex}, {GL_FRAGMENT_SHADER, kFeedbackFragment}},
                                  {"a", "b", "gl_NextBuffer", "c", "gl_Position"});
  print_program("transform feedback", feedback, V | F);
  // Parameters given after the link: the cached GL_PROGRAM_SEPARABLE and binary hint are
  // fetched anew.
  gl.glProgramParameteri(feedback, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
  gl.glProgramParameteri(feedback, GL_PROGRAM_SEPARABLE, GL_TRUE);
  print_program("transform feedback, given parameters", feedback, V | F);
  ask_refused = false;  // (the same interfaces as above: CI's time)
  print_program("separable geometry", gl.glCreateShaderProgramv(GL_GEOMETRY_SHADER, 1, &kGeometry), G);
  // Shaders detached after the link leave its stages as they were.
  const GLuint relinked = program({{GL_VERTEX_SHADER, kVertex}, {GL_GEOMETRY_SHADER, kGeometry},
                                   {GL_FRAGMENT_SHADER, kFragment}});
  const GLuint vertex_shader = last_shaders[0], geometry_shader = last_shaders[1];
  print_program("geometry, before detaching", relinked, V | G | F);
  if (!local_only) {
    // The interface changes only with the next link (the queries go on answering the old one).
    gl.glDetachShader(relinked, geometry_shader);
    print_program("geometry, a shader detached", relinked, V | G | F);
    // (A failed relink would leave Mesa 22.3 reading freed memory for
    // GL_TRANSFORM_FEEDBACK_VARYINGS: the new vertex shader writes what kFragment reads.)
    gl.glDetachShader(relinked, vertex_shader);
    GLuint vs = gl.glCreateShader(GL_VERTEX_SHADER);
    gl.glShaderSource(vs, 1, &kVertexToFragment, nullptr);
    gl.glCompileShader(vs);
    gl.glAttachShader(relinked, vs);
    gl.glLinkProgram(relinked);
    print_program("geometry, detached and relinked without it", relinked, V | F);
    print_program("failed link", program({{GL_VERTEX_SHADER, kVertex}, {GL_FRAGMENT_SHADER, kBadFragment}}), 0);
  }
  std::printf("programs and shaders queried after a link or compile: %d\n", programs_queried);
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
