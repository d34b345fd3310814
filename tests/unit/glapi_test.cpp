// The generated API model against independent sources: the symbols Mesa's libGL exports
// and the enum values of the system's GL headers (compiled in system_gl_values.c).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <set>
#include <string>

#include "glstream/gl_api_info.h"

extern "C" unsigned system_gl_value(const char* name, int* found);

namespace {

std::set<std::string> exported_gl_symbols(const char* library) {
  std::set<std::string> names;
  std::string cmd = std::string("nm -D --defined-only ") + library + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return names;
  char line[512];
  while (std::fgets(line, sizeof line, p)) {
    char type = 0, name[400] = "";
    unsigned long long addr = 0;
    if (std::sscanf(line, "%llx %c %399s", &addr, &type, name) == 3 && type == 'T' && std::strncmp(name, "gl", 2) == 0)
      names.insert(name);
  }
  pclose(p);
  return names;
}

TEST(GlApi, CoversEveryCommandOfTheDesktopGlAbi) {
  auto names = exported_gl_symbols(GLS_SYSTEM_LIBOPENGL);
  ASSERT_GT(names.size(), 1000u) << "could not read the exports of " << GLS_SYSTEM_LIBOPENGL;
  int missing = 0;
  for (const auto& n : names) {
    if (n.rfind("glX", 0) == 0) {
      EXPECT_GE(gls_glx_function_lookup(n.c_str()), 0) << n << " missing from the GLX model";
      continue;
    }
    if (gls_function_lookup(n.c_str()) < 0) {
      ++missing;
      ADD_FAILURE() << n << " is exported by libOpenGL but has no dispatch slot";
    }
  }
  EXPECT_EQ(missing, 0);
}

TEST(GlApi, TableIsCompleteAndConsistent) {
  EXPECT_EQ(GLS_FN_COUNT, GLS_FUNCTION_COUNT);
  for (int i = 0; i < GLS_FUNCTION_COUNT; ++i) {
    ASSERT_EQ(gls_function_lookup(gls_function_table[i].name), i) << gls_function_table[i].name;
  }
  EXPECT_EQ(gls_function_lookup("glTotallyBogusFunctionXYZ"), -1);
  for (const char* own : {"glBarrierCreateCR", "glBarrierExecCR", "glBarrierDestroyCR", "glSemaphoreCreateCR",
                          "glSemaphorePCR", "glSemaphoreVCR", "glSemaphoreDestroyCR"}) {
    int id = gls_function_lookup(own);
    ASSERT_GE(id, 0) << own;
    EXPECT_EQ(gls_function_table[id].origin, GLS_ORIGIN_GLSTREAM) << own;
  }
  EXPECT_EQ(gls_function_table[GLS_FN_glClear].origin, GLS_ORIGIN_CORE);
  EXPECT_EQ(gls_function_table[GLS_FN_glDrawArraysInstancedBaseInstance].origin, GLS_ORIGIN_CORE);
  EXPECT_EQ(gls_function_table[GLS_FN_glBindBufferARB].origin, GLS_ORIGIN_EXTENSION);
}

TEST(GlApi, EnumValuesMatchTheSystemHeaders) {
  int checked = 0;
  for (size_t i = 0; i < gls_enum_count; ++i) {
    int found = 0;
    unsigned v = system_gl_value(gls_enum_table[i].name, &found);
    if (!found) continue;
    ++checked;
    EXPECT_EQ(static_cast<uint32_t>(gls_enum_table[i].value), v) << gls_enum_table[i].name;
  }
  EXPECT_GT(checked, 50);
}

TEST(GlApi, EnumNamesPreferTheGroupAndCoreSpelling) {
  EXPECT_STREQ(gls_enum_name(GL_TRIANGLES, "PrimitiveType"), "GL_TRIANGLES");
  EXPECT_STREQ(gls_enum_name(0, "PrimitiveType"), "GL_POINTS");
  EXPECT_STREQ(gls_enum_name(0x0DE1, nullptr), "GL_TEXTURE_2D");
  EXPECT_STREQ(gls_enum_name(0x8892, nullptr), "GL_ARRAY_BUFFER");  // not GL_ARRAY_BUFFER_ARB
  int found = 0;
  EXPECT_EQ(gls_enum_value("GL_LINE", &found), 0x1B01u);
  EXPECT_EQ(found, 1);
  gls_enum_value("GL_NOT_AN_ENUM", &found);
  EXPECT_EQ(found, 0);
}

}  // namespace
