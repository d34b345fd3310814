// Property test: for every packable opcode, random arguments called directly on a
// recording table and called through pack -> Decoder -> the same recording table must
// record exactly the same bytes; a query's outputs and return value, made by the
// recorder from the call, must come back through the reply unchanged; where the recorder
// leaves a probed query's output unwritten, wholly or in part (as GL refuses a query),
// the caller's bytes must stay as they were (docs §3a). Every other iteration sends
// void* arrays as blobs (a tiny blob threshold).
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <string>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_written.h"
#include "wire_test_support.h"

namespace gls::wire::test {
namespace {

GlsDispatch recording{};
GlsDispatch packing{};
std::string failure;

PackContext& context() {
  static PackContext ctx;
  return ctx;
}

Decoder& decoder() {
  static Decoder d(recording);
  return d;
}
std::vector<uint8_t> reply;
int replies = 0;

void capture(void*, std::span<const uint8_t> payload) {
  reply.assign(payload.begin(), payload.end());
  ++replies;
}

void decode_pending(PackContext& ctx) {
  const uint64_t before = decoder().records_decoded();
  auto parts = ctx.writer.pending_parts();
  auto r = decoder().decode(InMessage{parts}, 0, capture, nullptr);
  if (!r) failure = r.error().message;
  else if (decoder().records_decoded() - before != 1)
    failure = "one call gave " + std::to_string(decoder().records_decoded() - before) + " records";
  ctx.writer.clear();
}

void decode_into_recorder(PackContext& ctx) { decode_pending(ctx); }

Result<std::span<const uint8_t>> round_trip(PackContext& ctx) {
  replies = 0;
  decode_pending(ctx);
  if (replies != 1) failure = "a query gave " + std::to_string(replies) + " replies";
  return std::span<const uint8_t>(reply);
}

void transport_failed(PackContext&, const Error& e) { failure = "transport failed: " + e.message; }

void refuse(PackContext&, GlsFunctionId fn) { failure = std::string("the packer refused ") + gls_function_table[fn].name; }

class RoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    fill_recorder(&recording);
    set_pack_context_provider(context);
    context().fallback = &recording;
    context().record_done = decode_into_recorder;
    context().unpackable = refuse;
    context().round_trip = round_trip;
    context().transport_failed = transport_failed;
    fill_pack_dispatch(&packing);
  }
};

TEST_F(RoundTrip, EveryPackableOpcodeRecordsTheSameCall) {
  constexpr int kIterations = 40;
  int functions = 0;
  uint64_t probed_twice = 0;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    if (!gls_wire_function_info[fn].packable) continue;
    ++functions;
    const char* name = gls_function_table[fn].name;
    Rng rng(0x9e3779b97f4a7c15ull * (fn + 1));
    for (int i = 0; i < kIterations; ++i) {
      recorder().calls.clear();
      recorder().mismatch.clear();
      failure.clear();
      context().writer.blob_threshold = i % 2 ? 1 : kDefaultBlobThreshold;
      const uint64_t second_runs = decoder().probe_second_runs();
      ASSERT_TRUE(random_call(fn, rng, recording, packing)) << name << ": no generated test case";
      ASSERT_EQ(failure, "") << name << " iteration " << i;
      ASSERT_EQ(recorder().mismatch, "") << name << " iteration " << i << ": the reply changed the answer";
      // A probed query whose outputs kept a unit of the first pattern ran twice (§3a).
      const uint64_t again = decoder().probe_second_runs() - second_runs;
      probed_twice += again;
      ASSERT_EQ(recorder().calls.size(), 2u + again) << name << " iteration " << i;
      for (size_t k = 1; k < recorder().calls.size(); ++k)
        ASSERT_EQ(recorder().calls[0], recorder().calls[k]) << name << " iteration " << i << ": the call changed on the wire";
    }
  }
  context().writer.blob_threshold = kDefaultBlobThreshold;
  // The packer handles far more than a handful: a broken generator cannot pass quietly.
  EXPECT_GT(functions, 2200);
  // Outputs of random bytes hold a unit of 0xAA now and then: the second run was taken.
  EXPECT_GT(probed_twice, 0u);
}

// A pname the size tables lack travels unsized (docs §3a): GL's answer decides. Refused,
// nothing is written; known to GL, exactly what it wrote comes back (a stand-in GL here).
GLint unknown_pname_values = 0;  // how many values the stand-in writes for pname 0xDEAD
void GLAPIENTRY write_unknown_pname(GLenum pname, GLint* data) {
  for (GLint i = 0; pname == 0xDEAD && i < unknown_pname_values; ++i) data[i] = 100 + i;
}

