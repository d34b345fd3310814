# Unit tests: one GoogleTest executable, glstream_unit_tests, for every unit test; add
# your file to its list below (one line each) and link what it needs.
add_executable(glstream_unit_tests
  chain_test.cpp
  config_test.cpp
  glapi_test.cpp
  loader_test.cpp
  system_gl_values.c
)
target_link_libraries(glstream_unit_tests PRIVATE glstream_config glstream_spu_loader glstream_glapi
  GTest::gtest_main ${CMAKE_DL_LIBS})

# Test SPUs live apart from the real ones, so `glstream spu list` never shows them.
set(test_spu_dir ${PROJECT_BINARY_DIR}/tests/spu)
foreach(spu recorder bad_abi options)
  glstream_add_spu(test_${spu} NO_INSTALL SOURCES spus/${spu}.cpp)
  set_target_properties(glstream_spu_test_${spu} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_spu_dir})
  add_dependencies(glstream_unit_tests glstream_spu_test_${spu})
endforeach()
foreach(spu passthrough print wireframe)
  if(TARGET glstream_spu_${spu})
    add_dependencies(glstream_unit_tests glstream_spu_${spu})
  endif()
endforeach()
# glvnd's libOpenGL exports the desktop GL ABI only (libGL.so.1 adds GLES commands).
find_library(GLS_SYSTEM_LIBOPENGL NAMES libOpenGL.so.0 OpenGL REQUIRED)
target_compile_definitions(glstream_unit_tests PRIVATE
  GLS_TEST_SPU_DIR="${test_spu_dir}"
  GLS_BUILD_SPU_DIR="${PROJECT_BINARY_DIR}/${GLS_SPU_SUBDIR}"
  GLS_SYSTEM_LIBOPENGL="${GLS_SYSTEM_LIBOPENGL}")
gtest_discover_tests(glstream_unit_tests PROPERTIES LABELS quick DISCOVERY_TIMEOUT 30)

# The `glstream` command line, run as a user would (needs the binary, the interposer and
# the SPUs that configs/local.toml names, so it is its own executable).
add_executable(glstream_cli_tests cli_test.cpp)
target_link_libraries(glstream_cli_tests PRIVATE glstream_glapi_headers GTest::gtest_main)
target_compile_definitions(glstream_cli_tests PRIVATE
  GLSTREAM_BIN="${PROJECT_BINARY_DIR}/bin/glstream"
  GLS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GLSTREAM_VERSION="${PROJECT_VERSION}"
  GLS_SANITIZER_PRELOAD="${GLS_SANITIZER_PRELOAD}")
# Build what the tests run (targets missing from a partial build are skipped; the
# tests that need them fail and say what is missing).
foreach(needed glstream glstream_opengl glstream_spu_render glstream_spu_passthrough)
  if(TARGET ${needed})
    add_dependencies(glstream_cli_tests ${needed})
  endif()
endforeach()
gtest_discover_tests(glstream_cli_tests PROPERTIES LABELS quick DISCOVERY_TIMEOUT 30)
