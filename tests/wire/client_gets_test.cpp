// The commands packer/client_memory resolves on the client or answers with a reply that
// carries its own length, against real Mesa: each is made natively and through the loop
// (client entries -> records -> decoder -> layer -> Mesa), and the answers, buffers and
// images must be equal: glGetUniform*v / glGetnUniform*v, glGetQueryObject*v (to memory
// and to a QUERY_BUFFER offset), indirect draws (commands in a buffer and in client
// memory, with buffer and client arrays), glClearBufferData / glClearTexImage.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "client_memory_fixture.h"

namespace gls::client_memory::test {
namespace {

class ClientGets : public ClientMemoryTest {};

// ---------------------------------------------------------------- uniforms

const char* kVertexShader = R"(#version 400
in vec4 position;
void main() { gl_Position = position; }
)";
const char* kFragmentShader = R"(#version 400
uniform float f;
uniform vec3 v3;
uniform mat4 m4;
uniform mat2x3 m23;
uniform int ints[3];
uniform uvec2 u2;
uniform bool b;
uniform dvec2 d2;
uniform dmat4 dm4;
out vec4 colour;
void main() {
  colour = vec4(f + v3.x + m4[1][2] + m23[1][2] + float(ints[2]) + float(u2.y) + (b ? 1.0 : 0.0) + float(d2.y)
                + float(dm4[3][3]));
}
)";

GLuint build_program(const GlsDispatch& t) { return link_program(t, kVertexShader, kFragmentShader); }

void set_uniforms(const GlsDispatch& t, GLuint p) {
  t.glUseProgram(p);
  t.glUniform1f(t.glGetUniformLocation(p, "f"), 0.25f);
  t.glUniform3f(t.glGetUniformLocation(p, "v3"), 1.5f, -2, 3);
  GLfloat m[16];
  for (int i = 0; i < 16; ++i) m[i] = float(i) * 0.5f - 3;
  t.glUniformMatrix4fv(t.glGetUniformLocation(p, "m4"), 1, GL_FALSE, m);
  t.glUniformMatrix2x3fv(t.glGetUniformLocation(p, "m23"), 1, GL_TRUE, m);
  const GLint ints[] = {7, -8, 9};
  t.glUniform1iv(t.glGetUniformLocation(p, "ints"), 3, ints);
  t.glUniform2ui(t.glGetUniformLocation(p, "u2"), 4000000000u, 17);
  t.glUniform1i(t.glGetUniformLocation(p, "b"), 1);
  t.glUniform2d(t.glGetUniformLocation(p, "d2"), 1e-300, -2.5);
  GLdouble dm[16];
  for (int i = 0; i < 16; ++i) dm[i] = 1.0 / (i + 1);
  t.glUniformMatrix4dv(t.glGetUniformLocation(p, "dm4"), 1, GL_FALSE, dm);
  t.glUseProgram(0);
}

// Every query of every uniform into a buffer of sentinel bytes: what GL wrote, and what
// it left alone, must be the same natively and through the wire.
std::vector<uint8_t> all_uniform_answers(const GlsDispatch& t, GLuint p) {
  std::vector<uint8_t> out;
  const char* names[] = {"f", "v3", "m4", "m23", "ints", "ints[1]", "ints[2]", "u2", "b", "d2", "dm4"};
  for (const char* name : names) {
    const GLint loc = t.glGetUniformLocation(p, name);
    EXPECT_GE(loc, 0) << name;
    for (int query = 0; query < 8; ++query) {
      uint8_t buf[160];
      std::memset(buf, 0xA5, sizeof buf);
      switch (query) {
        case 0: t.glGetUniformfv(p, loc, reinterpret_cast<GLfloat*>(buf)); break;
        case 1: t.glGetUniformiv(p, loc, reinterpret_cast<GLint*>(buf)); break;
        case 2: t.glGetUniformuiv(p, loc, reinterpret_cast<GLuint*>(buf)); break;
        case 3: t.glGetUniformdv(p, loc, reinterpret_cast<GLdouble*>(buf)); break;
        case 4: t.glGetnUniformfv(p, loc, 128, reinterpret_cast<GLfloat*>(buf)); break;
        case 5: t.glGetnUniformiv(p, loc, 128, reinterpret_cast<GLint*>(buf)); break;
        case 6: t.glGetnUniformuiv(p, loc, 128, reinterpret_cast<GLuint*>(buf)); break;
        default: t.glGetnUniformdv(p, loc, 160, reinterpret_cast<GLdouble*>(buf)); break;
      }
      out.insert(out.end(), buf, buf + sizeof buf);
      // The error each query raises (Mesa refuses some conversions) must be the same.
      const GLenum error = MesaTarget::get().gl.glGetError();
      out.insert(out.end(), reinterpret_cast<const uint8_t*>(&error), reinterpret_cast<const uint8_t*>(&error) + 4);
    }
  }
  return out;
}

