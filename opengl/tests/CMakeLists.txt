# Interposer tests: machine code, inertness, GetProcAddress/dlsym, the fake GLX, and
# real apps (glxgears links libGL; glmark2 dlopens it) against the counting test SPU.
# Test SPUs stay out of lib/glstream/spu, so `glstream spu list` never shows them; the
# loader still finds the real SPUs after GLSTREAM_SPU_PATH.
glstream_add_spu(opengl_test_counter NO_INSTALL SOURCES counter_spu.cpp LIBS glstream_glapi)
set_target_properties(glstream_spu_opengl_test_counter PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/spu)

# Native test apps link the system libGL, like any app (the interposer replaces it).
find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
add_executable(opengl_proc_address_probe proc_address_probe.cpp)
add_executable(opengl_glx_probe glx_probe.cpp)
target_link_libraries(opengl_glx_probe PRIVATE OpenGL::GL X11::X11 Threads::Threads)

set(lib $<TARGET_FILE:glstream_opengl>)
set(spu_dir ${PROJECT_BINARY_DIR}/tests/spu)
set(check_app ${CMAKE_CURRENT_SOURCE_DIR}/check_app.py --interposer ${lib} --spu-dir ${spu_dir})

add_test(NAME opengl_binary COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_binary.sh ${lib})
add_test(NAME opengl_inert COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_inert.sh ${lib})
# The config names a missing file: GetProcAddress and the stubs must not build the chain.
add_test(NAME opengl_proc_address COMMAND ${check_app} --config /nonexistent/glstream.toml
  --stderr-lacks "FAIL"
  --stderr-once "glstream: glXImportContextEXT is not supported by glstream's GLX; call ignored"
  --stderr-once "glstream: glTotallyBogusFunctionXYZ is not in the GL registry; call ignored"
  --stderr-once "glstream: glGetError called with no current context"
  -- $<TARGET_FILE:opengl_proc_address_probe>)

add_test(NAME opengl_glx_probe COMMAND ${check_app}
  --stderr-once "glXCreateGLXPixmap is not supported"
  --stderr-once "glXMakeCurrent: context 2 is current on another thread"
  --stderr-lacks "called with no current context"
  --count glsContextCreate==3 --count glsContextDestroy==3 --count glsSwapBuffers==3 --count glClear>=4
  --event "glsContextCreate ctx=1 share=0 0x7001=8"
  --event "glsContextCreate ctx=2 share=1 0x7010=3 0x7011=3 0x7012=1"
  --event "glsWindowCreate win=1 native=0x[0-9a-f]+ display=:[0-9]+ .*0x7007=1 .*0x7020=123 0x7021=77 0x7022=0"
  --event "glsWindowSize win=1 200x150"
  --event "glsWindowCreate win=2 .*0x7020=64 0x7021=48 0x7022=0"
  --event "glsWindowCreate win=3 native=0x0 .*0x7020=64 0x7021=32 0x7022=1"
  --event "glsWindowDestroy win=3"
  -- $<TARGET_FILE:opengl_glx_probe>)
add_test(NAME opengl_chain_error COMMAND ${check_app} --config /nonexistent/glstream.toml --expect-rc 1
  --stderr-has "glstream: cannot build the chain: .*/nonexistent/glstream.toml"
  -- $<TARGET_FILE:opengl_glx_probe>)

find_program(GLXGEARS glxgears)
find_program(GLMARK2 glmark2)
if(GLXGEARS)
  add_test(NAME opengl_glxgears COMMAND ${check_app} --exit-after-swaps 30
    --count glsSwapBuffers==30 --count glClear>=30 --count glCallList>=90 --count glNewList==3
    --event "glsWindowCreate win=1 .*0x7005=24 .*0x7007=1 .*0x7020=300 0x7021=300"
    --stderr-lacks "glstream: "
    -- ${GLXGEARS})
endif()
if(GLXGEARS)
  # The alternative delivery: shim/libGL.so.1 found through LD_LIBRARY_PATH, no preload.
  add_test(NAME opengl_shim_glxgears COMMAND ${check_app} --shim ${PROJECT_BINARY_DIR}/${GLS_LIB_SUBDIR}/shim
    --exit-after-swaps 10 --count glsSwapBuffers==10 --count glCallList>=30 --stderr-lacks "glstream: "
    -- ${GLXGEARS})
endif()
if(GLMARK2)
  # glmark2 links no GL library: it dlopens libGL.so.1 and looks functions up through
  # dlsym and glXGetProcAddress, so this checks the dlsym hook.
  add_test(NAME opengl_glmark2 COMMAND ${check_app}
    --count glClear>=1 --count glsSwapBuffers>=1 --count glDrawArrays>=1 --count glsContextCreate>=1 --event "glsWindowCreate win=1 .*0x7020=200 0x7021=200 0x7022=0"
    -- ${GLMARK2} -s 200x200 -b build:duration=0.3)
endif()

set(quick_tests opengl_binary opengl_inert opengl_proc_address opengl_glx_probe opengl_chain_error)
if(GLXGEARS)
  list(APPEND quick_tests opengl_glxgears opengl_shim_glxgears)
endif()
if(GLMARK2)
  list(APPEND quick_tests opengl_glmark2)
endif()
set_tests_properties(${quick_tests} PROPERTIES LABELS quick TIMEOUT 120)

# The real render path, when the render SPU is built: an app's cleared window read back
# through X must match native Mesa (run natively first, as the oracle's self-check).
add_executable(opengl_window_readback_app window_readback_app.cpp)
target_link_libraries(opengl_window_readback_app PRIVATE OpenGL::GL X11::X11)
if(TARGET glstream_spu_render)
  add_test(NAME opengl_readback_native COMMAND ${check_app} --native
    -- $<TARGET_FILE:opengl_window_readback_app>)
  add_test(NAME opengl_readback_render COMMAND ${check_app} --config ${PROJECT_SOURCE_DIR}/configs/local.toml
    --stderr-lacks "called with no current context" --stderr-has "glstream info \\[render\\]"
    -- $<TARGET_FILE:opengl_window_readback_app>)
  set_tests_properties(opengl_readback_native opengl_readback_render PROPERTIES LABELS quick TIMEOUT 120)
endif()

# Sanitizer builds: the scripts put ASan's runtime before the interposer in LD_PRELOAD.
glstream_sanitizer_test_environment(LOADS_MESA)
