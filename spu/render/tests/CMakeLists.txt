# The render SPU driven through its descriptor, on egl, osmesa and glx (private Xvfb).
add_executable(render_backend_test render_backend_test.cpp test_host.cpp)
target_link_libraries(render_backend_test PRIVATE glstream_spu_api GTest::gtest_main PNG::PNG X11::X11
                      ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(render_backend_test PRIVATE
                           RENDER_SPU_PATH="$<TARGET_FILE:glstream_spu_render>")
target_compile_options(render_backend_test PRIVATE -Wno-missing-field-initializers)
add_dependencies(render_backend_test glstream_spu_render)
include(GoogleTest)
gtest_discover_tests(render_backend_test PROPERTIES LABELS quick TIMEOUT 60 ${GLS_MESA_GTEST_PROPERTIES})

# End to end: glxgears through the interposer into render, per backend (needs the
# launcher and the interposer from this tree, and glxgears from mesa-utils).
find_program(GLXGEARS glxgears)
# (launcher/ and opengl/ are added after spu/, so test for their folders, not targets)
if(GLXGEARS AND EXISTS ${PROJECT_SOURCE_DIR}/launcher/CMakeLists.txt
   AND EXISTS ${PROJECT_SOURCE_DIR}/opengl/CMakeLists.txt)
  foreach(backend glx egl osmesa)
    add_test(NAME render_glxgears_frames_${backend}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/glxgears_frames.sh $<TARGET_FILE:glstream>
                     ${PROJECT_SOURCE_DIR}/configs/local.toml ${backend}
                     ${CMAKE_CURRENT_BINARY_DIR}/glxgears-${backend})
    set_tests_properties(render_glxgears_frames_${backend} PROPERTIES LABELS quick TIMEOUT 90
                         ENVIRONMENT "DISPLAY=")
  endforeach()
endif()

glstream_sanitizer_test_environment(LOADS_MESA)
