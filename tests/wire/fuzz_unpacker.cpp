// libFuzzer target over the unpacker: any bytes, decoded into the recording table (which
// reads every array byte the size functions name, so ASan sees any over-read).
// Build: CC=clang-14 CXX=clang++-14 cmake -DGLS_BUILD_FUZZERS=ON -DGLS_SANITIZE=ON ...
#include <cstdint>
#include <cstring>
#include <vector>

#include "glstream/wire_unpack.h"
#include "wire_test_support.h"

namespace {
GlsDispatch* table() {
  static GlsDispatch d = [] {
    GlsDispatch t{};
    gls::wire::test::fill_recorder(&t);
    return t;
  }();
  return &d;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The decoder requires an 8-aligned buffer (documented); libFuzzer's is not always.
  std::vector<uint64_t> aligned((size + 7) / 8);
  if (size) std::memcpy(aligned.data(), data, size);
  gls::wire::test::recorder().calls.clear();
  auto r = gls::wire::decode_buffer(reinterpret_cast<const uint8_t*>(aligned.data()), size, *table());
  (void)r;
  return 0;
}
