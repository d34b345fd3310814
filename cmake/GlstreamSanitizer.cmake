# glstream_sanitizer_test_environment(): call at the end of a test folder's CMakeLists.
# In sanitizer builds (GLS_SANITIZE) it gives every test of the folder
#   - GLS_SANITIZER_PRELOAD, the ASan runtime that must precede the instrumented
#     interposer in LD_PRELOAD of programs built without ASan;
#   - with LOADS_MESA, ASAN_OPTIONS=detect_leaks=0: Mesa, LLVM and Xlib keep allocations
#     until exit, and their frames have no frame pointers, so LeakSanitizer can neither
#     tell them from ours nor (with the slow unwinder, too slow for llvmpipe) suppress
#     them. Address and undefined-behaviour checks stay on; tests/unit keeps leak checks.
#     Also allocator_may_return_null=1: Mesa asks malloc for absurd sizes on some invalid
#     arguments and relies on NULL (GL_OUT_OF_MEMORY): dlist.c copies a glMap's points
#     with a negative order before any check. ASan would abort there; glibc returns NULL.
set(GLS_MESA_ASAN_OPTIONS "detect_leaks=0:allocator_may_return_null=1")

function(glstream_sanitizer_test_environment)
  cmake_parse_arguments(ARG "LOADS_MESA" "" "" ${ARGN})
  if(NOT GLS_SANITIZE)
    return()
  endif()
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(NOT tests)
    return()
  endif()
  set(env "GLS_SANITIZER_PRELOAD=${GLS_SANITIZER_PRELOAD}")
  if(ARG_LOADS_MESA)
    list(APPEND env "ASAN_OPTIONS=${GLS_MESA_ASAN_OPTIONS}")
  endif()
  set_property(TEST ${tests} APPEND PROPERTY ENVIRONMENT ${env})
endfunction()

# For gtest_discover_tests(... PROPERTIES ${GLS_MESA_GTEST_PROPERTIES}) of test programs
# that load Mesa themselves (their tests are only known at build time).
set(GLS_MESA_GTEST_PROPERTIES "")
if(GLS_SANITIZE)
  set(GLS_MESA_GTEST_PROPERTIES ENVIRONMENT ASAN_OPTIONS=${GLS_MESA_ASAN_OPTIONS})
endif()
