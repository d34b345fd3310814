// The legacy client arrays' formats, strides, pointers and buffers against Mesa step by
// step (beyond the random differential): every array's pointer call with every size and
// type around the legal ones, in the default VAO and a named one with and without an
// array buffer; glInterleavedArrays of every format; the texture coordinates of each
// client active texture; buffers deleted under the arrays; glPopClientAttrib of
// GL_CLIENT_VERTEX_ARRAY_BIT (Mesa's restore_array_attrib cases); and whether the
// generic attributes alias the legacy ones. After each step: the error, kLegacyPnames
// through the five glGet*v, glGetPointerv, the bound VAO's generic arrays.
#include <vector>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateLegacyArrays : public TrackedMesaTest {
 protected:
  void SetUp() override {
    TrackedMesaTest::SetUp();
    track->glGenVertexArrays(1, &vao);
    track->glGenBuffers(2, buffers);
  }
  void expect_same(const std::string& step) {
    EXPECT_EQ(gl->glGetError(), t.get_error()) << step;
    long forwarded = 0;
    EXPECT_EQ(compare_legacy_state(*gl, t, &forwarded), "") << step;
    const NamePools pools = {{"vertex_array", {{0, {vao}}}}};  // (the bound VAO: the generic arrays too)
    EXPECT_EQ(compare_vertex_arrays(*gl, t, pools), "") << step;
  }
  // The array's pointer call (its size and type where it takes them).
  void pointer_call(GLenum cap, GLint size, GLenum type, GLsizei stride, const void* p) {
    switch (cap) {
      case GL_VERTEX_ARRAY: return track->glVertexPointer(size, type, stride, p);
      case GL_NORMAL_ARRAY: return track->glNormalPointer(type, stride, p);
      case GL_COLOR_ARRAY: return track->glColorPointer(size, type, stride, p);
      case GL_SECONDARY_COLOR_ARRAY: return track->glSecondaryColorPointer(size, type, stride, p);
      case GL_FOG_COORD_ARRAY: return track->glFogCoordPointer(type, stride, p);
      case GL_INDEX_ARRAY: return track->glIndexPointer(type, stride, p);
      case GL_EDGE_FLAG_ARRAY: return track->glEdgeFlagPointer(stride, p);
      default: return track->glTexCoordPointer(size, type, stride, p);
    }
  }
  GLuint vao = 0;
  GLuint buffers[2] = {};
};

constexpr GLenum kCaps[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY,
                            GL_FOG_COORD_ARRAY, GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY, GL_TEXTURE_COORD_ARRAY};
constexpr GLenum kTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
                             GL_HALF_FLOAT, GL_FLOAT, GL_DOUBLE, GL_FIXED, GL_INT_2_10_10_10_REV,
                             GL_UNSIGNED_INT_2_10_10_10_REV, GL_UNSIGNED_INT_10F_11F_11F_REV, GL_BOOL, GL_RED};
constexpr GLint kSizes[] = {0, 1, 2, 3, 4, 5, GL_BGRA};

const void* offset(uintptr_t n) { return reinterpret_cast<const void*>(n); }

TEST_F(StateLegacyArrays, DefaultsAsMesa) { expect_same("a fresh context"); }

// Sizes, types, strides and pointers through every array's call: in the default VAO
// (any pointer), then in a named VAO without a buffer (a non-null pointer refused) and
// with one; the stride's errors do not stop the call, the format's do.
TEST_F(StateLegacyArrays, PointerCallsValidateAsMesa) {
  for (int setting = 0; setting < 3; ++setting) {
    if (setting == 1) track->glBindVertexArray(vao);
    if (setting == 2) track->glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    for (GLenum cap : kCaps)
      for (GLenum type : kTypes)
        for (GLint size : kSizes) {
          const GLsizei stride = size == 3 ? -1 : size == 5 ? 2049 : GLsizei(size * 4);
          const void* p = size % 2 ? offset(16 + uintptr_t(size)) : nullptr;
          pointer_call(cap, size, type, stride, p);
          std::string step = std::string(gls_enum_name(cap, nullptr)) + " size " + std::to_string(size) + " type " +
                             std::to_string(type) + " setting " + std::to_string(setting);
          expect_same(step);
          if (HasFailure()) return;
        }
  }
}

// The texture coordinates are the client active texture's: each unit its own array.
TEST_F(StateLegacyArrays, TextureCoordinatesPerClientActiveTexture) {
  for (GLuint unit = 0; unit < 8; ++unit) {
    track->glClientActiveTexture(GL_TEXTURE0 + unit);
    track->glTexCoordPointer(1 + int(unit % 4), unit % 2 ? GL_SHORT : GL_DOUBLE, GLsizei(unit * 8),
                             offset(0x100 * (unit + 1)));
    if (unit % 3 == 0) track->glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  for (GLuint unit = 0; unit < 8; ++unit) {
    track->glClientActiveTexture(GL_TEXTURE0 + unit);
    expect_same("unit " + std::to_string(unit));
  }
}

// glInterleavedArrays of every format (and a refused one), strides 0 (the format's) and
// 40, null and non-null pointers, in the default VAO and a named one without a buffer.
TEST_F(StateLegacyArrays, InterleavedArraysSetThePointersAsMesa) {
  const GLenum formats[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F,
                            GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F,
                            GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F, GL_RED};
  for (int named = 0; named < 2; ++named) {
    if (named) track->glBindVertexArray(vao);
    for (GLenum format : formats)
      for (GLsizei stride : {0, 40, -1})
        for (const void* p : {offset(0), offset(64)}) {
          track->glClientActiveTexture(stride == 40 ? GL_TEXTURE3 : GL_TEXTURE0);
          track->glInterleavedArrays(format, stride, p);
          expect_same("format " + std::to_string(format) + " stride " + std::to_string(stride) + " named " +
                      std::to_string(named));
        }
  }
}

// The buffer is GL_ARRAY_BUFFER's at the call; deleting it unbinds it from the bound
// VAO's arrays only (another VAO keeps the name).
TEST_F(StateLegacyArrays, BuffersFollowThePointerCallsAndDeletes) {
  track->glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  track->glVertexPointer(3, GL_FLOAT, 12, offset(8));
  track->glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  track->glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, offset(4));
  track->glEdgeFlagPointer(0, offset(0));
  expect_same("two buffers");
  track->glBindVertexArray(vao);
  track->glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  track->glNormalPointer(GL_BYTE, 3, offset(1));
  track->glDeleteBuffers(1, &buffers[1]);  // the named VAO's normal array loses it
  expect_same("deleted under the named VAO");
  track->glBindVertexArray(0);  // the default VAO still names it
  expect_same("the default VAO");
}

