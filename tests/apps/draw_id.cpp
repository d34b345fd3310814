// gl_DrawID (GL_ARB_shader_draw_parameters) through every multi-draw that glstream's
// client resolves itself: glMultiDrawElements(BaseVertex) with client indices or client
// arrays, and gl(Multi)Draw*Indirect(Count) with the commands in client memory or with
// client arrays enabled. A compatibility context (client arrays, client-memory indirect
// commands); each cell of a 4x4 grid is one multi-draw of four quads whose colour the
// vertex shader picks by gl_DrawIDARB, so a draw that reaches GL as four single draws
// (gl_DrawID 0 in each) paints four quads of one colour. The indirect cells draw two
// instances per command from varying base instances (an instanced client array). The
// last cell's element-buffer offsets are not all whole numbers of indices.
#include <cstdint>
#include <string>
#include <vector>

#include "app_common.h"
#include "gl_program.h"

namespace {

const char* kProgram = "draw_id";

#define GL_FUNCTIONS(X)                                                              \
  X(PFNGLGENBUFFERSPROC, glGenBuffers)                                               \
  X(PFNGLBINDBUFFERPROC, glBindBuffer)                                               \
  X(PFNGLBUFFERDATAPROC, glBufferData)                                               \
  X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                                         \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)                             \
  X(PFNGLVERTEXATTRIBDIVISORPROC, glVertexAttribDivisor)                             \
  X(PFNGLVERTEXATTRIB2FPROC, glVertexAttrib2f)                                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)                     \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, glDisableVertexAttribArray)                   \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                                         \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                                               \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)                               \
  X(PFNGLUNIFORM1IPROC, glUniform1i)                                                 \
  X(PFNGLUNIFORM3FPROC, glUniform3f)                                                 \
  X(PFNGLMULTIDRAWARRAYSPROC, glMultiDrawArrays)                                     \
  X(PFNGLMULTIDRAWELEMENTSPROC, glMultiDrawElements)                                 \
  X(PFNGLMULTIDRAWELEMENTSBASEVERTEXPROC, glMultiDrawElementsBaseVertex)             \
  X(PFNGLDRAWELEMENTSINDIRECTPROC, glDrawElementsIndirect)                           \
  X(PFNGLMULTIDRAWARRAYSINDIRECTPROC, glMultiDrawArraysIndirect)                     \
  X(PFNGLMULTIDRAWELEMENTSINDIRECTPROC, glMultiDrawElementsIndirect)                 \
  X(PFNGLMULTIDRAWARRAYSINDIRECTCOUNTPROC, glMultiDrawArraysIndirectCount)           \
  X(PFNGLMULTIDRAWELEMENTSINDIRECTCOUNTPROC, glMultiDrawElementsIndirectCount)

APPS_GL_TABLE(GL_FUNCTIONS);
Gl gl;

// The colour is the draw's index (rotated by the frame); the second instance is darker.
const char* kVertex = R"(#version 330 compatibility
#extension GL_ARB_shader_draw_parameters : require
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 shift;
uniform vec3 cell;
uniform int frame;
flat out vec4 colour;
const vec4 palette[8] = vec4[8](vec4(1.0, 0.2, 0.2, 1.0), vec4(0.2, 1.0, 0.2, 1.0), vec4(0.3, 0.4, 1.0, 1.0),
                                vec4(1.0, 1.0, 0.2, 1.0), vec4(1.0, 0.3, 1.0, 1.0), vec4(0.2, 1.0, 1.0, 1.0),
                                vec4(1.0, 0.6, 0.1, 1.0), vec4(0.9, 0.9, 0.9, 1.0));
void main() {
  gl_Position = vec4(cell.xy + (position + shift) * cell.z, 0.0, 1.0);
  // Opaque: a window without alpha reads back 1 where a pbuffer with alpha would not.
  colour = vec4(palette[(gl_DrawIDARB + frame) & 7].rgb * (gl_InstanceID == 0 ? 1.0 : 0.55), 1.0);
}
)";
const char* kFragment = R"(#version 330 core
flat in vec4 colour;
out vec4 fragColour;
void main() { fragColour = colour; }
)";

struct ArraysCommand {
  GLuint count, instance_count, first, base_instance;
};
struct ElementsCommand {
  GLuint count, instance_count, first_index;
  GLint base_vertex;
  GLuint base_instance;
};

