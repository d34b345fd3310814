#include "monitor.h"

#include <atomic>
#include <cstring>

#include <fmt/format.h>

namespace gls::net {

SocketMonitor::SocketMonitor(zmq::context_t& context, zmq::socket_t& watched, int events)
    : watched_(watched.handle()), pair_(context, zmq::socket_type::pair) {
  static std::atomic<uint64_t> counter{0};
  std::string endpoint = fmt::format("inproc://glstream-monitor-{}-{}", static_cast<const void*>(&watched), counter++);
  if (zmq_socket_monitor(watched_, endpoint.c_str(), events) != 0)
    throw zmq::error_t();
  pair_.set(zmq::sockopt::linger, 0);
  // No queue limit on our side (an inproc pipe is unbounded when either end's limit is
  // 0): events not yet read must never block libzmq's I/O thread (see monitor.h).
  pair_.set(zmq::sockopt::rcvhwm, 0);
  pair_.connect(endpoint);
}

SocketMonitor::~SocketMonitor() {
  // Stop the events first: the watched socket lingers after its owner closes it, and an
  // event it sent then into our closed PAIR would block libzmq's I/O thread for good.
  zmq_socket_monitor(watched_, nullptr, 0);
}

bool SocketMonitor::next(MonitorEvent& out) {
  zmq::message_t head, address;
  if (!pair_.recv(head, zmq::recv_flags::dontwait)) return false;
  if (head.more()) (void)pair_.recv(address);  // the address part follows at once
  if (head.size() >= 6) {
    std::memcpy(&out.event, head.data(), 2);
    std::memcpy(&out.value, static_cast<const uint8_t*>(head.data()) + 2, 4);
  }
  out.address = address.to_string();
  return true;
}

std::string describe_event(const MonitorEvent& e) {
  switch (e.event) {
    case ZMQ_EVENT_DISCONNECTED: return "the connection was closed (the peer exited, was killed, or stopped answering heartbeats)";
    case ZMQ_EVENT_HANDSHAKE_FAILED_AUTH: return fmt::format("authentication refused (ZAP status {}): this key is not accepted", e.value);
    case ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL: return "the security handshake failed (CURVE on one side only, or the wrong server key?)";
    case ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL: return fmt::format("the security handshake failed: {}", zmq_strerror(static_cast<int>(e.value)));
    default: return fmt::format("ZeroMQ event {:#x}", e.event);
  }
}

}  // namespace gls::net
