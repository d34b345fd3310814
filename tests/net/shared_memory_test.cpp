// Shared memory between a client and a server on one host (glstream/net/shared_memory.h):
// blobs arrive intact through the segment and the app's memory is free when send()
// returns; the ring reuses space only after acknowledgements; a malformed reference
// drops that connection and no other; a server that refuses leaves the socket path.
// Real ZeroMQ sockets over ipc, a real memfd opened through /proc.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <linux/falloc.h>
#include <sys/mman.h>
#include <unistd.h>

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
#include "glstream/net/shared_memory.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_format.h"
#include "glstream/wire_pack_records.h"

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

// A hostile client: while the server decodes messages whose blobs lie in its segment, it
// overwrites the whole ring again and again, punches a hole over it and tries to shrink
// and to grow the segment.
// The seals refuse every truncate (a shrunk segment would turn the server's reads into
// SIGBUS); the server decodes every message (lengths come from the records, never from
// the segment), hands glBufferData's bytes to GL in place (GL only copies them) and
// glCallLists' names from a copy taken before decoding; it does not crash.
GlsDispatch reading_dispatch() {
  GlsDispatch d{};
  static std::vector<uint8_t> storage;  // what GL would copy the bytes into
  d.glBufferData = [](GLenum, GLsizeiptr size, const void* data, GLenum) {
    storage.assign(static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + size);
  };
  d.glCallLists = [](GLsizei n, GLenum, const void* lists) {
    storage.assign(static_cast<const uint8_t*>(lists), static_cast<const uint8_t*>(lists) + n);
  };
  return d;
}

