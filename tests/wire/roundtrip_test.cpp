// Property test: for every packable opcode, random arguments called directly on a
// recording table and called through pack -> decode_buffer -> the same recording table
// must record exactly the same bytes.
#include <gtest/gtest.h>

#include <string>

#include "glstream/gl_api_info.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_unpack.h"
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

void decode_into_recorder(PackContext& ctx) {
  auto r = decode_buffer(ctx.writer.data(), ctx.writer.size(), recording);
  if (!r) failure = r.error().message;
  else if (r.value() != 1) failure = "one call gave " + std::to_string(r.value()) + " records";
  ctx.writer.clear();
}

void refuse(PackContext&, GlsFunctionId fn) { failure = std::string("the packer refused ") + gls_function_table[fn].name; }

class RoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    fill_recorder(&recording);
    set_pack_context_provider(context);
    context().fallback = &recording;
    context().record_done = decode_into_recorder;
    context().unpackable = refuse;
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
      failure.clear();
      ASSERT_TRUE(random_call(fn, rng, recording, packing)) << name << ": no generated test case";
      ASSERT_EQ(failure, "") << name << " iteration " << i;
      ASSERT_EQ(recorder().calls.size(), 2u) << name << " iteration " << i;
      ASSERT_EQ(recorder().calls[0], recorder().calls[1]) << name << " iteration " << i << ": the call changed on the wire";
    }
  }
  // The packer handles far more than a handful: a broken generator cannot pass quietly.
  EXPECT_GT(functions, 1500);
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
