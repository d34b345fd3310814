// Shared memory between a client and a server on one host (glstream/net/shared_memory.h):
// blobs arrive intact through the segment and the app's memory is free when send()
// returns; the ring reuses space only after acknowledgements; a malformed reference
// drops that connection and no other; a server that refuses leaves the socket path.
// Real ZeroMQ sockets over ipc, a real memfd opened through /proc.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <limits>
#include <thread>
#include <vector>

#include "glstream/net/client_connection.h"
#include "glstream/net/envelope.h"
#include "glstream/net/handshake.h"
#include "glstream/net/server_socket.h"
#include "glstream/net/shared_copies.h"
#include "glstream/net/shared_memory.h"
#include "glstream/wire_format.h"

namespace {

using namespace gls;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::string ipc_address(const std::string& name) {
  return "ipc://" + (std::filesystem::temp_directory_path() /
                     ("glstream-shm-test-" + std::to_string(getpid()) + "-" + name)).string();
}

std::vector<uint8_t> pattern(size_t size, uint32_t seed) {
  std::vector<uint8_t> v(size);
  for (size_t i = 0; i < size; ++i) v[i] = static_cast<uint8_t>((i + seed) * 2654435761u >> 24);
  return v;
}

// A server on its own thread that records every event and acknowledges each message
// after checking nothing: the test thread inspects what arrived.
struct Server {
  zmq::context_t context{1};
  std::unique_ptr<net::ServerSocket> socket;
  std::vector<std::string> log;
  std::vector<net::ServerEvent> events;

