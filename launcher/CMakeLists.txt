# The `glstream` command (see README.md). Built into <build>/bin, next to lib/glstream,
# which it finds relative to itself.
add_executable(glstream
  main.cpp
  run_command.cpp
  spu_command.cpp
  config_command.cpp
  api_command.cpp
  api_state_coverage.cpp
  checked_config.cpp
  child_process.cpp
  xvfb.cpp
  layout.cpp
  messages.cpp
  keygen_command.cpp
  server_nodes.cpp
  remote_command.cpp
  process_start.cpp
  app_ranks.cpp
  replay_command.cpp)
target_link_libraries(glstream PRIVATE glstream_wire_file glstream_client_memory_layer glstream_client_memory glstream_server_command glstream_net glstream_config glstream_spu_loader glstream_wire_model glstream_state glstream_glapi CLI11::CLI11 fmt::fmt)
target_compile_definitions(glstream PRIVATE GLSTREAM_VERSION="${PROJECT_VERSION}")
# CLI11's cost is code for its namespace-scope objects in every file that includes it
# (about 6 s of a subcommand file's 8), which a precompiled header does not save (0.5 s);
# so only the files that define a subcommand include it (commands.h forward-declares
# CLI::App), and those are compiled as one unit.
set(cli_sources main.cpp run_command.cpp spu_command.cpp config_command.cpp api_command.cpp keygen_command.cpp
    replay_command.cpp)
set_target_properties(glstream PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(${cli_sources} PROPERTIES UNITY_GROUP cli)
# api coverage --state lists the limits a server sends in its handshake (server/gl_constants_probe.h).
target_include_directories(glstream PRIVATE ${PROJECT_SOURCE_DIR}/server)
install(TARGETS glstream RUNTIME DESTINATION bin)

# Sanitizer builds name ASan's runtime, which `run` preloads first (run_command.cpp).
target_compile_definitions(glstream PRIVATE GLS_SANITIZER_PRELOAD="${GLS_SANITIZER_PRELOAD}")
