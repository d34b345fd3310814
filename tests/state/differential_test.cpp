// Oracle: random sequences of setter calls go both into the tracker and into a real
// Mesa compatibility context (through the tracking dispatch, whose child is Mesa);
// glGetError is compared after every call, and every covered pname after each sequence.
// GLS_STATE_SEQUENCES sets the number of sequences, GLS_STATE_FIRST_SEED=N starts them at
// sequence N (each starts from equal state, so a range runs alone), GLS_STATE_SEED=N replays sequence N
// alone on a fresh context; GLS_STATE_TRACE=1 prints every sequence's calls.
#include <gtest/gtest.h>

#include <cstdlib>

#include "state_oracle.h"

namespace gls::state::test {
namespace {

// Under ASan each sequence costs 5x: the 10,000 there (154 s of CI's time at 30,000);
// the plain build runs 30,000 here and 150,000 in state_differential_long.
#if defined(__SANITIZE_ADDRESS__)
constexpr long kDefaultSequences = 10000;
#else
constexpr long kDefaultSequences = 30000;
#endif

TEST(StateDifferential, RandomSequencesMatchMesa) {
  RealGl real;
  std::string error;
  ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
  const GlsDispatch& gl = real.mesa->gl();
  const long replay = env_or("GLS_STATE_SEED", -1);
  const long first_seed = env_or("GLS_STATE_FIRST_SEED", 0);
  const long count = replay >= 0 ? 1 : env_or("GLS_STATE_SEQUENCES", kDefaultSequences);
  const Context defaults = fresh_context();
  ASSERT_EQ(compare_state(gl, defaults), "") << "a fresh Mesa context differs from the tracker's defaults";
  ASSERT_EQ(compare_texture_objects(gl, defaults, real.pools), "") << "a fresh Mesa context's textures differ";

  Context previous = fresh_context();
  long calls = 0, inexact_sequences = 0;
  bool previous_inexact = false;  // the tracker lost the real context's values there
  BufferComparison buffers;
  long maps_forwarded = 0, selecting_sequences = 0, raster_unknown = 0, raster_moved = 0;
  long renewals = 0;
  for (long i = 0; i < count; ++i) {
    const uint64_t seed = replay >= 0 ? uint64_t(replay) : uint64_t(first_seed + i);
    // Each sequence starts where both sides are known equal. After a compared sequence
    // they were (every covered value and object compared), and the resets below act on
    // both alike. After an uncompared one (an inexact pop, a list the tracker could not
    // follow) Mesa may hold anything the tracker missed, objects included (a default
    // texture's swizzle set by a listed call: seed 48105 once failed after 48104): Mesa
    // gets a fresh context and the tracker a fresh Context, as a replayed seed starts.
    const bool renewed = previous_inexact;
    if (renewed) {
      ASSERT_TRUE(renew_real_context(real, error)) << error;
      previous = fresh_context();
      ++renewals;
    }
    // Back to defaults: the real context gets Switch(previous -> defaults).
    switch_context(previous, defaults, &gl);
    GLfloat shininess = 0;  // applies the materials it emitted (RandomArgs::flush_material)
    gl.glGetMaterialfv(GL_FRONT, GL_SHININESS, &shininess);
    clear_unbound_object_state(gl, real.pools);
    reset_default_vertex_array(&gl);  // object state Switch leaves alone
    reset_window_buffers(gl);
    reset_legacy_state(gl);  // render mode, name stack, pixel maps: object-like, left alone too
    reset_evaluator_maps(gl);  // (the same)
    gl.glWindowPos3f(0, 0, 0);  // the raster position's defaults, from the current values Switch restored
    while (gl.glGetError() != GL_NO_ERROR) {
    }
    if (i % 64 == 0 || previous_inexact) {
      const std::string reset = compare_state(gl, defaults) + compare_raster_position(gl, defaults);
      ASSERT_EQ(reset, "") << "Switch back to the defaults failed after sequence " << i - 1;
    }
    // Texture objects are the real context's, kept from sequence to sequence: the
    // tracker takes the previous one's, then both delete the pool textures and reset
    // the default textures.
    Context t = fresh_context();
    t.copy_objects_from(previous);
    current_tracking() = {&t, &gl};
    reset_texture_objects(tracking_table(), real.pools, t);
    delete_all_lists(tracking_table(), t);  // display lists: each sequence makes its own
    // Buffers live on for 16 sequences (their data, storage and maps meet later calls),
    // then both delete them (a replayed seed starts with none).
    if (i % 16 == 0 || renewed) reset_buffer_objects(tracking_table(), real.pools);
    // Vertex array objects: the pool's made again every sequence (the default one: above).
    ASSERT_TRUE(remake_pool_vertex_arrays(tracking_table(), real.pools, error)) << error;
    ASSERT_TRUE(remake_pool_framebuffers(gl, tracking_table(), real.pools, error)) << error;
    while (gl.glGetError() != GL_NO_ERROR) {
    }
    t.get_error();
    if (i % 64 == 0 || renewed) {
      const std::string objects = compare_texture_objects(gl, t, real.pools);
      ASSERT_EQ(objects, "") << "the texture objects differ after their reset, sequence " << i;
    }
    RandomArgs r(seed, real.pools);
    const int length = 1 + r.below(24);
    bool inexact = false;  // a pop the tracker cannot follow (the send SPU stops there)
    bool lost_list = false;
    const uint64_t validations = t.framebuffer_validations();
    for (int k = 0; k < length; ++k) {
      const uint64_t maps_left = t.pixel_map_calls_left_to_gl(), raster_left = t.raster_calls_left_to_gl();
      random_call(r, tracking_table());
      ++calls;
      inexact = t.take_inexact_pop() || inexact;
      // A list with a call the tracker could not record: its state and errors are GL's.
      lost_list = t.take_lost_list() || lost_list;
      inexact = lost_list || inexact;
      const GLenum real_error = gl.glGetError(), mine = t.get_error();
      if (lost_list) continue;
      // (A pixel map through an unpack buffer, a glBitmap under a program: their errors are GL's.)
      if (real_error != mine && t.pixel_map_calls_left_to_gl() == maps_left && t.raster_calls_left_to_gl() == raster_left) {
        current_tracking() = {};
        FAIL() << "glGetError after the last call: mesa " << real_error << ", tracker " << mine << "\n"
               << replay_text(seed, r, "GLS_STATE_SEED");
      }
    }
    current_tracking() = {};
    if (std::getenv("GLS_STATE_TRACE")) std::printf("%s", replay_text(seed, r, "GLS_STATE_SEED").c_str());
    // The stacks' depths, then both emptied (the pops are part of the sequence).
    std::string diff = end_list_compilation(gl, t, r);  // (before the pops, which a list would compile)
    if (lost_list) diff.clear();  // (only the tracked values' defaults are restored after it)
    if (diff.empty() && !lost_list) diff = compare_attrib_stack_depths(gl, t);
    pop_attrib_stacks(gl, t, r);
    const GLenum pop_error = gl.glGetError(), mine_pop_error = t.get_error();
    if (diff.empty() && !lost_list && pop_error != mine_pop_error)
      diff = "glGetError after the pops: mesa " + std::to_string(pop_error) + ", tracker " + std::to_string(mine_pop_error) + "\n";
    inexact = t.take_inexact_pop() || inexact;
    // A framebuffer object Mesa validated (see Context::framebuffer_validations()): the
    // clamping of colours under it, in glGet* and in texture border colours, is Mesa's
    // stale _AllColorBuffersFixedPoint (README, Known limits), so neither is compared.
    const bool framebuffer_validated = t.framebuffer_validations() != validations;
    inexact = framebuffer_validated || inexact;
    // An inexact pop: the tracker's values are not Mesa's (the send SPU forwards every
    // query from there on), so only the depths and errors above are compared.
    previous_inexact = inexact;
    inexact_sequences += inexact;
    if (diff.empty() && !inexact) diff = compare_state(gl, t);
    if (diff.empty() && !inexact) diff = compare_raster_position(gl, t);
    if (diff.empty() && !lost_list && !framebuffer_validated) diff = compare_texture_objects(gl, t, real.pools);
    if (diff.empty() && !lost_list) diff = compare_buffer_objects(gl, t, real.pools, &buffers);
    if (diff.empty() && !lost_list) diff = compare_vertex_arrays(gl, t, real.pools);
    if (diff.empty() && !lost_list) diff = compare_framebuffer_objects(gl, t, real.pools);
    if (diff.empty() && !lost_list) diff = compare_legacy_state(gl, t, &maps_forwarded);
    if (diff.empty() && !lost_list) diff = compare_evaluator_maps(gl, t);
    if (diff.empty() && !lost_list) diff = compare_lists(gl, t);
    selecting_sequences += t.render_mode_state().mode == GL_SELECT && t.render_mode_state().name_stack_depth > 0;
    raster_unknown += !t.raster_position().known;  // (raster_position.cpp: its queries GL's)
    const RasterPosition& raster = t.raster_position();
    raster_moved += raster.known && (raster.position[0] != 0 || raster.position[1] != 0 || !raster.valid);
    if (!diff.empty()) FAIL() << diff << replay_text(seed, r, "GLS_STATE_SEED");
    previous = std::move(t);
  }
  std::printf("%ld sequences, %ld calls, %d fields compared after each\n", count, calls, int(kFieldCount));
  // The pops flagged inexact (current values or materials changed under GL_CURRENT_BIT or
  // GL_LIGHTING_BIT, a pixel store buffer deleted) leave their sequence uncompared: few.
  std::printf("sequences with an inexact pop (not compared): %ld; fresh Mesa contexts after them: %ld\n",
              inexact_sequences, renewals);
  EXPECT_LT(inexact_sequences, count / 5 + 1);
  // Buffers become opaque only through the element array buffer, a size that may not fit
  // in memory, or Mesa's pinned-memory target (GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD),
  // which the random calls reach rarely (9 of 8.4 M queries in the 300,000-sequence run):
  // nearly every buffer query is compared.
  std::printf("buffer parameter queries: %ld compared, %ld left to GL\n", buffers.compared, buffers.forwarded);
  EXPECT_LE(buffers.forwarded * 10000, buffers.compared);
  // Sequences that end in GL_SELECT with names on the stack (legacy_oracle.cpp's weights).
  std::printf("sequences ending in GL_SELECT with names pushed: %ld; pixel map queries left to GL: %ld\n",
              selecting_sequences, maps_forwarded);
  // The raster position: compared after every sequence but those ending with it unknown
  // (a glRasterPos under lighting, texgen, clip planes or a program; few).
  std::printf("sequences ending with the raster position unknown (not compared): %ld, moved by their calls: %ld\n",
              raster_unknown, raster_moved);
  EXPECT_LT(raster_unknown * 10, count + 10);
  if (count >= 1000) {
    EXPECT_GT(raster_moved * 20, count);
  }
  if (count >= 1000) {
    EXPECT_GT(selecting_sequences * 400, count);  // 138 of 30,000 (display lists take their share)
  }
}

}  // namespace
}  // namespace gls::state::test
