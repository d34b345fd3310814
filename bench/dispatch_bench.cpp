// Dispatch cost: glVertex3f through the interposer's exported entry point -> passthrough
// -> a no-op SPU, against a direct call of the same no-op through a function pointer,
// in the same run. The difference is what glstream adds to a call it passes through.
//
// The chain is built when the first context is created, so it needs an X display
// (tests/harness/with-xvfb provides one):
//   tests/harness/with-xvfb build/bin/glstream_bench_dispatch [--benchmark_repetitions=5]
#include <X11/Xlib.h>
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using Vertex3f = void (*)(float, float, float);
using GetProcAddress = void* (*)(const unsigned char*);
using ChooseFBConfig = void** (*)(Display*, int, const int*, int*);
using CreateNewContext = void* (*)(Display*, void*, int, void*, int);
constexpr int kGlxRgbaType = 0x8014;

Vertex3f direct;      // the no-op SPU's function itself
Vertex3f interposed;  // the interposer's exported glVertex3f

[[noreturn]] void fail(const std::string& why) {
  std::fprintf(stderr, "glstream_bench_dispatch: %s\n", why.c_str());
  std::exit(1);
}

void setup() {
  setenv("GLSTREAM_CONFIG", GLS_BENCH_CONFIG, 1);
  setenv("GLSTREAM_SPU_PATH", GLS_BENCH_SPU_PATH, 1);
  void* interposer = dlopen(GLS_INTERPOSER, RTLD_NOW | RTLD_LOCAL);
  if (!interposer) fail(std::string("cannot load the interposer: ") + dlerror());
  auto gpa = reinterpret_cast<GetProcAddress>(dlsym(interposer, "glXGetProcAddressARB"));
  if (!gpa) fail("the interposer exports no glXGetProcAddressARB");
  interposed = reinterpret_cast<Vertex3f>(gpa(reinterpret_cast<const unsigned char*>("glVertex3f")));
  if (interposed != reinterpret_cast<Vertex3f>(dlsym(interposer, "glVertex3f")))
    fail("glXGetProcAddressARB(glVertex3f) is not the exported entry point");
  // Creating a context builds the chain.
  Display* dpy = XOpenDisplay(nullptr);
  if (!dpy) fail("cannot open the X display (run under tests/harness/with-xvfb)");
  auto choose = reinterpret_cast<ChooseFBConfig>(dlsym(interposer, "glXChooseFBConfig"));
  auto create = reinterpret_cast<CreateNewContext>(dlsym(interposer, "glXCreateNewContext"));
  const int attribs[] = {0};
  int count = 0;
  void** configs = choose ? choose(dpy, DefaultScreen(dpy), attribs, &count) : nullptr;
  if (!configs || count == 0 || !create || !create(dpy, configs[0], kGlxRgbaType, nullptr, 1))
    fail("the interposer could not create a context");
  void* noop = dlopen(GLS_BENCH_NOOP_SPU, RTLD_NOW | RTLD_NOLOAD);
  if (!noop) fail("the chain did not load the bench_noop SPU");
  direct = reinterpret_cast<Vertex3f>(dlsym(noop, "bench_noop_glVertex3f"));
  if (!direct) fail("bench_noop exports no bench_noop_glVertex3f");
}

// The same loop for both cases: only the pointer called differs.
void call_repeatedly(benchmark::State& state, Vertex3f fn) {
  benchmark::DoNotOptimize(fn);
  float x = 0;
  for (auto _ : state) {
    fn(x, 1.0f, 2.0f);
    x += 1.0f;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DirectFunctionPointer(benchmark::State& state) { call_repeatedly(state, direct); }
void BM_InterposerPassthroughNoop(benchmark::State& state) { call_repeatedly(state, interposed); }

BENCHMARK(BM_DirectFunctionPointer);
BENCHMARK(BM_InterposerPassthroughNoop);

}  // namespace

int main(int argc, char** argv) {
  setup();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