  explicit Server(const std::string& address, bool shared_memory = true) {
    net::ServerOptions o;
    o.address = address;
    o.context = &context;
    o.shared_memory = shared_memory;
    o.heartbeat.timeout = 2000ms;
    o.log = [this](const std::string& line) { log.push_back(line); };
    auto s = net::ServerSocket::bind(o);
    EXPECT_TRUE(s) << (s ? "" : s.error().message);
    socket = std::move(s.value());
  }
  net::ClientOptions client(std::vector<std::string>* client_log = nullptr) {
    net::ClientOptions o;
    o.address = socket->endpoint();
    o.context = &context;
    o.client_name = "shm test client";
    o.connect_timeout = 3000ms;
    o.reply_timeout = 3000ms;
    o.heartbeat.timeout = 2000ms;
    if (client_log) o.log = [client_log](const std::string& line) { client_log->push_back(line); };
    return o;
  }
  // Serves while `work` runs on this thread (the client), then stops.
  template <class Work>
  void serve_during(Work&& work, bool acknowledge = true) {
    std::atomic<bool> done{false};
    std::thread serving([&] {
      while (!done) {
        size_t before = events.size();
        socket->poll(5ms, events);
        for (size_t i = before; i < events.size(); ++i)
          if (acknowledge && events[i].kind == net::ServerEvent::Kind::Message) socket->acknowledge(events[i].peer, events[i].sequence);
      }
    });
    work();
    done = true;
    serving.join();
  }
  void poll_until(const auto& done) {
    auto deadline = Clock::now() + 5s;
    while (!done() && Clock::now() < deadline) socket->poll(20ms, events);
  }
  size_t count(net::ServerEvent::Kind kind) const {
    size_t n = 0;
    for (const auto& e : events) n += e.kind == kind;
    return n;
  }
};

std::span<const uint8_t> bytes_of(const zmq::message_t& m) { return {m.data<uint8_t>(), m.size()}; }

// A client of `server` that sends one message with a 1 MiB blob (pattern `seed`) and
// waits until it was acknowledged.
Result<std::unique_ptr<net::ClientConnection>> open_and_send_one_blob(Server& server, uint32_t seed) {
  Result<std::unique_ptr<net::ClientConnection>> c = Error{"not opened"};
  server.serve_during([&] {
    c = net::ClientConnection::open(server.client());
    if (!c) return;
    net::OutgoingMessage m;
    m.add_copy("records!", 8);
    m.add_owned(pattern(1u << 20, seed));
    ASSERT_TRUE(c.value()->send(std::move(m)));
    ASSERT_TRUE(c.value()->wait_executed(1));
  });
  return c;
}

// The server's last event is that message, its blob intact.
void expect_last_blob(const Server& server, uint32_t seed) {
  ASSERT_FALSE(server.events.empty());
  const auto& last = server.events.back();
  ASSERT_EQ(last.kind, net::ServerEvent::Kind::Message);
  ASSERT_EQ(last.parts.size(), 2u);
  EXPECT_EQ(std::vector<uint8_t>(last.parts[1].data<uint8_t>(), last.parts[1].data<uint8_t>() + last.parts[1].size()),
            pattern(1u << 20, seed));
}

TEST(SharedMemory, BlobsArriveIntactAndTheAppMayReuseItsMemoryAtOnce) {
  Server server(ipc_address("intact"));
  std::vector<std::string> client_log;
  Result<std::unique_ptr<net::ClientConnection>> c = Error{"not opened"};
  server.serve_during([&] { c = net::ClientConnection::open(server.client(&client_log)); }, false);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_TRUE(c.value()->shared_memory()) << c.value()->shared_memory_refusal();
  EXPECT_TRUE(client_log.empty()) << client_log.front();

  const size_t big = 4u << 20, medium = 100u << 10, small = 1000;  // both large ones fit the 8 MiB ring
  std::vector<uint8_t> app = pattern(big, 1), medium_blob = pattern(medium, 2), small_blob = pattern(small, 3);
  const std::vector<uint8_t> original = app;
  net::OutgoingMessage m;
  m.add_copy("records!", 8);
  m.parts.push_back({app.data(), app.size(), nullptr, nullptr, true});  // the app's own array
  m.add_copy(small_blob.data(), small_blob.size());
  m.add_copy(medium_blob.data(), medium_blob.size());
  ASSERT_TRUE(c.value()->send(std::move(m)));
  std::fill(app.begin(), app.end(), 0xEE);  // the application reuses its memory at once
  EXPECT_EQ(c.value()->stats().borrowed_parts, 0u) << "nothing waited for the socket";
  EXPECT_EQ(c.value()->stats().shared_parts, 2u) << "the 4 MiB and the 100 KiB blob; not the 1000-byte one";
  EXPECT_EQ(c.value()->stats().shared_bytes, big + medium);
  EXPECT_EQ(c.value()->stats().bytes, 8 + big + small + medium) << "back-pressure counts the blobs, not the references";

  server.poll_until([&] { return server.count(net::ServerEvent::Kind::Message) == 1; });
  ASSERT_EQ(server.events.size(), 2u);
  const auto& parts = server.events[1].parts;
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_EQ(parts[0].to_string(), "records!");
  ASSERT_EQ(parts[1].size(), big);
  EXPECT_EQ(std::memcmp(parts[1].data(), original.data(), big), 0) << "the server got bytes written after send()";
  ASSERT_EQ(parts[2].size(), small);
  EXPECT_EQ(std::memcmp(parts[2].data(), small_blob.data(), small), 0);
  ASSERT_EQ(parts[3].size(), medium);
  EXPECT_EQ(std::memcmp(parts[3].data(), medium_blob.data(), medium), 0);
}

// The ring is shared_memory_bytes, not the whole in-flight window: a blob larger than it
// takes the socket (from the app's memory), the others of the message still the ring.
TEST(SharedMemory, ABlobLargerThanTheRingTakesTheSocket) {
  Server server(ipc_address("larger"));
  auto options = server.client();
  options.shared_memory_bytes = 1u << 20;
  Result<std::unique_ptr<net::ClientConnection>> c = Error{"not opened"};
  std::vector<uint8_t> app = pattern(2u << 20, 7);
  const std::vector<uint8_t> original = app, medium = pattern(100u << 10, 8);
  server.serve_during([&] {
    c = net::ClientConnection::open(options);
    if (!c) return;
    net::OutgoingMessage m;
    m.add_copy("records!", 8);
    m.parts.push_back({app.data(), app.size(), nullptr, nullptr, true});
    m.add_copy(medium.data(), medium.size());
    ASSERT_TRUE(c.value()->send(std::move(m)));
    std::fill(app.begin(), app.end(), 0);
    ASSERT_TRUE(c.value()->wait_executed(1));
  });
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_TRUE(c.value()->shared_memory()) << c.value()->shared_memory_refusal();
  EXPECT_EQ(c.value()->stats().shared_parts, 1u) << "the 100 KiB blob";
  EXPECT_EQ(c.value()->stats().borrowed_parts, 1u) << "the 2 MiB array, through the socket";
  const auto& last = server.events.back();
  ASSERT_EQ(last.kind, net::ServerEvent::Kind::Message);
  ASSERT_EQ(last.parts.size(), 3u);
  ASSERT_EQ(last.parts[1].size(), original.size());
  EXPECT_EQ(std::memcmp(last.parts[1].data(), original.data(), original.size()), 0);
  ASSERT_EQ(last.parts[2].size(), medium.size());
  EXPECT_EQ(std::memcmp(last.parts[2].data(), medium.data(), medium.size()), 0);
}

// A ring of 1 MiB carrying 40 blobs of 300 KiB: space comes back only with acknowledgements,
// and every blob the server receives is the one sent (none overwritten by a later one).
TEST(SharedMemory, TheRingReusesSpaceOnlyAfterAcknowledgements) {
  Server server(ipc_address("ring"));
  auto options = server.client();
  options.max_bytes_in_flight = 1u << 20;
  const size_t blob = 300u << 10;
  const int count = 40;
  std::vector<bool> intact(count + 1, false);
  std::atomic<bool> done{false};
  // This server checks each message's blob before it acknowledges it.
  std::thread serving([&] {
    while (!done) {
      size_t before = server.events.size();
      server.socket->poll(5ms, server.events);
      for (size_t i = before; i < server.events.size(); ++i) {
        auto& e = server.events[i];
        if (e.kind != net::ServerEvent::Kind::Message) continue;
        auto expected = pattern(blob, static_cast<uint32_t>(e.sequence));
        intact[e.sequence] = e.parts.size() == 2 && e.parts[1].size() == blob &&
                             std::memcmp(e.parts[1].data(), expected.data(), blob) == 0;
        e.parts.clear();
        server.socket->acknowledge(e.peer, e.sequence);
      }
    }
  });
  auto c = net::ClientConnection::open(options);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_TRUE(c.value()->shared_memory()) << c.value()->shared_memory_refusal();
  for (int i = 1; i <= count; ++i) {
    net::OutgoingMessage m;
    m.add_copy("records!", 8);
    m.add_owned(pattern(blob, static_cast<uint32_t>(i)));
    auto sent = c.value()->send(std::move(m));
    ASSERT_TRUE(sent) << sent.error().message;
  }
  ASSERT_TRUE(c.value()->wait_executed(count));
  done = true;
  serving.join();
  EXPECT_EQ(c.value()->stats().shared_parts, static_cast<uint64_t>(count)) << "every blob went through the ring";
  for (int i = 1; i <= count; ++i) EXPECT_TRUE(intact[i]) << "blob of message " << i;
}

TEST(SharedMemory, TheRingAllocatesInOrderAndWraps) {
  auto s = net::SharedSegment::create(4096);
  ASSERT_TRUE(s) << s.error().message;
  auto& ring = s.value()->ring();
  auto a = ring.allocate(1500);  // message 1
  ring.assign_to(1);
  auto b = ring.allocate(1500);  // message 2
  ring.assign_to(2);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, net::kSharedHeaderBytes);
  EXPECT_EQ(*b, net::kSharedHeaderBytes + 1536) << "64-byte aligned";
  EXPECT_FALSE(ring.allocate(1500)) << "full until message 1 is acknowledged";
  EXPECT_FALSE(ring.could_ever_fit(4097));
  ring.release_through(1);
  auto c = ring.allocate(1500);  // message 3
  ASSERT_TRUE(c);
  EXPECT_EQ(*c, net::kSharedHeaderBytes) << "wrapped to the start, before message 2's block";
  EXPECT_FALSE(ring.allocate(1)) << "messages 2 and 3 hold the rest";
  ring.assign_to(3);
  ring.release_through(2);
  EXPECT_FALSE(ring.allocate(4096)) << "message 3 still holds its block";
  ring.release_through(3);
  EXPECT_EQ(*ring.allocate(4096), net::kSharedHeaderBytes) << "all free again";
}