constexpr int kDraws = 4;  // quads per cell, one draw each

// Quad k of a cell: x in [-1 + 0.5k, -0.6 + 0.5k], y in [0, 0.9].
void quad_corners(int k, float out[4][2]) {
  const float x0 = -0.97f + 0.5f * float(k), x1 = x0 + 0.42f;
  const float c[4][2] = {{x0, 0.0f}, {x1, 0.0f}, {x1, 0.9f}, {x0, 0.9f}};
  for (int i = 0; i < 4; ++i) out[i][0] = c[i][0], out[i][1] = c[i][1];
}

struct Geometry {
  std::vector<float> triangles;  // 6 vertices per quad (glMultiDrawArrays*, *ArraysIndirect*)
  std::vector<float> corners;    // 4 vertices per quad (element draws)
  std::vector<float> shifts;     // per instance (divisor 1)
  GLuint triangle_vbo = 0, corner_vbo = 0, shift_vbo = 0, element_buffer = 0;
  GLuint indirect_buffer = 0, parameter_buffer = 0;
};

const GLuint kQuadIndices[6] = {0, 1, 2, 0, 2, 3};

Geometry make_geometry() {
  Geometry g;
  for (int k = 0; k < kDraws; ++k) {
    float c[4][2];
    quad_corners(k, c);
    for (GLuint i : kQuadIndices) g.triangles.insert(g.triangles.end(), {c[i][0], c[i][1]});
    for (auto& v : c) g.corners.insert(g.corners.end(), {v[0], v[1]});
  }
  for (int i = 0; i < kDraws + 2; ++i) g.shifts.insert(g.shifts.end(), {0.0f, -0.35f * float(i)});
  // Element buffer: the indices of quad k at 6k (GL_UNSIGNED_INT), then one quad's
  // pattern at 24 for the base-vertex draws.
  std::vector<GLuint> elements;
  for (int k = 0; k < kDraws; ++k)
    for (GLuint i : kQuadIndices) elements.push_back(GLuint(4 * k) + i);
  elements.insert(elements.end(), std::begin(kQuadIndices), std::end(kQuadIndices));
  auto buffer = [](GLenum target, const void* data, size_t bytes) {
    GLuint b = 0;
    gl.glGenBuffers(1, &b);
    gl.glBindBuffer(target, b);
    gl.glBufferData(target, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    gl.glBindBuffer(target, 0);
    return b;
  };
  g.triangle_vbo = buffer(GL_ARRAY_BUFFER, g.triangles.data(), g.triangles.size() * sizeof(float));
  g.corner_vbo = buffer(GL_ARRAY_BUFFER, g.corners.data(), g.corners.size() * sizeof(float));
  g.shift_vbo = buffer(GL_ARRAY_BUFFER, g.shifts.data(), g.shifts.size() * sizeof(float));
  g.element_buffer = buffer(GL_ELEMENT_ARRAY_BUFFER, elements.data(), elements.size() * sizeof(GLuint));
  return g;
}

// Positions from client memory (`client`) or from a buffer; instance shifts likewise,
// or off (the current attribute, no shift).
void positions(const Geometry& g, bool triangles, bool client) {
  const std::vector<float>& v = triangles ? g.triangles : g.corners;
  gl.glBindBuffer(GL_ARRAY_BUFFER, client ? 0 : (triangles ? g.triangle_vbo : g.corner_vbo));
  gl.glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, client ? v.data() : nullptr);
  gl.glEnableVertexAttribArray(0);
  gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
}
enum class Shifts { kOff, kClient, kBuffer };
void shifts(const Geometry& g, Shifts s) {
  if (s == Shifts::kOff) {
    gl.glDisableVertexAttribArray(1);
    gl.glVertexAttrib2f(1, 0.0f, 0.0f);
    return;
  }
  gl.glBindBuffer(GL_ARRAY_BUFFER, s == Shifts::kClient ? 0 : g.shift_vbo);
  gl.glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, s == Shifts::kClient ? g.shifts.data() : nullptr);
  gl.glVertexAttribDivisor(1, 1);
  gl.glEnableVertexAttribArray(1);
  gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void buffer_data(GLenum target, GLuint buffer, const void* data, size_t bytes) {
  gl.glBindBuffer(target, buffer);
  gl.glBufferData(target, GLsizeiptr(bytes), data, GL_STREAM_DRAW);
}

