// The loader: finding SPUs, refusing foreign ones, validating options.
#include <gtest/gtest.h>

#include "glstream/chain.h"
#include "test_registry.h"

using gls::config::Location;
using gls::config::Value;

namespace {

TEST(SpuRegistry, FindsBuiltSpusByName) {
  auto names = gls::test::registry().available();
  for (const char* expected : {"passthrough", "print", "wireframe", "test_recorder"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  auto lib = gls::test::registry().open("wireframe");
  ASSERT_TRUE(lib.ok()) << lib.error().message;
  EXPECT_STREQ(lib.value()->descriptor->super_name, "passthrough");
}

TEST(SpuRegistry, UnknownSpuNamesWhatExists) {
  auto lib = gls::test::registry().open("no_such_spu");
  ASSERT_FALSE(lib.ok());
  EXPECT_NE(lib.error().message.find("no SPU named 'no_such_spu'"), std::string::npos) << lib.error().message;
  EXPECT_NE(lib.error().message.find("wireframe"), std::string::npos) << lib.error().message;
}

TEST(SpuRegistry, RefusesOtherAbiVersionNamingBoth) {
  auto lib = gls::test::registry().open("test_bad_abi");
  ASSERT_FALSE(lib.ok());
  const std::string& m = lib.error().message;
  EXPECT_NE(m.find("SPU 'test_bad_abi'"), std::string::npos) << m;
  EXPECT_NE(m.find("libglstream_spu_test_bad_abi.so"), std::string::npos) << m;
  EXPECT_NE(m.find("version " + std::to_string(GLS_SPU_ABI_VERSION + 41)), std::string::npos) << m;
  EXPECT_NE(m.find("version " + std::to_string(GLS_SPU_ABI_VERSION) + ";"), std::string::npos) << m;
}

class Options : public ::testing::Test {
 protected:
  const GlsSpuDescriptor& spu() {
    auto lib = gls::test::registry().open("test_options");
    EXPECT_TRUE(lib.ok());
    return *lib.value()->descriptor;
  }
  static Value at(Value v, int line) {
    v.where = Location{"my.toml", line};
    return v;
  }
  const GlsHost* host = gls::host_services();
};

TEST_F(Options, DefaultsFillEveryOption) {
  auto o = gls::validate_options(spu(), {}, Location{"my.toml", 3});
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_EQ(host->option_bool(o.value().get(), "flag"), 1);
  EXPECT_EQ(host->option_int(o.value().get(), "level"), 3);
  EXPECT_DOUBLE_EQ(host->option_float(o.value().get(), "scale"), 0.5);
  EXPECT_STREQ(host->option_string(o.value().get(), "path"), "out.png");
  EXPECT_STREQ(host->option_string(o.value().get(), "mode"), "fast");
  int64_t g[4] = {};
  ASSERT_EQ(host->option_ints(o.value().get(), "geometry", g, 4), 4u);
  EXPECT_EQ(g[3], 4);
  EXPECT_EQ(host->option_floats(o.value().get(), "weights", nullptr, 0), 0u);
}

TEST_F(Options, GivenValuesWinAndIntegersServeAsFloats) {
  std::map<std::string, Value> given{{"scale", at(Value{int64_t{2}}, 4)}, {"mode", at(Value{std::string("exact")}, 5)}};
  auto o = gls::validate_options(spu(), given, Location{"my.toml", 3});
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_DOUBLE_EQ(host->option_float(o.value().get(), "scale"), 2.0);
  EXPECT_STREQ(host->option_string(o.value().get(), "mode"), "exact");
}

TEST_F(Options, UnknownOptionNamesSpuOptionFileAndLine) {
  std::map<std::string, Value> given{{"levle", at(Value{int64_t{2}}, 12)}};
  auto o = gls::validate_options(spu(), given, Location{"my.toml", 3});
  ASSERT_FALSE(o.ok());
  const std::string& m = o.error().message;
  EXPECT_EQ(m.rfind("my.toml:12: SPU 'test_options' has no option 'levle'", 0), 0u) << m;
  EXPECT_NE(m.find("level"), std::string::npos) << m;
}

TEST_F(Options, WrongTypeRangeChoiceAndCountAreErrors) {
  struct Case {
    const char* option;
    Value value;
    const char* expected;
  };
  std::vector<Case> cases = {
      {"flag", Value{std::string("yes")}, "my.toml:9: SPU 'test_options' option 'flag': expected boolean"},
      {"level", Value{int64_t{11}}, "my.toml:9: SPU 'test_options' option 'level': 11 is out of range [0, 10]"},
      {"level", Value{1.5}, "option 'level': expected integer, got float"},
      {"mode", Value{std::string("slow")}, "option 'mode': 'slow' is not one of fast|exact"},
      {"geometry", Value{gls::config::ValueList{Value{int64_t{1}}}}, "option 'geometry': expected 4 values, got 1"},
  };
  for (auto& c : cases) {
    std::map<std::string, Value> given{{c.option, at(c.value, 9)}};
    auto o = gls::validate_options(spu(), given, Location{"my.toml", 3});
    ASSERT_FALSE(o.ok()) << c.option;
    EXPECT_NE(o.error().message.find(c.expected), std::string::npos) << o.error().message;
  }
}

}  // namespace
