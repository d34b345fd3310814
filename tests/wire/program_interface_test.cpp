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
  // Version 3: attached shaders, two blocks' binding, size and active uniforms, outputs
  // and a transform feedback varying.
  p.attached_shaders = {1, 2};
  p.block_pnames = {0x8A3F, 0x8A40, 0x8A42};
  p.max_uniform_buffer_bindings = 36;
  p.block_values = {{0, 32, 1}, {3, 16, 0}};
  p.block_uniform_indices = {{2}, {}};
  p.has_resources = true;
  p.outputs = {{1, 0x8B52, 0, "color"}, {2, 0x8B52, 1, "extra[0]"}};
  p.output_indices = {0, 1};
  p.feedback_varyings = {{1, 0x8B52, -1, "c"}};
  return p;
}

// The bytes version 3 appends to `p`'s record.
size_t version_3_bytes(const ProgramInterface& p) {
  ProgramInterface v2 = p;
  v2.attached_shaders.clear(), v2.block_pnames.clear(), v2.block_values.clear(), v2.block_uniform_indices.clear();
  v2.has_resources = false, v2.outputs.clear(), v2.output_indices.clear(), v2.feedback_varyings.clear();
  return gls::wire::encode_program_interface(p).size() - gls::wire::encode_program_interface(v2).size() + 8;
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

void expect_same_variables(const std::vector<ProgramVariable>& a, const std::vector<ProgramVariable>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].size, b[i].size);
    EXPECT_EQ(a[i].type, b[i].type);
    EXPECT_EQ(a[i].location, b[i].location);
  }
}

void expect_same(const ProgramInterface& a, const ProgramInterface& b) {
  EXPECT_EQ(a.is_program, b.is_program);
  EXPECT_EQ(a.is_shader, b.is_shader);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.linked, b.linked);
  EXPECT_EQ(a.parameters, b.parameters);
  EXPECT_EQ(a.info_log, b.info_log);
  expect_same_variables(a.attributes, b.attributes);
  expect_same_variables(a.uniforms, b.uniforms);
  EXPECT_EQ(a.uniform_blocks, b.uniform_blocks);
  EXPECT_EQ(a.uniform_pnames, b.uniform_pnames);
  EXPECT_EQ(a.uniform_values, b.uniform_values);
  EXPECT_EQ(a.attached_shaders, b.attached_shaders);
  EXPECT_EQ(a.block_pnames, b.block_pnames);
  EXPECT_EQ(a.block_values, b.block_values);
  EXPECT_EQ(a.block_uniform_indices, b.block_uniform_indices);
  EXPECT_EQ(a.max_uniform_buffer_bindings, b.max_uniform_buffer_bindings);
  EXPECT_EQ(a.has_resources, b.has_resources);
  expect_same_variables(a.outputs, b.outputs);
  EXPECT_EQ(a.output_indices, b.output_indices);
  expect_same_variables(a.feedback_varyings, b.feedback_varyings);
}

void put_u32(std::vector<uint8_t>& bytes, size_t at, uint32_t v) { std::memcpy(&bytes[at], &v, 4); }

TEST(ProgramInterfaceReply, DecodesWhatTheServerEncodes) {
  const ProgramInterface p = sample();
  auto decoded = gls::wire::decode_program_interface(gls::wire::encode_program_interface(p));
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  expect_same(p, *decoded);
  ASSERT_NE(decoded->block_value(1, 0x8A3F), nullptr);
  EXPECT_EQ(*decoded->block_value(1, 0x8A3F), 3);
  EXPECT_EQ(decoded->block_value(2, 0x8A3F), nullptr);  // no block 2
  EXPECT_EQ(decoded->block_value(0, 0x8A44), nullptr);  // a pname not fetched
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
  // The source's length past the end (the last field but three counts of 0: uniform
  // pnames, attached shaders, uniform block pnames).
  const ProgramInterface s = shader_sample();
  std::vector<uint8_t> bad = bytes;
  put_u32(bad, bad.size() - 12 - s.source.size() - 4, uint32_t(s.source.size() + 13));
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
  const size_t pnames_at =
      good.size() - version_3_bytes(p) - 4 * (p.uniform_pnames.size() * (1 + p.uniforms.size())) - 4;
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
  EXPECT_NE(r.error().message.find("bytes after the transform feedback varyings"), std::string::npos)
      << r.error().message;

  std::vector<uint8_t> version = bytes;
  put_u32(version, 0, gls::wire::kProgramInterfaceVersion + 1);
  EXPECT_FALSE(gls::wire::decode_program_interface(version).ok());
  std::vector<uint8_t> flags = bytes;
  put_u32(flags, 4, 16);  // bits 0-3 are defined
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

TEST(ProgramInterfaceReply, Version3FieldsAreChecked) {
  auto refused = [](const ProgramInterface& p, const char* why) {
    auto r = gls::wire::decode_program_interface(gls::wire::encode_program_interface(p));
    EXPECT_FALSE(r.ok()) << why;
    if (!r.ok()) {
      EXPECT_NE(r.error().message.find("glsGetProgramInterface reply"), std::string::npos);
    }
  };
  ProgramInterface p = sample();
  p.block_uniform_indices[0] = {3};  // the sample has uniforms 0-2
  refused(p, "a block listing a uniform past the last");
  p = sample();
  p.block_uniform_indices[1] = {0};  // block 1 has 0 active uniforms
  refused(p, "a block with more indices than its GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS");
  p = sample();
  p.block_values[0][2] = -1;
  refused(p, "a negative active uniform count");
  p = sample();
  p.linked = false, p.uniform_pnames.clear(), p.uniform_values.clear();
  refused(p, "block values of an unlinked program");
  p.block_pnames.clear(), p.block_values.clear(), p.block_uniform_indices.clear();
  refused(p, "resources of an unlinked program");
  p.has_resources = false, p.outputs.clear(), p.output_indices.clear(), p.feedback_varyings.clear();
  EXPECT_TRUE(gls::wire::decode_program_interface(gls::wire::encode_program_interface(p)).ok())
      << "an unlinked program with its attached shaders";
  ProgramInterface s = shader_sample();
  s.attached_shaders = {1};
  refused(s, "attached shaders of a shader");

  // Counts past the end: the attached shaders', the block pnames', an output index missing.
  const ProgramInterface good = sample();
  const std::vector<uint8_t> bytes = gls::wire::encode_program_interface(good);
  const size_t attached_at = bytes.size() - version_3_bytes(good);
  for (size_t at : {attached_at, attached_at + 4 + 4 * good.attached_shaders.size()}) {
    for (uint32_t bad : {0xFFFFFFFFu, 0x40000000u, uint32_t(bytes.size())}) {
      std::vector<uint8_t> b = bytes;
      put_u32(b, at, bad);
      EXPECT_FALSE(gls::wire::decode_program_interface(b).ok()) << "count " << bad << " at byte " << at;
    }
  }
  p = sample();
  p.output_indices.pop_back();  // encoded as one fewer: the varyings' count is read from an index
  EXPECT_FALSE(gls::wire::decode_program_interface(gls::wire::encode_program_interface(p)).ok());
}

}  // namespace
