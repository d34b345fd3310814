// Vertex array objects beyond the random oracle (StateDifferential compares every
// attribute and binding pname after random calls on the default and the pool VAOs):
// the limits the tracker validates against, new names (glGenVertexArrays: objects only
// once bound; glCreateVertexArrays: at once), deleting the bound VAO, a deleted buffer
// leaving the bound VAO only, and every answer given with no child. Each step is compared
// with a real Mesa context driven through the tracking dispatch.
#include <gtest/gtest.h>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateVertexArrays : public TrackedMesaTest {
 protected:
  // The tracker and Mesa agree: the last call's error, the tracked state, the VAOs.
  void expect_same(const char* step, const NamePools& pools) {
    expect_same_error_and_state(step);
    EXPECT_EQ(compare_vertex_arrays(*gl, t, pools), "") << step;
  }
};

TEST_F(StateVertexArrays, LimitsAreMesas) {
  const Limits l;
  expect_limits_as_mesa({{GL_MAX_VERTEX_ATTRIBS, l.max_vertex_attribs},
                         {GL_MAX_VERTEX_ATTRIB_BINDINGS, l.max_vertex_attrib_bindings},
                         {GL_MAX_VERTEX_ATTRIB_STRIDE, l.max_vertex_attrib_stride},
                         {GL_MAX_VERTEX_ATTRIB_RELATIVE_OFFSET, l.max_vertex_attrib_relative_offset}});
  EXPECT_LE(unsigned(l.max_vertex_attribs), kVertexAttribArrays);
}

TEST_F(StateVertexArrays, NamesBindingAndDeletionAsMesa) {
  GLuint generated[2] = {}, created[1] = {};
  track->glGenVertexArrays(2, generated);
  track->glCreateVertexArrays(1, created);
  ASSERT_NE(generated[0], 0u);
  ASSERT_NE(created[0], 0u);
  const NamePools pools = {{"vertex_array", {{0, {generated[0], generated[1], created[0], 900}}}}};
  expect_same("generated (not objects yet for DSA) and created", pools);
  track->glGenVertexArrays(-1, generated);
  expect_same("glGenVertexArrays(-1)", pools);
  track->glVertexArrayAttribFormat(generated[0], 1, 3, GL_SHORT, GL_TRUE, 8);
  expect_same("DSA on a generated name never bound: GL_INVALID_OPERATION", pools);
  track->glVertexArrayAttribFormat(created[0], 1, 3, GL_SHORT, GL_TRUE, 8);
  track->glVertexArrayVertexBuffer(created[0], 2, real.pools.at("buffer").at(0)[0], 64, 12);
  track->glVertexArrayAttribBinding(created[0], 1, 2);
  expect_same("DSA on a created VAO", pools);
  track->glBindVertexArray(900);
  expect_same("glBindVertexArray of a name never generated: GL_INVALID_OPERATION", pools);

  track->glBindVertexArray(generated[0]);
  track->glBindBuffer(GL_ARRAY_BUFFER, real.pools.at("buffer").at(0)[1]);
  track->glVertexAttribPointer(3, GL_BGRA, GL_UNSIGNED_BYTE, GL_TRUE, 0, reinterpret_cast<const void*>(16));
  track->glVertexAttribIPointer(4, 2, GL_INT, 24, reinterpret_cast<const void*>(8));
  track->glVertexAttribLPointer(5, 3, GL_DOUBLE, 0, nullptr);
  track->glEnableVertexAttribArray(3);
  track->glVertexAttribDivisor(4, 2);
  track->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, real.pools.at("buffer").at(0)[2]);
  expect_same("arrays of a bound VAO, element array buffer", pools);
  track->glBindBuffer(GL_ARRAY_BUFFER, 0);
  track->glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(4));
  expect_same("a pointer with no array buffer in a VAO: GL_INVALID_OPERATION (and set, as Mesa)", pools);

  // Deleting a buffer unbinds it from the bound VAO (bindings and element array buffer).
  track->glBindVertexArray(0);
  track->glBindVertexBuffer(1, real.pools.at("buffer").at(0)[2], 32, 8);
  track->glBindVertexArray(generated[0]);
  track->glDeleteBuffers(1, &real.pools.at("buffer").at(0)[2]);
  expect_same("a buffer deleted: gone from the bound VAO, kept by the default one", pools);
  track->glDeleteVertexArrays(1, &generated[0]);
  expect_same("the bound VAO deleted: the default one is bound", pools);
  track->glBindVertexArray(generated[0]);
  expect_same("binding the deleted name: GL_INVALID_OPERATION", pools);
  track->glDeleteVertexArrays(-1, generated);
  expect_same("glDeleteVertexArrays(-1)", pools);
}

