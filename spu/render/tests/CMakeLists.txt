# The render SPU driven through its descriptor, on egl, osmesa and glx (private Xvfb).
add_executable(render_backend_test render_backend_test.cpp test_host.cpp)
target_link_libraries(render_backend_test PRIVATE glstream_spu_api GTest::gtest_main PNG::PNG
                      ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(render_backend_test PRIVATE
                           RENDER_SPU_PATH="$<TARGET_FILE:glstream_spu_render>")
target_compile_options(render_backend_test PRIVATE -Wno-missing-field-initializers)
add_dependencies(render_backend_test glstream_spu_render)
include(GoogleTest)
gtest_discover_tests(render_backend_test PROPERTIES LABELS quick TIMEOUT 60)
