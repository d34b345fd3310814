// A registry over the real SPUs of this build plus the test SPUs in tests/unit/spus.
#pragma once
#include "glstream/chain.h"

namespace gls::test {

inline SpuRegistry& registry() {
  static SpuRegistry r({GLS_TEST_SPU_DIR, GLS_BUILD_SPU_DIR});
  return r;
}

inline config::NodeSpec node_with(std::initializer_list<const char*> spus) {
  config::NodeSpec node;
  node.name = "test";
  for (const char* s : spus) node.chain.push_back(config::SpuSpec{s, {}, {"test.toml", 7}});
  return node;
}

}  // namespace gls::test
