// Multi-draws the client resolves (glsMultiDraw) against real Mesa: each is drawn
// natively and through the loop with a shader that colours every draw by gl_DrawIDARB,
// so a multi-draw that reaches GL as single draws (gl_DrawID 0 in each) differs; each
// must travel as one record. And the layer refuses records that would read past their
// data.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "client_memory_fixture.h"
#include "glstream/multi_draw.h"
#include "glstream/wire_model.h"

namespace gls::client_memory::test {
namespace {

int multi_draws = 0;
GlsDispatch spy;  // the layer's table, with glsMultiDraw counted first
gls_pfn_glsMultiDraw layer_multi_draw;

void GLAPIENTRY count_multi_draw(GLuint opcode, GLenum mode, GLenum type, GLsizei drawcount, const GLuint* commands,
                                 GLsizeiptr index_bytes, const void* indices) {
  ++multi_draws;
  layer_multi_draw(opcode, mode, type, drawcount, commands, index_bytes, indices);
}

class ClientMultiDraw : public ClientMemoryTest {
 protected:
  void SetUp() override {
    attach();
    if (HasFatalFailure()) return;
    spy = layer->dispatch();
    layer_multi_draw = spy.glsMultiDraw;
    spy.glsMultiDraw = count_multi_draw;
    open_loop(spy);
    multi_draws = 0;
  }
};

const char* kVertex = R"(#version 330 compatibility
#extension GL_ARB_shader_draw_parameters : require
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 shift;
flat out vec4 colour;
const vec4 palette[4] = vec4[4](vec4(1, 0.2, 0.2, 1), vec4(0.2, 1, 0.2, 1), vec4(0.3, 0.4, 1, 1), vec4(1, 1, 0.2, 1));
void main() {
  gl_Position = vec4(position + shift, 0.0, 1.0);
  colour = palette[gl_DrawIDARB & 3] * (gl_InstanceID == 0 ? 1.0 : 0.5);
}
)";
const char* kFragment = R"(#version 330 core
flat in vec4 colour;
out vec4 fragColour;
void main() { fragColour = colour; }
)";

// A program that must link: without gl_DrawIDARB the comparison would prove nothing.
GLuint draw_id_program(const GlsDispatch& t) {
  GLuint program = link_program(t, kVertex, kFragment);
  GLint linked = 0;
  t.glGetProgramiv(program, GL_LINK_STATUS, &linked);
  EXPECT_EQ(linked, GL_TRUE) << "the gl_DrawIDARB program does not link";
  return program;
}

// Four quads in a row in the upper half; quad k's corners are vertices 4k..4k+3.
std::vector<float> quad_corners() {
  std::vector<float> v;
  for (int k = 0; k < 4; ++k) {
    const float x0 = -0.95f + 0.48f * float(k), x1 = x0 + 0.4f;
    v.insert(v.end(), {x0, 0.1f, x1, 0.1f, x1, 0.9f, x0, 0.9f});
  }
  return v;
}