// The server's copies release block by block, in any order: a block released before an
// older one keeps its space until the older one is released too.
TEST(SharedMemory, TheRingReusesABlockReleasedOutOfOrderOnlyAfterTheOlderOnes) {
  net::RingSpace ring(0, 3072);
  auto a = ring.allocate(1000), b = ring.allocate(1000), c = ring.allocate(1000);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(*b, 1024u);
  EXPECT_TRUE(ring.release(*b));
  EXPECT_FALSE(ring.release(*b)) << "released twice";
  EXPECT_FALSE(ring.release(5)) << "no block there";
  EXPECT_FALSE(ring.allocate(1)) << "b's space waits for a";
  EXPECT_EQ(ring.live_blocks(), 3u);
  EXPECT_TRUE(ring.release(*a));
  EXPECT_EQ(ring.live_blocks(), 1u) << "a and b came back together";
  auto d = ring.allocate(2048);
  ASSERT_TRUE(d);
  EXPECT_EQ(*d, 0u) << "a's and b's space, before c";
  EXPECT_FALSE(ring.allocate(1));
  EXPECT_TRUE(ring.release(*c));
  EXPECT_TRUE(ring.release(*d));
  EXPECT_EQ(ring.live_blocks(), 0u);
  EXPECT_EQ(*ring.allocate(3072), 0u);
}

