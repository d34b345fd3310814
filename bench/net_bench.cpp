// net_bench: the glstream connection (net/) against raw ZeroMQ on the same transport, in
// the same run (docs/performance.md §Network).
//   bulk: 256 MiB in 1 MiB messages, client -> server; glstream counts the envelope,
//         sequence checks and the per-message acknowledgement the server sends back
//   round trip: a 16-byte message and its answer (raw: a ping-pong; glstream: a message
//         and its acknowledgement, what glFinish costs through send)
//   net_bench [ipc|tcp] [MiB]
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "glstream/net/client_connection.h"
#include "glstream/net/process_context.h"
#include "glstream/net/server_socket.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace gls;
constexpr size_t kMessage = 1 << 20;
constexpr int kRoundTrips = 20000;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string endpoint(const std::string& transport, const char* what) {
  if (transport == "tcp") return "tcp://127.0.0.1:0";
  return "ipc:///tmp/glstream-net-bench-" + std::to_string(getpid()) + "-" + what;
}

void noop_free(void*, void*) {}

// Raw ZeroMQ: DEALER -> ROUTER, zero-copy sends, one final ack.
double raw_bulk(const std::string& transport, size_t total) {
  zmq::context_t ctx(1);
  zmq::socket_t router(ctx, zmq::socket_type::router), dealer(ctx, zmq::socket_type::dealer);
  for (auto* s : {&router, &dealer}) {
    s->set(zmq::sockopt::sndhwm, 0);
    s->set(zmq::sockopt::rcvhwm, 0);
    s->set(zmq::sockopt::sndbuf, 4 << 20);
    s->set(zmq::sockopt::rcvbuf, 4 << 20);
  }
  router.bind(endpoint(transport, "raw"));
  dealer.connect(router.get(zmq::sockopt::last_endpoint));
  std::vector<uint8_t> data(kMessage, 1);
  const size_t count = total / kMessage;
  std::thread server([&] {
    zmq::message_t id, m;
    for (size_t i = 0; i < count; ++i) {
      (void)router.recv(id);
      (void)router.recv(m);
    }
    router.send(id, zmq::send_flags::sndmore);
    router.send(zmq::str_buffer("done"));
  });
  auto start = Clock::now();
  for (size_t i = 0; i < count; ++i) {
    zmq::message_t m(data.data(), data.size(), noop_free, nullptr);
    dealer.send(m, zmq::send_flags::none);
  }
  zmq::message_t done;
  (void)dealer.recv(done);
  double s = seconds_since(start);
  server.join();
  return total / s;
}

double raw_round_trip(const std::string& transport) {
  zmq::context_t ctx(1);
  zmq::socket_t router(ctx, zmq::socket_type::router), dealer(ctx, zmq::socket_type::dealer);
  router.bind(endpoint(transport, "rawrt"));
  dealer.connect(router.get(zmq::sockopt::last_endpoint));
  std::thread server([&] {
    zmq::message_t id, m;
    for (int i = 0; i < kRoundTrips + 1; ++i) {
      (void)router.recv(id);
      (void)router.recv(m);
      router.send(id, zmq::send_flags::sndmore);
      router.send(m, zmq::send_flags::none);
    }
  });
  char ping[16] = {};
  zmq::message_t pong;
  dealer.send(zmq::buffer(ping), zmq::send_flags::none);
  (void)dealer.recv(pong);  // connected and warm
  auto start = Clock::now();
  for (int i = 0; i < kRoundTrips; ++i) {
    dealer.send(zmq::buffer(ping), zmq::send_flags::none);
    (void)dealer.recv(pong);
  }
  double s = seconds_since(start);
  server.join();
  return s / kRoundTrips;
}

struct GlstreamPair {
  std::unique_ptr<net::ServerSocket> server;
  std::unique_ptr<net::ClientConnection> client;
  std::atomic<bool> stop{false};
  std::thread serving;
  explicit GlstreamPair(const std::string& address) {
    net::ServerOptions so;
    so.address = address;
    so.context = &net::process_context();  // one I/O thread for both ends, as in the raw runs
    server = std::move(net::ServerSocket::bind(so).value());
    serving = std::thread([this] {
      std::vector<net::ServerEvent> events;
      while (!stop) {
        events.clear();
        server->poll(std::chrono::milliseconds(50), events);
        for (auto& e : events)
          if (e.kind == net::ServerEvent::Kind::Message) server->acknowledge(e.peer, e.sequence);
      }
    });
    net::ClientOptions co;
    co.address = server->endpoint();
    co.client_name = "net_bench";
    auto c = net::ClientConnection::open(co);
    if (!c) {
      std::fprintf(stderr, "net_bench: %s\n", c.error().message.c_str());
      std::exit(1);
    }
    client = std::move(c.value());
  }
  ~GlstreamPair() {
    (void)client->close();
    stop = true;
    serving.join();
  }
};

double glstream_bulk(const std::string& transport, size_t total) {
  GlstreamPair p(endpoint(transport, "gls"));
  std::vector<uint8_t> data(kMessage, 1);
  const size_t count = total / kMessage;
  auto start = Clock::now();
  for (size_t i = 0; i < count; ++i) {
    net::OutgoingMessage m;
    m.parts.push_back({data.data(), data.size(), nullptr, nullptr});  // static: nothing to free
    if (!p.client->send(std::move(m))) std::exit(1);
  }
  if (!p.client->wait_executed(p.client->last_sent())) std::exit(1);
  return total / seconds_since(start);
}

double glstream_round_trip(const std::string& transport) {
  GlstreamPair p(endpoint(transport, "glsrt"));
  static const uint8_t ping[16] = {};
  auto one = [&] {
    net::OutgoingMessage m;
    m.parts.push_back({ping, sizeof ping, nullptr, nullptr});
    auto seq = p.client->send(std::move(m));
    if (!seq || !p.client->wait_executed(*seq)) std::exit(1);
  };
  one();
  auto start = Clock::now();
  for (int i = 0; i < kRoundTrips; ++i) one();
  return seconds_since(start) / kRoundTrips;
}

}  // namespace

int main(int argc, char** argv) {
  std::string transport = argc > 1 ? argv[1] : "ipc";
  size_t mib = argc > 2 ? std::stoul(argv[2]) : 256;
  size_t total = mib << 20;
  double raw = raw_bulk(transport, total), ours = glstream_bulk(transport, total);
  std::printf("%s bulk %zu MiB in 1 MiB messages: raw ZeroMQ %.2f GB/s, glstream net %.2f GB/s (%.0f %%)\n", transport.c_str(),
              mib, raw / 1e9, ours / 1e9, 100 * ours / raw);
  double raw_rt = raw_round_trip(transport), our_rt = glstream_round_trip(transport);
  std::printf("%s round trip of 16 bytes: raw ZeroMQ ping-pong %.1f us, glstream message + acknowledgement %.1f us (%.2fx)\n",
              transport.c_str(), raw_rt * 1e6, our_rt * 1e6, our_rt / raw_rt);
  return 0;
}