TEST_F(ClientMultiDraw, EveryResolvedMultiDrawCountsGlDrawIdLikeMesa) {
  const char* extensions = reinterpret_cast<const char*>(gl->glGetString(GL_EXTENSIONS));
  ASSERT_NE(extensions, nullptr);
  ASSERT_NE(std::string(extensions).find("GL_ARB_shader_draw_parameters"), std::string::npos)
      << "Mesa without gl_DrawIDARB: this oracle cannot run";
  const std::vector<float> corners = quad_corners();
  const float shifts[] = {0, 0, 0, -1.0f, 0, -0.5f};
  const GLsizei counts[4] = {6, 6, 6, 6};
  GLushort client_indices[4][6];
  const void* client_pointers[4];
  const GLuint pattern[6] = {0, 1, 2, 0, 2, 3};
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 6; ++i) client_indices[k][i] = GLushort(4 * k + int(pattern[i]));
    client_pointers[k] = client_indices[k];
  }
  const void* pattern_offsets[4] = {nullptr, nullptr, nullptr, nullptr};
  const GLint base_vertices[4] = {0, 4, 8, 12};
  // Two instances from base instance k % 2 (a shift per instance, divisor 1).
  const MultiDrawCommand commands[4] = {{6, 2, 0, 0, 0}, {6, 2, 0, 4, 1}, {6, 1, 0, 8, 0}, {6, 2, 0, 12, 1}};
  const GLuint arrays_commands[4][4] = {{3, 1, 0, 0}, {3, 2, 4, 1}, {3, 1, 8, 0}, {3, 1, 12, 0}};
  GLuint buffers[2];
  gl->glGenBuffers(2, buffers);
  // One program for both runs, made on the Mesa context: a name the client did not
  // create travels as it is. (The program is not what is tested.)
  const GLuint program = draw_id_program(*gl);
  expect_same_image([&](const GlsDispatch& t) {
    t.glUseProgram(program);
    t.glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, corners.data());
    t.glEnableVertexAttribArray(0);
    t.glVertexAttrib2f(1, 0, 0);
    // Client indices, client arrays.
    t.glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, client_pointers, 4);
    // Element-buffer offsets with base vertices.
    t.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[0]);
    t.glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof pattern, pattern, GL_STATIC_DRAW);
    t.glVertexAttrib2f(1, 0, -0.33f);
    t.glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts, GL_UNSIGNED_INT, pattern_offsets, 4, base_vertices);
    // Indirect, commands in a buffer, client arrays with an instanced one.
    t.glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, shifts);
    t.glVertexAttribDivisor(1, 1);
    t.glEnableVertexAttribArray(1);
    t.glBindBuffer(GL_DRAW_INDIRECT_BUFFER, buffers[1]);
    t.glBufferData(GL_DRAW_INDIRECT_BUFFER, sizeof commands, commands, GL_STATIC_DRAW);
    t.glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr, 4, 0);
    // Indirect, commands in client memory.
    t.glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    t.glMultiDrawArraysIndirect(GL_TRIANGLES, arrays_commands, 4, 0);
    t.glDisableVertexAttribArray(1);
    t.glVertexAttribDivisor(1, 0);
    // Element-buffer offsets that are not whole indices, client arrays: GL skips those
    // draws and counts their gl_DrawID. An empty draw at byte 2 among whole ones (one
    // multi-draw natively: quads 0, 2, 3 in draws 0, 2, 3's colours), then every draw at
    // byte 2 (nothing drawn).
    t.glVertexAttrib2f(1, 0, -1.05f);
    const GLsizei gapped_counts[4] = {6, 0, 6, 6};
    const void* byte_two = reinterpret_cast<const void*>(uintptr_t(2));
    const void* gapped[4] = {nullptr, byte_two, nullptr, nullptr};
    t.glMultiDrawElementsBaseVertex(GL_TRIANGLES, gapped_counts, GL_UNSIGNED_INT, gapped, 4, base_vertices);
    const void* unaligned[4] = {byte_two, byte_two, byte_two, byte_two};
    t.glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts, GL_UNSIGNED_INT, unaligned, 4, base_vertices);
    t.glDisableVertexAttribArray(0);
    t.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    t.glUseProgram(0);
  });
  gl->glDeleteProgram(program);
  gl->glDeleteBuffers(2, buffers);
  EXPECT_EQ(multi_draws, 6) << "each multi-draw travels as one glsMultiDraw";
}