TEST_F(ClientGets, GetUniformAnswersWhatMesaWritesAndNoMore) {
  GLuint native = build_program(*gl);
  GLint linked = 0;
  gl->glGetProgramiv(native, GL_LINK_STATUS, &linked);
  ASSERT_EQ(linked, GL_TRUE) << "the test's shaders do not link on this Mesa";
  set_uniforms(*gl, native);
  const GLenum native_setup_error = gl->glGetError();
  const GlsDispatch& app = loop->app();
  // Made natively (like the other client-memory tests' objects: a name the client did
  // not allocate travels verbatim); the uniforms are set and asked through the wire.
  GLuint through = build_program(*gl);
  set_uniforms(app, through);
  EXPECT_EQ(gl->glGetError(), native_setup_error) << "setting the uniforms raised another error through the wire";
  std::vector<uint8_t> want = all_uniform_answers(*gl, native), got = all_uniform_answers(app, through);
  ASSERT_EQ(want.size(), got.size());
  constexpr size_t kPerQuery = 160 + 4;  // the answer's bytes, then the GL error
  for (size_t i = 0; i < want.size(); ++i)
    ASSERT_EQ(want[i], got[i]) << "answer byte " << i << " (uniform " << i / (kPerQuery * 8) << ", query "
                               << i / kPerQuery % 8 << ", byte " << i % kPerQuery << ")";
  // A robust query with too small a buffer writes nothing and raises INVALID_OPERATION.
  for (const GlsDispatch* t : {gl, &app}) {
    GLuint p = t == gl ? native : through;
    GLfloat small[16];
    std::memset(small, 0x5A, sizeof small);
    t->glGetnUniformfv(p, t->glGetUniformLocation(p, "m4"), 8, small);
    EXPECT_EQ(gl->glGetError(), GLenum(GL_INVALID_OPERATION));
    for (GLfloat v : small) {
      uint32_t bits;
      std::memcpy(&bits, &v, 4);
      EXPECT_EQ(bits, 0x5A5A5A5Au);
    }
  }
  gl->glDeleteProgram(native);
  gl->glDeleteProgram(through);
}

// ---------------------------------------------------------------- queries

// A quad over the left half of the framebuffer, from a vertex buffer (no client arrays).
struct Quad {
  GLuint buffer = 0;
  explicit Quad(const GlsDispatch& t) {
    const GLfloat v[] = {-1, -1, 0, -1, 0, 1, -1, 1};
    t.glGenBuffers(1, &buffer);
    t.glBindBuffer(GL_ARRAY_BUFFER, buffer);
    t.glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
    t.glVertexPointer(2, GL_FLOAT, 0, nullptr);
    t.glBindBuffer(GL_ARRAY_BUFFER, 0);
    t.glEnableClientState(GL_VERTEX_ARRAY);
  }
  void done(const GlsDispatch& t) {
    t.glDisableClientState(GL_VERTEX_ARRAY);
    t.glDeleteBuffers(1, &buffer);
  }
};

