// Client arrays through client-side memory against real Mesa: every scene is drawn
// natively and through the loop (client entries -> records -> decoder -> layer -> Mesa)
// and the framebuffers must be equal; the records must carry exactly the referenced
// elements of each array.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "client_memory_fixture.h"
#include "glstream/wire_model.h"

namespace gls::client_memory::test {
namespace {

struct Sent {
  GLenum array;
  GLuint index;
  uint64_t first_byte;
  int64_t bytes;
};
std::vector<Sent> sent;
GlsDispatch spy;  // the layer's table, with glsClientArrayData recorded first
gls_pfn_glsClientArrayData layer_array_data;

void GLAPIENTRY record_array_data(GLenum array, GLuint index, GLint size, GLenum type, GLboolean normalized,
                                  GLsizei stride, GLuint64 first_byte, GLsizeiptr bytes, const void* data) {
  sent.push_back({array, index, first_byte, bytes});
  layer_array_data(array, index, size, type, normalized, stride, first_byte, bytes, data);
}

struct Vertex {
  float position[3];
  uint8_t colour[4];
  float texcoord[2];
  float padding;  // stride differs from the attributes' sum
};
constexpr uint64_t kStride = sizeof(Vertex);

std::vector<Vertex> grid(int n) {
  std::vector<Vertex> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      float x = -0.9f + 1.8f * i / n, y = -0.9f + 1.8f * j / n;
      v.push_back({{x, y, 0.1f * ((i + j) % 3)},
                   {uint8_t(40 + 15 * i), uint8_t(200 - 12 * j), uint8_t(90 + 7 * (i ^ j)), 255},
                   {float(i) / n, float(j) / n},
                   0});
    }
  return v;
}

class ClientArrays : public ClientMemoryTest {
 protected:
  void SetUp() override {
    attach();
    if (HasFatalFailure()) return;
    spy = layer->dispatch();
    layer_array_data = spy.glsClientArrayData;
    spy.glsClientArrayData = record_array_data;
    open_loop(spy);
    sent.clear();
  }
};

void pointers(const GlsDispatch& t, const std::vector<Vertex>& v) {
  t.glVertexPointer(3, GL_FLOAT, GLsizei(kStride), v[0].position);
  t.glColorPointer(4, GL_UNSIGNED_BYTE, GLsizei(kStride), v[0].colour);
  t.glEnableClientState(GL_VERTEX_ARRAY);
  t.glEnableClientState(GL_COLOR_ARRAY);
}
void no_arrays(const GlsDispatch& t) {
  t.glDisableClientState(GL_VERTEX_ARRAY);
  t.glDisableClientState(GL_COLOR_ARRAY);
  t.glDisableClientState(GL_NORMAL_ARRAY);
  t.glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

TEST_F(ClientArrays, DrawArraysSendsExactlyTheReferencedElements) {
  auto v = grid(6);
  expect_same_image([&](const GlsDispatch& t) {
    pointers(t, v);
    t.glDrawArrays(GL_TRIANGLE_STRIP, 5, 9);
    no_arrays(t);
  });
  ASSERT_EQ(sent.size(), 2u);
  for (const Sent& s : sent) {
    uint64_t offset = s.array == GL_VERTEX_ARRAY ? 0 : offsetof(Vertex, colour);
    uint64_t size = s.array == GL_VERTEX_ARRAY ? 12 : 4;
    EXPECT_EQ(s.first_byte, 5 * kStride) << s.array;
    EXPECT_EQ(uint64_t(s.bytes), 8 * kStride + size) << s.array;
    (void)offset;
  }
}

TEST_F(ClientArrays, DrawElementsScansClientIndices) {
  auto v = grid(6);
  std::vector<uint16_t> indices = {9, 30, 17, 17, 30, 33, 12, 40, 44};
  expect_same_image([&](const GlsDispatch& t) {
    pointers(t, v);
    t.glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_SHORT, indices.data());
    no_arrays(t);
  });
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0].first_byte, 9 * kStride);
  EXPECT_EQ(uint64_t(sent[0].bytes), (44 - 9) * kStride + 12);
}

