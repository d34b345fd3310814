# Benchmark programs (not tests): see docs/performance.md for how to run them.
find_package(benchmark REQUIRED)

set(bench_spu_dir ${PROJECT_BINARY_DIR}/bench/spu)
glstream_add_spu(bench_noop NO_INSTALL SOURCES spus/noop.cpp)
set_target_properties(glstream_spu_bench_noop PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${bench_spu_dir})

if(TARGET glstream_opengl)
  add_executable(glstream_bench_dispatch dispatch_bench.cpp)
  target_link_libraries(glstream_bench_dispatch PRIVATE benchmark::benchmark X11::X11 ${CMAKE_DL_LIBS})
  add_dependencies(glstream_bench_dispatch glstream_spu_bench_noop glstream_spu_passthrough glstream_opengl)
  target_compile_definitions(glstream_bench_dispatch PRIVATE
    GLS_BENCH_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/configs/dispatch.toml"
    GLS_BENCH_SPU_PATH="${bench_spu_dir}:${PROJECT_BINARY_DIR}/${GLS_SPU_SUBDIR}"
    GLS_BENCH_NOOP_SPU="${bench_spu_dir}/libglstream_spu_bench_noop.so"
    GLS_INTERPOSER="$<TARGET_FILE:glstream_opengl>")
endif()

# State tracker: Diff vs resending the full state, context switch, setter cost.
add_executable(glstream_bench_state_diff state_diff_bench.cpp)
target_link_libraries(glstream_bench_state_diff PRIVATE glstream_state benchmark::benchmark)

# Network: glstream's connection vs raw ZeroMQ on the same transport (docs/performance.md).
if(TARGET glstream_net)
  add_executable(glstream_bench_net net_bench.cpp)
  target_link_libraries(glstream_bench_net PRIVATE glstream_net)
endif()

# Wire protocol: pack/unpack of a glVertex3f stream and of recordings vs memcpy
# (bench/record-mix.sh records the glxgears/glmark2 files it takes; docs/performance.md).
if(TARGET glstream_wire_file)
  add_executable(glstream_bench_wire wire_bench.cpp)
  target_link_libraries(glstream_bench_wire PRIVATE glstream_packer glstream_wire_file)
endif()

# Network end to end: an app's uploads and glFinish through send -> server
# (bench/net_send_bench.sh runs it next to glstream_bench_net; docs/performance.md).
if(TARGET gls_test_app_common)
  add_executable(net_upload net_upload.cpp)
  target_link_libraries(net_upload PRIVATE gls_test_app_common)
  set_target_properties(net_upload PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