void draw_frame(const apps::Options& options, int frame, GLuint program, Geometry& g) {
  glViewport(0, 0, options.width, options.height);
  glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  apps::apply_polygon_mode(options);
  gl.glUseProgram(program);
  gl.glUniform1i(gl.glGetUniformLocation(program, "frame"), frame);
  const GLint cell_location = gl.glGetUniformLocation(program, "cell");
  int next_cell = 0;
  auto cell = [&] {
    const int column = next_cell % 4, row = next_cell / 4;
    ++next_cell;
    gl.glUniform3f(cell_location, -0.75f + 0.5f * float(column), 0.7f - 0.5f * float(row), 0.22f);
  };

  // Commands: draw k covers quad k; indirect ones draw two instances from base k % 3.
  ArraysCommand arrays[kDraws];
  ElementsCommand elements[kDraws], based[kDraws];
  for (GLuint k = 0; k < kDraws; ++k) {
    arrays[k] = {6, 2, 6 * k, k % 3};
    elements[k] = {6, 2, 6 * k, 0, k % 3};
    based[k] = {6, 2, 24, GLint(4 * k), (k + 1) % 3};
  }
  // The arrays commands again, 24 bytes apart (a stride).
  struct StridedArrays {
    ArraysCommand c;
    GLuint unused[2];
  } strided[kDraws];
  for (int k = 0; k < kDraws; ++k) strided[k] = {arrays[k], {0xdeadu, 0xbeefu}};

  // 0. glMultiDrawArrays, client arrays.
  cell();
  positions(g, true, true);
  shifts(g, Shifts::kOff);
  GLint firsts[kDraws];
  GLsizei counts[kDraws];
  for (int k = 0; k < kDraws; ++k) firsts[k] = 6 * k, counts[k] = 6;
  gl.glMultiDrawArrays(GL_TRIANGLES, firsts, counts, kDraws);

  // 1. glMultiDrawElements, client arrays, client indices (one array per draw).
  cell();
  positions(g, false, true);
  GLushort short_indices[kDraws][6];
  const void* short_pointers[kDraws];
  for (int k = 0; k < kDraws; ++k) {
    for (int i = 0; i < 6; ++i) short_indices[k][i] = GLushort(4 * k + int(kQuadIndices[i]));
    short_pointers[k] = short_indices[k];
  }
  gl.glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, short_pointers, kDraws);

  // 2. glMultiDrawElementsBaseVertex, client arrays, one client index array for all.
  cell();
  const GLubyte byte_indices[6] = {0, 1, 2, 0, 2, 3};
  const void* byte_pointers[kDraws] = {byte_indices, byte_indices, byte_indices, byte_indices};
  GLint base_vertices[kDraws] = {0, 4, 8, 12};
  gl.glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts, GL_UNSIGNED_BYTE, byte_pointers, kDraws, base_vertices);

  // 3. glMultiDrawElements, positions in a buffer, indices in the element buffer.
  cell();
  positions(g, false, false);
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.element_buffer);
  const void* offsets[kDraws];
  for (int k = 0; k < kDraws; ++k) offsets[k] = reinterpret_cast<const void*>(uintptr_t(24 * k));
  gl.glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_INT, offsets, kDraws);

  // 4. glMultiDrawElementsBaseVertex, client arrays, indices in the element buffer.
  cell();
  positions(g, false, true);
  const void* pattern[kDraws];
  for (auto& p : pattern) p = reinterpret_cast<const void*>(uintptr_t(24 * sizeof(GLuint)));
  gl.glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts, GL_UNSIGNED_INT, pattern, kDraws, base_vertices);

  // 5. glMultiDrawArraysIndirect, commands in client memory, arrays in buffers.
  cell();
  positions(g, true, false);
  shifts(g, Shifts::kBuffer);
  gl.glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
  gl.glMultiDrawArraysIndirect(GL_TRIANGLES, arrays, kDraws, 0);

  // 6. glMultiDrawElementsIndirect, commands in client memory, client arrays.
  cell();
  positions(g, false, true);
  shifts(g, Shifts::kClient);
  gl.glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, elements, kDraws, 0);

  // 7. glMultiDrawArraysIndirect, commands in a buffer, client arrays.
  cell();
  positions(g, true, true);
  buffer_data(GL_DRAW_INDIRECT_BUFFER, g.indirect_buffer, arrays, sizeof arrays);
  gl.glMultiDrawArraysIndirect(GL_TRIANGLES, nullptr, kDraws, 0);

  // 8. glMultiDrawElementsIndirect, commands in a buffer (base vertices), client arrays.
  cell();
  positions(g, false, true);
  buffer_data(GL_DRAW_INDIRECT_BUFFER, g.indirect_buffer, based, sizeof based);
  gl.glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr, kDraws, 0);

  // 9. glMultiDrawArraysIndirectCount: three of at most four, client arrays.
  cell();
  positions(g, true, true);
  const GLsizei three = 3;
  buffer_data(GL_PARAMETER_BUFFER, g.parameter_buffer, &three, sizeof three);
  buffer_data(GL_DRAW_INDIRECT_BUFFER, g.indirect_buffer, arrays, sizeof arrays);
  gl.glMultiDrawArraysIndirectCount(GL_TRIANGLES, nullptr, 0, kDraws, 0);

  // 10. glMultiDrawElementsIndirectCount: all four, client arrays.
  cell();
  positions(g, false, true);
  const GLsizei four = 4;
  buffer_data(GL_PARAMETER_BUFFER, g.parameter_buffer, &four, sizeof four);
  buffer_data(GL_DRAW_INDIRECT_BUFFER, g.indirect_buffer, elements, sizeof elements);
  gl.glMultiDrawElementsIndirectCount(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr, 0, kDraws, 0);
  gl.glBindBuffer(GL_PARAMETER_BUFFER, 0);

  // 11. Strided commands in client memory with client arrays, and a single
  //     glDrawElementsIndirect (gl_DrawID 0) over the first quad.
  cell();
  gl.glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
  positions(g, true, true);
  gl.glMultiDrawArraysIndirect(GL_TRIANGLES, &strided[1], kDraws - 1, sizeof(StridedArrays));
  positions(g, false, true);
  shifts(g, Shifts::kOff);
  const ElementsCommand single = {6, 1, 0, 0, 0};
  gl.glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, &single);

  // 12. glMultiDrawElements from the element buffer with an empty draw at byte 2, not a
  //     whole number of indices: Mesa makes it one multi-draw all the same (it skips
  //     unaligned draws, counting their gl_DrawID), quads 0, 2, 3 in draws 0, 2, 3's
  //     colours.
  cell();
  positions(g, false, false);
  const GLsizei gapped_counts[kDraws] = {6, 0, 6, 6};
  const void* gapped[kDraws] = {offsets[0], reinterpret_cast<const void*>(uintptr_t(2)), offsets[2], offsets[3]};
  gl.glMultiDrawElements(GL_TRIANGLES, gapped_counts, GL_UNSIGNED_INT, gapped, kDraws);

  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  gl.glDisableVertexAttribArray(0);
  gl.glUseProgram(0);
}

}  // namespace

