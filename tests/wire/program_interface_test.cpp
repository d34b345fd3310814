// glsGetProgramInterface's reply (glstream/program_interface.h): what the server encodes
// decodes to the same interface, and every malformed reply (truncated at any byte, counts
// and lengths past its end, trailing bytes, unknown version or flags, over the limit) is
// an error with a reason, never a read past the reply (ASan build).
#include <gtest/gtest.h>

#include <cstring>

#include "glstream/program_interface.h"

namespace {

using gls::wire::ProgramInterface;
using gls::wire::ProgramVariable;

ProgramInterface sample() {
  ProgramInterface p;
  p.is_program = true;
  p.linked = true;
  p.parameters = {{0x8B82, 1}, {0x8B84, 0}, {0x8B89, 2}, {0x8B86, 3}};
  p.info_log = "warning: something\n";
  p.attributes = {{1, 0x8B52, 0, "position"}, {2, 0x8B50, 3, "uv"}};
  p.uniforms = {{1, 0x8B5C, 0, "mvp"}, {4, 0x1406, 4, "weights[0]"}, {1, 0x8B52, -1, "Block.color"}};
  p.uniform_blocks = {"Block", "Inst[0]"};
  return p;
}

void expect_same(const ProgramInterface& a, const ProgramInterface& b) {
  EXPECT_EQ(a.is_program, b.is_program);
  EXPECT_EQ(a.linked, b.linked);
  EXPECT_EQ(a.parameters, b.parameters);
  EXPECT_EQ(a.info_log, b.info_log);
  ASSERT_EQ(a.attributes.size(), b.attributes.size());
  ASSERT_EQ(a.uniforms.size(), b.uniforms.size());
  for (size_t i = 0; i < a.uniforms.size(); ++i) {
    EXPECT_EQ(a.uniforms[i].name, b.uniforms[i].name);
    EXPECT_EQ(a.uniforms[i].size, b.uniforms[i].size);
    EXPECT_EQ(a.uniforms[i].type, b.uniforms[i].type);
    EXPECT_EQ(a.uniforms[i].location, b.uniforms[i].location);
  }
  for (size_t i = 0; i < a.attributes.size(); ++i) EXPECT_EQ(a.attributes[i].name, b.attributes[i].name);
  EXPECT_EQ(a.uniform_blocks, b.uniform_blocks);
}

void put_u32(std::vector<uint8_t>& bytes, size_t at, uint32_t v) { std::memcpy(&bytes[at], &v, 4); }

TEST(ProgramInterfaceReply, DecodesWhatTheServerEncodes) {
  const ProgramInterface p = sample();
  auto decoded = gls::wire::decode_program_interface(gls::wire::encode_program_interface(p));
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  expect_same(p, *decoded);
  ASSERT_NE(decoded->parameter(0x8B89), nullptr);
  EXPECT_EQ(*decoded->parameter(0x8B89), 2);
  EXPECT_EQ(decoded->parameter(0x1234), nullptr);

  ProgramInterface none;  // a name that is not a program
  auto not_program = gls::wire::decode_program_interface(gls::wire::encode_program_interface(none));
  ASSERT_TRUE(not_program.ok()) << not_program.error().message;
  EXPECT_FALSE(not_program->is_program);
}

TEST(ProgramInterfaceReply, EveryTruncationIsRefused) {
  const std::vector<uint8_t> bytes = gls::wire::encode_program_interface(sample());
  for (size_t n = 0; n < bytes.size(); ++n) {
    // A copy of exactly n bytes: ASan sees a read past it.
    std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + std::ptrdiff_t(n));
    auto r = gls::wire::decode_program_interface(prefix);
    EXPECT_FALSE(r.ok()) << "a reply cut to " << n << " of " << bytes.size() << " bytes was accepted";
    if (!r.ok()) {
      EXPECT_NE(r.error().message.find("glsGetProgramInterface reply"), std::string::npos);
    }
  }
}

TEST(ProgramInterfaceReply, CountsAndLengthsPastTheEndAreRefused) {
  const ProgramInterface p = sample();
  const std::vector<uint8_t> good = gls::wire::encode_program_interface(p);
  const size_t parameters_at = 8, log_at = 12 + 8 * p.parameters.size(), attributes_at = log_at + 4 + p.info_log.size();
  for (size_t at : {parameters_at, log_at, attributes_at}) {
    for (uint32_t bad : {0xFFFFFFFFu, 0x80000000u, uint32_t(good.size())}) {
      std::vector<uint8_t> bytes = good;
      put_u32(bytes, at, bad);
      auto r = gls::wire::decode_program_interface(bytes);
      EXPECT_FALSE(r.ok()) << "count/length " << bad << " at byte " << at << " was accepted";
    }
  }
  // A variable's name length past the end.
  std::vector<uint8_t> bytes = good;
  put_u32(bytes, attributes_at + 4 + 12, 1000);
  EXPECT_FALSE(gls::wire::decode_program_interface(bytes).ok());
}

TEST(ProgramInterfaceReply, OversizedVersionsFlagsAndTrailingBytesAreRefused) {
  std::vector<uint8_t> bytes = gls::wire::encode_program_interface(sample());
  std::vector<uint8_t> trailing = bytes;
  trailing.push_back(0);
  auto r = gls::wire::decode_program_interface(trailing);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("after the uniform blocks"), std::string::npos) << r.error().message;

  std::vector<uint8_t> version = bytes;
  put_u32(version, 0, gls::wire::kProgramInterfaceVersion + 1);
  EXPECT_FALSE(gls::wire::decode_program_interface(version).ok());
  std::vector<uint8_t> flags = bytes;
  put_u32(flags, 4, 4);
  EXPECT_FALSE(gls::wire::decode_program_interface(flags).ok());
  // Not a program, yet an interface.
  std::vector<uint8_t> not_program = bytes;
  put_u32(not_program, 4, 0);
  EXPECT_FALSE(gls::wire::decode_program_interface(not_program).ok());

  std::vector<uint8_t> huge(size_t(gls::wire::kMaxProgramInterfaceBytes) + 1, 0);
  auto over = gls::wire::decode_program_interface(huge);
  ASSERT_FALSE(over.ok());
  EXPECT_NE(over.error().message.find("at most"), std::string::npos) << over.error().message;
}

}  // namespace