TEST_F(ClientArrays, PrimitiveRestartIndicesAreNotPartOfTheRange) {
  auto v = grid(6);
  std::vector<uint32_t> indices = {3, 10, 4, 11, 0xFFFFFFFFu, 20, 27, 21, 28};
  expect_same_image([&](const GlsDispatch& t) {
    pointers(t, v);
    t.glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    t.glDrawElements(GL_TRIANGLE_STRIP, GLsizei(indices.size()), GL_UNSIGNED_INT, indices.data());
    t.glDisable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    no_arrays(t);
  });
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0].first_byte, 3 * kStride);
  EXPECT_EQ(uint64_t(sent[0].bytes), (28 - 3) * kStride + 12);
}

TEST_F(ClientArrays, RangeElementsMultiDrawAndInstancedEqualMesa) {
  auto v = grid(8);
  std::vector<uint8_t> lower = {0, 1, 10, 1, 11, 10, 2, 3, 12, 3, 13, 12};
  GLint firsts[] = {18, 36, 54};
  GLsizei counts[] = {9, 7, 5};
  const GLsizei multi_counts[] = {6, 3};
  std::vector<uint16_t> a = {20, 21, 30}, b = {40, 41, 50};
  const void* multi_indices[] = {lower.data(), nullptr};
  std::vector<uint8_t> second = {60, 61, 70};
  multi_indices[1] = second.data();
  expect_same_image([&](const GlsDispatch& t) {
    pointers(t, v);
    t.glDrawRangeElements(GL_TRIANGLES, 0, 13, GLsizei(lower.size()), GL_UNSIGNED_BYTE, lower.data());
    t.glMultiDrawArrays(GL_LINE_STRIP, firsts, counts, 3);
    t.glMultiDrawElements(GL_TRIANGLES, multi_counts, GL_UNSIGNED_BYTE, multi_indices, 2);
    t.glDrawArraysInstanced(GL_TRIANGLES, 72, 6, 2);
    t.glDrawElementsBaseVertex(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, a.data(), 2);
    no_arrays(t);
  });
  EXPECT_GE(sent.size(), 10u);
}

TEST_F(ClientArrays, InterleavedArraysAndArrayElementEqualMesa) {
  struct C3fV3f {
    float c[3], v[3];
  };
  std::vector<C3fV3f> fan = {{{1, 1, 1}, {0, 0, 0}}};
  for (int k = 0; k <= 8; ++k)
    fan.push_back({{0.2f + 0.1f * k, 0.9f - 0.1f * k, 0.5f},
                   {0.8f * std::cos(0.35f * k), 0.8f * std::sin(0.35f * k), 0}});
  expect_same_image([&](const GlsDispatch& t) {
    t.glInterleavedArrays(GL_C3F_V3F, 0, fan.data());
    t.glBegin(GL_TRIANGLE_FAN);
    for (int k = 0; k < int(fan.size()); ++k) t.glArrayElement(k);
    t.glEnd();
    t.glDrawArrays(GL_LINE_LOOP, 1, 9);
    no_arrays(t);
  });
  EXPECT_EQ(sent.size(), 2u) << "glArrayElement travels as immediate-mode calls, glDrawArrays as data";
}

// Indices in an element buffer with client vertex arrays: the client reads the indices
// back (a round trip) to know the range; vertex positions in an array buffer travel as
// an offset while the colours are client memory.
TEST_F(ClientArrays, BufferIndicesAndBufferPointersEqualMesa) {
  auto v = grid(6);
  std::vector<uint16_t> indices = {7, 8, 14, 8, 15, 14, 22, 23, 29};
  GLuint buffers[2];
  gl->glGenBuffers(2, buffers);
  expect_same_image([&](const GlsDispatch& t) {
    t.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[0]);
    t.glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * 2), indices.data(), GL_STATIC_DRAW);
    t.glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
    t.glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * kStride), v.data(), GL_STATIC_DRAW);
    t.glVertexPointer(3, GL_FLOAT, GLsizei(kStride), nullptr);  // offset 0 in the buffer
    t.glBindBuffer(GL_ARRAY_BUFFER, 0);
    t.glColorPointer(4, GL_UNSIGNED_BYTE, GLsizei(kStride), v[0].colour);
    t.glEnableClientState(GL_VERTEX_ARRAY);
    t.glEnableClientState(GL_COLOR_ARRAY);
    t.glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);  // bound at draw time: the client array still is client memory
    t.glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_SHORT, nullptr);
    t.glBindBuffer(GL_ARRAY_BUFFER, 0);
    t.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    no_arrays(t);
  });
  gl->glDeleteBuffers(2, buffers);
  ASSERT_EQ(sent.size(), 1u) << "only the colours are client memory";
  EXPECT_EQ(sent[0].array, GLenum(GL_COLOR_ARRAY));
  EXPECT_EQ(sent[0].first_byte, 7 * kStride);
  EXPECT_EQ(uint64_t(sent[0].bytes), (29 - 7) * kStride + 4);
}

