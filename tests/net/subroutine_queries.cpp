// subroutine_queries: links programs with subroutines in the vertex and fragment stages
// (two subroutine types, a subroutine of both, a subroutine uniform array) and in the
// tessellation evaluation and geometry stages, and prints, one line each, the
// ARB_shader_subroutine queries of every stage: glGetProgramStageiv's five pnames,
// glGetActiveSubroutineName, glGetSubroutineIndex, glGetActiveSubroutineUniformName,
// glGetActiveSubroutineUniformiv's four pnames, glGetSubroutineUniformLocation, and the
// context's selections (glGetUniformSubroutineuiv) after glUseProgram, after
// glUniformSubroutinesuiv (accepted, and refused part way: Mesa keeps the indices before
// the refused one), and after glUseProgram again (Mesa's defaults). The oracle of
// net.send_answers_subroutine_queries_locally (tests/net/net-scenario subroutine-queries),
// as tests/net/program_queries is:
// - `--local` asks only what the send SPU's program cache answers: the lines equal native
//   ones with exactly one round trip per program queried after a link;
// - without it also a program with explicit subroutine indices (GL's to answer) and what
//   GL refuses (a stage the program lacks, a shader type GL refuses,
//   an index or location past the last, a pname GL refuses, a shader's name, an unlinked
//   program, a negative bufSize) with glGetError after each: equal to native line for line.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app_common.h"
#include "gl_program.h"

namespace {

#define FUNCTIONS(X)                                                            \
  X(PFNGLCREATESHADERPROC, glCreateShader)                                      \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                                      \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                                    \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                                    \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                                      \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                        \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                                          \
  X(PFNGLGETPROGRAMSTAGEIVPROC, glGetProgramStageiv)                            \
  X(PFNGLGETSUBROUTINEINDEXPROC, glGetSubroutineIndex)                          \
  X(PFNGLGETSUBROUTINEUNIFORMLOCATIONPROC, glGetSubroutineUniformLocation)      \
  X(PFNGLGETACTIVESUBROUTINENAMEPROC, glGetActiveSubroutineName)                \
  X(PFNGLGETACTIVESUBROUTINEUNIFORMNAMEPROC, glGetActiveSubroutineUniformName)  \
  X(PFNGLGETACTIVESUBROUTINEUNIFORMIVPROC, glGetActiveSubroutineUniformiv)      \
  X(PFNGLUNIFORMSUBROUTINESUIVPROC, glUniformSubroutinesuiv)                    \
  X(PFNGLGETUNIFORMSUBROUTINEUIVPROC, glGetUniformSubroutineuiv)
APPS_GL_TABLE(FUNCTIONS);
#undef FUNCTIONS
Gl gl;
bool local_only = false;   // --local: only what the program cache answers
int programs_queried = 0;  // programs queried after a link (one fetch each)

const char* kVertex = R"(#version 450
in vec4 position;
out vec4 v_color;
subroutine vec4 Move(vec4 p);
subroutine(Move) vec4 stay(vec4 p) { return p; }
subroutine(Move) vec4 flip(vec4 p) { return -p; }
subroutine(Move) vec4 half_way(vec4 p) { return p * 0.5; }
subroutine uniform Move move;
void main() { v_color = position; gl_Position = move(position); })";
// Two types, a subroutine of both, an array of subroutine uniforms.
const char* kFragment = R"(#version 450
in vec4 v_color;
out vec4 color;
subroutine vec4 Shade(vec4 c);
subroutine vec4 Other(vec4 c);
subroutine(Shade) vec4 plain(vec4 c) { return c; }
subroutine(Other) vec4 other_one(vec4 c) { return c * 0.5; }
subroutine(Shade, Other) vec4 either_kind(vec4 c) { return c * 0.25; }
subroutine(Shade) vec4 inverted(vec4 c) { return 1.0 - c; }
subroutine uniform Other other;
subroutine uniform Shade shades[3];
subroutine uniform Shade shade;
void main() { color = shade(v_color) + shades[1](v_color) + shades[2](v_color) + other(v_color); })";
const char* kPassVertex = R"(#version 450
in vec4 position;
out vec4 v_color;
void main() { v_color = position; gl_Position = position; })";
const char* kTessControl = R"(#version 450
layout(vertices = 3) out;
in vec4 v_color[];
out vec4 tc_color[];
void main() {
  tc_color[gl_InvocationID] = v_color[gl_InvocationID];
  gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
  gl_TessLevelOuter[0] = 1.0;
  gl_TessLevelOuter[1] = 1.0;
  gl_TessLevelOuter[2] = 1.0;
  gl_TessLevelInner[0] = 1.0;
})";
const char* kTessEvaluation = R"(#version 450
layout(triangles) in;
in vec4 tc_color[];
out vec4 te_color;
subroutine vec4 Weigh(vec4 a, vec4 b);
subroutine(Weigh) vec4 first_one(vec4 a, vec4 b) { return a; }
subroutine(Weigh) vec4 sum_of(vec4 a, vec4 b) { return a + b; }
subroutine uniform Weigh weighs[2];
void main() {
  te_color = weighs[0](tc_color[0], tc_color[1]) + weighs[1](tc_color[1], tc_color[2]);
  gl_Position = gl_in[0].gl_Position * gl_TessCoord.x + gl_in[1].gl_Position * gl_TessCoord.y +
                gl_in[2].gl_Position * gl_TessCoord.z;
})";
const char* kGeometry = R"(#version 450
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec4 te_color[];
out vec4 v_color;
subroutine float Scale();
subroutine(Scale) float unit_scale() { return 1.0; }
subroutine(Scale) float double_scale() { return 2.0; }
subroutine uniform Scale scale_by;
subroutine uniform Scale scale_again;
void main() {
  for (int i = 0; i < 3; ++i) {
    v_color = te_color[i] * scale_by() * scale_again();
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
})";
// Explicit indices in another order than the declarations' (Mesa's GL_COMPATIBLE_SUBROUTINES
// lists positions): the program cache leaves this program's subroutine queries to GL.
const char* kIndexedVertex = R"(#version 450
in vec4 position;
out vec4 v_color;
subroutine vec4 Move(vec4 p);
layout(index = 1) subroutine(Move) vec4 stay(vec4 p) { return p; }
layout(index = 0) subroutine(Move) vec4 flip(vec4 p) { return -p; }
layout(location = 0) subroutine uniform Move move;
void main() { v_color = position; gl_Position = move(position); })";
const char* kPlainFragment = R"(#version 450
in vec4 v_color;
out vec4 color;
void main() { color = v_color; })";