// SAMPLES_PASSED of the quad, asked every way: to memory, and to a QUERY_BUFFER offset.
std::vector<uint64_t> query_answers(const GlsDispatch& t) {
  Quad quad(t);
  GLuint q = 0;
  t.glGenQueries(1, &q);
  t.glBeginQuery(GL_SAMPLES_PASSED, q);
  t.glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  t.glEndQuery(GL_SAMPLES_PASSED);
  std::vector<uint64_t> out;
  GLint i = -1;
  GLuint u = 0;
  GLint64 i64 = -1;
  GLuint64 u64 = 0;
  t.glGetQueryObjectiv(q, GL_QUERY_RESULT, &i);
  t.glGetQueryObjectuiv(q, GL_QUERY_RESULT_AVAILABLE, &u);
  out.push_back(uint64_t(i));
  out.push_back(u);
  t.glGetQueryObjecti64v(q, GL_QUERY_RESULT, &i64);
  t.glGetQueryObjectui64v(q, GL_QUERY_RESULT, &u64);
  out.push_back(uint64_t(i64));
  out.push_back(u64);
  // With a query buffer bound, params is an offset into it.
  GLuint qb = 0;
  t.glGenBuffers(1, &qb);
  t.glBindBuffer(GL_QUERY_BUFFER, qb);
  std::vector<uint8_t> zeros(64, 0xEE);
  t.glBufferData(GL_QUERY_BUFFER, GLsizeiptr(zeros.size()), zeros.data(), GL_DYNAMIC_READ);
  t.glGetQueryObjectuiv(q, GL_QUERY_RESULT, reinterpret_cast<GLuint*>(uintptr_t(4)));
  t.glGetQueryObjectui64v(q, GL_QUERY_RESULT, reinterpret_cast<GLuint64*>(uintptr_t(16)));
  t.glGetQueryObjectiv(q, GL_QUERY_RESULT_AVAILABLE, reinterpret_cast<GLint*>(uintptr_t(32)));
  t.glGetQueryObjecti64v(q, GL_QUERY_RESULT, reinterpret_cast<GLint64*>(uintptr_t(40)));
  std::vector<uint8_t> written(64);
  t.glGetBufferSubData(GL_QUERY_BUFFER, 0, GLsizeiptr(written.size()), written.data());
  t.glBindBuffer(GL_QUERY_BUFFER, 0);
  for (size_t k = 0; k < written.size(); k += 8) {
    uint64_t v;
    std::memcpy(&v, &written[k], 8);
    out.push_back(v);
  }
  t.glDeleteBuffers(1, &qb);
  t.glDeleteQueries(1, &q);
  quad.done(t);
  return out;
}

TEST_F(ClientGets, GetQueryObjectToMemoryAndToAQueryBufferEqualMesa) {
  std::vector<uint64_t> want = query_answers(*gl), got = query_answers(loop->app());
  ASSERT_GT(want[0], 0u) << "the quad passed no samples: the comparison would prove nothing";
  EXPECT_EQ(want, got);
}

// ---------------------------------------------------------------- indirect draws

struct Vertex {
  GLfloat x, y;
  GLubyte rgba[4];
};
std::vector<Vertex> strip_vertices() {
  std::vector<Vertex> v;
  for (int i = 0; i < 24; ++i) {
    GLfloat x = -0.95f + 0.08f * GLfloat(i), y = (i % 2) ? 0.6f : -0.6f + 0.02f * GLfloat(i);
    v.push_back({x, y, {GLubyte(30 + 9 * i), GLubyte(250 - 8 * i), GLubyte(60 + (i % 5) * 40), 255}});
  }
  return v;
}
struct ArraysCommand {
  GLuint count, instances, first, base_instance;
};
struct ElementsCommand {
  GLuint count, instances, first_index;
  GLint base_vertex;
  GLuint base_instance;
};

// The vertex data from a buffer (offsets) or from client memory.
void vertex_arrays(const GlsDispatch& t, const std::vector<Vertex>& v, GLuint buffer) {
  t.glBindBuffer(GL_ARRAY_BUFFER, buffer);
  // An offset into the buffer, or an address: formed as integers (no arithmetic on NULL).
  const uintptr_t base = buffer ? 0 : reinterpret_cast<uintptr_t>(v.data());
  t.glVertexPointer(2, GL_FLOAT, sizeof(Vertex), reinterpret_cast<const void*>(base));
  t.glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), reinterpret_cast<const void*>(base + offsetof(Vertex, rgba)));
  t.glBindBuffer(GL_ARRAY_BUFFER, 0);
  t.glEnableClientState(GL_VERTEX_ARRAY);
  t.glEnableClientState(GL_COLOR_ARRAY);
}

