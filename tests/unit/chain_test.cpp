// Chains: back-to-front building, inheritance from the super SPU without indirection,
// the wireframe template, generic interception (print) and empty-slot reporting.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "glstream/chain.h"
#include "test_registry.h"

namespace {

std::vector<std::string>& recorder() {
  auto lib = gls::test::registry().open("test_recorder");
  EXPECT_TRUE(lib.ok());
  auto fn = reinterpret_cast<std::vector<std::string>* (*)()>(dlsym(lib.value()->handle, "recorder_log"));
  return *fn();
}

std::unique_ptr<gls::Chain> build(std::initializer_list<const char*> spus) {
  auto chain = gls::Chain::build(gls::test::node_with(spus), gls::test::registry(), {});
  EXPECT_TRUE(chain.ok()) << chain.error().message;
  return chain.ok() ? std::move(chain.value()) : nullptr;
}

TEST(Chain, InheritedSlotsAreTheChildsFunctionItself) {
  auto chain = build({"wireframe", "test_recorder"});
  ASSERT_TRUE(chain);
  auto lib = gls::test::registry().open("test_recorder");
  // The recorder's own table is the head's child; find its glClear through a fresh chain.
  auto alone = build({"passthrough", "test_recorder"});
  ASSERT_TRUE(alone);
  EXPECT_EQ(reinterpret_cast<void*>(chain->head()->glClear), reinterpret_cast<void*>(alone->head()->glClear));
  EXPECT_NE(reinterpret_cast<void*>(chain->head()->glPolygonMode), reinterpret_cast<void*>(alone->head()->glPolygonMode));
  recorder().clear();
  chain->head()->glClear(GL_COLOR_BUFFER_BIT);
  ASSERT_EQ(recorder().size(), 1u);
  EXPECT_EQ(recorder()[0], "glClear 16384");
}

TEST(Chain, WireframeForcesLinesAndDiscardsAppPolygonMode) {
  auto chain = build({"wireframe", "test_recorder"});
  ASSERT_TRUE(chain);
  recorder().clear();
  chain->head()->glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  EXPECT_TRUE(recorder().empty());
  chain->head()->glsMakeCurrent(1, 1, 3);
  ASSERT_EQ(recorder().size(), 2u);
  EXPECT_EQ(recorder()[0], "glsMakeCurrent 1 1 3");
  EXPECT_EQ(recorder()[1], "glPolygonMode " + std::to_string(GL_FRONT_AND_BACK) + " " + std::to_string(GL_LINE));
  recorder().clear();
  chain->head()->glsMakeCurrent(0, 0, 0);  // release: nothing to force
  EXPECT_EQ(recorder().size(), 1u);
}

TEST(Chain, PassthroughCannotEndAChain) {
  auto chain = gls::Chain::build(gls::test::node_with({"wireframe"}), gls::test::registry(), {});
  ASSERT_FALSE(chain.ok());
  EXPECT_NE(chain.error().message.find("test.toml:7"), std::string::npos) << chain.error().message;
  EXPECT_NE(chain.error().message.find("nothing follows it"), std::string::npos) << chain.error().message;
}

TEST(Chain, EmptySlotsReportInsteadOfCrashing) {
  auto chain = build({"test_recorder"});
  ASSERT_TRUE(chain);
  recorder().clear();
  chain->head()->glFlush();  // the recorder does not implement it
  EXPECT_EQ(chain->head()->glGetError(), 0u);
  EXPECT_TRUE(recorder().empty());
}

class Print : public ::testing::Test {
 protected:
  std::string file = ::testing::TempDir() + "/print_test.txt";
  std::unique_ptr<gls::Chain> chain;
  void SetUp() override {
    auto node = gls::test::node_with({"print", "test_recorder"});
    node.chain[0].options["file"] = gls::config::Value{file, {"test.toml", 8}};
    auto built = gls::Chain::build(node, gls::test::registry(), {});
    ASSERT_TRUE(built.ok()) << built.error().message;
    chain = std::move(built.value());
    recorder().clear();
  }
  std::vector<std::string> printed() {
    chain.reset();  // destroy flushes and closes the file
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }
};

TEST_F(Print, DecodesEnumsBitfieldsAndForwardsArgumentsExactly) {
  const GlsDispatch* d = chain->head();
  d->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  d->glClearColor(0.1f, 0.25f, 1e-7f, 1.0f);
  d->glClearDepth(0.123456789012345678);
  GLfloat position[4] = {1.5f, 2, 3, 0};
  d->glLightfv(GL_LIGHT0, GL_POSITION, position);
  ASSERT_EQ(recorder().size(), 4u);
  EXPECT_EQ(recorder()[1], "glClearColor 0.100000001 0.25 1.00000001e-07 1");
  EXPECT_EQ(recorder()[2], "glClearDepth 0.12345678901234568");
  auto lines = printed();
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "glClear(mask=GL_DEPTH_BUFFER_BIT|GL_COLOR_BUFFER_BIT)");
  EXPECT_EQ(lines[1], "glClearColor(red=0.1, green=0.25, blue=1e-07, alpha=1)");
  EXPECT_EQ(lines[3].rfind("glLightfv(light=GL_LIGHT0, pname=GL_POSITION, params=", 0), 0u) << lines[3];
}

TEST_F(Print, ReturnValuesComeBackAndArePrinted) {
  const GlsDispatch* d = chain->head();
  EXPECT_STREQ(reinterpret_cast<const char*>(d->glGetString(GL_VERSION)), "recorder 1.0");
  EXPECT_EQ(d->glIsEnabled(GL_DEPTH_TEST), GL_TRUE);
  EXPECT_EQ(d->glGetUniformLocation(7, "u_color"), -5);
  auto lines = printed();
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "glGetString(name=GL_VERSION) = \"recorder 1.0\"");
  EXPECT_EQ(lines[1], "glIsEnabled(cap=GL_DEPTH_TEST) = GL_TRUE");
  EXPECT_EQ(lines[2], "glGetUniformLocation(program=7, name=\"u_color\") = -5");
}

TEST(PrintOptions, UnknownCommandInOnlyIsAnError) {
  auto node = gls::test::node_with({"print", "test_recorder"});
  node.chain[0].options["only"] = gls::config::Value{std::string("glClear,glNoSuchThing"), {"test.toml", 9}};
  auto built = gls::Chain::build(node, gls::test::registry(), {});
  ASSERT_FALSE(built.ok());
  EXPECT_NE(built.error().message.find("'glNoSuchThing' is not a command"), std::string::npos) << built.error().message;
}

}  // namespace