// Mesa's VAO keeps the legacy arrays apart from the generic attributes: glVertexPointer
// leaves glGetVertexAttrib(0) alone, glVertexAttribPointer(0) GL_VERTEX_ARRAY_SIZE.
TEST_F(StateLegacyArrays, GenericAttributesDoNotAliasThem) {
  track->glVertexPointer(2, GL_SHORT, 4, offset(32));
  track->glEnableClientState(GL_VERTEX_ARRAY);
  expect_same("glVertexPointer");
  track->glVertexAttribPointer(0, 3, GL_UNSIGNED_BYTE, GL_TRUE, 6, offset(48));
  track->glEnableVertexAttribArray(3);
  expect_same("glVertexAttribPointer(0)");
}

// glPopClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT): the VAO bound at the push with its arrays,
// the array and element buffers; exact (not flagged) but where a binding names a buffer
// deleted since the push.
TEST_F(StateLegacyArrays, PopRestoresTheVertexArrayObject) {
  track->glBindVertexArray(vao);
  track->glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  track->glColorPointer(3, GL_SHORT, 6, offset(12));
  track->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  track->glClientActiveTexture(GL_TEXTURE2);
  track->glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  track->glColorPointer(4, GL_FLOAT, 0, offset(0));
  track->glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  track->glClientActiveTexture(GL_TEXTURE1);
  track->glBindVertexArray(0);
  track->glBindBuffer(GL_ARRAY_BUFFER, 0);
  track->glVertexPointer(2, GL_INT, 0, offset(4));
  track->glPopClientAttrib();
  EXPECT_FALSE(t.take_inexact_pop());
  expect_same("pop into the named VAO");
  // Nested, the inner one in the default VAO.
  track->glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  track->glBindVertexArray(0);
  track->glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  track->glIndexPointer(GL_DOUBLE, 16, offset(8));
  track->glBindVertexArray(vao);
  track->glPopClientAttrib();
  expect_same("inner pop");
  track->glPopClientAttrib();
  EXPECT_FALSE(t.take_inexact_pop());
  expect_same("outer pop");
}

// The VAO deleted since the push: nothing of the bit comes back (not even the client
// active texture); its array buffer deleted: the arrays stay, the binding too.
TEST_F(StateLegacyArrays, PopAfterDeletesAsMesa) {
  track->glBindVertexArray(vao);
  track->glClientActiveTexture(GL_TEXTURE2);
  track->glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  track->glClientActiveTexture(GL_TEXTURE1);
  track->glDeleteVertexArrays(1, &vao);
  track->glPopClientAttrib();
  EXPECT_FALSE(t.take_inexact_pop());
  expect_same("VAO deleted");

  track->glGenVertexArrays(1, &vao);
  track->glBindVertexArray(vao);
  track->glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  track->glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  track->glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  track->glFogCoordPointer(GL_HALF_FLOAT, 2, offset(6));
  track->glDeleteBuffers(1, &buffers[0]);
  track->glPopClientAttrib();
  EXPECT_FALSE(t.take_inexact_pop());
  expect_same("array buffer deleted (named VAO)");

  // The default VAO: its array buffer at the push is bound again, made anew.
  track->glBindVertexArray(0);
  track->glGenBuffers(1, &buffers[0]);
  track->glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  track->glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  track->glDeleteBuffers(1, &buffers[0]);
  track->glPopClientAttrib();
  EXPECT_FALSE(t.take_inexact_pop());
  expect_same("array buffer deleted (default VAO)");

  // A binding to a buffer deleted since the push: Mesa's copy holds the deleted object.
  track->glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  track->glTexCoordPointer(2, GL_FLOAT, 0, offset(0));
  track->glBindBuffer(GL_ARRAY_BUFFER, 0);
  track->glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  track->glDeleteBuffers(1, &buffers[1]);
  track->glPopClientAttrib();
  EXPECT_TRUE(t.take_inexact_pop());
}

// glGetPointerv of the selection and feedback buffers: the application's (as Mesa), kept
// through a refused call.
TEST_F(StateLegacyArrays, SelectionAndFeedbackBufferPointers) {
  static GLuint selection[4];
  static GLfloat feedback[4];
  track->glSelectBuffer(4, selection);
  track->glFeedbackBuffer(4, GL_2D, feedback);
  expect_same("buffers given");
  track->glFeedbackBuffer(4, GL_2D, nullptr);  // refused (size 0), the pointer kept
  track->glSelectBuffer(-1, nullptr);
  expect_same("refused calls");
}

}  // namespace
}  // namespace gls::state::test