void print_error(const char* what) {
  if (!local_only) std::printf("  glGetError after %s: 0x%x\n", what, glGetError());
}

GLuint program(const std::vector<std::pair<GLenum, const char*>>& stages) {
  GLuint p = gl.glCreateProgram();
  for (const auto& [kind, source] : stages) {
    GLuint s = gl.glCreateShader(kind);
    gl.glShaderSource(s, 1, &source, nullptr);
    gl.glCompileShader(s);
    gl.glAttachShader(p, s);
  }
  gl.glLinkProgram(p);
  return p;
}

struct Stage { GLenum type; const char* name; };
const Stage kStages[] = {{GL_VERTEX_SHADER, "vertex"},          {GL_TESS_CONTROL_SHADER, "tess control"},
                         {GL_TESS_EVALUATION_SHADER, "tess evaluation"}, {GL_GEOMETRY_SHADER, "geometry"},
                         {GL_FRAGMENT_SHADER, "fragment"},      {GL_COMPUTE_SHADER, "compute"}};
struct Pname { GLenum value; const char* name; };
const Pname kStagePnames[] = {{GL_ACTIVE_SUBROUTINES, "GL_ACTIVE_SUBROUTINES"},
                              {GL_ACTIVE_SUBROUTINE_UNIFORMS, "GL_ACTIVE_SUBROUTINE_UNIFORMS"},
                              {GL_ACTIVE_SUBROUTINE_UNIFORM_LOCATIONS, "GL_ACTIVE_SUBROUTINE_UNIFORM_LOCATIONS"},
                              {GL_ACTIVE_SUBROUTINE_MAX_LENGTH, "GL_ACTIVE_SUBROUTINE_MAX_LENGTH"},
                              {GL_ACTIVE_SUBROUTINE_UNIFORM_MAX_LENGTH, "GL_ACTIVE_SUBROUTINE_UNIFORM_MAX_LENGTH"}};
const Pname kUniformPnames[] = {{GL_NUM_COMPATIBLE_SUBROUTINES, "GL_NUM_COMPATIBLE_SUBROUTINES"},
                                {GL_COMPATIBLE_SUBROUTINES, "GL_COMPATIBLE_SUBROUTINES"},
                                {GL_UNIFORM_SIZE, "GL_UNIFORM_SIZE"},
                                {GL_UNIFORM_NAME_LENGTH, "GL_UNIFORM_NAME_LENGTH"}};