// The multi-binds and glVertexArrayElementBuffer: a buffer name must be an object (no
// object is made), each binding raises its own error and the others are bound.
TEST_F(StateVertexArrays, MultiBindsAndElementBufferAsMesa) {
  GLuint created[1] = {}, buffers_made[2] = {};
  track->glCreateVertexArrays(1, created);
  track->glCreateBuffers(2, buffers_made);
  const GLuint generated = real.pools.at("buffer").at(0)[0];  // no object until bound
  const NamePools pools = {{"vertex_array", {{0, {created[0]}}}}};
  const GLuint buffers[4] = {buffers_made[0], generated, 0, buffers_made[1]};
  const GLintptr offsets[4] = {16, 32, 48, -4}, good_offsets[4] = {8, 8, 8, 8};
  const GLsizei strides[4] = {12, 20, 2049, 4}, good_strides[4] = {4, 4, 4, 4};
  track->glBindVertexBuffers(2, 4, buffers, offsets, strides);
  expect_same("a generated name, a stride past the limit, a negative offset: each skipped", pools);
  track->glBindVertexBuffers(14, 3, buffers, good_offsets, good_strides);
  expect_same("first + count past GL_MAX_VERTEX_ATTRIB_BINDINGS: GL_INVALID_OPERATION", pools);
  track->glBindVertexBuffers(5, -1, buffers, good_offsets, good_strides);
  expect_same("count -1 (Mesa adds it unsigned)", pools);
  track->glBindVertexBuffers(0, -1, buffers, good_offsets, good_strides);
  expect_same("count -1 from 0", pools);
  track->glBindVertexBuffers(2, 2, nullptr, nullptr, nullptr);
  expect_same("no buffers: reset to 0, offset 0, stride 16", pools);
  track->glVertexArrayVertexBuffers(created[0], 0, 4, buffers, good_offsets, good_strides);
  track->glVertexArrayVertexBuffers(generated, 0, 1, buffers, good_offsets, good_strides);
  expect_same("the DSA form: a created VAO, a name that is none", pools);
  track->glVertexArrayElementBuffer(created[0], buffers_made[1]);
  track->glVertexArrayElementBuffer(0, buffers_made[0]);
  expect_same("element buffers of a created and the default VAO", pools);
  track->glVertexArrayElementBuffer(created[0], generated);
  expect_same("a generated buffer name: GL_INVALID_OPERATION", pools);
  // A name deleted since it was bound: Mesa keeps the binding's object (no lookup).
  track->glBindVertexArray(created[0]);
  track->glBindVertexArray(0);
  track->glDeleteBuffers(1, &buffers_made[0]);
  track->glVertexArrayVertexBuffers(created[0], 0, 1, buffers, good_offsets, good_strides);
  expect_same("the deleted name a binding holds", pools);
  track->glBindVertexBuffers(0, 1, buffers, good_offsets, good_strides);
  expect_same("the deleted name elsewhere: GL_INVALID_OPERATION", pools);
}

// Buffer objects left to GL (a share group): which bindings a multi-bind takes is GL's.
TEST_F(StateVertexArrays, MultiBindsInAShareGroupLeaveTheVertexArrayToGl) {
  t.leave_objects_to_gl();
  const GLuint buffers[1] = {77};
  const GLintptr offsets[1] = {0};
  const GLsizei strides[1] = {4};
  track->glBindVertexBuffers(0, 1, buffers, offsets, strides);
  GLint value = -1;
  EXPECT_FALSE(t.get_integeri_v(GL_VERTEX_BINDING_BUFFER, 0, &value));
  EXPECT_FALSE(t.get_integerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &value));
  while (gl->glGetError() != GL_NO_ERROR) {
  }
}

// The send SPU answers from the tracker alone: every query the oracle compares must
// be answered without a child.
TEST_F(StateVertexArrays, AnsweredWithoutChild) {
  GLuint created[1] = {};
  track->glCreateVertexArrays(1, created);
  track->glBindVertexArray(created[0]);
  track->glVertexAttribFormat(2, 2, GL_HALF_FLOAT, GL_FALSE, 4);
  current_tracking() = {&t, nullptr};
  GLint i = -1;
  GLint64 l = -1;
  GLdouble d = -1;
  void* p = nullptr;
  GLboolean b = GL_FALSE;
  EXPECT_TRUE(t.get_vertex_attribiv(2, GL_VERTEX_ATTRIB_ARRAY_TYPE, &i));
  EXPECT_EQ(i, GL_HALF_FLOAT);
  EXPECT_TRUE(t.get_vertex_attrib_ldv(2, GL_VERTEX_ATTRIB_RELATIVE_OFFSET, &d));
  EXPECT_EQ(d, 4.0);
  EXPECT_TRUE(t.get_vertex_attrib_pointerv(2, GL_VERTEX_ATTRIB_ARRAY_POINTER, &p));
  EXPECT_TRUE(t.get_integer64i_v(GL_VERTEX_BINDING_STRIDE, 2, &l));
  EXPECT_EQ(l, 16);
  EXPECT_TRUE(t.get_vertex_arrayiv(created[0], GL_ELEMENT_ARRAY_BUFFER_BINDING, &i));
  EXPECT_TRUE(t.get_vertex_array_indexediv(created[0], 2, GL_VERTEX_ATTRIB_ARRAY_SIZE, &i));
  EXPECT_EQ(i, 2);
  EXPECT_TRUE(t.get_vertex_array_indexed64iv(created[0], 2, GL_VERTEX_BINDING_OFFSET, &l));
  EXPECT_TRUE(t.get_integerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &i));
  EXPECT_TRUE(t.is_vertex_array(created[0], &b));
  EXPECT_EQ(b, GL_TRUE);
  EXPECT_EQ(t.get_error(), GLenum(GL_NO_ERROR));
  current_tracking() = {&t, gl};
  expect_same("the same, asked of Mesa", {{"vertex_array", {{0, {created[0]}}}}});
}

}  // namespace
}  // namespace gls::state::test
