# net: connections over ZeroMQ (tcp://, ipc://, inproc://) with glstream's handshake,
# acknowledgements for flow control, replies, heartbeats and optional CURVE (docs/network.md).
pkg_check_modules(ZMQ REQUIRED IMPORTED_TARGET libzmq)
add_library(glstream_net STATIC
  handshake.cpp
  job_id.cpp
  gl_constants.cpp
  envelope.cpp
  message.cpp
  socket_options.cpp
  monitor.cpp
  client_connection.cpp
  server_socket.cpp
  shared_segment.cpp
  shared_mapping.cpp
  curve_keys.cpp
  zap_handler.cpp
  process_context.cpp)
target_include_directories(glstream_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glstream_net PUBLIC glstream_common glstream_wire_model PkgConfig::ZMQ Threads::Threads PRIVATE fmt::fmt)
