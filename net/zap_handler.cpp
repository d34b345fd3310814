#include "zap_handler.h"

#include <atomic>
#include <cerrno>
#include <vector>

#include <fmt/format.h>

namespace gls::net {

ZapHandler::ZapHandler(zmq::context_t& context, const std::vector<std::string>& allowed_z85,
                       std::function<void(const std::string&)> log)
    : handler_(context, zmq::socket_type::rep),
      stop_receiver_(context, zmq::socket_type::pair),
      stop_sender_(context, zmq::socket_type::pair),
      log_(std::move(log)) {
  for (const auto& k : allowed_z85) {
    uint8_t binary[32];
    if (zmq_z85_decode(binary, k.c_str())) allowed_.insert(std::string(reinterpret_cast<char*>(binary), 32));
  }
  static std::atomic<uint64_t> counter{0};
  std::string stop = fmt::format("inproc://glstream-zap-stop-{}", counter++);
  handler_.set(zmq::sockopt::linger, 0);
  stop_receiver_.set(zmq::sockopt::linger, 0);
  stop_sender_.set(zmq::sockopt::linger, 0);
  handler_.bind("inproc://zeromq.zap.01");
  stop_receiver_.bind(stop);
  stop_sender_.connect(stop);
  thread_ = std::thread([this] { serve(); });
}

ZapHandler::~ZapHandler() {
  stop_sender_.send(zmq::str_buffer("stop"), zmq::send_flags::none);
  thread_.join();
}

void ZapHandler::serve() {
  zmq::pollitem_t items[] = {{handler_.handle(), 0, ZMQ_POLLIN, 0}, {stop_receiver_.handle(), 0, ZMQ_POLLIN, 0}};
  for (;;) {
    try {
      zmq::poll(items, 2, std::chrono::milliseconds(-1));
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR) throw;  // a signal for the process, taken by this thread
      continue;
    }
    if (items[1].revents & ZMQ_POLLIN) return;
    if (!(items[0].revents & ZMQ_POLLIN)) continue;
    std::vector<zmq::message_t> request;
    do {
      zmq::message_t part;
      if (!handler_.recv(part)) break;
      bool more = part.more();
      request.push_back(std::move(part));
      if (!more) break;
    } while (request.size() < 16);
    // version, request id, domain, address, identity, mechanism, credentials...
    std::string request_id = request.size() > 1 ? request[1].to_string() : "";
    bool ok = request.size() >= 7 && request[5].to_string() == "CURVE" && request[6].size() == 32 &&
              allowed_.count(request[6].to_string());
    if (!ok) {
      char z85[41] = "?";
      if (request.size() >= 7 && request[6].size() == 32) zmq_z85_encode(z85, request[6].data<uint8_t>(), 32);
      log_(fmt::format("refused a client from {} with CURVE key {}: not among the accepted client keys",
                       request.size() > 3 ? request[3].to_string() : "?", z85));
    }
    const std::string reply[] = {"1.0", request_id, ok ? "200" : "400", ok ? "OK" : "key not accepted", "", ""};
    for (size_t i = 0; i < 6; ++i)
      handler_.send(zmq::buffer(reply[i]), i + 1 < 6 ? zmq::send_flags::sndmore : zmq::send_flags::none);
  }
}

}  // namespace gls::net
