// Buffer objects beyond the random oracle (StateDifferential compares every buffer
// parameter after random glBindBuffer*/glBufferData/glBufferStorage/glMapBuffer*/
// glUnmapBuffer/glDeleteBuffers and their glNamed* forms): names from glGenBuffers and
// glCreateBuffers, deletion while bound on generic and indexed binding points, the
// element array buffer left to GL, local answers without a child; and DSA-created
// texture names. Each step is compared with a real Mesa context driven through the
// tracking dispatch.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tracked_mesa_test.h"

namespace gls::state::test {
namespace {

class StateBuffers : public TrackedMesaTest {
 protected:
  // The tracker and Mesa agree: the last call's error, the tracked state, the objects.
  void expect_same(const char* step, const NamePools& pools) {
    expect_same_error_and_state(step);
    BufferComparison stats;
    EXPECT_EQ(compare_buffer_objects(*gl, t, pools, &stats), "") << step;
    EXPECT_EQ(stats.forwarded, 0) << step;
  }
  void expect_error(const char* step, GLenum expected) {
    const GLenum real_error = gl->glGetError();
    EXPECT_EQ(real_error, expected) << step << " (Mesa)";
    EXPECT_EQ(t.get_error(), real_error) << step;
  }
};

TEST_F(StateBuffers, GeneratedCreatedAndDeletedNamesAsMesa) {
  GLuint generated[2] = {}, created[2] = {};
  track->glGenBuffers(2, generated);
  track->glCreateBuffers(2, created);
  const NamePools pools = {{"buffer", {{0, {generated[0], generated[1], created[0], created[1], 700}}}}};
  expect_same("generated names are no buffers yet, created ones are", pools);
  track->glGenBuffers(-1, generated);
  expect_error("glGenBuffers(-1)", GL_INVALID_VALUE);
  track->glCreateBuffers(-1, created);
  expect_error("glCreateBuffers(-1)", GL_INVALID_VALUE);
  track->glNamedBufferData(generated[0], 16, nullptr, GL_STATIC_DRAW);
  expect_error("a generated name never bound, by name", GL_INVALID_OPERATION);
  track->glNamedBufferData(created[0], 64, nullptr, GL_DYNAMIC_COPY);
  expect_same("a created buffer's data by name", pools);

  // Bound on generic and indexed binding points (and a name never generated: the
  // compatibility profile takes it), then deleted: unbound everywhere.
  const GLuint never_generated = 700;
  track->glBindBuffer(GL_ARRAY_BUFFER, generated[0]);
  track->glBindBuffer(GL_COPY_READ_BUFFER, generated[0]);
  track->glBindBufferRange(GL_UNIFORM_BUFFER, 5, generated[0], 16, 32);
  track->glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, generated[0]);
  track->glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 1, generated[0], 0, 8);
  track->glBindBufferBase(GL_ATOMIC_COUNTER_BUFFER, 3, never_generated);
  track->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, created[1]);
  expect_same("bound on eight binding points", pools);
  track->glBufferData(GL_ARRAY_BUFFER, 48, nullptr, GL_STREAM_READ);
  expect_same("data through GL_ARRAY_BUFFER", pools);
  track->glDeleteBuffers(1, generated);
  expect_same("deleted while bound", pools);
  track->glDeleteBuffers(1, &never_generated);
  expect_same("the atomic counter buffer deleted", pools);
  track->glDeleteBuffers(-1, generated);
  expect_error("glDeleteBuffers(-1)", GL_INVALID_VALUE);
  // An invalid glBindBufferRange still makes the object (Mesa makes it first).
  track->glBindBufferRange(GL_TEXTURE_2D, 0, generated[1], 0, 16);
  expect_error("glBindBufferRange of a bad target", GL_INVALID_ENUM);
  expect_same("the object exists all the same", pools);
  track->glBindBuffer(GL_ARRAY_BUFFER, generated[0]);
  expect_same("bound again after deletion: a new object", pools);
}

