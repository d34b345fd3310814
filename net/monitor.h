// A ZeroMQ socket monitor: connection events of one socket (zmq_socket_monitor), read
// from a PAIR socket. Used to notice a peer that went away (DISCONNECTED), a rejected
// CURVE key (HANDSHAKE_FAILED_AUTH) and, on a server, which file descriptor a client
// connection had (ACCEPTED / DISCONNECTED carry it).
#pragma once
#include <cstdint>
#include <string>

#include <zmq.hpp>

namespace gls::net {

struct MonitorEvent {
  uint16_t event = 0;  // ZMQ_EVENT_*
  uint32_t value = 0;  // fd, errno or status code, per event
  std::string address;
};

class SocketMonitor {
 public:
  SocketMonitor(zmq::context_t& context, zmq::socket_t& watched, int events);
  // Reads one event if one is queued; false when none is.
  bool next(MonitorEvent& out);
  zmq::socket_t& socket() { return pair_; }

 private:
  zmq::socket_t pair_;
};

std::string describe_event(const MonitorEvent& e);

}  // namespace gls::net
