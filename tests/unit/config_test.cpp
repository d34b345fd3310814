// config: the schema reader and --set overrides. Every schema error must name the line
// the user has to fix, so the tests check the exact file:line prefix.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "glstream/config.h"

namespace gls::config {
namespace {

const char* kGood = R"(# a local restyle
[[nodes]]
name = "app"
kind = "app"
count = 2

  [[nodes.spus]]
  spu = "wireframe"
  width = 2
  color = [1.0, 0.5, 0]
  smooth = true
  label = "lines"

  [[nodes.spus]]
  spu = "render"
  scale = 0.25

[[nodes]]
name = "wall"
kind = "server"
host = "node7"
  [[nodes.spus]]
  spu = "render"

[[edges]]
from = "app"
to = "wall"
)";

Config parse_ok(const std::string& text) {
  auto c = parse(text, "t.toml");
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
  return c.ok() ? std::move(c.value()) : Config{};
}

std::string parse_error(const std::string& text) {
  auto c = parse(text, "t.toml");
  EXPECT_FALSE(c.ok()) << "expected an error for:\n" << text;
  return c.ok() ? std::string() : c.error().message;
}

TEST(ConfigParse, GoodFileKeepsStructureTypesAndLines) {
  Config c = parse_ok(kGood);
  EXPECT_EQ(c.file, "t.toml");
  ASSERT_EQ(c.nodes.size(), 2u);
  const NodeSpec& app = c.nodes[0];
  EXPECT_EQ(app.name, "app");
  EXPECT_EQ(app.kind, NodeKind::App);
  EXPECT_EQ(app.count, 2);
  EXPECT_EQ(app.host, "localhost");
  EXPECT_EQ(app.where.describe(), "t.toml:2");
  ASSERT_EQ(app.chain.size(), 2u);
  EXPECT_EQ(app.chain[0].spu, "wireframe");
  EXPECT_EQ(app.chain[0].where.describe(), "t.toml:7");
  EXPECT_EQ(app.chain[1].spu, "render");
  EXPECT_EQ(app.chain[0].options.count("spu"), 0u);

  const auto& o = app.chain[0].options;
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(std::get<int64_t>(o.at("width").data), 2);
  EXPECT_EQ(o.at("width").type_name(), "integer");
  EXPECT_EQ(o.at("width").where.describe(), "t.toml:9");
  EXPECT_EQ(o.at("color").type_name(), "array");
  const auto& color = std::get<ValueList>(o.at("color").data);
  ASSERT_EQ(color.size(), 3u);
  EXPECT_EQ(color[0].type_name(), "float");
  EXPECT_EQ(color[2].type_name(), "integer");  // integers stay integers
  EXPECT_EQ(o.at("color").to_string(), "[1.0, 0.5, 0]");
  EXPECT_EQ(o.at("smooth").to_string(), "true");
  EXPECT_EQ(o.at("label").to_string(), "\"lines\"");
  EXPECT_EQ(o.at("label").where.line, 12);
  EXPECT_DOUBLE_EQ(std::get<double>(app.chain[1].options.at("scale").data), 0.25);

  const NodeSpec& wall = c.nodes[1];
  EXPECT_EQ(wall.kind, NodeKind::Server);
  EXPECT_EQ(wall.host, "node7");
  EXPECT_EQ(wall.count, 1);
  ASSERT_EQ(c.edges.size(), 1u);
  EXPECT_EQ(c.edges[0].from, "app");
  EXPECT_EQ(c.edges[0].to, "wall");
  EXPECT_EQ(c.edges[0].where.describe(), "t.toml:25");
  EXPECT_EQ(c.find_node("wall"), &c.nodes[1]);
  EXPECT_EQ(c.find_node("nope"), nullptr);
}

TEST(ConfigParse, LargeIntegersStayExact) {
  Config c = parse_ok("[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='x'\nbig = 9007199254740993\n");
  EXPECT_EQ(std::get<int64_t>(c.nodes[0].chain[0].options.at("big").data), 9007199254740993LL);
}

TEST(ConfigParse, InlineTablesWork) {
  Config c = parse_ok("nodes = [{ name = 'a', spus = [{ spu = 'render' }] }]\n");
  ASSERT_EQ(c.nodes.size(), 1u);
  EXPECT_EQ(c.nodes[0].chain[0].spu, "render");
}

TEST(ConfigParse, TomlSyntaxErrorNamesLine) {
  std::string e = parse_error("[[nodes]]\nname = 'a'\ncount = = 3\n");
  EXPECT_EQ(e.rfind("t.toml:3: ", 0), 0u) << e;
}

TEST(ConfigParse, UnknownTopLevelKey) {
  std::string e = parse_error("[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\n[[servers]]\nname='b'\n");
  EXPECT_EQ(e, "t.toml:5: unknown top-level key 'servers' (expected nodes, edges)");
}

TEST(ConfigParse, UnknownNodeKey) {
  std::string e = parse_error("[[nodes]]\nname='a'\ncolour='red'\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_EQ(e, "t.toml:3: unknown node key 'colour' (expected name, kind, count, start_ranks, host, spus)");
}

TEST(ConfigParse, MissingNodeName) {
  std::string e = parse_error("[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\n\n[[nodes]]\nkind='app'\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_EQ(e, "t.toml:6: node without a 'name'");
}

TEST(ConfigParse, DuplicateNodeName) {
  std::string e = parse_error("[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\n[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_EQ(e, "t.toml:5: duplicate node name 'a' (first defined at t.toml:1)");
}

TEST(ConfigParse, BadNodeName) {
  std::string e = parse_error("[[nodes]]\nname='a.b'\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_EQ(e.rfind("t.toml:2: node name 'a.b' must be", 0), 0u) << e;
}

TEST(ConfigParse, BadKind) {
  std::string e = parse_error("[[nodes]]\nname='a'\nkind='client'\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_EQ(e, "t.toml:3: node kind 'client' is not app or server");
}

TEST(ConfigParse, CountBelowOne) {
  std::string e = parse_error("[[nodes]]\nname='a'\ncount=0\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_EQ(e, "t.toml:3: node count 0 must be at least 1");
}

TEST(ConfigParse, StartRanksIsLauncherOrProgram) {
  std::string e = parse_error("[[nodes]]\nname='a'\ncount=2\nstart_ranks='mpi'\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_EQ(e, "t.toml:4: node start_ranks 'mpi' is not launcher or program (an mpirun/srun that starts the ranks)");
}

TEST(ConfigParse, CountWrongType) {
  std::string e = parse_error("[[nodes]]\nname='a'\ncount='2'\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_EQ(e, "t.toml:3: node 'count' must be an integer, not a string");
}

TEST(ConfigParse, NameWrongType) {
  std::string e = parse_error("[[nodes]]\nname=3\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_NE(e.find("t.toml:2: node 'name' must be a string, not an integer"), std::string::npos) << e;
}

TEST(ConfigParse, SpuEntryWithoutSpu) {
  std::string e = parse_error("[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\n[[nodes.spus]]\nwidth=3\n");
  EXPECT_EQ(e, "t.toml:5: SPU entry of node 'a' without 'spu' (the SPU's name)");
}

TEST(ConfigParse, NodeWithoutSpus) {
  std::string e = parse_error("[[nodes]]\nname='a'\n");
  EXPECT_EQ(e, "t.toml:1: node 'a' has no SPU chain (add [[nodes.spus]] entries)");
}

TEST(ConfigParse, TableOptionIsRefused) {
  std::string e = parse_error("[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\nsub = { x = 1 }\n");
  EXPECT_EQ(e.rfind("t.toml:5: option 'sub' cannot be a table", 0), 0u) << e;
}

TEST(ConfigParse, EdgeToUnknownNode) {
  std::string e = parse_error(
      "[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\n\n[[edges]]\nfrom='a'\nto='b'\n");
  EXPECT_EQ(e, "t.toml:6: edge names unknown node 'b'");
}

TEST(ConfigParse, EdgeUnknownKeyAndMissingEnd) {
  std::string e = parse_error(
      "[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\n[[edges]]\nfrom='a'\nvia='x'\n");
  EXPECT_EQ(e, "t.toml:5: edge without 'to'\nt.toml:7: unknown edge key 'via' (expected from, to)");
}

TEST(ConfigParse, CycleIsRefused) {
  std::string e = parse_error(
      "[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\n[[nodes]]\nname='b'\n[[nodes.spus]]\nspu='r'\n"
      "[[edges]]\nfrom='a'\nto='b'\n[[edges]]\nfrom='b'\nto='a'\n");
  EXPECT_EQ(e, "t.toml:12: edge b -> a closes a cycle (the node graph must be acyclic)");
}

TEST(ConfigParse, ReportsAllErrorsSortedByLine) {
  std::string e = parse_error("[[nodes]]\nname='a'\nzzz=1\naaa=2\ncount=-1\n[[nodes.spus]]\nspu='r'\n");
  EXPECT_EQ(e,
            "t.toml:3: unknown node key 'zzz' (expected name, kind, count, start_ranks, host, spus)\n"
            "t.toml:4: unknown node key 'aaa' (expected name, kind, count, start_ranks, host, spus)\n"
            "t.toml:5: node count -1 must be at least 1");
}

TEST(ConfigParse, EmptyFileNeedsNodes) {
  std::string e = parse_error("");
  EXPECT_EQ(e, "t.toml:1: no [[nodes]]: a config needs at least one node");
}

TEST(ConfigLoad, MissingFileNamesIt) {
  auto c = load("/nonexistent/x.toml");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message.rfind("cannot read config /nonexistent/x.toml: ", 0), 0u) << c.error().message;
}

TEST(ConfigLoad, ReadsFileAndNamesItInLocations) {
  auto path = std::filesystem::temp_directory_path() / ("glstream_config_test_" + std::to_string(::getpid()) + ".toml");
  { std::ofstream(path) << kGood; }
  auto c = load(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->nodes[0].chain[0].options.at("width").where.describe(), path.string() + ":9");
}

TEST(Location, Describe) {
  EXPECT_EQ((Location{"a.toml", 3}).describe(), "a.toml:3");
  EXPECT_EQ((Location{"--set", 0}).describe(), "--set");
  EXPECT_EQ(Location{}.describe(), "default");
}

TEST(Value, ToStringIsConfigSyntax) {
  Value s{std::string("a\"b\\c\n"), {}};
  EXPECT_EQ(s.to_string(), R"("a\"b\\c\n")");
  EXPECT_EQ((Value{2.0, {}}).to_string(), "2.0");
  EXPECT_EQ((Value{1e300, {}}).to_string(), "1e+300");
  EXPECT_EQ((Value{int64_t{-5}, {}}).to_string(), "-5");
  EXPECT_EQ((Value{false, {}}).to_string(), "false");
  // Round trip: what to_string writes, parse reads back as the same value.
  Config c = parse_ok("[[nodes]]\nname='a'\n[[nodes.spus]]\nspu='r'\nv = " + s.to_string() + "\n");
  EXPECT_EQ(std::get<std::string>(c.nodes[0].chain[0].options.at("v").data), "a\"b\\c\n");
}

class ConfigOverride : public ::testing::Test {
 protected:
  Config config = parse_ok(kGood);
  const Value& option(int node, int spu, const std::string& name) {
    return config.nodes.at(node).chain.at(spu).options.at(name);
  }
};

TEST_F(ConfigOverride, SpuOptionEverywhereWithTomlValue) {
  ASSERT_TRUE(apply_override(config, "render.scale=2").ok());
  EXPECT_EQ(std::get<int64_t>(option(0, 1, "scale").data), 2);
  EXPECT_EQ(std::get<int64_t>(option(1, 0, "scale").data), 2);  // the server's render too
  EXPECT_EQ(option(0, 1, "scale").where.describe(), "--set");
}

TEST_F(ConfigOverride, NodeSpuOptionOnlyThatNode) {
  ASSERT_TRUE(apply_override(config, "wall.render.backend=osmesa").ok());
  EXPECT_EQ(std::get<std::string>(option(1, 0, "backend").data), "osmesa");  // bare word
  EXPECT_EQ(config.nodes[0].chain[1].options.count("backend"), 0u);
}

TEST_F(ConfigOverride, ValueKinds) {
  ASSERT_TRUE(apply_override(config, "wireframe.color=[0, 1, 0]").ok());
  EXPECT_EQ(option(0, 0, "color").to_string(), "[0, 1, 0]");
  ASSERT_TRUE(apply_override(config, "wireframe.smooth=false").ok());
  EXPECT_EQ(option(0, 0, "smooth").to_string(), "false");
  ASSERT_TRUE(apply_override(config, "wireframe.label=\"a b\"").ok());
  EXPECT_EQ(std::get<std::string>(option(0, 0, "label").data), "a b");
  ASSERT_TRUE(apply_override(config, "wireframe.label=out/%05d.png").ok());
  EXPECT_EQ(std::get<std::string>(option(0, 0, "label").data), "out/%05d.png");
  ASSERT_TRUE(apply_override(config, "wireframe.label=").ok());
  EXPECT_EQ(std::get<std::string>(option(0, 0, "label").data), "");
  ASSERT_TRUE(apply_override(config, "wireframe.width=1.5").ok());
  EXPECT_EQ(option(0, 0, "width").type_name(), "float");
  ASSERT_TRUE(apply_override(config, "wireframe.text=a=b").ok());  // first '=' splits
  EXPECT_EQ(std::get<std::string>(option(0, 0, "text").data), "a=b");
}

TEST_F(ConfigOverride, Errors) {
  auto r = apply_override(config, "blur.radius=3");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "--set blur.radius=3: no SPU 'blur' in t.toml");
  r = apply_override(config, "wall.wireframe.width=3");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "--set wall.wireframe.width=3: node 'wall' has no SPU 'wireframe'");
  r = apply_override(config, "nowhere.render.scale=3");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "--set nowhere.render.scale=3: no node 'nowhere' in t.toml");
  for (const char* bad : {"render", "render.scale", "scale=3", "a.b.c.d=1", ".x=1", "render.=1"}) {
    r = apply_override(config, bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find("expected SPU.OPTION=VALUE"), std::string::npos) << r.error().message;
  }
  r = apply_override(config, "render.spu=print");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "--set render.spu=print: 'spu' is the SPU's name, not an option");
  r = apply_override(config, "render.sub={ a = 1 }");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("table"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace gls::config
