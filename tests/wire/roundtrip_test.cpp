// Property test: for every packable opcode, random arguments called directly on a
// recording table and called through pack -> Decoder -> the same recording table must
// record exactly the same bytes; a query's outputs and return value, made by the
// recorder from the call, must come back through the reply unchanged. Every other
// iteration sends void* arrays as blobs (a tiny blob threshold).
#include <gtest/gtest.h>

#include <string>

#include "glstream/gl_api_info.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_decoder.h"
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
      ASSERT_TRUE(random_call(fn, rng, recording, packing)) << name << ": no generated test case";
      ASSERT_EQ(failure, "") << name << " iteration " << i;
      ASSERT_EQ(recorder().mismatch, "") << name << " iteration " << i << ": the reply changed the answer";
      ASSERT_EQ(recorder().calls.size(), 2u) << name << " iteration " << i;
      ASSERT_EQ(recorder().calls[0], recorder().calls[1]) << name << " iteration " << i << ": the call changed on the wire";
    }
  }
  context().writer.blob_threshold = kDefaultBlobThreshold;
  // The packer handles far more than a handful: a broken generator cannot pass quietly.
  EXPECT_GT(functions, 2200);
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