TEST_F(StateBuffers, StorageAndMapStateAsMesa) {
  const GLuint a = 801, b = 802;
  const NamePools pools = {{"buffer", {{0, {a, b}}}}};
  track->glBindBuffer(GL_COPY_WRITE_BUFFER, a);
  track->glMapBuffer(GL_COPY_WRITE_BUFFER, GL_READ_ONLY);
  expect_error("mapping an empty buffer", GL_INVALID_OPERATION);
  track->glBufferData(GL_COPY_WRITE_BUFFER, 100, nullptr, GL_DYNAMIC_DRAW);
  track->glMapBufferRange(GL_COPY_WRITE_BUFFER, 8, 40, GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
  expect_same("mapped for writing, a range", pools);
  track->glMapBuffer(GL_COPY_WRITE_BUFFER, GL_READ_WRITE);
  expect_error("mapped twice", GL_INVALID_OPERATION);
  track->glBufferData(GL_COPY_WRITE_BUFFER, 20, nullptr, GL_STATIC_READ);
  expect_same("glBufferData unmaps", pools);
  track->glUnmapBuffer(GL_COPY_WRITE_BUFFER);
  expect_error("unmapping a buffer not mapped", GL_INVALID_OPERATION);
  track->glMapBuffer(GL_COPY_WRITE_BUFFER, GL_WRITE_ONLY);
  expect_same("mapped whole, write only", pools);
  track->glUnmapBuffer(GL_COPY_WRITE_BUFFER);
  expect_same("unmapped", pools);

  // Immutable storage: its flags decide which maps are allowed.
  track->glBindBuffer(GL_QUERY_BUFFER, b);
  track->glBufferStorage(GL_QUERY_BUFFER, 64, nullptr, GL_MAP_COHERENT_BIT | GL_MAP_WRITE_BIT);
  expect_error("coherent without persistent", GL_INVALID_VALUE);
  track->glBufferStorage(GL_QUERY_BUFFER, 64, nullptr,
                         GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT | GL_MAP_WRITE_BIT | GL_DYNAMIC_STORAGE_BIT);
  expect_same("immutable storage", pools);
  track->glNamedBufferData(b, 8, nullptr, GL_STATIC_DRAW);
  expect_error("glBufferData of immutable storage", GL_INVALID_OPERATION);
  track->glMapNamedBufferRange(b, 0, 64, GL_MAP_READ_BIT);
  expect_error("reading storage made for writing", GL_INVALID_OPERATION);
  track->glMapNamedBufferRange(b, 16, 48, GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT);
  expect_same("a persistent coherent map", pools);
  track->glMapNamedBufferRange(a, 10, 20, GL_MAP_READ_BIT);
  expect_error("past the end", GL_INVALID_VALUE);
  // Deleting a mapped buffer unmaps it; the name is no buffer afterwards.
  track->glDeleteBuffers(1, &b);
  expect_same("deleted while mapped", pools);
}

// The element array buffer is the bound vertex array's: data through it, and its
// unbinding when the buffer is deleted.
TEST_F(StateBuffers, ElementArrayBufferAsMesa) {
  const GLuint element = 811;
  const NamePools pools = {{"buffer", {{0, {element}}}}};
  track->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, element);
  track->glBufferData(GL_ELEMENT_ARRAY_BUFFER, 24, nullptr, GL_STATIC_DRAW);
  expect_same("data through the element array buffer", pools);
  track->glMapBufferRange(GL_ELEMENT_ARRAY_BUFFER, 4, 8, GL_MAP_READ_BIT);
  expect_same("mapped through it", pools);
  track->glDeleteBuffers(1, &element);
  expect_same("deleted: the vertex array's binding is gone", pools);
}

