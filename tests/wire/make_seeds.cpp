// Writes a seed corpus for fuzz_unpacker: valid record streams with random arguments,
// 64 packable commands per file. Usage: glstream_wire_make_seeds DIR
#include <cstdio>
#include <string>

#include "glstream/wire_pack.h"
#include "wire_test_support.h"

using namespace gls::wire;

namespace {
PackContext& context() {
  static PackContext ctx;
  return ctx;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  GlsDispatch recording{}, packing{};
  test::fill_recorder(&recording);
  set_pack_context_provider(context);
  context().fallback = &recording;
  context().record_done = [](PackContext&) {};
  context().unpackable = [](PackContext&, GlsFunctionId) {};
  fill_pack_dispatch(&packing);
  test::Rng rng(1);
  int in_file = 0, files = 0;
  auto flush = [&] {
    std::string path = std::string(argv[1]) + "/seed-" + std::to_string(files++);
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    std::fwrite(context().writer.data(), 1, context().writer.size(), f);
    std::fclose(f);
    context().writer.clear();
    in_file = 0;
    return true;
  };
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    if (!gls_wire_function_info[fn].packable) continue;
    test::random_call(fn, rng, recording, packing);
    if (++in_file == 64 && !flush()) return 1;
  }
  if (in_file && !flush()) return 1;
  std::printf("wrote %d seed files to %s\n", files, argv[1]);
  return 0;
}
