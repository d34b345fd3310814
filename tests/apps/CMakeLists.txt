# Native GL test programs: the oracle glstream's output is compared against.
# They are ordinary GL apps (they include <GL/gl.h> and link libGL), unlike
# everything else in the project.
# Link libGL.so.1 (pkg-config `gl`), like glxgears and most real apps, rather than
# CMake's GLVND split libOpenGL + libGLX.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLS_TEST_LIBGL REQUIRED IMPORTED_TARGET gl)

set(GLS_TEST_BIN_DIR ${PROJECT_BINARY_DIR}/tests/bin)
set(GLS_TEST_HARNESS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../harness)

add_library(gls_test_app_common STATIC app_common.cpp gl_program.cpp)
target_include_directories(gls_test_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gls_test_app_common PUBLIC PkgConfig::GLS_TEST_LIBGL X11::X11 PNG::PNG
                      Threads::Threads)

set(GLS_TEST_APPS
  immediate_lighting
  vertex_arrays
  textures
  display_lists
  core33
  two_threads
  draw_id)
# An odd width makes the rows of the RGBA readback (GL_PACK_ALIGNMENT 8) padded,
# so the stream has to carry pack state right; non-square catches swapped sizes.
set(GLS_TEST_APP_SIZE 253x197)
# Exported for tests/integration.
set(GLS_TEST_APPS ${GLS_TEST_APPS} PARENT_SCOPE)
set(GLS_TEST_APP_SIZE ${GLS_TEST_APP_SIZE} PARENT_SCOPE)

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
            -- $<TARGET_FILE:${app}> --frames 5 --size ${GLS_TEST_APP_SIZE})
  set_tests_properties(apps.native_determinism.${app} PROPERTIES LABELS "quick" TIMEOUT 60)
endforeach()

# The wireframe oracle must really differ from the filled picture, otherwise the
# wireframe comparison in tests/integration could not fail.
foreach(app ${GLS_TEST_APPS})
  add_test(NAME apps.polygon_mode_line_differs.${app}
    COMMAND ${GLS_TEST_HARNESS_DIR}/with-xvfb
            ${GLS_TEST_HARNESS_DIR}/compare-native --against-native --expect-different
            --native-args "--polygon-mode line" --pngdiff $<TARGET_FILE:pngdiff>
            -- $<TARGET_FILE:${app}> --frames 2 --size ${GLS_TEST_APP_SIZE})
  set_tests_properties(apps.polygon_mode_line_differs.${app} PROPERTIES
    LABELS "quick" TIMEOUT 60)
endforeach()

glstream_sanitizer_test_environment(LOADS_MESA)