// A name, asked from zero-filled memory (Mesa may read past a name's NUL:
// tests/net/program_queries.cpp, PaddedName).
struct PaddedName {
  char bytes[256] = {};
  explicit PaddedName(const std::string& name) { std::strncpy(bytes, name.c_str(), sizeof bytes - 1); }
};

// glGetActiveSubroutineName or glGetActiveSubroutineUniformName into 64, 3 and 1 bytes.
template <typename Get>
std::string print_name(const char* what, Get get, GLuint index) {
  char text[64];
  std::memset(text, '#', sizeof text);
  GLsizei length = -7;
  get(index, GLsizei(sizeof text), &length, text);
  std::string name(text, size_t(std::clamp<GLsizei>(length, 0, 60)));
  std::printf("   %s %u (%d): %s\n", what, index, length, name.c_str());
  std::memset(text, '#', 8);
  get(index, 3, &length, text);
  std::printf("   %s %u in 3 (%d): %.5s\n", what, index, length, text);
  std::memset(text, '#', 8);
  get(index, 1, nullptr, text);
  std::printf("   %s %u in 1 without length: %.5s\n", what, index, text);
  print_error(what);
  return name;
}

void print_stage(GLuint p, const Stage& stage, bool linked_stage) {
  if (local_only && !linked_stage) return;
  std::printf("  %s stage:\n", stage.name);
  GLint counts[5] = {};
  for (size_t k = 0; k < 5; ++k) {
    GLint v = -7;
    gl.glGetProgramStageiv(p, stage.type, kStagePnames[k].value, &v);
    counts[k] = v;
    std::printf("   glGetProgramStageiv %s: %d\n", kStagePnames[k].name, v);
    print_error(kStagePnames[k].name);
  }
  if (!local_only) {
    GLint v = -7;
    gl.glGetProgramStageiv(p, stage.type, GL_LINK_STATUS, &v);
    std::printf("   glGetProgramStageiv GL_LINK_STATUS: %d\n", v);
    print_error("glGetProgramStageiv(GL_LINK_STATUS)");
  }
  const GLint subroutines = std::max(counts[0], 0), uniforms = std::max(counts[1], 0);
  const GLint past = local_only ? 0 : 1;
  for (GLint i = 0; i < subroutines + past; ++i) {
    const std::string name = print_name(
        "subroutine",
        [&](GLuint index, GLsizei size, GLsizei* length, GLchar* out) {
          gl.glGetActiveSubroutineName(p, stage.type, index, size, length, out);
        },
        GLuint(i));
    if (!name.empty())
      std::printf("   glGetSubroutineIndex \"%s\": %u\n", name.c_str(),
                  gl.glGetSubroutineIndex(p, stage.type, PaddedName(name).bytes));
  }
  for (GLint i = 0; i < uniforms + past; ++i) {
    const std::string name = print_name(
        "subroutine uniform",
        [&](GLuint index, GLsizei size, GLsizei* length, GLchar* out) {
          gl.glGetActiveSubroutineUniformName(p, stage.type, index, size, length, out);
        },
        GLuint(i));
    for (const Pname& n : kUniformPnames) {
      GLint values[8];
      std::fill(std::begin(values), std::end(values), -7);
      gl.glGetActiveSubroutineUniformiv(p, stage.type, GLuint(i), n.value, values);
      std::printf("   uniform %d %s:", i, n.name);
      for (GLint v : values) std::printf(" %d", v);
      std::printf("\n");
      print_error(n.name);
    }
    if (!name.empty())
      std::printf("   glGetSubroutineUniformLocation \"%s\": %d\n", name.c_str(),
                  gl.glGetSubroutineUniformLocation(p, stage.type, PaddedName(name).bytes));
  }
  std::printf("   glGetSubroutineIndex \"nothere\": %u\n", gl.glGetSubroutineIndex(p, stage.type, PaddedName("nothere").bytes));
  std::printf("   glGetSubroutineUniformLocation \"nothere\": %d\n",
              gl.glGetSubroutineUniformLocation(p, stage.type, PaddedName("nothere").bytes));
  print_error("the names");
  if (!local_only) {
    for (const char* n : {"shades", "shades[1]", "", "gl_Position", "move[0]"})
      std::printf("   glGetSubroutineUniformLocation \"%s\": %d, glGetSubroutineIndex: %u\n", n,
                  gl.glGetSubroutineUniformLocation(p, stage.type, PaddedName(n).bytes),
                  gl.glGetSubroutineIndex(p, stage.type, PaddedName(n).bytes));
    print_error("names for GL");
    char text[8] = "#######";
    gl.glGetActiveSubroutineName(p, stage.type, 0, -1, nullptr, text);
    print_error("glGetActiveSubroutineName(bufSize -1)");
    GLint v = -7;
    gl.glGetActiveSubroutineUniformiv(p, stage.type, 0, GL_UNIFORM_TYPE, &v);
    std::printf("   uniform 0 GL_UNIFORM_TYPE: %d\n", v);
    print_error("glGetActiveSubroutineUniformiv(GL_UNIFORM_TYPE)");
  }
}