enum Draws { kArrays = 1, kElements = 2, kBoth = 3 };
void indirect_scene(const GlsDispatch& t, bool vertex_buffer, bool command_buffer, int draws = kBoth) {
  auto v = strip_vertices();
  const std::vector<uint16_t> indices = {0, 1, 2, 2, 1, 3, 10, 11, 12, 12, 11, 13, 20, 21, 22};
  const ArraysCommand arrays[] = {{5, 1, 2, 0}, {0, 1, 0, 0}, {4, 1, 14, 0}};
  const ElementsCommand elements[] = {{6, 1, 0, 0, 0}, {3, 1, 12, 0, 0}, {6, 1, 6, 2, 0}};
  GLuint b[3] = {};
  t.glGenBuffers(3, b);
  t.glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  t.glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vertex)), v.data(), GL_STATIC_DRAW);
  t.glBindBuffer(GL_ARRAY_BUFFER, 0);
  t.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  t.glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * 2), indices.data(), GL_STATIC_DRAW);
  vertex_arrays(t, v, vertex_buffer ? b[0] : 0);
  uintptr_t arrays_at = reinterpret_cast<uintptr_t>(arrays), elements_at = reinterpret_cast<uintptr_t>(elements);
  if (command_buffer) {
    std::vector<uint8_t> both(sizeof arrays + sizeof elements);
    std::memcpy(both.data(), arrays, sizeof arrays);
    std::memcpy(both.data() + sizeof arrays, elements, sizeof elements);
    t.glBindBuffer(GL_DRAW_INDIRECT_BUFFER, b[2]);
    t.glBufferData(GL_DRAW_INDIRECT_BUFFER, GLsizeiptr(both.size()), both.data(), GL_STATIC_DRAW);
    arrays_at = 0;
    elements_at = sizeof arrays;
  }
  auto at = [](uintptr_t p) { return reinterpret_cast<const void*>(p); };
  if (draws & kArrays) {
    t.glDrawArraysIndirect(GL_TRIANGLE_STRIP, at(arrays_at));
    t.glMultiDrawArraysIndirect(GL_TRIANGLE_STRIP, at(arrays_at + sizeof(ArraysCommand)), 2, 0);
  }
  if (draws & kElements) {
    t.glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_SHORT, at(elements_at));
    t.glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_SHORT, at(elements_at + sizeof(ElementsCommand)), 2,
                                  sizeof(ElementsCommand));
  }
  t.glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
  t.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  t.glDisableClientState(GL_VERTEX_ARRAY);
  t.glDisableClientState(GL_COLOR_ARRAY);
  t.glDeleteBuffers(3, b);
}

TEST_F(ClientGets, IndirectDrawsFromABufferWithBufferArraysEqualMesa) {
  expect_same_image([](const GlsDispatch& t) { indirect_scene(t, true, true); });
}
TEST_F(ClientGets, IndirectDrawsFromABufferWithClientArraysEqualMesa) {
  expect_same_image([](const GlsDispatch& t) { indirect_scene(t, false, true); });
}
TEST_F(ClientGets, IndirectArrayDrawsFromClientMemoryEqualMesa) {
  expect_same_image([](const GlsDispatch& t) { indirect_scene(t, true, false, kArrays); });
  expect_same_image([](const GlsDispatch& t) { indirect_scene(t, false, false, kArrays); });
}
TEST_F(ClientGets, IndirectElementDrawsFromClientMemoryEqualMesa) {
  // With the vertices in a buffer: Mesa 22 (the native oracle) crashes on element
  // commands in client memory with client vertex arrays, so that pair has no oracle.
  expect_same_image([](const GlsDispatch& t) { indirect_scene(t, true, false, kElements); });
}

// ---------------------------------------------------------------- clears

std::vector<uint8_t> cleared_buffer(const GlsDispatch& t) {
  GLuint b = 0;
  t.glGenBuffers(1, &b);
  t.glBindBuffer(GL_COPY_WRITE_BUFFER, b);
  std::vector<uint8_t> initial(96);
  for (size_t i = 0; i < initial.size(); ++i) initial[i] = uint8_t(i * 7);
  t.glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(initial.size()), initial.data(), GL_DYNAMIC_DRAW);
  const GLubyte rgba[4] = {1, 2, 3, 4};
  const GLushort rg16[2] = {0xBEEF, 0x1234};
  const GLuint packed = 0x11223344u;
  t.glClearBufferSubData(GL_COPY_WRITE_BUFFER, GL_RGBA8, 8, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  t.glClearBufferSubData(GL_COPY_WRITE_BUFFER, GL_RG16UI, 32, 16, GL_RG_INTEGER, GL_UNSIGNED_SHORT, rg16);
  t.glClearBufferSubData(GL_COPY_WRITE_BUFFER, GL_RGBA8, 48, 8, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &packed);
  t.glClearBufferSubData(GL_COPY_WRITE_BUFFER, GL_R32F, 64, 8, GL_RED, GL_FLOAT, nullptr);  // zeros
  std::vector<uint8_t> out(initial.size());
  t.glGetBufferSubData(GL_COPY_WRITE_BUFFER, 0, GLsizeiptr(out.size()), out.data());
  const GLfloat one = 1.5f;
  t.glClearBufferData(GL_COPY_WRITE_BUFFER, GL_R32F, GL_RED, GL_FLOAT, &one);
  std::vector<uint8_t> all(initial.size());
  t.glGetBufferSubData(GL_COPY_WRITE_BUFFER, 0, GLsizeiptr(all.size()), all.data());
  out.insert(out.end(), all.begin(), all.end());
  t.glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
  t.glDeleteBuffers(1, &b);
  return out;
}

