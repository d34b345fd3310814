# The SPU loader: finds SPU libraries, validates options, builds chains, and offers the
# host services (logging, option access, libffi generic interception) SPUs call.
add_library(glstream_spu_loader STATIC
  host.cpp
  intercept.cpp
  options.cpp
  spu_registry.cpp
  chain.cpp
  environment_chain.cpp)
target_include_directories(glstream_spu_loader PUBLIC include)
target_link_libraries(glstream_spu_loader
  PUBLIC glstream_spu_api glstream_config glstream_common glstream_glapi
  PRIVATE PkgConfig::FFI fmt::fmt ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(glstream_spu_loader PRIVATE GLSTREAM_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/glstream")
