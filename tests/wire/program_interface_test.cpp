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
  p.uniform_pnames = {0x8A37, 0x8A38, 0x8A3A};  // type, size, block index
  p.uniform_values = {{0x8B5C, 1, -1}, {0x1406, 4, -1}, {0x8B52, 1, 0}};
  return p;
}

// A compiled shader: its glGetShaderiv answers, log and source (version 2).
ProgramInterface shader_sample() {
  ProgramInterface s;
  s.is_shader = true;
  s.parameters = {{0x8B4F, 0x8B31}, {0x8B80, 0}, {0x8B81, 1}, {0x8B84, 0}, {0x8B88, 30}};
  s.info_log = "0:1(10): warning: x\n";
  s.source = "#version 330\nvoid main() {}\n";
  return s;
}

void expect_same(const ProgramInterface& a, const ProgramInterface& b) {
  EXPECT_EQ(a.is_program, b.is_program);
  EXPECT_EQ(a.is_shader, b.is_shader);
  EXPECT_EQ(a.source, b.source);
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
  EXPECT_EQ(a.uniform_pnames, b.uniform_pnames);
  EXPECT_EQ(a.uniform_values, b.uniform_values);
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

  const ProgramInterface shader = shader_sample();
  auto decoded_shader = gls::wire::decode_program_interface(gls::wire::encode_program_interface(shader));
  ASSERT_TRUE(decoded_shader.ok()) << decoded_shader.error().message;
  expect_same(shader, *decoded_shader);
}

TEST(ProgramInterfaceReply, EveryTruncatedShaderIsRefused) {
  const std::vector<uint8_t> bytes = gls::wire::encode_program_interface(shader_sample());
  for (size_t n = 0; n < bytes.size(); ++n) {
    std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + std::ptrdiff_t(n));
    EXPECT_FALSE(gls::wire::decode_program_interface(prefix).ok()) << "a shader cut to " << n << " bytes was accepted";
  }
  // The source's length past the end (the last field but the uniform pname count, 0).
  const ProgramInterface s = shader_sample();
  std::vector<uint8_t> bad = bytes;
  put_u32(bad, bad.size() - 4 - s.source.size() - 4, uint32_t(s.source.size() + 5));
  EXPECT_FALSE(gls::wire::decode_program_interface(bad).ok());
}

TEST(ProgramInterfaceReply, UniformValuesMustMatchTheUniforms) {
  const ProgramInterface p = sample();
  const std::vector<uint8_t> good = gls::wire::encode_program_interface(p);
  std::vector<uint8_t> one_short(good.begin(), good.end() - 4);  // a uniform's last value missing
  EXPECT_FALSE(gls::wire::decode_program_interface(one_short).ok());
  std::vector<uint8_t> one_more = good;  // a value more than pnames x uniforms
  one_more.insert(one_more.end(), {0, 0, 0, 0});
  EXPECT_FALSE(gls::wire::decode_program_interface(one_more).ok());
  // A pname count that the values cannot fill.
  const size_t pnames_at = good.size() - 4 * (p.uniform_pnames.size() * (1 + p.uniforms.size())) - 4;
  for (uint32_t bad : {0xFFFFFFFFu, 4u, 2u}) {
    std::vector<uint8_t> bytes = good;
    put_u32(bytes, pnames_at, bad);
    EXPECT_FALSE(gls::wire::decode_program_interface(bytes).ok()) << "uniform pname count " << bad;
  }
  ProgramInterface unlinked = sample();
  unlinked.linked = false;  // values of a program that is not linked
  EXPECT_FALSE(gls::wire::decode_program_interface(gls::wire::encode_program_interface(unlinked)).ok());
}

TEST(ProgramInterfaceReply, ShaderAndProgramFieldsDoNotMix) {
  ProgramInterface both = sample();
  both.is_shader = true;  // a program and a shader at once
  EXPECT_FALSE(gls::wire::decode_program_interface(gls::wire::encode_program_interface(both)).ok());
  ProgramInterface linked_shader = shader_sample();
  linked_shader.linked = true;
  EXPECT_FALSE(gls::wire::decode_program_interface(gls::wire::encode_program_interface(linked_shader)).ok());
  ProgramInterface shader_with_uniforms = shader_sample();
  shader_with_uniforms.uniforms = {{1, 0x8B5C, 0, "mvp"}};
  EXPECT_FALSE(gls::wire::decode_program_interface(gls::wire::encode_program_interface(shader_with_uniforms)).ok());
  ProgramInterface program_with_source = sample();
  program_with_source.source = "void main() {}";
  EXPECT_FALSE(gls::wire::decode_program_interface(gls::wire::encode_program_interface(program_with_source)).ok());
  ProgramInterface nothing_with_log;  // neither, yet a log
  nothing_with_log.info_log = "x";
  EXPECT_FALSE(gls::wire::decode_program_interface(gls::wire::encode_program_interface(nothing_with_log)).ok());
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
  EXPECT_NE(r.error().message.find("bytes of uniform values"), std::string::npos) << r.error().message;

  std::vector<uint8_t> version = bytes;
  put_u32(version, 0, gls::wire::kProgramInterfaceVersion + 1);
  EXPECT_FALSE(gls::wire::decode_program_interface(version).ok());
  std::vector<uint8_t> flags = bytes;
  put_u32(flags, 4, 8);  // bits 0-2 are defined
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