TEST_F(ClientGets, ClearBufferDataEqualsMesa) {
  std::vector<uint8_t> want = cleared_buffer(*gl), got = cleared_buffer(loop->app());
  EXPECT_EQ(want, got);
  EXPECT_EQ(want[8], 1);  // the clear happened
}

std::vector<uint8_t> cleared_texture(const GlsDispatch& t) {
  GLuint tex = 0;
  t.glGenTextures(1, &tex);
  t.glBindTexture(GL_TEXTURE_2D, tex);
  t.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  const GLubyte red[4] = {200, 10, 20, 255};
  const GLfloat blue[4] = {0, 0.25f, 1, 0.5f};
  t.glClearTexImage(tex, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
  t.glClearTexSubImage(tex, 0, 2, 1, 0, 3, 2, 1, GL_RGBA, GL_FLOAT, blue);
  std::vector<uint8_t> out(8 * 4 * 4);
  t.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  t.glBindTexture(GL_TEXTURE_2D, 0);
  t.glDeleteTextures(1, &tex);
  return out;
}

TEST_F(ClientGets, ClearTexImageEqualsMesa) {
  std::vector<uint8_t> want = cleared_texture(*gl), got = cleared_texture(loop->app());
  EXPECT_EQ(want, got);
  EXPECT_EQ(want[0], 200);
}

// ---------------------------------------------------------------- client-kept state

void GLAPIENTRY debug_callback(GLenum, GLenum, GLuint, GLenum, GLsizei, const GLchar*, const void*) {}

TEST_F(ClientGets, DebugCallbackAndNamedBufferPointerAnswerLikeMesa) {
  int marker = 0;
  std::vector<void*> answers[2];
  GLuint buffer = 0;
  gl->glCreateBuffers(1, &buffer);  // a DSA object at once (glGenBuffers names one at its first bind)
  const std::vector<uint8_t> data(64, 9);
  for (int side = 0; side < 2; ++side) {
    const GlsDispatch& t = side ? loop->app() : *gl;
    t.glDebugMessageCallback(debug_callback, &marker);
    void *f = nullptr, *u = nullptr;
    t.glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &f);
    t.glGetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &u);
    answers[side] = {f, u};
    t.glDebugMessageCallback(nullptr, nullptr);
    t.glNamedBufferData(buffer, GLsizeiptr(data.size()), data.data(), GL_STATIC_DRAW);
    void* mapped = t.glMapNamedBuffer(buffer, GL_READ_ONLY);
    ASSERT_NE(mapped, nullptr);
    void* asked = nullptr;
    t.glGetNamedBufferPointerv(buffer, GL_BUFFER_MAP_POINTER, &asked);
    EXPECT_EQ(asked, mapped);
    EXPECT_EQ(std::memcmp(mapped, data.data(), data.size()), 0);
    EXPECT_EQ(t.glUnmapNamedBuffer(buffer), GLboolean(GL_TRUE));
    t.glGetNamedBufferPointerv(buffer, GL_BUFFER_MAP_POINTER, &asked);
    EXPECT_EQ(asked, nullptr);
  }
  EXPECT_EQ(answers[0], answers[1]);
  EXPECT_EQ(answers[1][0], reinterpret_cast<void*>(debug_callback));
  gl->glDeleteBuffers(1, &buffer);
}

}  // namespace
}  // namespace gls::client_memory::test
