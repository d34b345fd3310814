# The SPU ABI, the loader, and one folder per SPU.
add_library(glstream_spu_api INTERFACE)
target_include_directories(glstream_spu_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glstream_spu_api INTERFACE glstream_glapi_headers)

add_subdirectory(loader)
set(GLS_SPUS passthrough render print wireframe CACHE STRING "The SPUs to build")
foreach(spu ${GLS_SPUS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${spu}/CMakeLists.txt)
    add_subdirectory(${spu})
  endif()
endforeach()
