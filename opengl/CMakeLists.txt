# The interposing libGL: LD_PRELOADed into unmodified apps by `glstream run` (see README.md).
pkg_check_modules(XCB REQUIRED IMPORTED_TARGET xcb)

add_library(glstream_opengl SHARED
  exports.cpp
  export_table.c
  no_context.cpp
  runtime.cpp
  proc_address.cpp
  unknown_names.cpp
  glx_unsupported.cpp
  dlsym_hook.cpp
  glx_configs.cpp
  glx_contexts.cpp
  glx_drawables.cpp
  glx_queries.cpp
  glx_visuals.cpp
  x_connection.cpp)
# Every GL call goes through an export: keep them one load and a tail jump in every
# build type (checked by opengl_binary), so a Debug or sanitizer build of glstream does
# not slow every call an app makes. The dlsym hook must tail-jump to the real dlsym in
# every build type too: that keeps dlsym(RTLD_NEXT) meaning "after the caller". Neither
# has anything to sanitize, and the sanitizer runtimes call dlsym while they initialise,
# before shadow memory exists.
set(uninstrumented_options -O2)
if(GLS_SANITIZE)
  list(APPEND uninstrumented_options -fno-sanitize=all)
endif()
set_source_files_properties(exports.cpp dlsym_hook.cpp PROPERTIES COMPILE_OPTIONS "${uninstrumented_options}")
target_include_directories(glstream_opengl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glstream_opengl PRIVATE
  glstream_spu_loader glstream_glapi PkgConfig::FFI PkgConfig::XCB X11::X11
  Threads::Threads ${CMAKE_DL_LIBS})
set_target_properties(glstream_opengl PROPERTIES
  OUTPUT_NAME glstream_opengl
  CXX_VISIBILITY_PRESET hidden
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# -Bsymbolic-functions: our own references (&glClear in the GetProcAddress table, the
# loader's calls to dlsym) bind to our definitions, never to another library's.
# --exclude-libs: the loader and config archives linked in export nothing.
target_link_options(glstream_opengl PRIVATE -Wl,-Bsymbolic-functions -Wl,--no-undefined -Wl,--exclude-libs,ALL
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
set_property(TARGET glstream_opengl APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
install(TARGETS glstream_opengl LIBRARY DESTINATION ${GLS_LIB_SUBDIR})

# Alternative delivery for apps that bypass LD_PRELOAD: put shim/ on LD_LIBRARY_PATH and
# the system loader finds us under the glvnd names.
set(shim_dir ${PROJECT_BINARY_DIR}/${GLS_LIB_SUBDIR}/shim)
add_custom_command(TARGET glstream_opengl POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${shim_dir}
  COMMAND ${CMAKE_COMMAND} -E create_symlink ../libglstream_opengl.so ${shim_dir}/libGL.so.1
  COMMAND ${CMAKE_COMMAND} -E create_symlink ../libglstream_opengl.so ${shim_dir}/libGLX.so.0
  COMMAND ${CMAKE_COMMAND} -E create_symlink ../libglstream_opengl.so ${shim_dir}/libOpenGL.so.0
  COMMENT "Linking shim/libGL.so.1, libGLX.so.0, libOpenGL.so.0 to the interposer")
install(CODE "
  file(MAKE_DIRECTORY \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${GLS_LIB_SUBDIR}/shim)
  foreach(n libGL.so.1 libGLX.so.0 libOpenGL.so.0)
    file(CREATE_LINK ../libglstream_opengl.so \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${GLS_LIB_SUBDIR}/shim/\${n} SYMBOLIC)
  endforeach()")

if(GLS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
