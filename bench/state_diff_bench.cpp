// State tracker costs (state_tracker/): Diff before every draw of a typical frame
// against resending the full state, a server's context switch between two busy
// contexts, and the tracking cost of a setter. Calls and bytes (as a packer would
// encode the emitted calls: 4-byte opcode, arguments at their sizes) are reported as
// counters per iteration. Emitted calls go to a dispatch table of no-ops.
//   build/bin/glstream_bench_state_diff [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <type_traits>

#include "glstream/state/context.h"

namespace {

using gls::state::Context;
using gls::state::EmitStats;

template <typename T>
T zero() {
  if constexpr (!std::is_void_v<T>) return T{};
}

const GlsDispatch& noop_table() {
  static const GlsDispatch table = [] {
    GlsDispatch d{};
#define GLS_FUNCTION(ret, name, params, args) d.name = [] params -> ret { return zero<ret>(); };
#include "glstream/gl_functions.inc"
#undef GLS_FUNCTION
    return d;
  }();
  return table;
}

// What a typical frame of a textured, lit scene changes between draws: three
// "materials" (texture, blend, depth write, program, VAO, buffer) used in turn, with a
// few one-off changes per frame.
struct Material {
  GLuint texture, program, vao, buffer;
  bool blend;
  GLboolean depth_write;
  GLenum src, dst;
};
const Material kMaterials[3] = {
    {1, 1, 1, 1, false, GL_TRUE, GL_ONE, GL_ZERO},
    {2, 2, 2, 2, true, GL_FALSE, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
    {3, 1, 3, 3, false, GL_TRUE, GL_ONE, GL_ZERO},
};
constexpr int kDrawsPerFrame = 60;

void apply(Context& c, const Material& m) {
  c.glActiveTexture(GL_TEXTURE0);
  c.glBindTexture(GL_TEXTURE_2D, m.texture);
  c.glUseProgram(m.program);
  c.glBindVertexArray(m.vao);
  c.glBindBuffer(GL_ARRAY_BUFFER, m.buffer);
  if (m.blend) c.glEnable(GL_BLEND);
  else c.glDisable(GL_BLEND);
  c.glBlendFunc(m.src, m.dst);
  c.glDepthMask(m.depth_write);
}

// One frame: the frame's fixed state, then per draw a material and a Diff.
EmitStats frame(Context& app, Context& mirror) {
  EmitStats s;
  app.glViewport(0, 0, 1280, 1024);
  app.glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  app.glEnable(GL_DEPTH_TEST);
  for (int i = 0; i < kDrawsPerFrame; ++i) {
    apply(app, kMaterials[i % 3]);
    if (i % 20 == 0) app.glPolygonOffset(float(i), 1.0f);
    s += gls::state::diff(mirror, app, &noop_table(), 0);
  }
  return s;
}

void report(benchmark::State& state, const EmitStats& s) {
  state.counters["calls"] = double(s.calls);
  state.counters["bytes"] = double(s.bytes);
}

void BM_DiffBeforeEachDraw(benchmark::State& state) {
  Context app, mirror;
  frame(app, mirror);  // warm: the mirror holds the frame's state
  EmitStats last;
  for (auto _ : state) last = frame(app, mirror);
  report(state, last);
  state.SetLabel("per frame of 60 draws");
}
BENCHMARK(BM_DiffBeforeEachDraw);

// The baseline without a tracker: the whole tracked state before each draw.
void BM_FullStateBeforeEachDraw(benchmark::State& state) {
  Context app, mirror;
  frame(app, mirror);
  EmitStats last;
  for (auto _ : state) {
    EmitStats s;
    for (int i = 0; i < kDrawsPerFrame; ++i) {
      apply(app, kMaterials[i % 3]);
      s += gls::state::emit_full(app, &noop_table());
    }
    last = s;
  }
  report(state, last);
  state.SetLabel("per frame of 60 draws");
}
BENCHMARK(BM_FullStateBeforeEachDraw)->Unit(benchmark::kMicrosecond);

// Once per frame: the full state against the frame's accumulated Diff.
void BM_FullStateOnce(benchmark::State& state) {
  Context app, mirror;
  frame(app, mirror);
  EmitStats last;
  for (auto _ : state) last = gls::state::emit_full(app, &noop_table());
  report(state, last);
}
BENCHMARK(BM_FullStateOnce)->Unit(benchmark::kMicrosecond);

// A server moving between two busy client contexts (and back).
void busy(Context& c, int flavor) {
  for (int u = 0; u < 8; ++u) {
    c.glActiveTexture(GL_TEXTURE0 + u);
    c.glBindTexture(GL_TEXTURE_2D, 10 * flavor + u + 1);
    c.glBindSampler(u, flavor + 1);
  }
  c.glActiveTexture(GL_TEXTURE0);
  apply(c, kMaterials[flavor]);
  c.glViewport(0, 0, 640 + flavor, 480);
  c.glScissor(0, 0, 320, 240 + flavor);
  c.glEnable(GL_SCISSOR_TEST);
  c.glEnable(GL_CULL_FACE);
  c.glCullFace(flavor ? GL_FRONT : GL_BACK);
  c.glStencilFunc(GL_EQUAL, flavor + 1, 0xFF);
  c.glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE);
  c.glPixelStorei(GL_UNPACK_ALIGNMENT, flavor ? 1 : 8);
  c.glClearColor(0.5f * flavor, 0, 0, 1);
  c.glLineWidth(1.0f + flavor);
}

void BM_ContextSwitch(benchmark::State& state) {
  Context a, b;
  busy(a, 1);
  busy(b, 2);
  EmitStats last;
  for (auto _ : state) {
    last = gls::state::switch_context(a, b, &noop_table());
    last += gls::state::switch_context(b, a, &noop_table());
  }
  report(state, last);
  state.SetLabel("A->B and B->A");
}
BENCHMARK(BM_ContextSwitch);

// What tracking adds to one setter call (compare, store, mark dirty bits of 256
// destinations), alternating values so that every call is a change.
void BM_TrackedSetter(benchmark::State& state) {
  Context c;
  GLenum f[2] = {GL_LESS, GL_GREATER};
  int i = 0;
  for (auto _ : state) {
    c.glDepthFunc(f[i ^= 1]);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_TrackedSetter);

}  // namespace

BENCHMARK_MAIN();
