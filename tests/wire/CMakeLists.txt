find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Wire protocol tests: packer -> unpacker round trip for every packable opcode (queries
# and blobs included), messages, names, the
# decoder on hostile input, the opcode table's append-only rule; the libFuzzer target
# when GLS_BUILD_FUZZERS is on (clang only, see docs/wire-protocol.md §8).
# The generated recorder/random-call code for ~2000 commands, compiled once for the three
# programs below (it was compiled into six files); -O1 keeps its build short, and under
# the sanitizers -O0 (ASan at -O1 took 78-118 s for this file alone, -O0 40 % of that).
add_library(glstream_wire_test_cases STATIC wire_test_cases.cpp)
target_link_libraries(glstream_wire_test_cases PUBLIC glstream_wire_model)
add_dependencies(glstream_wire_test_cases glstream_wire_generated)
if(GLS_SANITIZE)
  target_compile_options(glstream_wire_test_cases PRIVATE -O0 -g1)
else()
  target_compile_options(glstream_wire_test_cases PRIVATE -O1 -g1)
endif()

add_executable(glstream_wire_tests roundtrip_test.cpp decoder_test.cpp message_test.cpp names_test.cpp run_test.cpp
               program_interface_test.cpp returned_names_test.cpp
               format_facts_test.cpp)
target_link_libraries(glstream_wire_tests PRIVATE glstream_packer glstream_unpacker glstream_wire_test_cases
                      GTest::gtest_main)
gtest_discover_tests(glstream_wire_tests PROPERTIES LABELS quick DISCOVERY_TIMEOUT 30)

add_test(NAME wire.opcode_table_is_append_only
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/opcode_table_test.py
          ${PROJECT_SOURCE_DIR}/glapi/gen_wire.py ${GLS_GL_XML} ${PROJECT_SOURCE_DIR}/glapi/glstream.xml
          ${PROJECT_SOURCE_DIR}/glapi/annotations/wire.toml ${PROJECT_SOURCE_DIR}/glapi/annotations/opcodes.txt)
set_tests_properties(wire.opcode_table_is_append_only PROPERTIES LABELS quick TIMEOUT 120)

add_executable(glstream_wire_make_seeds make_seeds.cpp)
target_link_libraries(glstream_wire_make_seeds PRIVATE glstream_packer glstream_wire_test_cases)

# .glst recordings -> fuzz seeds (tests/wire/fuzz-session records the test apps).
add_executable(glstream_wire_file_seeds file_seeds.cpp)
target_link_libraries(glstream_wire_file_seeds PRIVATE glstream_wire_file)

if(GLS_BUILD_FUZZERS)
  add_executable(fuzz_unpacker fuzz_unpacker.cpp)
  target_link_libraries(fuzz_unpacker PRIVATE glstream_unpacker glstream_wire_test_cases)
  target_compile_options(fuzz_unpacker PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_unpacker PRIVATE -fsanitize=fuzzer)
  # The session's seeds also come from streams recorded from the test apps when
  # GLS_FUZZ_RECORD_BUILD names a build directory with the launcher and the test apps
  # (the gcc build: scripts/fuzz.sh passes it); this build has neither. That build's seed
  # tools are used too: they need the packer, whose generated code would be the longest
  # compile of this build, and seeds need no instrumentation.
  set(GLS_FUZZ_SECONDS 60 CACHE STRING "Seconds of the wire.fuzz_unpacker session")
  set(GLS_FUZZ_RECORD_BUILD "" CACHE PATH "A glstream build whose bin/glstream records the test apps for seeds")
  set(record_args "")
  set(make_seeds $<TARGET_FILE:glstream_wire_make_seeds>)
  if(GLS_FUZZ_RECORD_BUILD)
    set(make_seeds ${GLS_FUZZ_RECORD_BUILD}/bin/glstream_wire_make_seeds)
    set(record_args --file-seeds ${GLS_FUZZ_RECORD_BUILD}/bin/glstream_wire_file_seeds
        --record ${GLS_FUZZ_RECORD_BUILD}/bin/glstream --config ${PROJECT_SOURCE_DIR}/configs/record.toml
        --with-xvfb ${PROJECT_SOURCE_DIR}/tests/harness/with-xvfb)
    foreach(app textures vertex_arrays core33 display_lists draw_id)
      list(APPEND record_args --app ${GLS_FUZZ_RECORD_BUILD}/tests/bin/${app})
    endforeach()
  endif()
  add_test(NAME wire.fuzz_unpacker
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fuzz-session
            --fuzzer $<TARGET_FILE:fuzz_unpacker> --make-seeds ${make_seeds}
            --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz --seconds ${GLS_FUZZ_SECONDS} ${record_args})
  math(EXPR fuzz_timeout "${GLS_FUZZ_SECONDS} + 420")
  set_tests_properties(wire.fuzz_unpacker PROPERTIES LABELS fuzz TIMEOUT ${fuzz_timeout})
endif()

# Client-side memory (packer/client_memory, unpacker/client_memory) against real Mesa:
# uploads/readbacks under random pixel stores, client arrays drawn natively and through
# the wire, map shadows. OSMesa is opened with dlopen (tests/state/osmesa_gl.cpp).
add_executable(glstream_client_memory_tests client_pixels_test.cpp client_arrays_test.cpp client_gets_test.cpp
               client_readbacks_test.cpp client_dsa_test.cpp client_multi_draw_test.cpp)
target_link_libraries(glstream_client_memory_tests PRIVATE glstream_client_memory glstream_client_memory_layer
                      glstream_unpacker glstream_osmesa_gl GTest::gtest_main)
gtest_discover_tests(glstream_client_memory_tests DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS quick ${GLS_MESA_GTEST_PROPERTIES})
# The test apps through configs/loopback.toml: no client-memory command may be reported
# as "not packed" (the pictures are compared by integration.loopback.*).
if(TARGET glstream AND TARGET vertex_arrays AND TARGET textures AND TARGET core33 AND TARGET draw_id)
  foreach(app vertex_arrays textures core33 draw_id)
    add_test(NAME wire.client_memory_on_the_wire.${app}
      COMMAND ${PROJECT_SOURCE_DIR}/tests/harness/with-xvfb ${Python3_EXECUTABLE}
              ${CMAKE_CURRENT_SOURCE_DIR}/client_memory_loopback_test.py
              $<TARGET_FILE:glstream> ${PROJECT_SOURCE_DIR}/configs/loopback.toml
              -- $<TARGET_FILE:${app}> --frames 3 --size 200x150)
    set_tests_properties(wire.client_memory_on_the_wire.${app} PROPERTIES LABELS integration TIMEOUT 180)
  endforeach()
endif()

if(TARGET glstream)
  add_test(NAME wire.api_coverage_is_consistent
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/coverage_test.py $<TARGET_FILE:glstream>)
  set_tests_properties(wire.api_coverage_is_consistent PROPERTIES LABELS quick TIMEOUT 60)
endif()