// The layer takes records from the network: commands past the indices the record
// carries, past a client-array copy, too many, or of a kind the command cannot be, are
// refused before GL reads memory.
TEST_F(ClientMultiDraw, LayerRefusesMultiDrawsPastTheirData) {
  using namespace gls::wire;
  const GlsDispatch& server = layer->dispatch();
  const MultiDrawCommand three = {3, 1, 0, 0, 0};
  const auto* words = reinterpret_cast<const GLuint*>(&three);
  const GLushort two[2] = {0, 1};
  server.glsMultiDraw(OP_glDrawElements, GL_TRIANGLES, GL_UNSIGNED_SHORT, 1, words, 0, nullptr);
  EXPECT_NE(layer->take_error().find("opcode " + std::to_string(OP_glDrawElements) + " (glDrawElements) is not a"),
            std::string::npos);
  server.glsMultiDraw(OP_glMultiDrawElements, GL_TRIANGLES, GL_UNSIGNED_SHORT, kMostMultiDraws + 1, words, 0,
                      nullptr);
  EXPECT_NE(layer->take_error().find("1048577 draws (at most 1048576)"), std::string::npos);
  server.glsMultiDraw(OP_glMultiDrawElements, GL_TRIANGLES, GL_UNSIGNED_SHORT, 1, words, sizeof two, two);
  EXPECT_NE(layer->take_error().find("draw 0 reads index bytes [0, 6) of the 4 the record carries"),
            std::string::npos);
  server.glsMultiDraw(OP_glMultiDrawElements, GL_TRIANGLES, GL_UNSIGNED_SHORT, 1, words, 0, nullptr);
  EXPECT_NE(layer->take_error().find("no buffer bound to GL_ELEMENT_ARRAY_BUFFER"), std::string::npos);
  server.glsMultiDraw(OP_glMultiDrawArraysIndirect, GL_TRIANGLES, 0, 1, words, sizeof two, two);
  EXPECT_NE(layer->take_error().find("4 bytes of"), std::string::npos) << "indirect draws read no client indices";
  const MultiDrawCommand instanced = {3, 2, 0, 0, 0};
  server.glsMultiDraw(OP_glMultiDrawElementsBaseVertex, GL_TRIANGLES, GL_UNSIGNED_SHORT, 1,
                      reinterpret_cast<const GLuint*>(&instanced), sizeof two, two);
  EXPECT_NE(layer->take_error().find("draw 0 has 2 instances"), std::string::npos);
  // `first` is a byte offset: client indices starting inside an index, and element-buffer
  // offsets Mesa would draw one at a time (not whole indices apart), are refused.
  const GLushort four[4] = {0, 1, 2, 0};
  const MultiDrawCommand odd = {1, 1, 1, 0, 0};
  server.glsMultiDraw(OP_glMultiDrawElements, GL_TRIANGLES, GL_UNSIGNED_SHORT, 1,
                      reinterpret_cast<const GLuint*>(&odd), sizeof four, four);
  EXPECT_NE(layer->take_error().find("draw 0 reads index bytes [1, 3) of the 8"), std::string::npos);
  GLuint element_buffer = 0;
  gl->glGenBuffers(1, &element_buffer);
  gl->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, element_buffer);
  gl->glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof four, four, GL_STATIC_DRAW);
  const MultiDrawCommand apart[2] = {{3, 1, 0, 0, 0}, {1, 1, 3, 0, 0}};
  server.glsMultiDraw(OP_glMultiDrawElements, GL_TRIANGLES, GL_UNSIGNED_SHORT, 2,
                      reinterpret_cast<const GLuint*>(apart), 0, nullptr);
  EXPECT_NE(layer->take_error().find("offsets that are not whole indices apart"), std::string::npos);
  gl->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  gl->glDeleteBuffers(1, &element_buffer);
  // A copy of three vertices: an indirect command past them is refused, one inside drawn.
  const float vertices[6] = {0, 0, 1, 0, 0, 1};
  gl->glEnableVertexAttribArray(0);
  server.glsClientArrayData(GLS_GENERIC_ARRAY, 0, 2, GL_FLOAT, GL_FALSE, 0, 0, sizeof vertices, vertices);
  const MultiDrawCommand far = {300, 1, 0, 0, 0};
  server.glsMultiDraw(OP_glMultiDrawArraysIndirect, GL_TRIANGLES, 0, 1, reinterpret_cast<const GLuint*>(&far), 0,
                      nullptr);
  EXPECT_NE(layer->take_error().find("glMultiDrawArraysIndirect: reads bytes [0, 2400)"), std::string::npos);
  server.glsMultiDraw(OP_glMultiDrawArraysIndirect, GL_TRIANGLES, 0, 1, words, 0, nullptr);
  EXPECT_EQ(layer->take_error(), "");
  gl->glDisableVertexAttribArray(0);
}

}  // namespace
}  // namespace gls::client_memory::test
