# glstream_add_spu(NAME [NO_INSTALL] SOURCES... [LIBS ...]): a SPU library, libglstream_spu_NAME.so,
# built into and installed at lib/glstream/spu where the loader looks for it.
function(glstream_add_spu name)
  cmake_parse_arguments(ARG "NO_INSTALL" "" "SOURCES;LIBS" ${ARGN})
  set(target glstream_spu_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE glstream_spu_api ${ARG_LIBS})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    OUTPUT_NAME glstream_spu_${name}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${GLS_SPU_SUBDIR}
    CXX_VISIBILITY_PRESET hidden
    C_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # -Bsymbolic: a SPU's own references bind to itself, never to the interposer's
  # exported gl* symbols (see shared/reference/platform-facts.md §2).
  target_link_options(${target} PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined)
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${GLS_SPU_SUBDIR})
  endif()
endfunction()