int main(int argc, char** argv) {
  apps::Options options = apps::parse_options(argc, argv, kProgram);
  apps::Window window;
  std::string error;
  if (!apps::create_legacy_window(options, kProgram, window, error)) return apps::fail(kProgram, error);
  const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!extensions || std::string(extensions).find("GL_ARB_shader_draw_parameters") == std::string::npos)
    return apps::fail(kProgram, "the GL lacks GL_ARB_shader_draw_parameters (gl_DrawIDARB)");
  gl.load();
  GLuint program = apps::link_program(kVertex, kFragment, "gl_DrawID", {}, error);
  if (!program) return apps::fail(kProgram, error);
  Geometry geometry = make_geometry();
  gl.glGenBuffers(1, &geometry.indirect_buffer);
  gl.glGenBuffers(1, &geometry.parameter_buffer);
  for (int frame = 0; frame < options.frames; ++frame) {
    draw_frame(options, frame, program, geometry);
    if (!apps::end_frame(options, window, frame, options.out, error)) return apps::fail(kProgram, error);
  }
  if (!apps::check_gl_errors("the last frame", error)) return apps::fail(kProgram, error);
  const GLuint buffers[] = {geometry.triangle_vbo, geometry.corner_vbo,      geometry.shift_vbo,
                            geometry.element_buffer, geometry.indirect_buffer, geometry.parameter_buffer};
  gl.glDeleteBuffers(6, buffers);
  gl.glDeleteProgram(program);
  apps::destroy_window(window);
  return 0;
}