// Copies live in the reserved memory while it has room, stay as copied while their
// messages live (whatever the source does afterwards), give their space back when the
// messages are destroyed, and a message may outlive the copies' owner.
TEST(SharedMemory, TheServersCopiesStayAsCopiedWhileTheirMessagesLive) {
  auto created = net::SharedCopies::create(1u << 20);
  ASSERT_TRUE(created) << created.error().message;
  std::shared_ptr<net::SharedCopies> copies = created.value();
  const size_t blob = 400u << 10;
  std::vector<uint8_t> source = pattern(blob, 1);
  std::vector<zmq::message_t> held;
  for (uint32_t i = 1; i <= 3; ++i) {
    source = pattern(blob, i);
    held.push_back(copies->copy(source));
  }
  std::fill(source.begin(), source.end(), 0xEE);  // the client writes its segment again
  EXPECT_EQ(copies->stats().reserved, 2u) << "two 400 KiB copies fit in 1 MiB";
  EXPECT_EQ(copies->stats().heap, 1u) << "the third found no room and went to the heap";
  held.erase(held.begin());  // message 1 executed
  source = pattern(blob, 4);
  held.push_back(copies->copy(source));
  EXPECT_EQ(copies->stats().reserved, 3u) << "message 1's space came back";
  copies.reset();  // the connection is gone; its messages are still queued
  for (uint32_t i = 0; i < held.size(); ++i) {
    auto expected = pattern(blob, i + 2);
    ASSERT_EQ(held[i].size(), blob);
    EXPECT_EQ(std::memcmp(held[i].data(), expected.data(), blob), 0) << "copy of message " << i + 2;
  }
  auto none = net::SharedCopies::create(0);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("copies of shared-memory blobs"), std::string::npos) << none.error().message;
}

