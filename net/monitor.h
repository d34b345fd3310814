// A ZeroMQ socket monitor: connection events of one socket (zmq_socket_monitor), read
// from a PAIR socket. Used to notice a peer that went away (DISCONNECTED), a rejected
// CURVE key (HANDSHAKE_FAILED_AUTH) and, on a server, which file descriptor a client
// connection had (ACCEPTED / DISCONNECTED carry it).
//
// libzmq sends each event from its I/O thread with a *blocking* send into the monitor's
// PAIR. An event for a monitor whose reading end is gone, or whose queue is full, blocks
// that thread for good, and with it every connection of the ZeroMQ context (libzmq issue
// #3575). So the reading end has no queue limit, and the destructor stops the monitor
// before closing it; the watched socket must outlive this object (declare it first).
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
  ~SocketMonitor();
  SocketMonitor(const SocketMonitor&) = delete;
  SocketMonitor& operator=(const SocketMonitor&) = delete;
  // Reads one event if one is queued; false when none is.
  bool next(MonitorEvent& out);
  zmq::socket_t& socket() { return pair_; }

 private:
  void* watched_;  // the watched socket's handle
  zmq::socket_t pair_;
};

std::string describe_event(const MonitorEvent& e);

}  // namespace gls::net
