// Writes a seed corpus for fuzz_unpacker: valid messages (fuzz_message.h) with random
// arguments, up to 64 packable commands per file, queries and creates included; every
// other file sends void* arrays as blobs (a tiny blob threshold) and ends at the first;
// every third asks for pauses (fuzz_message.h). Usage: glstream_wire_make_seeds DIR
#include <cstdio>
#include <string>

#include "fuzz_message.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_run.h"
#include "wire_test_support.h"

using namespace gls::wire;

namespace {
PackContext& context() {
  static PackContext ctx;
  return ctx;
}
gls::Result<std::span<const uint8_t>> keep_record(PackContext&) {
  // The records stay in the writer; the reply is never used (zero_ outputs follow).
  return gls::Error{"seeds: no server"};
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
  context().round_trip = keep_record;
  context().transport_failed = [](PackContext&, const gls::Error&) {};
  fill_pack_dispatch(&packing);
  test::Rng rng(1);
  int in_file = 0, files = 0;
  auto flush = [&] {
    std::string path = std::string(argv[1]) + "/seed-" + std::to_string(files++);
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    auto parts = context().writer.pending_parts();
    // The fuzz format has one blob: a file ends after the first call that made one.
    // Every third file asks the fuzzer to pause and resume the decoder (every 1st..5th call).
    const uint32_t pause = files % 3 == 2 ? static_cast<uint32_t>(files % 5 + 1) : 0u;
    uint32_t header[2] = {parts.size() > 1 ? static_cast<uint32_t>(parts[1].size()) : 0u, pause};
    std::fwrite(header, 1, sizeof header, f);
    std::fwrite(parts[0].data(), 1, parts[0].size(), f);
    if (parts.size() > 1) std::fwrite(parts[1].data(), 1, parts[1].size(), f);
    std::fclose(f);
    context().writer.clear();
    in_file = 0;
    context().writer.blob_threshold = files % 2 ? 16 : kDefaultBlobThreshold;
    return true;
  };
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    if (!gls_wire_function_info[fn].packable) continue;
    // Every fourth command that may form runs three times in a row: wire.Run seeds too.
    const int calls = run_block_bytes(gls_wire_function_info[fn].opcode) && fn % 4 == 0 ? 3 : 1;
    for (int i = 0; i < calls; ++i) test::random_call(fn, rng, recording, packing);
    if ((++in_file == 64 || context().writer.blob_count() > 0) && !flush()) return 1;
  }
  if (in_file && !flush()) return 1;
  std::printf("wrote %d seed files to %s\n", files, argv[1]);
  return 0;
}
