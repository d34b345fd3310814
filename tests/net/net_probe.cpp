// net_probe: a misbehaving (or merely curious) client for the network tests.
//
//   net_probe ADDRESS garbage N        N random bytes as the first message (no handshake)
//   net_probe ADDRESS truncated        a good handshake, then a message whose record is cut short
//   net_probe ADDRESS bad-version      a Hello with protocol version 999
//   net_probe ADDRESS bad-hash         a Hello with another opcode-table hash
//   net_probe ADDRESS connect [SERVER.pub CLIENT.key]   the real client handshake (CURVE optional)
//
// Prints "refused: REASON" (the server's wire.Error or the client's error) or "accepted",
// and exits 0 for either; 2 on bad usage, 3 when the server did not answer in 10 s.
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include <zmq.hpp>

#include "glstream/net/client_connection.h"
#include "glstream/net/envelope.h"
#include "glstream/net/handshake.h"
#include "glstream/net/process_context.h"
#include "glstream/wire_format.h"

namespace {

using namespace gls::net;

int answer(zmq::socket_t& s) {
  zmq::pollitem_t item{s.handle(), 0, ZMQ_POLLIN, 0};
  for (;;) {
    if (zmq::poll(&item, 1, std::chrono::milliseconds(10000)) == 0) {
      std::puts("no answer within 10 s");
      return 3;
    }
    zmq::message_t m;
    (void)s.recv(m);
    std::span<const uint8_t> bytes(m.data<uint8_t>(), m.size());
    while (m.more()) (void)s.recv(m);
    if (envelope_opcode(bytes) == 7) {
      auto e = decode_error(bytes);
      std::printf("refused: %s\n", e ? e->reason.c_str() : e.error().message.c_str());
      return 0;
    }
    if (envelope_opcode(bytes) == 6) continue;  // the HelloReply before the verdict
    std::printf("accepted (opcode %u)\n", envelope_opcode(bytes));
    return 0;
  }
}

void send(zmq::socket_t& s, std::initializer_list<std::vector<uint8_t>> parts) {
  size_t i = 0;
  for (const auto& p : parts) s.send(zmq::buffer(p), ++i < parts.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: net_probe ADDRESS garbage N|truncated|bad-version|bad-hash|connect [SERVER.pub CLIENT.key]\n");
    return 2;
  }
  std::string address = argv[1], mode = argv[2];
  if (mode == "connect") {
    ClientOptions o;
    o.address = address;
    o.client_name = "net_probe";
    o.process_token = 7;
    o.connect_timeout = std::chrono::milliseconds(5000);
    if (argc >= 5) {
      auto keys = load_client_keys(argv[3], argv[4]);
      if (!keys) {
        std::printf("bad keys: %s\n", keys.error().message.c_str());
        return 2;
      }
      o.curve = *keys;
    }
    auto c = ClientConnection::open(o);
    if (!c) {
      std::printf("refused: %s\n", c.error().message.c_str());
      return 0;
    }
    std::puts("accepted");
    (void)c.value()->close();
    return 0;
  }
  zmq::socket_t s(process_context(), zmq::socket_type::dealer);
  s.set(zmq::sockopt::linger, 1000);
  s.connect(address);
  Hello hello = local_hello("net_probe", 9);
  if (mode == "garbage") {
    std::vector<uint8_t> junk(argc > 3 ? std::stoul(argv[3]) : 100);
    std::mt19937 random(1234);
    for (auto& b : junk) b = static_cast<uint8_t>(random());
    send(s, {junk});
  } else if (mode == "truncated") {
    send(s, {encode_hello(hello, false)});
    std::vector<uint8_t> records(16, 0);
    gls::wire::put_header(records.data(), 2991, 64);  // says 64 bytes, carries 16
    send(s, {encode_token({1}), records});
  } else if (mode == "bad-version" || mode == "bad-hash") {
    if (mode == "bad-version") hello.protocol_version = 999;
    else hello.opcode_table_hash ^= 0x5a5a;
    send(s, {encode_hello(hello, false)});
  } else {
    std::fprintf(stderr, "net_probe: unknown mode %s\n", mode.c_str());
    return 2;
  }
  return answer(s);
}