// Map shadows: a read map sees the buffer, a write map's bytes reach it on unmap, an
// explicit-flush map sends only what was flushed.
TEST_F(ClientArrays, MapShadowsReadWriteAndFlush) {
  const GlsDispatch& app = loop->app();
  std::vector<uint8_t> initial(256);
  for (size_t i = 0; i < initial.size(); ++i) initial[i] = uint8_t(i * 7);
  GLuint buffer;
  gl->glGenBuffers(1, &buffer);
  app.glBindBuffer(GL_COPY_WRITE_BUFFER, buffer);
  app.glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(initial.size()), initial.data(), GL_DYNAMIC_DRAW);
  auto* read = static_cast<const uint8_t*>(app.glMapBufferRange(GL_COPY_WRITE_BUFFER, 16, 64, GL_MAP_READ_BIT));
  ASSERT_NE(read, nullptr);
  EXPECT_EQ(std::memcmp(read, initial.data() + 16, 64), 0);
  EXPECT_EQ(app.glUnmapBuffer(GL_COPY_WRITE_BUFFER), GLboolean(GL_TRUE));

  auto* write = static_cast<uint8_t*>(app.glMapBuffer(GL_COPY_WRITE_BUFFER, GL_WRITE_ONLY));
  ASSERT_NE(write, nullptr);
  write[3] = 0xEE;  // the rest must keep its contents
  EXPECT_EQ(app.glUnmapBuffer(GL_COPY_WRITE_BUFFER), GLboolean(GL_TRUE));
  initial[3] = 0xEE;

  auto* flushed = static_cast<uint8_t*>(app.glMapBufferRange(
      GL_COPY_WRITE_BUFFER, 128, 64, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT | GL_MAP_INVALIDATE_RANGE_BIT));
  ASSERT_NE(flushed, nullptr);
  std::memset(flushed, 0x11, 64);
  app.glFlushMappedBufferRange(GL_COPY_WRITE_BUFFER, 8, 4);  // only bytes 136..139 travel
  EXPECT_EQ(app.glUnmapBuffer(GL_COPY_WRITE_BUFFER), GLboolean(GL_TRUE));
  std::memset(initial.data() + 136, 0x11, 4);

  std::vector<uint8_t> now(initial.size());
  gl->glGetBufferSubData(GL_COPY_WRITE_BUFFER, 0, GLsizeiptr(now.size()), now.data());
  EXPECT_EQ(now, initial);
  EXPECT_EQ(app.glUnmapBuffer(GL_COPY_WRITE_BUFFER), GLboolean(GL_FALSE)) << "not mapped";
  app.glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
  gl->glDeleteBuffers(1, &buffer);
}

