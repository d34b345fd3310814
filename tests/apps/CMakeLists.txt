# Native GL test programs: the oracle glstream's output is compared against.
# They are ordinary GL apps (they include <GL/gl.h> and link libGL), unlike
# everything else in the project.
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)

set(GLS_TEST_BIN_DIR ${PROJECT_BINARY_DIR}/tests/bin)
set(GLS_TEST_HARNESS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../harness)

add_library(gls_test_app_common STATIC app_common.cpp)
target_include_directories(gls_test_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gls_test_app_common PUBLIC OpenGL::GL OpenGL::GLX X11::X11 PNG::PNG
                      Threads::Threads)

set(GLS_TEST_APPS
  immediate_lighting
  vertex_arrays
  textures
  display_lists
  core33
  two_threads)
# Exported for tests/integration.
set(GLS_TEST_APPS ${GLS_TEST_APPS} PARENT_SCOPE)

foreach(app ${GLS_TEST_APPS})
  add_executable(${app} ${app}.cpp)
  target_link_libraries(${app} PRIVATE gls_test_app_common)
  set_target_properties(${app} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${GLS_TEST_BIN_DIR})
endforeach()

# Native determinism: each app run twice natively must give identical images,
# otherwise it cannot serve as an oracle for glstream.
foreach(app ${GLS_TEST_APPS})
  add_test(NAME apps.native_determinism.${app}
    COMMAND ${GLS_TEST_HARNESS_DIR}/with-xvfb
            ${GLS_TEST_HARNESS_DIR}/compare-native --determinism
            --pngdiff $<TARGET_FILE:pngdiff>
            -- $<TARGET_FILE:${app}> --frames 5 --size 256x256)
  set_tests_properties(apps.native_determinism.${app} PROPERTIES LABELS "quick" TIMEOUT 60)
endforeach()

# The wireframe oracle must really differ from the filled picture (otherwise the
# wireframe comparison in tests/integration could not fail).
add_test(NAME apps.polygon_mode_line_differs.immediate_lighting
  COMMAND ${GLS_TEST_HARNESS_DIR}/with-xvfb
          ${GLS_TEST_HARNESS_DIR}/compare-native --expect-different
          --pngdiff $<TARGET_FILE:pngdiff> --native-args "--polygon-mode line"
          -- $<TARGET_FILE:immediate_lighting> --frames 2)
set_tests_properties(apps.polygon_mode_line_differs.immediate_lighting PROPERTIES
  LABELS "quick" TIMEOUT 60)
