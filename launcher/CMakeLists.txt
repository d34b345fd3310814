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
# CLI11 and fmt are header-only and every subcommand includes them (commands.h): parsed
# once instead of in each file, they no longer dominate the launcher's build.
target_precompile_headers(glstream PRIVATE <CLI/CLI.hpp> <fmt/format.h> <filesystem> <functional> <string> <vector>)
# api coverage --state lists the limits a server sends in its handshake (server/gl_constants_probe.h).
target_include_directories(glstream PRIVATE ${PROJECT_SOURCE_DIR}/server)
install(TARGETS glstream RUNTIME DESTINATION bin)

# Sanitizer builds name ASan's runtime, which `run` preloads first (run_command.cpp).
target_compile_definitions(glstream PRIVATE GLS_SANITIZER_PRELOAD="${GLS_SANITIZER_PRELOAD}")