TEST(SharedMemory, EnvelopeRecordsRoundTripAndRejectBadPartLists) {
  net::SharedMemoryOffer offer{42, 7, 1u << 20, {}};
  offer.nonce[3] = 9;
  auto o = net::decode_shared_memory_offer(net::encode_shared_memory_offer(offer));
  ASSERT_TRUE(o) << o.error().message;
  EXPECT_EQ(o->pid, 42u);
  EXPECT_EQ(o->fd, 7u);
  EXPECT_EQ(o->size, 1u << 20);
  EXPECT_EQ(o->nonce, offer.nonce);
  auto a = net::decode_shared_memory_answer(net::encode_shared_memory_answer({2, "no"}));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->code, 2u);
  EXPECT_EQ(a->reason, "no");
  auto t = net::decode_shared_token(net::encode_shared_token({5, {1, 3}}), 3);
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->sequence, 5u);
  EXPECT_EQ(t->parts, (std::vector<uint32_t>{1, 3}));
  EXPECT_FALSE(net::decode_shared_token(net::encode_shared_token({5, {1, 3}}), 2)) << "part 3 of 2 blobs";
  EXPECT_FALSE(net::decode_shared_token(net::encode_shared_token({5, {2, 2}}), 3)) << "not ascending";
  EXPECT_FALSE(net::decode_shared_token(net::encode_shared_token({5, {0}}), 3)) << "part 0 is the records";
  EXPECT_FALSE(net::decode_shared_token(net::encode_shared_token({5, {}}), 3)) << "no references";
  auto truncated = net::encode_shared_token({5, {1, 2, 3}});
  wire::put_u32(&truncated[16], 1000);
  EXPECT_FALSE(net::decode_shared_token(truncated, 3)) << "a count beyond the record";
}

// A hand-made client: handshake, a real segment offered, then whatever references it likes.
struct RawClient {
  zmq::socket_t socket;
  std::unique_ptr<net::SharedSegment> segment;
  RawClient(zmq::context_t& context, const std::string& address) : socket(context, zmq::socket_type::dealer) {
    socket.set(zmq::sockopt::linger, 0);
    socket.connect(address);
  }
  std::vector<zmq::message_t> receive() {
    std::vector<zmq::message_t> parts;
    socket.set(zmq::sockopt::rcvtimeo, 5000);
    for (;;) {
      zmq::message_t part;
      if (!socket.recv(part)) break;
      bool more = part.more();
      parts.push_back(std::move(part));
      if (!more) break;
    }
    return parts;
  }
  // Runs the handshake and the offer while `server` serves on another thread.
  void attach(Server& server) {
    server.serve_during([&] {
      socket.send(zmq::buffer(net::encode_hello(net::local_hello("raw client", 99), false)));
      ASSERT_FALSE(receive().empty()) << "no HelloReply";
      auto s = net::SharedSegment::create(1u << 20);
      ASSERT_TRUE(s) << s.error().message;
      segment = std::move(s.value());
      socket.send(zmq::buffer(net::encode_shared_memory_offer(segment->offer())));
      auto answer = receive();
      ASSERT_EQ(answer.size(), 1u);
      auto a = net::decode_shared_memory_answer(bytes_of(answer[0]));
      ASSERT_TRUE(a) << a.error().message;
      ASSERT_EQ(a->code, 0u) << a->reason;
    });
  }
  void send_reference(uint64_t offset, uint64_t length, uint64_t sequence = 1) {
    std::vector<uint8_t> reference(16);
    wire::put_u64(&reference[0], offset);
    wire::put_u64(&reference[8], length);
    socket.send(zmq::buffer(net::encode_shared_token({sequence, {1}})), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(std::string("records!")), zmq::send_flags::sndmore);
    socket.send(zmq::buffer(reference));
  }
};

TEST(SharedMemory, AMalformedReferenceDropsThatConnectionAndTheServerServesOthers) {
  Server server(ipc_address("malformed"));
  RawClient past_the_end(server.context, server.socket->endpoint()), overflowing(server.context, server.socket->endpoint());
  past_the_end.attach(server);
  overflowing.attach(server);
  const uint64_t size = past_the_end.segment->offer().size;
  past_the_end.send_reference(size - 8, 16);
  overflowing.send_reference(64, std::numeric_limits<uint64_t>::max() - 32);  // offset + length wraps around
  server.poll_until([&] { return server.count(net::ServerEvent::Kind::Closed) == 2; });
  EXPECT_EQ(server.count(net::ServerEvent::Kind::Message), 0u) << "no bad reference reached the decoder";
  ASSERT_EQ(server.count(net::ServerEvent::Kind::Closed), 2u);
  for (const auto& e : server.events)
    if (e.kind == net::ServerEvent::Kind::Closed) {
      EXPECT_NE(e.reason.find("outside the"), std::string::npos) << e.reason;
    }
  for (RawClient* raw : {&past_the_end, &overflowing}) {
    auto error = raw->receive();
    ASSERT_EQ(error.size(), 1u);
    auto e = net::decode_error(bytes_of(error[0]));
    ASSERT_TRUE(e);
    EXPECT_EQ(e->code, net::kProtocolError);
    EXPECT_NE(e->reason.find("shared-memory reference"), std::string::npos) << e->reason;
  }

  // Another client is served as before, through its own segment.
  auto c = open_and_send_one_blob(server, 5);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_TRUE(c.value()->shared_memory());
  expect_last_blob(server, 5);
}

