// The fixture of the object-state tests: a tracker fed through the tracking dispatch
// and a real Mesa context (context 0 of open_real_gl) behind it, compared step by step.
#pragma once
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <utility>

#include "state_oracle.h"

namespace gls::state::test {

class TrackedMesaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(open_real_gl(real, 1, error)) << error;
    gl = &real.mesa->gl();
    t = fresh_context();
    current_tracking() = {&t, gl};
  }
  void TearDown() override { current_tracking() = {}; }
  // The tracker and Mesa agree on the last call's error and on the tracked state; each
  // test's expect_same adds its objects.
  void expect_same_error_and_state(const char* step) {
    EXPECT_EQ(gl->glGetError(), t.get_error()) << step;
    EXPECT_EQ(compare_state(*gl, t), "") << step;
  }
  // The tracker's limits (Limits' defaults) are the real GL's.
  void expect_limits_as_mesa(std::initializer_list<std::pair<GLenum, int>> limits) {
    for (auto [pname, mine] : limits) {
      GLint mesa = -1;
      gl->glGetIntegerv(pname, &mesa);
      EXPECT_EQ(mesa, mine) << gls_enum_name(pname, nullptr);
    }
  }
  RealGl real;
  const GlsDispatch* gl = nullptr;
  Context t;
  const GlsDispatch* track = tracking_table();
};

}  // namespace gls::state::test
