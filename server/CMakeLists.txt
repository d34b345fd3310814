# The glstream server (docs/network.md): accepts clients over net/, serializes their
# streams (barriers, semaphores), translates their context/window ids and feeds a SPU
# chain. glstream_server is the library (tests drive it in-process); the `glstream server`
# subcommand (server_command.cpp) is linked into the launcher.
add_library(glstream_server STATIC
  server.cpp
  client_ids.cpp
  sync_objects.cpp
  stream_layer.cpp
  record_decoder.cpp
  gl_constants_probe.cpp)
# The unpacker may offer the Decoder (glstream/wire_decoder.h); record_decoder.cpp adapts.
target_include_directories(glstream_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glstream_server PUBLIC glstream_net glstream_unpacker glstream_client_memory_layer glstream_glapi PRIVATE fmt::fmt)

add_library(glstream_server_command STATIC server_command.cpp)
target_include_directories(glstream_server_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(glstream_server_command PUBLIC glstream_server glstream_config glstream_spu_loader CLI11::CLI11 PRIVATE fmt::fmt)