// A client that writes its segment after the server received a message (or names the
// same bytes in several messages) changes nothing the decoder sees: each message carries
// the bytes as they were when it arrived.
TEST(SharedMemory, AClientWritingItsSegmentAfterTheServerReceivedChangesNoMessage) {
  Server server(ipc_address("rewritten"));
  RawClient raw(server.context, server.socket->endpoint());
  raw.attach(server);
  const size_t blob = 300u << 10;
  const uint64_t offset = net::kSharedHeaderBytes;
  for (uint64_t sequence = 1; sequence <= 4; ++sequence) {
    auto bytes = pattern(blob, static_cast<uint32_t>(sequence));
    std::memcpy(raw.segment->at(offset), bytes.data(), blob);
    raw.send_reference(offset, blob, sequence);  // the same bytes of the segment each time
    server.poll_until([&] { return server.count(net::ServerEvent::Kind::Message) == sequence; });
    ASSERT_EQ(server.count(net::ServerEvent::Kind::Message), sequence);
  }
  std::memset(raw.segment->at(offset), 0xEE, blob);
  for (const auto& e : server.events) {
    if (e.kind != net::ServerEvent::Kind::Message) continue;
    auto expected = pattern(blob, static_cast<uint32_t>(e.sequence));
    ASSERT_EQ(e.parts.size(), 2u);
    ASSERT_EQ(e.parts[1].size(), blob);
    EXPECT_EQ(std::memcmp(e.parts[1].data(), expected.data(), blob), 0) << "message " << e.sequence;
  }
}

TEST(SharedMemory, AReferenceWithoutAMappedSegmentIsAProtocolError) {
  Server server(ipc_address("unmapped"));
  RawClient raw(server.context, server.socket->endpoint());
  server.serve_during([&] {
    raw.socket.send(zmq::buffer(net::encode_hello(net::local_hello("raw client", 99), false)));
    ASSERT_FALSE(raw.receive().empty());
  });
  raw.send_reference(0, 16);
  server.poll_until([&] { return server.count(net::ServerEvent::Kind::Closed) == 1; });
  ASSERT_EQ(server.count(net::ServerEvent::Kind::Closed), 1u);
  EXPECT_NE(server.events.back().reason.find("without mapped shared memory"), std::string::npos) << server.events.back().reason;
}

TEST(SharedMemory, ARefusingServerLeavesTheSocketPathWithOneLogLine) {
  Server server(ipc_address("refused"), false);
  std::vector<std::string> client_log;
  Result<std::unique_ptr<net::ClientConnection>> c = Error{"not opened"};
  std::vector<uint8_t> app = pattern(2u << 20, 8);
  const std::vector<uint8_t> original = app;
  server.serve_during([&] {
    c = net::ClientConnection::open(server.client(&client_log));
    if (!c) return;
    net::OutgoingMessage m;
    m.add_copy("records!", 8);
    m.parts.push_back({app.data(), app.size(), nullptr, nullptr, true});
    ASSERT_TRUE(c.value()->send(std::move(m)));
    std::fill(app.begin(), app.end(), 0);
    ASSERT_TRUE(c.value()->wait_executed(1));
  });
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_FALSE(c.value()->shared_memory());
  EXPECT_NE(c.value()->shared_memory_refusal().find("shared memory is off"), std::string::npos)
      << c.value()->shared_memory_refusal();
  ASSERT_EQ(client_log.size(), 1u);
  EXPECT_NE(client_log[0].find("blobs go through the socket"), std::string::npos) << client_log[0];
  EXPECT_EQ(c.value()->stats().shared_parts, 0u);
  EXPECT_EQ(c.value()->stats().borrowed_parts, 1u) << "the socket path, zero-copy as before";
  const auto& last = server.events.back();
  ASSERT_EQ(last.kind, net::ServerEvent::Kind::Message);
  ASSERT_EQ(last.parts.size(), 2u);
  ASSERT_EQ(last.parts[1].size(), original.size());
  EXPECT_EQ(std::memcmp(last.parts[1].data(), original.data(), original.size()), 0);
}

