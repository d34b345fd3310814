# The wire protocol's generated code (glapi/gen_wire.py) and the packer.
#   glstream_wire_model  opcodes, classes, size functions, name scopes (shared by packer and unpacker)
#   glstream_packer      records into a growable buffer; the packing dispatch entries
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# libFuzzer targets (tests/wire); clang only. The wire libraries get coverage
# instrumentation so the fuzzer can steer through the decoder.
option(GLS_BUILD_FUZZERS "Build the libFuzzer targets (needs clang, e.g. CC=clang-14 CXX=clang++-14)" OFF)
set(wire_gen_dir ${PROJECT_BINARY_DIR}/generated/wire)
set(wire_annotations ${PROJECT_SOURCE_DIR}/glapi/annotations/wire.toml)
set(wire_opcodes ${PROJECT_SOURCE_DIR}/glapi/annotations/opcodes.txt)
# The generated packer and decoder are spread over this many files each (gen_wire.py
# --pack-parts, --unpack-parts): as one file each they were the two longest compiles of
# every build (the decoder over ten minutes under clang's ASan and fuzzer instrumentation),
# and could not use a second core. wire_pack.cpp and wire_unpack.cpp only join the parts.
set(wire_parts 8)
math(EXPR last_part "${wire_parts} - 1")
set(wire_pack_sources ${wire_gen_dir}/wire_pack.cpp)
set(wire_unpack_sources ${wire_gen_dir}/wire_unpack.cpp)
foreach(k RANGE ${last_part})
  list(APPEND wire_pack_sources ${wire_gen_dir}/wire_pack_part${k}.cpp)
  list(APPEND wire_unpack_sources ${wire_gen_dir}/wire_unpack_part${k}.cpp)
endforeach()
set(wire_unpack_sources ${wire_unpack_sources} PARENT_SCOPE)  # for unpacker/
set(wire_gen_args
  --gl-xml ${GLS_GL_XML} --own-xml ${PROJECT_SOURCE_DIR}/glapi/glstream.xml
  --annotations ${wire_annotations} --opcodes ${wire_opcodes}
  --pack-parts ${wire_parts} --unpack-parts ${wire_parts})
set(wire_outputs
  ${wire_gen_dir}/glstream/wire_model.h
  ${wire_gen_dir}/glstream/wire_sizes.h
  ${wire_gen_dir}/glstream/wire_pack_records.h
  ${wire_gen_dir}/wire_model.cpp
  ${wire_pack_sources}
  ${wire_unpack_sources}
  ${wire_gen_dir}/wire_test_cases.inc)
add_custom_command(
  OUTPUT ${wire_outputs}
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/glapi/gen_wire.py ${wire_gen_args} --out-dir ${wire_gen_dir}
  DEPENDS ${PROJECT_SOURCE_DIR}/glapi/gen_wire.py ${PROJECT_SOURCE_DIR}/glapi/gen_glapi.py
          ${PROJECT_SOURCE_DIR}/glapi/wire_names_out.py
          ${wire_annotations} ${wire_opcodes} ${PROJECT_SOURCE_DIR}/glapi/glstream.xml ${GLS_GL_XML}
  COMMENT "Generating the wire protocol from gl.xml and glapi/annotations")
add_custom_target(glstream_wire_generated DEPENDS ${wire_outputs})
# Appends commands new to the API model to the committed opcode table (never renumbers).
add_custom_target(update-opcodes
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/glapi/gen_wire.py ${wire_gen_args} --update
  COMMENT "Appending new commands to glapi/annotations/opcodes.txt")

add_library(glstream_wire_model STATIC names.cpp wire_run.cpp wire_written.cpp program_interface.cpp format_facts.cpp
            ${wire_gen_dir}/wire_model.cpp)
add_dependencies(glstream_wire_model glstream_wire_generated)
target_include_directories(glstream_wire_model PUBLIC ${wire_gen_dir} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glstream_wire_model PUBLIC glstream_glapi)
# program_interface.cpp: glsGetProgramInterface's reply, encoded by the server, decoded by send.
# format_facts.cpp: glsGetFormatFacts's reply, the same way.
target_link_libraries(glstream_wire_model PUBLIC glstream_common PRIVATE fmt::fmt)

add_library(glstream_packer STATIC writer.cpp part_pool.cpp ${wire_pack_sources})
target_link_libraries(glstream_packer PUBLIC glstream_wire_model glstream_common)
# Generated code, one set of options (a second set_source_files_properties would replace
# the first): line tables are enough to debug it (full debug info of 60,000 generated
# lines costs a third of these files' build time); thousands of small functions, so -O1
# builds them in a fraction of -O2's time, and they are memcpy sequences either way;
# sibling calls: the run entries' record_done and slow path are tail calls, so their
# fast path needs no stack frame.
set_source_files_properties(${wire_pack_sources} PROPERTIES COMPILE_OPTIONS "-O1;-g1;-foptimize-sibling-calls")
if(GLS_BUILD_FUZZERS)
  target_compile_options(glstream_wire_model PUBLIC -fsanitize=fuzzer-no-link)
endif()
# Client-side memory: arrays, pixels, maps (packer/client_memory/CMakeLists.txt).
add_subdirectory(client_memory)