TEST_F(RoundTrip, UnknownPnamesAreAnsweredByGl) {
  ASSERT_LT(gls_wire_count_glGetIntegerv_data(0xDEAD), 0) << "0xDEAD became a known pname: pick another";
  const auto recording_entry = recording.glGetIntegerv;
  recording.glGetIntegerv = write_unknown_pname;
  for (GLint n : {0, 1, 3, 1000}) {
    unknown_pname_values = n;
    failure.clear();
    GLint out[1024];
    std::fill(std::begin(out), std::end(out), -7);
    packing.glGetIntegerv(0xDEAD, out);
    ASSERT_EQ(failure, "") << n << " values";
    for (GLint i = 0; i < 1024; ++i) ASSERT_EQ(out[i], i < n ? 100 + i : -7) << "value " << i << " of " << n;
    // The reply: 4096 bytes of output and one bit per GLint of them.
    EXPECT_EQ(reply.size(), size_t(kUnsizedOutputBytes + kUnsizedOutputBytes / 4 / 8));
  }
  recording.glGetIntegerv = recording_entry;
}

// The written map's pieces (glstream/wire_written.h), as both sides use them.
TEST(WrittenMap, MarksCopiesAndRefusesExactly) {
  // The server: a unit still holding the first pattern asks for the second run.
  uint8_t first[12], second[12];
  std::fill(std::begin(first), std::end(first), kProbeFirstPattern);
  std::fill(std::begin(second), std::end(second), kProbeSecondPattern);
  EXPECT_TRUE(needs_second_run(first, 12, 4));
  first[0] = 1;                      // unit 0 written (differs from the first pattern)
  std::fill(second + 4, second + 8, kProbeFirstPattern);  // unit 1 written 0xAAAAAAAA
  uint8_t map[1] = {0xFF};
  mark_written(first, second, 12, 4, map);
  EXPECT_EQ(map[0], 0b011);          // unit 2 untouched in both runs
  EXPECT_EQ(first[8], 0);            // and zeroed in the reply
  // The client: only marked units are copied; a run of marked units at once.
  const uint8_t src[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  uint8_t dst[12];
  std::fill(std::begin(dst), std::end(dst), 0xEE);
  const uint8_t odd[1] = {0b101};
  copy_written(dst, src, 12, 4, odd);
  EXPECT_EQ(std::vector<uint8_t>(dst, dst + 12),
            (std::vector<uint8_t>{1, 2, 3, 4, 0xEE, 0xEE, 0xEE, 0xEE, 9, 10, 11, 12}));
  EXPECT_TRUE(written_map_valid(odd, 12, 4));
  const uint8_t past[1] = {0b1000};  // a bit for a unit 3 of a 3-unit output
  EXPECT_FALSE(written_map_valid(past, 12, 4));
  // Units: elements (the last may be short), or the whole output as one.
  EXPECT_EQ(written_units(10, 4), 3u);
  EXPECT_EQ(written_units(10, 0), 1u);
  EXPECT_EQ(written_units(0, 0), 0u);
  EXPECT_EQ(written_map_bytes(4096, 4), 128u);
}

// Each record names its command: the opcode table maps back to the same function.
TEST(OpcodeTable, OpcodesMapBackToTheirFunctions) {
  int with_opcode = 0;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    uint32_t op = gls_wire_function_info[fn].opcode;
    if (!op) continue;
    ++with_opcode;
    ASSERT_GT(op, static_cast<uint32_t>(GLS_WIRE_TRANSPORT_OPCODES)) << gls_function_table[fn].name;
    ASSERT_LT(op, static_cast<uint32_t>(GLS_WIRE_OPCODE_COUNT));
    EXPECT_EQ(gls_wire_opcode_function[op], fn) << gls_function_table[fn].name;
  }
  EXPECT_EQ(with_opcode, GLS_FUNCTION_COUNT);  // opcodes.txt is up to date with the model
}

// Bytes on the wire for the commonest call (docs/wire-protocol.md §2).
TEST(Layout, Vertex3fIsOneAlignedRecord) {
  recorder().calls.clear();
  failure.clear();
  fill_recorder(&recording);
  set_pack_context_provider(context);
  context().fallback = &recording;
  context().record_done = [](PackContext&) {};
  context().unpackable = refuse;
  context().round_trip = nullptr;
  context().writer.clear();
  fill_pack_dispatch(&packing);
  packing.glVertex3f(1.0f, 2.0f, 3.0f);
  ASSERT_EQ(context().writer.size(), 24u);
  const uint8_t* r = context().writer.data();
  EXPECT_EQ(get_u32(r), OP_glVertex3f);
  EXPECT_EQ(get_u32(r + 4), 24u);
  float f[3];
  std::memcpy(f, r + 8, 12);
  EXPECT_EQ(f[0], 1.0f);
  EXPECT_EQ(f[2], 3.0f);
  EXPECT_EQ(get_u32(r + 20), 0u);  // padding is zero, never stale memory
  context().writer.clear();
}

}  // namespace
}  // namespace gls::wire::test