// The current program's selections of every stage it has.
void print_selections(const char* when, const std::vector<std::pair<GLenum, GLint>>& stages) {
  std::printf(" selections %s:", when);
  for (const auto& [type, locations] : stages) {
    std::printf(" [");
    for (GLint l = 0; l < locations + (local_only ? 0 : 1); ++l) {
      GLuint v = 12345;
      gl.glGetUniformSubroutineuiv(type, l, &v);
      std::printf(" %u", v);
    }
    std::printf(" ]");
  }
  std::printf("\n");
  print_error("glGetUniformSubroutineuiv");
}

// For every location of `type`'s stage of `p` a compatible subroutine: the `pick`th from
// the end of its uniform's list, one further for each element of an array.
std::vector<GLuint> choices(GLuint p, GLenum type, GLint locations, size_t pick) {
  std::vector<GLuint> out(size_t(std::max(locations, 0)), 0);
  GLint uniforms = 0;
  gl.glGetProgramStageiv(p, type, GL_ACTIVE_SUBROUTINE_UNIFORMS, &uniforms);
  for (GLint u = 0; u < uniforms; ++u) {
    char name[64] = {};
    gl.glGetActiveSubroutineUniformName(p, type, GLuint(u), sizeof name, nullptr, name);
    const GLint location = gl.glGetSubroutineUniformLocation(p, type, name);
    GLint size = 1, count = 0;
    GLint compatible[8] = {};
    gl.glGetActiveSubroutineUniformiv(p, type, GLuint(u), GL_UNIFORM_SIZE, &size);
    gl.glGetActiveSubroutineUniformiv(p, type, GLuint(u), GL_NUM_COMPATIBLE_SUBROUTINES, &count);
    gl.glGetActiveSubroutineUniformiv(p, type, GLuint(u), GL_COMPATIBLE_SUBROUTINES, compatible);
    for (GLint e = 0; e < size && count > 0; ++e)
      if (location >= 0 && location + e < locations)
        out[size_t(location + e)] = GLuint(compatible[size_t(count - 1) - (pick + size_t(e)) % size_t(count)]);
  }
  return out;
}

void print_program(const char* what, GLuint p, const std::vector<GLenum>& linked) {
  std::printf("program %s:\n", what);
  ++programs_queried;
  for (const Stage& s : kStages) print_stage(p, s, std::find(linked.begin(), linked.end(), s.type) != linked.end());
  std::vector<std::pair<GLenum, GLint>> stages;
  for (GLenum type : linked) {
    GLint locations = 0;
    gl.glGetProgramStageiv(p, type, GL_ACTIVE_SUBROUTINE_UNIFORM_LOCATIONS, &locations);
    stages.emplace_back(type, locations);
  }
  gl.glUseProgram(p);
  print_selections("after glUseProgram", stages);
  for (size_t pick = 0; pick < 2; ++pick) {
    for (const auto& [type, locations] : stages) {
      if (locations == 0) continue;  // (Mesa 22.3 reads an empty remap table's first entry: a crash)
      const std::vector<GLuint> chosen = choices(p, type, locations, pick);
      gl.glUniformSubroutinesuiv(type, locations, chosen.data());
    }
    print_selections(pick ? "after the second glUniformSubroutinesuiv" : "after glUniformSubroutinesuiv", stages);
  }
  // Refused part way: an index no subroutine has at the last location (GL_INVALID_VALUE),
  // an incompatible one (the fragment stage's "other" takes neither "plain" nor "inverted"),
  // a count that is not the stage's locations.
  for (const auto& [type, locations] : stages) {
    if (locations == 0) continue;
    std::vector<GLuint> chosen = choices(p, type, locations, 0);
    chosen.back() = 99;
    gl.glUniformSubroutinesuiv(type, locations, chosen.data());
    print_error("glUniformSubroutinesuiv(index 99)");
    chosen = choices(p, type, locations, 1);
    GLint functions = 0;
    gl.glGetProgramStageiv(p, type, GL_ACTIVE_SUBROUTINES, &functions);
    for (size_t l = 1; l < chosen.size(); ++l) chosen[l] = GLuint(std::max(functions - 1, 0) - GLint(l % 2));
    gl.glUniformSubroutinesuiv(type, locations, chosen.data());
    print_error("glUniformSubroutinesuiv(perhaps incompatible)");
    chosen.push_back(0);  // (count + 1 indices: the call reads as many)
    gl.glUniformSubroutinesuiv(type, locations + 1, chosen.data());
    print_error("glUniformSubroutinesuiv(count + 1)");
  }
  print_selections("after refused glUniformSubroutinesuiv", stages);
  gl.glUseProgram(p);
  print_selections("after glUseProgram again", stages);
  if (!local_only) {
    GLuint v = 12345;
    gl.glGetUniformSubroutineuiv(GL_COMPUTE_SHADER, 0, &v);
    print_error("glGetUniformSubroutineuiv(a stage the program lacks)");
    gl.glGetUniformSubroutineuiv(GL_TEXTURE_2D, 0, &v);
    print_error("glGetUniformSubroutineuiv(GL_TEXTURE_2D)");
    gl.glGetUniformSubroutineuiv(GL_VERTEX_SHADER, -1, &v);
    print_error("glGetUniformSubroutineuiv(location -1)");
    GLint stage_value = -7;
    gl.glGetProgramStageiv(p, GL_TEXTURE_2D, GL_ACTIVE_SUBROUTINES, &stage_value);
    std::printf(" glGetProgramStageiv(GL_TEXTURE_2D): %d\n", stage_value);
    print_error("glGetProgramStageiv(GL_TEXTURE_2D)");
  }
  gl.glUseProgram(0);
}

}  // namespace

