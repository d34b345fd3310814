// libFuzzer target over the unpacker: any bytes, as a message (fuzz_message.h: a record
// buffer and one blob), decoded by a Decoder with name translation into the recording
// table (which reads every array byte the size functions name and writes every output,
// so ASan sees any over-read or over-write). Replies are dropped. When the message asks
// for pauses, it is decoded a second time, paused after every k-th call and resumed
// from the offset decode() returned; that must make exactly the calls of the first pass
// (a difference, or a resume that does not move on, aborts: libFuzzer saves the input).
// Build: CC=clang-14 CXX=clang++-14 cmake -DGLS_BUILD_FUZZERS=ON -DGLS_SANITIZE=ON ...
#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_unpacker: %s\n", what);
  std::abort();
}

// Pauses `decoder` after every `every`-th call the recorder sees.
struct Pauser {
  gls::wire::Decoder* decoder;
  uint32_t every;
  uint32_t calls = 0;
  static void after_call(void* user) {
    auto* p = static_cast<Pauser*>(user);
    if (++p->calls % p->every == 0) p->decoder->pause();
  }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint64_t> records;
  std::span<const uint8_t> parts[2];
  const uint32_t pause_every = gls::wire::test::split_fuzz_message(data, size, &records, &parts[0], &parts[1]);
  const gls::wire::InMessage message{parts};
  auto& recorder = gls::wire::test::recorder();
  recorder.calls.clear();
  recorder.after_call = nullptr;
  gls::wire::Decoder straight(*table(), std::make_shared<gls::wire::NameSpaces>());
  auto r = straight.decode(message, 0, drop_reply, nullptr);
  if (!pause_every) return 0;

  const std::vector<std::vector<uint8_t>> expected = std::move(recorder.calls);
  recorder.calls.clear();
  gls::wire::Decoder paused(*table(), std::make_shared<gls::wire::NameSpaces>());
  Pauser pauser{&paused, pause_every};
  recorder.after_call = Pauser::after_call;
  recorder.after_call_user = &pauser;
  size_t offset = 0;
  for (;;) {
    auto p = paused.decode(message, offset, drop_reply, nullptr);
    if (!p) {
      if (r) fail("paused decoding failed where straight decoding did not");
      break;
    }
    if (*p >= parts[0].size()) {
      if (!r) fail("paused decoding succeeded where straight decoding failed");
      break;
    }
    // Short of the end means paused, and a pause comes after a call: it moved on.
    if (*p <= offset) fail("a paused decode() did not move on");
    offset = *p;
  }
  recorder.after_call = nullptr;
  if (recorder.calls != expected) fail("paused and resumed decoding made other calls than straight decoding");
  return 0;
}
