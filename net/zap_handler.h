// A ZAP handler (ZeroMQ RFC 27) for a CURVE server: accepts a connection only when the
// client's public key is one of the accepted keys. Runs on its own thread, bound to
// inproc://zeromq.zap.01 of the server's context (one per context); stops when destroyed.
#pragma once
#include <functional>
#include <set>
#include <string>
#include <thread>

#include <zmq.hpp>

namespace gls::net {

class ZapHandler {
 public:
  // `log` receives one line per refused key (called on the handler's thread).
  ZapHandler(zmq::context_t& context, const std::vector<std::string>& allowed_z85,
             std::function<void(const std::string&)> log);
  ~ZapHandler();
  ZapHandler(const ZapHandler&) = delete;
  ZapHandler& operator=(const ZapHandler&) = delete;

 private:
  void serve();
  zmq::socket_t handler_;
  zmq::socket_t stop_receiver_, stop_sender_;
  std::set<std::string> allowed_;  // 32-byte binary keys
  std::function<void(const std::string&)> log_;
  std::thread thread_;
};

}  // namespace gls::net
