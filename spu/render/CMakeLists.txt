# The render SPU: real GL through privately dlopen()ed libGL/libEGL/libOSMesa (never
# linked: see README.md), X11 for our own windows, libpng for save_frames.
glstream_add_spu(render
  SOURCES render_spu.cpp options.cpp frame_saver.cpp readback.cpp default_framebuffer.cpp
          backend_glx.cpp backend_egl.cpp backend_osmesa.cpp
  LIBS glstream_glapi X11::X11 PNG::PNG ${CMAKE_DL_LIBS} Threads::Threads)

# Designated initializers leave the remaining option fields zero on purpose.
target_compile_options(glstream_spu_render PRIVATE -Wno-missing-field-initializers)

if(GLS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
