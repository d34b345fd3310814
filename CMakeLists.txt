cmake_minimum_required(VERSION 3.25)
project(glstream VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(GLS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLS_BUILD_TESTS "Build the test suite" ON)
option(GLS_BUILD_BENCH "Build the benchmark programs" ON)

set(GLS_SANITIZER_PRELOAD "")
if(GLS_SANITIZE)
  # -O1 -g1: what ASan recommends, and line tables are all its reports need; full debug
  # info made the generated packer alone take 80 s to compile on CI's two cores.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
  # A preloaded, instrumented interposer needs ASan's runtime loaded first in programs
  # built without it (glxgears, sh): tests put this before it in LD_PRELOAD, and the
  # launcher does the same at run time.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE GLS_SANITIZER_PRELOAD OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
# Line tables only (file:line in backtraces and sanitizer reports) unless asked for more:
# full debug info made files compile 15-35 % slower. -g1 comes after
# CMAKE_CXX_FLAGS_RELWITHDEBINFO's -g on the command line, so it wins.
set(GLS_DEBUG_INFO lines CACHE STRING "Debug info of RelWithDebInfo builds: lines (-g1) or full (-g)")
set_property(CACHE GLS_DEBUG_INFO PROPERTY STRINGS lines full)
if(NOT GLS_DEBUG_INFO MATCHES "^(lines|full)$")
  message(FATAL_ERROR "GLS_DEBUG_INFO is '${GLS_DEBUG_INFO}': use lines or full")
endif()
if(CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo" AND GLS_DEBUG_INFO STREQUAL "lines" AND NOT GLS_SANITIZE)
  add_compile_options(-g1)
endif()
# Designated initializers leave optional descriptor fields out on purpose.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

# Layout of the build tree mirrors the install tree, so everything finds everything
# relative to itself: bin/glstream, lib/glstream/<libs>, lib/glstream/spu/<SPUs>.
set(GLS_LIB_SUBDIR lib/glstream)
set(GLS_SPU_SUBDIR lib/glstream/spu)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${GLS_LIB_SUBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/archive)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib/glstream")

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(X11 REQUIRED)
pkg_check_modules(FFI REQUIRED IMPORTED_TARGET libffi)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)

include(cmake/GlstreamSpu.cmake)
include(cmake/GlstreamSanitizer.cmake)

# Before the components: some keep their tests next to their code (spu/render/tests).
if(GLS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(glapi)
add_subdirectory(common)
add_subdirectory(config)
add_subdirectory(spu)
add_subdirectory(state_tracker)
add_subdirectory(packer)
add_subdirectory(unpacker)
# ZeroMQ connections (net) and the server's library and `glstream server` command,
# which the launcher links (docs/network.md).
add_subdirectory(net)
add_subdirectory(server)
# Developers may build a subset (e.g. -DGLS_PROGRAMS=launcher) while others are broken.
set(GLS_PROGRAMS opengl launcher CACHE STRING "Program components to build")
foreach(part ${GLS_PROGRAMS})
  add_subdirectory(${part})
endforeach()

install(DIRECTORY configs/ DESTINATION share/glstream/configs)

if(GLS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GLS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