int main(int argc, char** argv) {
  local_only = apps::take_flag(argc, argv, "--local");
  apps::Options options = apps::parse_options(argc, argv, "subroutine_queries");
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, "subroutine_queries", window, error)) {
    std::fprintf(stderr, "subroutine_queries: %s\n", error.c_str());
    return 1;
  }
  gl.load();
  std::printf("GL_VERSION: %s\n", reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  const GLuint both = program({{GL_VERTEX_SHADER, kVertex}, {GL_FRAGMENT_SHADER, kFragment}});
  print_program("vertex and fragment", both, {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER});
  const GLuint later = program({{GL_VERTEX_SHADER, kPassVertex}, {GL_TESS_CONTROL_SHADER, kTessControl},
                                {GL_TESS_EVALUATION_SHADER, kTessEvaluation}, {GL_GEOMETRY_SHADER, kGeometry},
                                {GL_FRAGMENT_SHADER, kPlainFragment}});
  print_program("tessellation and geometry", later,
                {GL_VERTEX_SHADER, GL_TESS_CONTROL_SHADER, GL_TESS_EVALUATION_SHADER, GL_GEOMETRY_SHADER,
                 GL_FRAGMENT_SHADER});
  // Switching programs: each glUseProgram gives the installed program Mesa's defaults.
  gl.glUseProgram(both);
  const std::vector<GLuint> chosen = choices(both, GL_FRAGMENT_SHADER, 5, 1);
  gl.glUniformSubroutinesuiv(GL_FRAGMENT_SHADER, 5, chosen.data());
  gl.glUseProgram(later);
  gl.glUseProgram(both);
  print_selections("after switching programs", {{GL_VERTEX_SHADER, 1}, {GL_FRAGMENT_SHADER, 5}});
  if (!local_only) {
    print_program("explicit indices", program({{GL_VERTEX_SHADER, kIndexedVertex}, {GL_FRAGMENT_SHADER, kPlainFragment}}),
                  {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER});
    const GLuint unlinked = gl.glCreateProgram();
    const GLuint shader = gl.glCreateShader(GL_VERTEX_SHADER);
    for (GLuint name : {unlinked, shader, 9999u}) {
      GLint v = -7;
      gl.glGetProgramStageiv(name, GL_VERTEX_SHADER, GL_ACTIVE_SUBROUTINES, &v);
      std::printf("glGetProgramStageiv of name %u: %d\n", name, v);
      print_error("glGetProgramStageiv");
      std::printf("glGetSubroutineIndex of name %u: %u\n", name, gl.glGetSubroutineIndex(name, GL_VERTEX_SHADER, "stay"));
      print_error("glGetSubroutineIndex");
    }
  }
  std::printf("programs and shaders queried after a link or compile: %d\n", programs_queried);
  std::fflush(stdout);
  apps::destroy_window(window);
  return 0;
}