// The layer takes records from the network: a draw past the bytes sent, a byte count that
// does not match, an offset with no buffer bound are refused before GL reads memory.
TEST_F(ClientArrays, LayerRefusesRecordsThatWouldReadPastTheirData) {
  const GlsDispatch& server = layer->dispatch();
  const float three[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  gl->glEnableClientState(GL_VERTEX_ARRAY);
  server.glsClientArrayData(GL_VERTEX_ARRAY, 0, 3, GL_FLOAT, GL_FALSE, 0, 0, sizeof three, three);
  server.glDrawArrays(GL_TRIANGLES, 0, 3);  // inside: drawn
  EXPECT_EQ(layer->take_error(), "");
  server.glDrawArrays(GL_TRIANGLES, 0, 300000);
  EXPECT_NE(layer->take_error().find("glDrawArrays: reads bytes [0, 3600000)"), std::string::npos);
  const uint16_t far_index[3] = {0, 1, 5000};
  server.glsDrawElements(gls::wire::OP_glDrawElements, GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, 0, 0, 1, 0, 0, 0,
                         sizeof far_index, far_index);
  EXPECT_NE(layer->take_error().find("glsDrawElements(glDrawElements): reads"), std::string::npos);
  server.glsDrawElements(gls::wire::OP_glDrawElements, GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, 0, 0, 1, 0, 0, 0, 4,
                         far_index);
  EXPECT_NE(layer->take_error().find("carries 4 bytes of indices"), std::string::npos);
  server.glsDrawElements(gls::wire::OP_glDrawElements, GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, 0, 0, 1, 0, 0, 64, 0,
                         nullptr);
  EXPECT_NE(layer->take_error().find("no buffer bound to GL_ELEMENT_ARRAY_BUFFER"), std::string::npos);
  gl->glDisableClientState(GL_VERTEX_ARRAY);
  server.glDrawArrays(GL_TRIANGLES, 0, 300000);  // the copy is not in use: GL reads no array
  EXPECT_EQ(layer->take_error(), "");
  const uint8_t texels[12] = {};
  server.glsPixelUpload(gls::wire::OP_glTexImage2D, 0, GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 0, 64, 64, 1, 0, GL_RGBA,
                        GL_UNSIGNED_BYTE, 0, 0, 0, 0, 0, 0, sizeof texels, texels);
  EXPECT_NE(layer->take_error().find("carries 12 bytes but 64x64x1 GL_RGBA/GL_UNSIGNED_BYTE needs 16384"),
            std::string::npos);
  server.glsPixelUpload(gls::wire::OP_glTexSubImage2D, 0, GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2, 1, 0, GL_RGBA,
                        GL_UNSIGNED_BYTE, 0, 0, 0, 0, 0, 128, 0, nullptr);
  EXPECT_NE(layer->take_error().find("no buffer bound to GL_PIXEL_UNPACK_BUFFER"), std::string::npos);
  gl->glPixelStorei(GL_UNPACK_ROW_LENGTH, 1000);  // a stream that left the server's store changed
  uint8_t small[16] = {};
  server.glsPixelUpload(gls::wire::OP_glTexImage2D, 0, GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 0, 2, 2, 1, 0, GL_RGBA,
                        GL_UNSIGNED_BYTE, 0, 0, 0, 0, 0, 0, sizeof small, small);
  EXPECT_NE(layer->take_error().find("GL_UNPACK_ROW_LENGTH at 1000"), std::string::npos);
  gl->glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

// Client state is answered from the client: the server's pixel store stays at the
// defaults, its array pointers point at its copies, its buffers are never mapped.
TEST_F(ClientArrays, QueriesOfClientStateAnswerTheApplicationsValues) {
  const GlsDispatch& app = loop->app();
  app.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  app.glPixelStorei(GL_PACK_ROW_LENGTH, 17);
  GLint alignment = 0, row_length = 0, server_alignment = 0;
  app.glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  app.glGetIntegerv(GL_PACK_ROW_LENGTH, &row_length);
  gl->glGetIntegerv(GL_UNPACK_ALIGNMENT, &server_alignment);
  EXPECT_EQ(alignment, 1);
  EXPECT_EQ(row_length, 17);
  EXPECT_EQ(server_alignment, 4);
  app.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  app.glPixelStorei(GL_PACK_ROW_LENGTH, 0);

  auto v = grid(2);
  pointers(app, v);
  app.glDrawArrays(GL_POINTS, 0, 3);
  void* p = nullptr;
  app.glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
  EXPECT_EQ(p, static_cast<void*>(v[0].colour));
  no_arrays(app);

  GLuint buffer;
  gl->glGenBuffers(1, &buffer);
  app.glBindBuffer(GL_ARRAY_BUFFER, buffer);
  app.glBufferData(GL_ARRAY_BUFFER, 64, nullptr, GL_STREAM_DRAW);
  void* mapped = app.glMapBufferRange(GL_ARRAY_BUFFER, 8, 16, GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
  GLint is_mapped = 0, server_mapped = 1;
  GLint64 length = 0;
  app.glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &is_mapped);
  app.glGetBufferParameteri64v(GL_ARRAY_BUFFER, GL_BUFFER_MAP_LENGTH, &length);
  gl->glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &server_mapped);
  void* where = nullptr;
  app.glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &where);
  EXPECT_EQ(is_mapped, GL_TRUE);
  EXPECT_EQ(length, 16);
  EXPECT_EQ(server_mapped, GL_FALSE);
  EXPECT_EQ(where, mapped);
  EXPECT_EQ(app.glUnmapBuffer(GL_ARRAY_BUFFER), GLboolean(GL_TRUE));
  app.glBindBuffer(GL_ARRAY_BUFFER, 0);
  gl->glDeleteBuffers(1, &buffer);
}

}  // namespace
}  // namespace gls::client_memory::test
