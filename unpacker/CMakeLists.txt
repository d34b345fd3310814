# The unpacker: decodes wire record buffers into any GlsDispatch, bounds-checked.
set(wire_gen_dir ${PROJECT_BINARY_DIR}/generated/wire)
# wire_unpack_sources: the generated decoder (packer/CMakeLists.txt).
add_library(glstream_unpacker STATIC decoder.cpp names.cpp decode_buffer.cpp ${wire_unpack_sources})
add_dependencies(glstream_unpacker glstream_wire_generated)
target_include_directories(glstream_unpacker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glstream_unpacker PUBLIC glstream_wire_model glstream_common PRIVATE fmt::fmt)
# -O1 -g1 for the ~2,000 generated decoders (load, check, call: -O2 and full debug info only
# add build time); the opcode tables (wire_unpack.cpp) keep the default options.
set(wire_unpack_functions ${wire_unpack_sources})
list(REMOVE_ITEM wire_unpack_functions ${wire_gen_dir}/wire_unpack.cpp)
set_source_files_properties(${wire_unpack_functions} PROPERTIES COMPILE_OPTIONS "-O1;-g1")
# The server side of client-side memory (unpacker/client_memory/CMakeLists.txt).
add_subdirectory(client_memory)

# .glst recordings (glstream/wire_file.h): written by loopback's `record` option, read by
# `glstream replay`. Its header is the handshake's wire.Hello (net/).
add_library(glstream_wire_file STATIC wire_file.cpp)
target_link_libraries(glstream_wire_file PUBLIC glstream_unpacker glstream_net PRIVATE fmt::fmt)
