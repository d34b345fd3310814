# The API model, generated at build time from Debian's khronos-api registry.
set(GLS_GL_XML /usr/share/khronos-api/gl.xml CACHE FILEPATH "Khronos gl.xml")
set(GLS_GLX_XML /usr/share/khronos-api/glx.xml CACHE FILEPATH "Khronos glx.xml")
foreach(f ${GLS_GL_XML} ${GLS_GLX_XML})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "${f} not found: install Debian's khronos-api package (scripts/setup-debian.sh)")
  endif()
endforeach()

set(gen_dir ${PROJECT_BINARY_DIR}/generated)
set(gen_outputs
  ${gen_dir}/glstream/gl_api.h
  ${gen_dir}/glstream/gl_functions.inc
  ${gen_dir}/glstream/gl_app_functions.inc
  ${gen_dir}/glstream/glx_functions.inc
  ${gen_dir}/gl_api_info.c)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_command(
  OUTPUT ${gen_outputs}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/gen_glapi.py
          --gl-xml ${GLS_GL_XML} --glx-xml ${GLS_GLX_XML}
          --own-xml ${CMAKE_CURRENT_SOURCE_DIR}/glstream.xml --out-dir ${gen_dir}
  DEPENDS gen_glapi.py glstream.xml ${GLS_GL_XML} ${GLS_GLX_XML}
  COMMENT "Generating the GL API model from gl.xml")
add_custom_target(glstream_glapi_generated DEPENDS ${gen_outputs})

# Headers only: the dispatch table and types.
add_library(glstream_glapi_headers INTERFACE)
add_dependencies(glstream_glapi_headers glstream_glapi_generated)
target_include_directories(glstream_glapi_headers INTERFACE ${gen_dir} ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The model as data (names, signatures, enums).
add_library(glstream_glapi STATIC ${gen_dir}/gl_api_info.c lookup.cpp)
target_link_libraries(glstream_glapi PUBLIC glstream_glapi_headers)
