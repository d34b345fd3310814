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
  // Version 4: a vertex, geometry and fragment program's geometry pnames, and two
  // interfaces' resource tables (uniforms with names, an unnamed atomic counter buffer
  // with an array property).
  p.linked_stages = GL_VERTEX_SHADER_BIT | GL_GEOMETRY_SHADER_BIT | GL_FRAGMENT_SHADER_BIT;
  p.stage_parameters = {{GL_GEOMETRY_VERTICES_OUT, {3}}, {GL_GEOMETRY_INPUT_TYPE, {GL_TRIANGLES}}};
  ProgramInterface::Interface uniforms;
  uniforms.interface = GL_UNIFORM;
  uniforms.parameters = {{GL_ACTIVE_RESOURCES, 2}, {GL_MAX_NAME_LENGTH, 11}};
  uniforms.properties = {GL_NAME_LENGTH, GL_LOCATION};
  uniforms.resources = {{"mvp", {{4}, {0}}}, {"weights[0]", {{11}, {4}}}};
  ProgramInterface::Interface counters;
  counters.interface = GL_ATOMIC_COUNTER_BUFFER;
  counters.parameters = {{GL_ACTIVE_RESOURCES, 1}, {GL_MAX_NUM_ACTIVE_VARIABLES, 2}};
  counters.properties = {GL_NUM_ACTIVE_VARIABLES, GL_ACTIVE_VARIABLES};
  counters.resources = {{"", {{2}, {0, 1}}}};
  p.interfaces = {uniforms, counters};
  return p;
}

// The bytes version 3 appends to `p`'s record.
size_t version_3_bytes(const ProgramInterface& p) {
  ProgramInterface v2 = p;
  v2.attached_shaders.clear(), v2.block_pnames.clear(), v2.block_values.clear(), v2.block_uniform_indices.clear();
  v2.has_resources = false, v2.outputs.clear(), v2.output_indices.clear(), v2.feedback_varyings.clear();
  v2.linked_stages = 0, v2.stage_parameters.clear(), v2.interfaces.clear();
  // (v2 keeps version 3's two counts and version 4's stages and count: 16 bytes.)
  return gls::wire::encode_program_interface(p).size() - gls::wire::encode_program_interface(v2).size() + 16;
}
// The bytes version 4 appends to `p`'s record.
size_t version_4_bytes(const ProgramInterface& p) {
  ProgramInterface v3 = p;
  v3.linked_stages = 0, v3.stage_parameters.clear(), v3.interfaces.clear();
  const size_t empty = 8 + (p.has_resources ? 4 : 0);  // stages, count, interface count
  return gls::wire::encode_program_interface(p).size() - gls::wire::encode_program_interface(v3).size() + empty;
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
  EXPECT_EQ(a.linked_stages, b.linked_stages);
  EXPECT_EQ(a.stage_parameters, b.stage_parameters);
  ASSERT_EQ(a.interfaces.size(), b.interfaces.size());
  for (size_t i = 0; i < a.interfaces.size(); ++i) {
    EXPECT_EQ(a.interfaces[i].interface, b.interfaces[i].interface);
    EXPECT_EQ(a.interfaces[i].parameters, b.interfaces[i].parameters);
    EXPECT_EQ(a.interfaces[i].properties, b.interfaces[i].properties);
    ASSERT_EQ(a.interfaces[i].resources.size(), b.interfaces[i].resources.size());
    for (size_t r = 0; r < a.interfaces[i].resources.size(); ++r) {
      EXPECT_EQ(a.interfaces[i].resources[r].name, b.interfaces[i].resources[r].name);
      EXPECT_EQ(a.interfaces[i].resources[r].values, b.interfaces[i].resources[r].values);
    }
  }
}

void put_u32(std::vector<uint8_t>& bytes, size_t at, uint32_t v) { std::memcpy(&bytes[at], &v, 4); }

// `p` encoded decodes to an error with its reason (`why`: what is wrong with it).
void refused(const ProgramInterface& p, const char* why) {
  auto r = gls::wire::decode_program_interface(gls::wire::encode_program_interface(p));
  EXPECT_FALSE(r.ok()) << why;
  if (!r.ok()) {
    EXPECT_NE(r.error().message.find("glsGetProgramInterface reply"), std::string::npos);
  }
}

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
  // The source's length past the end (the last field but five words of 0: uniform
  // pnames, attached shaders, uniform block pnames, linked stages, stage parameters).
  const ProgramInterface s = shader_sample();
  std::vector<uint8_t> bad = bytes;
  put_u32(bad, bad.size() - 20 - s.source.size() - 4, uint32_t(s.source.size() + 21));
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
  EXPECT_NE(r.error().message.find("bytes after the program resources"), std::string::npos)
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
  p.linked_stages = 0, p.stage_parameters.clear();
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