// AMD_pinned_memory's target: its binding is not kept, so a call through it makes every
// buffer opaque (queries left to GL, no error guessed); buffers made later are answered.
TEST(StateBufferObjects, CallsThroughAnUnkeptBindingLeaveBuffersToGl) {
  Context c;
  c.glBindBuffer(GL_ARRAY_BUFFER, 5);
  c.glBufferData(GL_ARRAY_BUFFER, 12, nullptr, GL_STREAM_DRAW);
  GLint64 size = -1;
  ASSERT_TRUE(c.get_named_buffer_parameteri64v(5, GL_BUFFER_SIZE, &size));
  EXPECT_EQ(size, 12);
  c.glBufferData(GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, 4096, nullptr, GL_STREAM_DRAW);
  EXPECT_EQ(c.get_error(), GLenum(GL_NO_ERROR)) << "GL's error, if any";
  EXPECT_FALSE(c.get_named_buffer_parameteri64v(5, GL_BUFFER_SIZE, &size)) << "opaque: asks GL";
  EXPECT_FALSE(c.get_buffer_parameteri64v(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size)) << "opaque: asks GL";
  EXPECT_FALSE(c.get_buffer_parameteri64v(GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, GL_BUFFER_SIZE, &size));
  c.glNamedBufferData(5, 8, nullptr, GL_STATIC_DRAW);
  EXPECT_EQ(c.get_error(), GLenum(GL_NO_ERROR)) << "an opaque buffer's errors are GL's";
  c.glBindBuffer(GL_COPY_READ_BUFFER, 6);
  c.glBufferData(GL_COPY_READ_BUFFER, 20, nullptr, GL_STREAM_DRAW);
  ASSERT_TRUE(c.get_named_buffer_parameteri64v(6, GL_BUFFER_SIZE, &size));
  EXPECT_EQ(size, 20);
  c.glNamedBufferData(6, GLsizeiptr(1) << 40, nullptr, GL_STATIC_DRAW);
  EXPECT_FALSE(c.get_named_buffer_parameteri64v(6, GL_BUFFER_SIZE, &size)) << "may be GL_OUT_OF_MEMORY: asks GL";
}

TEST_F(StateBuffers, LocalQueriesNeedNoChild) {
  const GLuint name = 821;
  track->glBindBuffer(GL_UNIFORM_BUFFER, name);
  track->glBufferStorage(GL_UNIFORM_BUFFER, 256, nullptr, GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT);
  track->glMapBufferRange(GL_UNIFORM_BUFFER, 64, 128, GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT);
  EXPECT_EQ(gl->glGetError(), t.get_error());
  GlsDispatch local{};
  install_local_queries(&local);
  current_tracking() = {&t, nullptr};  // no child: every answer must come from the tracker
  for (size_t k = 0; k < kBufferParameterPnameCount; ++k) {
    const BufferParameterPname& p = kBufferParameterPnames[k];
    GLint mine = 7, real_value = 8;
    GLint64 mine64 = 7, real64 = 8;
    local.glGetBufferParameteriv(GL_UNIFORM_BUFFER, p.pname, &mine);
    local.glGetNamedBufferParameteri64v(name, p.pname, &mine64);
    gl->glGetBufferParameteriv(GL_UNIFORM_BUFFER, p.pname, &real_value);
    gl->glGetNamedBufferParameteri64v(name, p.pname, &real64);
    EXPECT_EQ(mine, real_value) << p.name;
    EXPECT_EQ(mine64, real64) << p.name;
  }
  EXPECT_EQ(local.glIsBuffer(name), gl->glIsBuffer(name));
  EXPECT_EQ(local.glIsBuffer(name + 1), gl->glIsBuffer(name + 1));
  EXPECT_EQ(gl->glGetError(), t.get_error());
}

