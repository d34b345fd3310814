# Image tools for the test harness (pngdiff: the image oracle; pngstat: blank-frame check).
add_library(gls_test_png_io STATIC png_io.cpp)
target_include_directories(gls_test_png_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gls_test_png_io PUBLIC PNG::PNG)

foreach(tool pngdiff pngstat)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE gls_test_png_io)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/bin)
endforeach()

# The oracle itself must detect differences: equal, different, tolerance, size
# mismatch and unreadable files are checked against exact exit codes and output.
add_test(NAME tools.pngdiff_selftest
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/pngdiff_selftest.py
          $<TARGET_FILE:pngdiff> $<TARGET_FILE:pngstat>)
set_tests_properties(tools.pngdiff_selftest PROPERTIES LABELS "quick" TIMEOUT 30)
