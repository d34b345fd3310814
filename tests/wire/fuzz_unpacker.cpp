// libFuzzer target over the unpacker: any bytes, as a message (fuzz_message.h: a record
// buffer and one blob), decoded by a Decoder with name translation into the recording
// table (which reads every array byte the size functions name and writes every output,
// so ASan sees any over-read or over-write). Replies are dropped.
// Build: CC=clang-14 CXX=clang++-14 cmake -DGLS_BUILD_FUZZERS=ON -DGLS_SANITIZE=ON ...
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_message.h"
#include "glstream/wire_decoder.h"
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

void drop_reply(void*, std::span<const uint8_t> payload) {
  // Touch every byte: a reply claiming more than its buffer is caught here.
  uint8_t x = 0;
  for (uint8_t b : payload) x ^= b;
  volatile uint8_t sink = x;
  (void)sink;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint64_t> records;
  std::span<const uint8_t> parts[2];
  gls::wire::test::split_fuzz_message(data, size, &records, &parts[0], &parts[1]);
  gls::wire::test::recorder().calls.clear();
  gls::wire::Decoder decoder(*table(), std::make_shared<gls::wire::NameSpaces>());
  auto r = decoder.decode(gls::wire::InMessage{parts}, 0, drop_reply, nullptr);
  (void)r;
  return 0;
}