TEST(SharedMemory, AClientWritingAndTruncatingItsSegmentCannotCrashTheServer) {
  Server server(ipc_address("hostile"));
  RawClient raw(server.context, server.socket->endpoint());
  raw.attach(server);
  const uint64_t ring = raw.segment->offer().size - net::kSharedHeaderBytes;
  const int fd = static_cast<int>(raw.segment->offer().fd);
  // Two blobs of 300 KiB: glBufferData's data, then glCallLists' names.
  const size_t blob = 300u << 10;
  wire::Writer writer;
  auto bytes = pattern(blob, 1);
  ASSERT_TRUE(wire::pack_glBufferData(writer, GL_ARRAY_BUFFER, GLsizeiptr(blob), bytes.data(), GL_STATIC_DRAW));
  ASSERT_TRUE(wire::pack_glCallLists(writer, GLsizei(blob), GL_UNSIGNED_BYTE, bytes.data()));
  wire::OutMessage records = writer.take_message();
  ASSERT_EQ(records.part_count(), 3u);
  const uint64_t offsets[2] = {net::kSharedHeaderBytes, net::kSharedHeaderBytes + blob};

  std::atomic<bool> done{false};
  std::atomic<uint64_t> scribbles{0}, truncates_refused{0}, truncates_allowed{0}, holes_punched{0};
  std::thread hostile([&] {
    for (uint8_t value = 0; !done; ++value) {
      std::memset(raw.segment->at(net::kSharedHeaderBytes), value, ring);
      ++scribbles;
      for (off_t size : {off_t(net::kSharedHeaderBytes), off_t(0), off_t(raw.segment->offer().size * 2)})
        (ftruncate(fd, size) == 0 ? truncates_allowed : truncates_refused)++;
      // Punching a hole is allowed (only F_SEAL_WRITE would refuse it): the server then
      // reads zeros there, no SIGBUS.
      holes_punched += fallocate(fd, FALLOC_FL_PUNCH_HOLE | FALLOC_FL_KEEP_SIZE, off_t(net::kSharedHeaderBytes), off_t(ring)) == 0;
    }
  });
  constexpr uint64_t kMessages = 20;
  const GlsDispatch reading = reading_dispatch();
  wire::Decoder decoder(reading);
  uint64_t decoded = 0;
  for (uint64_t sequence = 1; sequence <= kMessages; ++sequence) {
    // At least one more round of scribbles and truncates before each message, and more
    // while the server receives and decodes it.
    const uint64_t rounds = scribbles.load();
    for (auto deadline = Clock::now() + 5s; scribbles.load() == rounds && Clock::now() < deadline;) std::this_thread::yield();
    ASSERT_GT(scribbles.load(), rounds) << "the hostile thread stopped";
    std::vector<std::vector<uint8_t>> references;
    for (int k = 0; k < 2; ++k) {
      references.emplace_back(16);
      wire::put_u64(&references.back()[0], offsets[k]);
      wire::put_u64(&references.back()[8], blob);
    }
    raw.socket.send(zmq::buffer(net::encode_shared_token({sequence, {1, 2}})), zmq::send_flags::sndmore);
    raw.socket.send(zmq::buffer(records.part(0).data, records.part(0).size), zmq::send_flags::sndmore);
    raw.socket.send(zmq::buffer(references[0]), zmq::send_flags::sndmore);
    raw.socket.send(zmq::buffer(references[1]));
    server.poll_until([&] { return server.count(net::ServerEvent::Kind::Message) == sequence; });
    ASSERT_EQ(server.count(net::ServerEvent::Kind::Message), sequence) << "message " << sequence << " never arrived";
    const net::ServerEvent& e = server.events.back();
    EXPECT_EQ(e.shared, (std::vector<uint8_t>{0, 1, 1})) << "the records travel on the socket, both blobs in the segment";
    // The decoder needs part 0 8-aligned, as the server's own copy gives it.
    std::vector<uint64_t> aligned((e.parts[0].size() + 7) / 8);
    std::memcpy(aligned.data(), e.parts[0].data(), e.parts[0].size());
    std::vector<std::span<const uint8_t>> parts{{reinterpret_cast<const uint8_t*>(aligned.data()), e.parts[0].size()}};
    for (size_t i = 1; i < e.parts.size(); ++i) parts.emplace_back(e.parts[i].data<uint8_t>(), e.parts[i].size());
    auto r = decoder.decode(wire::InMessage{parts, e.shared}, 0, nullptr, nullptr);
    ASSERT_TRUE(r) << r.error().message;
    decoded += r.value() == e.parts[0].size();
  }
  done = true;
  hostile.join();
  EXPECT_EQ(decoded, kMessages);
  EXPECT_EQ(decoder.shared_blobs_in_place(), kMessages) << "glBufferData's bytes straight from the segment";
  EXPECT_EQ(decoder.shared_blobs_copied(), kMessages) << "glCallLists' names from a private copy";
  EXPECT_GT(scribbles.load(), 0u);
  EXPECT_EQ(truncates_allowed.load(), 0u) << "the seals refuse every truncate";
  EXPECT_GT(truncates_refused.load(), 0u);
  EXPECT_GT(holes_punched.load(), 0u);
  EXPECT_EQ(server.count(net::ServerEvent::Kind::Closed), 0u) << "the hostile client stayed connected";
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
  // A memfd without F_SEAL_SHRINK (its owner could truncate it under the mapping).
  int unsealed = memfd_create("glstream-unsealed-test", MFD_CLOEXEC);
  ASSERT_GE(unsealed, 0);
  ASSERT_EQ(ftruncate(unsealed, off_t(offer.size)), 0);
  ASSERT_EQ(pwrite(unsealed, offer.nonce.data(), offer.nonce.size(), 0), ssize_t(offer.nonce.size()));
  auto not_sealed = offer;
  not_sealed.fd = static_cast<uint32_t>(unsealed);
  auto unsealed_refused = net::SharedMapping::open(not_sealed, offer.pid);
  ASSERT_FALSE(unsealed_refused);
  EXPECT_NE(unsealed_refused.error().message.find("F_SEAL_SHRINK"), std::string::npos) << unsealed_refused.error().message;
  close(unsealed);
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
