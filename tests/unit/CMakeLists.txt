# Unit tests: one GoogleTest executable; add your file to the list below (one line each)
# and link what it needs.
add_executable(glstream_unit_tests
  config_test.cpp
)
target_link_libraries(glstream_unit_tests PRIVATE glstream_config GTest::gtest_main)
gtest_discover_tests(glstream_unit_tests PROPERTIES LABELS quick DISCOVERY_TIMEOUT 30)

# The `glstream` command line, run as a user would (needs the binary, the interposer and
# the SPUs that configs/local.toml names, so it is its own executable).
add_executable(glstream_cli_tests cli_test.cpp)
target_link_libraries(glstream_cli_tests PRIVATE glstream_glapi_headers GTest::gtest_main)
target_compile_definitions(glstream_cli_tests PRIVATE
  GLSTREAM_BIN="${PROJECT_BINARY_DIR}/bin/glstream"
  GLS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GLSTREAM_VERSION="${PROJECT_VERSION}")
# Build what the tests run (targets missing from a partial build are skipped; the
# tests that need them fail and say what is missing).
foreach(needed glstream glstream_opengl glstream_spu_render glstream_spu_passthrough)
  if(TARGET ${needed})
    add_dependencies(glstream_cli_tests ${needed})
  endif()
endforeach()
gtest_discover_tests(glstream_cli_tests PROPERTIES LABELS quick DISCOVERY_TIMEOUT 30)