// The client offers only where its address says the server is on this host; over tcp
// to 127.0.0.1 the server maps it too (it checks the peer's address is loopback).
TEST(SharedMemory, OnlyAddressesOfThisHostAreOfferedSharedMemory) {
  EXPECT_TRUE(net::is_same_host_address("ipc:///tmp/x.sock"));
  EXPECT_TRUE(net::is_same_host_address("tcp://127.0.0.1:5555"));
  EXPECT_TRUE(net::is_same_host_address("tcp://[::1]:5555"));
  EXPECT_TRUE(net::is_same_host_address("tcp://localhost:5555"));
  EXPECT_FALSE(net::is_same_host_address("tcp://10.0.0.5:5555"));
  EXPECT_FALSE(net::is_same_host_address("tcp://render1:5555"));
  EXPECT_FALSE(net::is_same_host_address("tcp://127.0.0.1"));
  EXPECT_FALSE(net::is_same_host_address("inproc://x"));
  Server server("tcp://127.0.0.1:0");
  auto c = open_and_send_one_blob(server, 6);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_TRUE(c.value()->shared_memory()) << c.value()->shared_memory_refusal();
  EXPECT_EQ(c.value()->stats().shared_parts, 1u);
  expect_last_blob(server, 6);
}

TEST(SharedMemory, TheServerOpensOnlyASealedSegmentWithTheOfferedNonce) {
  auto s = net::SharedSegment::create(1u << 20);
  ASSERT_TRUE(s) << s.error().message;
  net::SharedMemoryOffer offer = s.value()->offer();
  auto mapped = net::SharedMapping::open(offer, offer.pid);
  ASSERT_TRUE(mapped) << mapped.error().message;
  EXPECT_EQ(mapped.value()->size(), offer.size);
  auto wrong_nonce = offer;
  wrong_nonce.nonce[0] ^= 1;
  auto refused = net::SharedMapping::open(wrong_nonce, offer.pid);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("nonce"), std::string::npos) << refused.error().message;
  auto wrong_size = offer;
  wrong_size.size += 4096;
  EXPECT_FALSE(net::SharedMapping::open(wrong_size, offer.pid));
  auto wrong_pid = net::SharedMapping::open(offer, offer.pid + 1);
  ASSERT_FALSE(wrong_pid);
  EXPECT_NE(wrong_pid.error().message.find("socket's peer"), std::string::npos) << wrong_pid.error().message;
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  auto not_memfd = offer;
  not_memfd.fd = static_cast<uint32_t>(pipe_fds[0]);
  EXPECT_FALSE(net::SharedMapping::open(not_memfd, offer.pid)) << "a pipe is no segment";
  close(pipe_fds[0]);
  close(pipe_fds[1]);
  s.value()->close_descriptor();
  auto gone = net::SharedMapping::open(offer, offer.pid);
  ASSERT_FALSE(gone);
  EXPECT_NE(gone.error().message.find("cannot open"), std::string::npos) << gone.error().message;
  // A reference is checked against the mapping, with no overflow.
  std::vector<uint8_t> reference(16);
  wire::put_u64(&reference[0], offer.size);
  wire::put_u64(&reference[8], 0);
  EXPECT_TRUE(mapped.value()->resolve(reference)) << "an empty range at the end";
  wire::put_u64(&reference[8], 1);
  EXPECT_FALSE(mapped.value()->resolve(reference));
  wire::put_u64(&reference[0], 1);
  wire::put_u64(&reference[8], std::numeric_limits<uint64_t>::max());
  EXPECT_FALSE(mapped.value()->resolve(reference));
  EXPECT_FALSE(mapped.value()->resolve(std::span<const uint8_t>(reference.data(), 15)));
}

}  // namespace
