// Liveness settings shared by both ends of a connection.
#pragma once
#include <chrono>

namespace gls::net {

// ZMTP heartbeats: PING every `interval`; a connection without traffic for `timeout` is
// closed by ZeroMQ, which our socket monitors report as a lost peer. They are answered by
// ZeroMQ's I/O thread, so a peer busy rendering is never taken for a dead one.
struct Heartbeat {
  std::chrono::milliseconds interval{1000};
  std::chrono::milliseconds timeout{5000};
};

}  // namespace gls::net