TEST(ProgramInterfaceReply, Version4FieldsAreChecked) {
  const ProgramInterface good = sample();
  auto decoded = gls::wire::decode_program_interface(gls::wire::encode_program_interface(good));
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  ASSERT_NE(decoded->stage_parameter(GL_GEOMETRY_VERTICES_OUT), nullptr);
  EXPECT_EQ(*decoded->stage_parameter(GL_GEOMETRY_VERTICES_OUT), std::vector<int32_t>{3});
  EXPECT_EQ(decoded->stage_parameter(GL_COMPUTE_WORK_GROUP_SIZE), nullptr);
  ASSERT_NE(decoded->resource_interface(GL_ATOMIC_COUNTER_BUFFER), nullptr);
  EXPECT_EQ(decoded->resource_interface(GL_ATOMIC_COUNTER_BUFFER)->resources[0].values[1],
            (std::vector<int32_t>{0, 1}));
  EXPECT_EQ(decoded->resource_interface(GL_PROGRAM_INPUT), nullptr);
  EXPECT_EQ(gls::wire::stage_of_program_pname(GL_TESS_GEN_MODE), uint32_t(GL_TESS_EVALUATION_SHADER_BIT));
  EXPECT_EQ(gls::wire::stage_of_program_pname(GL_LINK_STATUS), 0u);

  ProgramInterface p = good;
  p.linked_stages = 0x40;  // no such stage bit
  refused(p, "an unknown stage bit");
  p = good;
  p.interfaces.push_back(p.interfaces[0]);
  refused(p, "an interface listed twice");
  p = good;
  p.interfaces[0].parameters[0].second = 3;  // lists 2
  refused(p, "GL_ACTIVE_RESOURCES other than the resources listed");
  p = good;
  p.interfaces[0].resources[1].values.pop_back();  // encoded as an empty list: one per property
  auto padded = gls::wire::decode_program_interface(gls::wire::encode_program_interface(p));
  ASSERT_TRUE(padded.ok()) << padded.error().message;
  ASSERT_EQ(padded->interfaces[0].resources[1].values.size(), 2u);
  EXPECT_TRUE(padded->interfaces[0].resources[1].values[1].empty());
  p = sample();
  p.linked = false, p.uniform_pnames.clear(), p.uniform_values.clear(), p.block_pnames.clear();
  p.block_values.clear(), p.block_uniform_indices.clear(), p.has_resources = false, p.outputs.clear();
  p.output_indices.clear(), p.feedback_varyings.clear(), p.interfaces.clear();
  refused(p, "stages and stage parameters of an unlinked program");
  p.linked_stages = 0, p.stage_parameters.clear();
  EXPECT_TRUE(gls::wire::decode_program_interface(gls::wire::encode_program_interface(p)).ok());

  // A version 3 record is refused whole (its layout ends before version 4's fields).
  const std::vector<uint8_t> bytes = gls::wire::encode_program_interface(good);
  std::vector<uint8_t> v3 = bytes;
  put_u32(v3, 0, 3);
  auto old = gls::wire::decode_program_interface(v3);
  ASSERT_FALSE(old.ok());
  EXPECT_NE(old.error().message.find("version 3"), std::string::npos) << old.error().message;

  // Every count of version 4 past the end: the stage parameters', the interfaces', an
  // interface's pnames', properties' and resources', a name's, a value list's.
  const size_t v4_at = bytes.size() - version_4_bytes(good);
  const size_t stage_count_at = v4_at + 4;
  size_t at = stage_count_at + 4;
  for (const auto& [pname, values] : good.stage_parameters) at += 8 + 4 * values.size();
  const size_t interface_count_at = at;
  const size_t pnames_at = interface_count_at + 8;
  const size_t properties_at = pnames_at + 4 + 8 * good.interfaces[0].parameters.size();
  const size_t resources_at = properties_at + 4 + 4 * good.interfaces[0].properties.size();
  const size_t name_at = resources_at + 4;
  const size_t values_at = name_at + 4 + good.interfaces[0].resources[0].name.size();
  for (size_t where : {stage_count_at, stage_count_at + 8, interface_count_at, pnames_at, properties_at, resources_at,
                       name_at, values_at}) {
    for (uint32_t bad : {0xFFFFFFFFu, 0x40000000u, uint32_t(bytes.size())}) {
      std::vector<uint8_t> b = bytes;
      put_u32(b, where, bad);
      EXPECT_FALSE(gls::wire::decode_program_interface(b).ok()) << "count " << bad << " at byte " << where;
    }
  }
  // The offsets above are right: the counts they name read back as the sample's.
  auto word = [&](size_t where) {
    uint32_t v;
    std::memcpy(&v, &bytes[where], 4);
    return v;
  };
  EXPECT_EQ(word(v4_at), good.linked_stages);
  EXPECT_EQ(word(stage_count_at), good.stage_parameters.size());
  EXPECT_EQ(word(interface_count_at), good.interfaces.size());
  EXPECT_EQ(word(resources_at), good.interfaces[0].resources.size());
  EXPECT_EQ(word(values_at), 1u);
}

}  // namespace