// Random sequences of only the buffer calls (bindings, data, storage, maps, deletion),
// where maps meet the data and storage they need far more often than among all calls.
// GLS_BUFFER_SEQUENCES=N runs N sequences (4,000 by default).
TEST(StateBufferSequences, RandomBufferCallsMatchMesa) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  const Context defaults = fresh_context();
  Context previous = fresh_context();
  BufferComparison stats;
  long mapped = 0;
  std::vector<std::string> previous_calls;
  const char* more = std::getenv("GLS_BUFFER_SEQUENCES");  // a longer run by hand
  const long kSequences = more && *more ? std::strtol(more, nullptr, 10) : 4000;
  for (long i = 0; i < kSequences; ++i) {
    switch_context(previous, defaults, &gl);
    clear_unbound_object_state(gl, real.pools);
    reset_default_vertex_array(&gl);  // its element array buffer (Switch leaves objects alone)
    while (gl.glGetError() != GL_NO_ERROR) {
    }
    Context t = fresh_context();
    t.copy_objects_from(previous);
    current_tracking() = {&t, &gl};
    if (i % 16 == 0) reset_buffer_objects(tracking_table(), real.pools);  // (as StateDifferential)
    while (gl.glGetError() != GL_NO_ERROR) {
    }
    t.get_error();
    RandomArgs r(uint64_t(i) + 7000000, real.pools);
    const int length = 1 + r.below(24);
    for (int k = 0; k < length; ++k) {
      random_buffer_call(r, tracking_table());
      const GLenum real_error = gl.glGetError(), mine = t.get_error();
      if (real_error != mine) {
        current_tracking() = {};
        std::string calls;
        for (const auto& c : r.calls) calls += "  " + c + "\n";
        FAIL() << "sequence " << i << ": glGetError mesa " << real_error << ", tracker " << mine << "\n" << calls;
      }
    }
    current_tracking() = {};
    std::string diff = compare_state(gl, t);
    if (diff.empty()) diff = compare_buffer_objects(gl, t, real.pools, &stats);
    if (!diff.empty()) {
      std::string calls;
      for (const auto& c : r.calls) calls += "  " + c + "\n";
      std::string before;
      for (const auto& c : previous_calls) before += "  " + c + "\n";
      FAIL() << "sequence " << i << ":\n" << diff << calls << "after the sequence before:\n" << before;
    }
    previous_calls = r.calls;
    for (const auto& [key, names] : real.pools.at("buffer"))
      for (GLuint name : names)
        if (const BufferObject* o = t.buffer_objects().find(name)) mapped += o->mapped;
    previous = std::move(t);
  }
  std::printf("%ld sequences: %ld buffer queries compared, %ld left to GL; %ld pool buffers mapped after a sequence\n",
              kSequences, stats.compared, stats.forwarded, mapped);
  EXPECT_EQ(stats.forwarded, 0);
  EXPECT_GT(mapped, kSequences / 20) << "the random calls rarely map a buffer: the map state goes untested";
}

// glCreateTextures: objects at once, with their target and its defaults.
TEST_F(StateBuffers, CreatedTexturesAsMesa) {
  GLuint multisample = 0, rectangle = 0, plain = 0, unused = 0;
  track->glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &multisample);
  track->glCreateTextures(GL_TEXTURE_RECTANGLE, 1, &rectangle);
  track->glCreateTextures(GL_TEXTURE_3D, 1, &plain);
  const NamePools pools = {{"texture", {{GL_TEXTURE_2D_MULTISAMPLE, {multisample}},
                                        {GL_TEXTURE_RECTANGLE, {rectangle}},
                                        {GL_TEXTURE_3D, {plain}}}}};
  EXPECT_EQ(gl->glGetError(), t.get_error());
  EXPECT_EQ(compare_texture_objects(*gl, t, pools), "") << "created textures";
  track->glCreateTextures(GL_TEXTURE_CUBE_MAP_POSITIVE_X, -1, &unused);
  expect_error("a bad target and a negative count", GL_INVALID_ENUM);
  track->glCreateTextures(GL_TEXTURE_2D, -1, &unused);
  expect_error("a negative count", GL_INVALID_VALUE);
  track->glBindTexture(GL_TEXTURE_2D, plain);
  expect_error("a created 3D texture bound as 2D", GL_INVALID_OPERATION);
  track->glTextureParameteri(plain, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
  track->glBindTexture(GL_TEXTURE_3D, plain);
  EXPECT_EQ(gl->glGetError(), t.get_error());
  EXPECT_EQ(compare_state(*gl, t), "");
  EXPECT_EQ(compare_texture_objects(*gl, t, pools), "") << "a created texture's parameters";
}

}  // namespace
}  // namespace gls::state::test
