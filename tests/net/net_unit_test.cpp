// Unit tests of net/ (handshake, envelopes, connections over inproc and ipc, flow
// control, dead peers, CURVE) and of the server's serializer (barriers, semaphores, id
// translation, context switches), driven in-process with a recording dispatch table.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "glstream/net/client_connection.h"
#include "glstream/net/curve_keys.h"
#include "glstream/net/envelope.h"
#include "glstream/net/handshake.h"
#include "glstream/net/server_socket.h"
#include "glstream/server.h"
#include "glstream/wire_pack.h"
#include "sync_objects.h"

namespace {

using namespace gls;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("glstream-net-test-" + std::to_string(getpid()) + "-" + name)).string();
}

TEST(Handshake, RoundTripsAndChecksEveryField) {
  net::Hello h = net::local_hello("app[1]@host thread 1", 42);
  auto bytes = net::encode_hello(h, false);
  EXPECT_EQ(bytes.size() % 8, 0u);
  auto back = net::decode_hello(bytes, false);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->peer_name, h.peer_name);
  EXPECT_EQ(back->process_token, 42u);
  EXPECT_EQ(back->opcode_table_hash, h.opcode_table_hash);
  EXPECT_FALSE(net::decode_hello(bytes, true)) << "a Hello is not a HelloReply";
  for (size_t cut : {size_t{0}, size_t{8}, size_t{95}, bytes.size() - 8}) {
    auto truncated = net::decode_hello(std::span(bytes.data(), cut), false);
    EXPECT_FALSE(truncated) << cut;
  }
  auto corrupt = bytes;
  corrupt[88] = 0xff;  // name length beyond the record
  EXPECT_FALSE(net::decode_hello(corrupt, false));
  // A parallel job's rank and rank count; a rank outside 0..ranks-1 is refused.
  h.rank = 2;
  h.ranks = 3;
  auto ranked = net::decode_hello(net::encode_hello(h, false), false);
  ASSERT_TRUE(ranked) << ranked.error().message;
  EXPECT_EQ(ranked->rank, 2u);
  EXPECT_EQ(ranked->ranks, 3u);
  for (auto [rank, ranks] : {std::pair{3u, 3u}, std::pair{1u, 0u}, std::pair{0u, net::kMaxRanks + 1}}) {
    h.rank = rank;
    h.ranks = ranks;
    auto bad = net::decode_hello(net::encode_hello(h, false), false);
    ASSERT_FALSE(bad) << rank << " of " << ranks;
    EXPECT_NE(bad.error().message.find("rank"), std::string::npos) << bad.error().message;
  }
  // The job id (since version 5) travels whole.
  h.rank = 1;
  h.ranks = 2;
  h.job = {0x0123456789abcdefu, 0xfedcba9876543210u};
  auto of_job = net::decode_hello(net::encode_hello(h, false), false);
  ASSERT_TRUE(of_job) << of_job.error().message;
  EXPECT_EQ(of_job->job, h.job);
  // A peer of another protocol version is told the version, whatever its layout breaks:
  // version 4's Hello had no job id (16 bytes shorter), version 3's no ranks either.
  for (auto [version, shorter] : {std::pair{4u, 16u}, std::pair{3u, 24u}}) {
    auto older = net::encode_hello(net::local_hello("app", 1), false);
    older[12] = static_cast<uint8_t>(version);
    older.resize(older.size() - shorter);
    older[4] = static_cast<uint8_t>(older.size());
    auto refused = net::decode_hello(older, false);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find(fmt::format("protocol version {} (this is version {})", version, net::kProtocolVersion)), std::string::npos)
        << refused.error().message;
  }
}

TEST(Handshake, MismatchNamesBothSides) {
  net::Hello self = net::local_hello("server 'render'", 0), peer = net::local_hello("app[7]@h", 1);
  EXPECT_TRUE(net::check_compatible(self, peer, "server", "client"));
  peer.protocol_version = 9;
  auto v = net::check_compatible(self, peer, "server", "client");
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find(fmt::format("version {} (this server) differs from version 9 (client 'app[7]@h')",
                                               net::kProtocolVersion)),
            std::string::npos)
      << v.error().message;
  peer = net::local_hello("app[7]@h", 1);
  peer.opcode_table_hash = 0x1234;
  auto o = net::check_compatible(self, peer, "server", "client");
  ASSERT_FALSE(o);
  EXPECT_NE(o.error().message.find("differs from 0000000000001234 (client 'app[7]@h'"), std::string::npos) << o.error().message;
}

// The HelloReply's constant GL state (net/gl_constants.h): what the server encodes comes
// back exactly, and every truncation or corrupted count is refused, never misread.
TEST(Handshake, ReplyCarriesTheServersConstants) {
  net::Hello h = net::local_hello("server 'render'", 0);
  h.constants.present = true;
  h.constants.vendor = "Mesa";
  h.constants.renderer = "llvmpipe";
  h.constants.version = "4.5 (Compatibility Profile) Mesa 22.3.6";
  h.constants.shading_language_version = "4.50";
  h.constants.extensions_string = "GL_ARB_a GL_ARB_b ";
  h.constants.extensions = {"GL_ARB_b", "GL_ARB_a"};
  h.constants.limits = {{0x0D33, {{16384, 16384.0, 16384, 16384.0f, 1}}},
                        {0x846E, {{1, 1.0, 1, 1.0f, 1}, {7, 7.5, 8, 7.5f, 1}}},
                        {0x9111, {{INT64_MAX, 9.2e18, INT32_MAX, 9.2e18f, 1}}}};
  auto bytes = net::encode_hello(h, true);
  auto back = net::decode_hello(bytes, true);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->constants, h.constants);
  EXPECT_EQ(back->peer_name, h.peer_name);
  ASSERT_NE(back->constants.find(0x846E), nullptr);
  EXPECT_EQ(back->constants.find(0x846E)->values[1].integer, 8);
  EXPECT_EQ(back->constants.find(0x1234), nullptr);

  size_t fixed = net::encode_hello(net::local_hello("server 'render'", 0), true).size();
  for (size_t cut = fixed + 1; cut < bytes.size(); cut += 3) {
    std::vector<uint8_t> t(bytes.begin(), bytes.begin() + cut);
    uint32_t length = static_cast<uint32_t>(cut);
    std::memcpy(&t[4], &length, 4);  // a consistent record length: only the section is short
    EXPECT_FALSE(net::decode_hello(t, true)) << "cut at " << cut;
  }
  auto corrupt = bytes;
  uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(&corrupt[fixed], &huge, 4);  // string count
  EXPECT_FALSE(net::decode_hello(corrupt, true));
  corrupt = bytes;
  std::memcpy(&corrupt[fixed + 4], &huge, 4);  // limit count
  EXPECT_FALSE(net::decode_hello(corrupt, true));

  // No constants: a reply as before, and a Hello never carries them.
  net::Hello plain = net::local_hello("server", 0);
  auto none = net::decode_hello(net::encode_hello(plain, true), true);
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->constants.present);
  auto hello_bytes = net::encode_hello(h, false);
  EXPECT_TRUE(net::decode_hello(hello_bytes, false));
  EXPECT_EQ(hello_bytes.size(), (112 + h.peer_name.size() + 7) / 8 * 8);  // 112 fixed bytes since version 5
}

TEST(Envelope, RecordsRoundTripAndRejectBadLengths) {
  auto t = net::decode_token(net::encode_token({77}));
  ASSERT_TRUE(t);
  EXPECT_EQ(t->sequence, 77u);
  auto r = net::decode_reply(net::encode_reply({5, 12}));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->bytes, 12u);
  auto e = net::decode_error(net::encode_error({net::kRefused, "no"}));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason, "no");
  auto bad = net::encode_token({1});
  bad[4] = 24;  // length says 24 in a 16-byte part
  EXPECT_FALSE(net::decode_token(bad));
  EXPECT_FALSE(net::decode_error(std::vector<uint8_t>(8, 0)));
}

struct Pair {
  zmq::context_t context{1};
  std::unique_ptr<net::ServerSocket> server;
  std::vector<net::ServerEvent> events;
  std::string address;

  explicit Pair(const std::string& address_, net::CurveServerKeys curve = {}) : address(address_) {
    net::ServerOptions o;
    o.address = address;
    o.context = &context;
    o.curve = curve;
    o.heartbeat.timeout = 1000ms;
    auto s = net::ServerSocket::bind(o);
    EXPECT_TRUE(s) << (s ? "" : s.error().message);
    server = std::move(s.value());
  }
  net::ClientOptions client_options() {
    net::ClientOptions o;
    o.address = server->endpoint();
    o.context = &context;
    o.client_name = "test client";
    o.process_token = 5;
    o.connect_timeout = 2000ms;
    o.reply_timeout = 2000ms;
    o.heartbeat.timeout = 1000ms;
    return o;
  }
  // Serves the handshake (and collects events) on a thread while the client connects.
  Result<std::unique_ptr<net::ClientConnection>> connect(net::ClientOptions o) {
    std::atomic<bool> done{false};
    std::thread serve([&] {
      while (!done) server->poll(10ms, events);
    });
    auto c = net::ClientConnection::open(o);
    done = true;
    serve.join();
    return c;
  }
  void poll_until(size_t count) {
    auto deadline = Clock::now() + 5s;
    while (events.size() < count && Clock::now() < deadline) server->poll(50ms, events);
  }
};

net::OutgoingMessage message_of(size_t bytes) {
  net::OutgoingMessage m;
  m.add_owned(std::vector<uint8_t>(bytes, 0));
  return m;
}

TEST(Connection, MessagesAcknowledgementsAndRepliesOverInproc) {
  Pair p("inproc://net-test-1");
  auto c = p.connect(p.client_options());
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(p.events.size(), 1u);
  EXPECT_EQ(p.events[0].kind, net::ServerEvent::Kind::Connected);
  EXPECT_EQ(p.events[0].hello.process_token, 5u);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(c.value()->send(message_of(64 * (i + 1))));
  p.poll_until(4);
  ASSERT_EQ(p.events.size(), 4u);
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(p.events[i].kind, net::ServerEvent::Kind::Message);
    EXPECT_EQ(p.events[i].sequence, uint64_t(i));
    EXPECT_EQ(p.events[i].parts.at(0).size(), size_t(64 * i));
  }
  const uint8_t payload[] = {1, 2, 3, 4, 5};
  p.server->acknowledge(p.events[0].peer, 3);
  p.server->reply(p.events[0].peer, 2, payload);
  ASSERT_TRUE(c.value()->wait_executed(3));
  EXPECT_EQ(c.value()->bytes_in_flight(), 0u);
  auto reply = c.value()->wait_reply(2);
  ASSERT_TRUE(reply) << reply.error().message;
  EXPECT_EQ(std::vector<uint8_t>(reply->begin(), reply->end()), std::vector<uint8_t>(payload, payload + 5));
}

TEST(Connection, BytesInFlightAreBoundedAndTheWaitTimesOut) {
  Pair p("inproc://net-test-2");
  auto o = p.client_options();
  o.max_bytes_in_flight = 1000;
  o.reply_timeout = 200ms;
  auto c = p.connect(o);
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_TRUE(c.value()->send(message_of(600)));
  auto start = Clock::now();
  auto second = c.value()->send(message_of(600));  // nobody acknowledges: back-pressure
  ASSERT_FALSE(second);
  EXPECT_GE(Clock::now() - start, 190ms);
  EXPECT_NE(second.error().message.find("max_bytes_in_flight"), std::string::npos) << second.error().message;
  EXPECT_FALSE(c.value()->send(message_of(8))) << "errors are sticky";
}

TEST(Connection, AcknowledgementsReleaseBackPressure) {
  Pair p("inproc://net-test-3");
  auto o = p.client_options();
  o.max_bytes_in_flight = 1000;
  auto c = p.connect(o);
  ASSERT_TRUE(c) << c.error().message;
  std::atomic<bool> done{false};
  std::thread server([&] {
    std::vector<net::ServerEvent> events;
    while (!done) {
      events.clear();
      p.server->poll(10ms, events);
      for (auto& e : events)
        if (e.kind == net::ServerEvent::Kind::Message) p.server->acknowledge(e.peer, e.sequence);
    }
  });
  for (int i = 0; i < 50; ++i) ASSERT_TRUE(c.value()->send(message_of(600))) << i;
  EXPECT_GT(c.value()->stats().flow_control_waits, 0u);
  EXPECT_LE(c.value()->bytes_in_flight(), 1000u);
  ASSERT_TRUE(c.value()->close());
  done = true;
  server.join();
}

// A borrowed part is the application's own array (the send SPU's zero_copy_bytes): GL
// lets the application overwrite it as soon as the call returns, so send() may return
// only once ZeroMQ has written it to the socket. The array is overwritten right after
// send(); the server must still receive the original bytes (8 MiB: more than the
// socket buffers hold, so an early return would be caught).
TEST(Connection, BorrowedPartsAreOnTheSocketWhenSendReturns) {
  Pair p("ipc://" + temp_path("borrowed"));
  auto options = p.client_options();
  options.shared_memory = false;  // the socket path (shared_memory_test.cpp has the other)
  auto c = p.connect(options);
  ASSERT_TRUE(c) << c.error().message;
  const size_t size = 8u << 20;
  std::vector<uint8_t> app(size), original(size);
  for (size_t i = 0; i < size; ++i) original[i] = app[i] = static_cast<uint8_t>(i * 2654435761u >> 24);
  net::OutgoingMessage m;
  m.add_copy("records", 8);
  m.parts.push_back({app.data(), app.size(), nullptr, nullptr, true});
  ASSERT_TRUE(c.value()->send(std::move(m)));
  std::fill(app.begin(), app.end(), 0xEE);  // the application reuses its memory
  EXPECT_EQ(c.value()->stats().borrowed_parts, 1u);
  EXPECT_EQ(c.value()->stats().borrowed_bytes, size);
  p.poll_until(2);
  ASSERT_EQ(p.events.size(), 2u);
  ASSERT_EQ(p.events[1].parts.size(), 2u);
  const auto& got = p.events[1].parts[1];
  ASSERT_EQ(got.size(), size);
  EXPECT_EQ(std::memcmp(got.data(), original.data(), size), 0) << "the server got bytes the application wrote after send()";
}

// The packer's side: a blob of at least borrow_threshold bytes is not copied; its part
// is the caller's memory, flagged so the transport waits for it.
TEST(Connection, TheWriterBorrowsLargeBlobsInsteadOfCopying) {
  wire::Writer w;
  w.borrow_threshold = 1u << 20;
  std::vector<uint8_t> big(2u << 20, 7), small(128u << 10, 9);
  w.add_blob(small.data(), small.size());
  w.add_blob(big.data(), big.size());
  EXPECT_EQ(w.borrowed_count(), 1u);
  auto m = w.take_message();
  EXPECT_EQ(w.borrowed_count(), 0u);
  ASSERT_EQ(m.part_count(), 3u);
  EXPECT_FALSE(m.part(1).borrowed);
  EXPECT_NE(m.part(1).data, small.data()) << "a blob under the threshold is copied";
  EXPECT_TRUE(m.part(2).borrowed);
  EXPECT_EQ(m.part(2).data, big.data()) << "a blob over the threshold is the caller's memory";
  EXPECT_EQ(m.part(2).size, big.size());
}

TEST(Connection, NoServerIsReportedWithTheAddressAfterTheConnectTimeout) {
  zmq::context_t context(1);
  net::ClientOptions o;
  o.address = "ipc://" + temp_path("nobody");
  o.context = &context;
  o.connect_timeout = 300ms;
  auto c = net::ClientConnection::open(o);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find(o.address), std::string::npos) << c.error().message;
  EXPECT_NE(c.error().message.find("300 ms"), std::string::npos) << c.error().message;
}

TEST(Connection, ADeadServerIsNoticedAtOnceOverIpc) {
  auto p = std::make_unique<Pair>("ipc://" + temp_path("dead-server"));
  auto c = p->connect(p->client_options());
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_TRUE(c.value()->send(message_of(64)));
  p->poll_until(2);
  p->server.reset();  // the server goes away without a word
  auto start = Clock::now();
  auto r = c.value()->wait_executed(1);
  ASSERT_FALSE(r);
  EXPECT_LT(Clock::now() - start, 1500ms);
  EXPECT_NE(r.error().message.find("lost server"), std::string::npos) << r.error().message;
}

TEST(Connection, TheServerReportsAClientThatVanishesOverIpc) {
  Pair p("ipc://" + temp_path("vanishing-client"));
  auto c = p.connect(p.client_options());
  ASSERT_TRUE(c) << c.error().message;
  std::string peer = p.events.at(0).peer;
  c.value().reset();  // closed without goodbye
  auto deadline = Clock::now() + 5s;
  bool closed = false;
  while (!closed && Clock::now() < deadline) {
    p.server->poll(50ms, p.events);
    for (auto& e : p.events) closed |= e.kind == net::ServerEvent::Kind::Closed && e.peer == peer;
  }
  EXPECT_TRUE(closed);
}

// libzmq sends socket-monitor events from its I/O thread with a blocking send: an event
// for a monitor whose reading end was closed blocks that thread for good, and with it
// every connection of the process (libzmq issue #3575; net_bench's second handshake timed
// out so). A connection's socket outlives its owner while it lingers: here a handshake
// times out against a peer that never speaks ZMTP, the connection is destroyed with its
// Hello unsent, and only then does the peer hang up. The process's other connections
// must still work.
TEST(Connection, APeerLeavingAfterItsConnectionWasDestroyedStallsNoOtherConnection) {
  // One I/O thread for everything, as in every glstream process. If it stalls, the
  // context could never be terminated: it is then leaked, and the test fails instead of hanging.
  auto* context = new zmq::context_t(1);
  const std::string silent_path = temp_path("silent-peer");
  std::filesystem::remove(silent_path);
  int listener = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(listener, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(silent_path.size(), sizeof address.sun_path);
  std::memcpy(address.sun_path, silent_path.c_str(), silent_path.size() + 1);
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0) << silent_path;
  ASSERT_EQ(::listen(listener, 4), 0);
  net::ClientOptions o;
  o.address = "ipc://" + silent_path;
  o.context = context;
  o.connect_timeout = 300ms;
  auto failed = net::ClientConnection::open(o);
  ASSERT_FALSE(failed) << "the silent peer never answers the handshake";
  // The connection is gone, its socket still lingers; now its peer hangs up.
  pollfd pending{listener, POLLIN, 0};
  ASSERT_EQ(::poll(&pending, 1, 2000), 1) << "the client connected";
  int peer = ::accept(listener, nullptr, nullptr);
  ASSERT_GE(peer, 0);
  ::close(peer);
  ::close(listener);
  std::filesystem::remove(silent_path);

  net::ServerOptions so;
  so.address = "ipc://" + temp_path("after-silent-peer");
  so.context = context;
  auto server = net::ServerSocket::bind(so);
  ASSERT_TRUE(server) << server.error().message;
  std::atomic<bool> done{false};
  std::thread serve([&] {
    std::vector<net::ServerEvent> events;
    while (!done) server.value()->poll(10ms, events);
  });
  net::ClientOptions good;
  good.address = server.value()->endpoint();
  good.context = context;
  good.client_name = "after the silent peer";
  good.connect_timeout = 3000ms;
  auto c = net::ClientConnection::open(good);
  done = true;
  serve.join();
  ASSERT_TRUE(c) << c.error().message << " (libzmq's I/O thread is stalled)";
  c.value().reset();
  server.value().reset();
  delete context;
}

TEST(Curve, OnlyAcceptedKeysGetIn) {
  auto server_keys = net::generate_curve_keys(), good = net::generate_curve_keys(), stranger = net::generate_curve_keys();
  ASSERT_TRUE(server_keys && good && stranger);
  net::CurveServerKeys sk{*server_keys, {good->public_key}};
  Pair p("ipc://" + temp_path("curve"), sk);
  auto o = p.client_options();
  o.connect_timeout = 1500ms;
  o.curve = {server_keys->public_key, *good};
  auto accepted = p.connect(o);
  EXPECT_TRUE(accepted) << accepted.error().message;
  o.curve = {server_keys->public_key, *stranger};
  auto refused = p.connect(o);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("authentication refused"), std::string::npos) << refused.error().message;
}

TEST(CurveKeys, FilesRoundTripAndErrorsNameTheFile) {
  std::string stem = temp_path("keyfile");
  auto keys = net::generate_curve_keys();
  ASSERT_TRUE(keys);
  ASSERT_TRUE(net::write_curve_key_files(stem, *keys));
  EXPECT_FALSE(net::write_curve_key_files(stem, *keys)) << "never overwrites";
  auto both = net::read_curve_key_file(stem + ".key");
  ASSERT_TRUE(both) << both.error().message;
  EXPECT_EQ(both->secret_key, keys->secret_key);
  auto pub = net::read_curve_key_file(stem + ".pub");
  ASSERT_TRUE(pub);
  EXPECT_TRUE(pub->secret_key.empty());
  EXPECT_EQ(std::filesystem::status(stem + ".key").permissions() & std::filesystem::perms::group_read, std::filesystem::perms::none);
  { std::ofstream(stem + ".bad") << "public = \"short\"\n"; }
  auto bad = net::read_curve_key_file(stem + ".bad");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find(stem + ".bad:1"), std::string::npos) << bad.error().message;
  for (auto ext : {".key", ".pub", ".bad"}) std::filesystem::remove(stem + ext);
}

// --- the serializer, through a real Server and real connections (inproc) ---

std::vector<std::string>* calls = nullptr;
void GLAPIENTRY rec_clear(GLbitfield mask) { calls->push_back("clear " + std::to_string(mask)); }
void GLAPIENTRY rec_context_create(GLuint c, GLuint s, const GLint*) { calls->push_back("context " + std::to_string(c) + " share " + std::to_string(s)); }
void GLAPIENTRY rec_window_create(GLuint w, GLuint64 native, const GLchar*, const GLint*) {
  calls->push_back("window " + std::to_string(w) + " native " + std::to_string(native));
}
void GLAPIENTRY rec_make_current(GLuint d, GLuint r, GLuint c) {
  calls->push_back("current " + std::to_string(d) + " " + std::to_string(r) + " " + std::to_string(c));
}
void GLAPIENTRY rec_context_destroy(GLuint c) { calls->push_back("destroy context " + std::to_string(c)); }
void GLAPIENTRY rec_window_destroy(GLuint w) { calls->push_back("destroy window " + std::to_string(w)); }

wire::PackContext* packing = nullptr;
wire::PackContext& packing_context() { return *packing; }

struct Client {
  wire::PackContext ctx;
  GlsDispatch gl{};
  std::unique_ptr<net::ClientConnection> connection;
  Client() {
    ctx.record_done = [](wire::PackContext&) {};
    packing = &ctx;
    wire::set_pack_context_provider(packing_context);
    wire::fill_pack_dispatch(&gl);
  }
  // Everything packed since the last send, as one message.
  void send() {
    net::OutgoingMessage m;
    m.add_copy(ctx.writer.data(), ctx.writer.size());
    ctx.writer.clear();
    ASSERT_TRUE(connection->send(std::move(m)));
  }
  // The packer keeps each thread's context until the provider is set again.
  void use() {
    packing = &ctx;
    wire::set_pack_context_provider(packing_context);
  }
};

struct SerializerTest : ::testing::Test {
  zmq::context_t context{1};
  GlsDispatch chain{};
  std::vector<std::string> log;
  std::vector<std::string> server_log;  // the server's log lines
  std::unique_ptr<server::Server> srv;
  std::vector<std::unique_ptr<Client>> clients;

  void start(bool shared_window, std::chrono::milliseconds rank_wait = 10000ms, std::string address = "") {
    calls = &log;
    chain.glClear = rec_clear;
    chain.glsContextCreate = rec_context_create;
    chain.glsWindowCreate = rec_window_create;
    chain.glsMakeCurrent = rec_make_current;
    chain.glsContextDestroy = rec_context_destroy;
    chain.glsWindowDestroy = rec_window_destroy;
    server::ServerConfig config;
    config.net.address =
        address.empty() ? "inproc://serializer-" + std::to_string(reinterpret_cast<uintptr_t>(this)) : address;
    config.net.context = &context;
    config.net.heartbeat.timeout = 1000ms;
    config.shared_window = shared_window;
    config.rank_wait = rank_wait;
    config.log = [this](const std::string& line) { server_log.push_back(line); };
    auto s = server::Server::start(config, chain);
    ASSERT_TRUE(s) << s.error().message;
    srv = std::move(s.value());
  }
  Client& connect(uint64_t token, uint32_t rank = 0, uint32_t ranks = 0, net::JobId job = {}) {
    auto c = std::make_unique<Client>();
    net::ClientOptions o;
    o.address = srv->endpoint();
    o.context = &context;
    o.client_name = "client " + std::to_string(clients.size());
    o.process_token = token;
    o.rank = rank;
    o.ranks = ranks;
    o.job = job;
    o.heartbeat.timeout = 1000ms;
    std::atomic<bool> done{false};
    std::thread serve([&] {
      while (!done) srv->step(10ms);
    });
    auto opened = net::ClientConnection::open(o);
    done = true;
    serve.join();
    EXPECT_TRUE(opened) << (opened ? "" : opened.error().message);
    c->connection = std::move(opened.value());
    clients.push_back(std::move(c));
    return *clients.back();
  }
  // Serves until every client's messages were executed (or 5 s passed).
  void serve_all() {
    auto deadline = Clock::now() + 5s;
    for (;;) {
      srv->step(20ms);
      bool all = true;
      for (auto& c : clients) all &= c->connection->executed() == c->connection->last_sent();
      for (auto& c : clients) (void)c->connection->wait_executed(0);  // reads acknowledgements
      if (all || Clock::now() > deadline) return;
    }
  }
  // Serves for a while where a stream is expected to stay blocked (a negative check
  // has no event to wait for).
  void serve_for(std::chrono::milliseconds time) {
    auto end = Clock::now() + time;
    while (Clock::now() < end) srv->step(20ms);
  }
  void setup_window(Client& c, GLuint id) {
    c.use();
    const GLint attribs[] = {0};
    c.gl.glsContextCreate(id, 0, attribs);
    c.gl.glsWindowCreate(id, 0x1234, ":0", attribs);
    c.gl.glsMakeCurrent(id, id, id);
  }
  bool logged(const std::string& text) const {
    return std::any_of(server_log.begin(), server_log.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
  }
  size_t index_of(const std::string& call) {
    auto it = std::find(log.begin(), log.end(), call);
    EXPECT_NE(it, log.end()) << call;
    return it - log.begin();
  }
};

TEST_F(SerializerTest, ClientIdsAreTranslatedPerProcessAndNativeWindowsDropped) {
  start(false);
  Client& a = connect(100);
  Client& b = connect(200);
  setup_window(a, 1);
  a.send();
  setup_window(b, 1);  // the same client ids in another process
  b.send();
  serve_all();
  EXPECT_NE(std::find(log.begin(), log.end(), "context 1 share 0"), log.end());
  EXPECT_NE(std::find(log.begin(), log.end(), "context 2 share 0"), log.end());
  EXPECT_NE(std::find(log.begin(), log.end(), "window 2 native 0"), log.end());
  EXPECT_NE(std::find(log.begin(), log.end(), "current 2 2 2"), log.end());
}

TEST_F(SerializerTest, ABarrierOrdersStreamsAndSwitchesContexts) {
  start(true);
  Client& a = connect(100);
  Client& b = connect(200);
  setup_window(a, 1);
  a.gl.glBarrierCreateCR(7, 2);
  a.gl.glBarrierExecCR(7);
  a.gl.glClear(1);  // after the barrier
  a.send();
  serve_for(300ms);  // a is blocked: nothing after its barrier runs
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 1"), 0);
  setup_window(b, 1);
  b.gl.glClear(2);  // before the barrier
  b.gl.glBarrierCreateCR(7, 2);
  b.gl.glBarrierExecCR(7);
  b.gl.glClear(3);
  b.send();
  serve_all();
  EXPECT_LT(index_of("clear 2"), index_of("clear 1"));
  // Shared window: both clients draw into server window 1; each stream has its context.
  EXPECT_EQ(std::count(log.begin(), log.end(), "window 1 native 0"), 1);
  size_t a_clear = index_of("clear 1");
  ASSERT_GT(a_clear, 0u);
  EXPECT_EQ(log[a_clear - 1], "current 1 1 1") << "the server binds a's context before a's stream continues";
  EXPECT_GE(srv->stats().switches, 1u);
}

TEST_F(SerializerTest, SemaphoresOrderStreams) {
  start(true);
  Client& a = connect(100);
  Client& b = connect(200);
  setup_window(a, 1);
  a.gl.glSemaphoreCreateCR(5, 0);
  a.gl.glSemaphorePCR(5);  // waits for b's V
  a.gl.glClear(10);
  a.send();
  serve_for(300ms);
  setup_window(b, 1);
  b.gl.glClear(20);
  b.gl.glSemaphoreVCR(5);
  b.send();
  serve_all();
  EXPECT_LT(index_of("clear 20"), index_of("clear 10"));
}

TEST_F(SerializerTest, AClientThatGoesAwayLeavesItsBarriers) {
  start(true);
  Client& a = connect(100);
  Client& b = connect(200);
  setup_window(b, 1);
  b.gl.glBarrierCreateCR(9, 2);
  b.gl.glBarrierExecCR(9);  // b takes part once
  b.send();
  setup_window(a, 1);
  a.gl.glBarrierCreateCR(9, 2);
  a.gl.glBarrierExecCR(9);
  a.gl.glBarrierExecCR(9);  // the second time b never comes
  a.gl.glClear(4);
  a.send();
  serve_for(300ms);
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 4"), 0);
  ASSERT_TRUE(b.connection->close());  // goodbye: b leaves the barrier
  serve_all();
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 4"), 1);
  EXPECT_NE(std::find(log.begin(), log.end(), "destroy context 2"), log.end()) << "b's context is released";
}

// A parallel job's rank that never connects (it died before its first GL call) cannot
// be told from a late one until rank_wait has passed since the job's first rank: then it
// is taken for dead, and the barrier the others wait at needs one stream fewer.
TEST_F(SerializerTest, ARankThatNeverConnectsIsTakenForDeadAfterTheRankWait) {
  start(true, 600ms);
  auto first = Clock::now();
  Client& a = connect(100, 0, 3);
  Client& b = connect(200, 1, 3);
  for (auto [c, id] : {std::pair{&a, 1u}, std::pair{&b, 1u}}) {
    setup_window(*c, id);
    c->gl.glBarrierCreateCR(7, 3);
    c->gl.glBarrierExecCR(7);
    c->gl.glClear(c == &a ? 1 : 2);
    c->send();
  }
  serve_for(200ms);
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 1"), 0) << "rank 2 may only be late";
  auto deadline = Clock::now() + 5s;
  while (std::count(log.begin(), log.end(), "clear 2") == 0 && Clock::now() < deadline) srv->step(20ms);
  EXPECT_GE(Clock::now() - first, 600ms);
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 1"), 1);
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 2"), 1);
  EXPECT_TRUE(logged("rank 2 of a 3-rank job has not connected within 600 ms")) << fmt::format("{}", fmt::join(server_log, "\n"));
}

// The deadlock breaker (docs/network.md §7, step 4) releases streams that wait for a
// client that vanished. A rank of the job that has not connected yet may be the one they
// wait for: until it came (or rank_wait passed) nothing is released, and the late rank's
// part keeps its place in the order.
TEST_F(SerializerTest, ALateRankIsNotMistakenForADeadOne) {
  start(true, 10000ms, "ipc://" + temp_path("late-rank"));
  Client& a = connect(100, 0, 3);
  Client& b = connect(200, 1, 3);
  setup_window(b, 1);
  b.send();
  serve_all();
  b.connection.reset();  // rank 1 vanishes without a goodbye
  auto deadline = Clock::now() + 5s;
  while (!logged("is gone") && Clock::now() < deadline) srv->step(20ms);
  ASSERT_TRUE(logged("is gone")) << "the server noticed rank 1's death";
  setup_window(a, 1);
  a.gl.glBarrierCreateCR(7, 3);
  a.gl.glBarrierExecCR(7);  // needs rank 2 now (rank 1 is deducted)
  a.gl.glClear(1);
  a.send();
  serve_for(500ms);  // every connected stream is blocked and a client vanished, yet rank 2 is awaited
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 1"), 0);
  EXPECT_FALSE(logged("released from"));
  Client& c = connect(300, 2, 3);
  setup_window(c, 1);
  c.gl.glClear(2);
  c.gl.glBarrierCreateCR(7, 3);
  c.gl.glBarrierExecCR(7);
  c.send();
  deadline = Clock::now() + 5s;
  while (std::count(log.begin(), log.end(), "clear 1") == 0 && Clock::now() < deadline) srv->step(20ms);
  EXPECT_LT(index_of("clear 2"), index_of("clear 1")) << "rank 2's part before the barrier runs first";
  EXPECT_FALSE(logged("released from"));
}

// Serves until `call` was executed (or 5 s passed).
void serve_until(SerializerTest& t, const std::string& call) {
  auto deadline = Clock::now() + 5s;
  while (std::count(t.log.begin(), t.log.end(), call) == 0 && Clock::now() < deadline) t.srv->step(20ms);
}

// Chromium's parallel_parts pattern for one frame of rank r of 2: a barrier, then the
// ranks in order through semaphores 100 and 101, then the frame's end barrier.
void one_ordered_frame(Client& c, uint32_t rank, GLbitfield tag) {
  c.gl.glBarrierCreateCR(1, 2);
  c.gl.glSemaphoreCreateCR(100 + rank, rank == 0 ? 1 : 0);
  c.gl.glBarrierExecCR(1);
  c.gl.glSemaphorePCR(100 + rank);
  c.gl.glClear(tag);
  c.gl.glSemaphoreVCR(100 + (rank + 1) % 2);
  c.gl.glBarrierExecCR(1);
  c.send();
}

// Two jobs of the same size on one server use the same barrier and semaphore names
// (docs/network.md §7, decisions.md): each job's names are its own, so each is ordered
// by itself, and a job waiting for its late rank does not hold the other up. With jobs
// told apart by rank count alone, job B's rank 0 completed job A's barrier.
TEST_F(SerializerTest, TwoJobsOfOneSizeKeepTheirBarriersAndSemaphoresApart) {
  start(true);
  const net::JobId job_a{1, 0xa}, job_b{2, 0xb};
  Client& a0 = connect(100, 0, 2, job_a);
  Client& b0 = connect(200, 0, 2, job_b);
  Client& b1 = connect(201, 1, 2, job_b);
  setup_window(a0, 1);
  one_ordered_frame(a0, 0, 10);
  serve_for(200ms);
  setup_window(b0, 1);
  one_ordered_frame(b0, 0, 20);
  serve_for(200ms);
  setup_window(b1, 1);
  one_ordered_frame(b1, 1, 21);
  serve_until(*this, "clear 21");
  EXPECT_LT(index_of("clear 20"), index_of("clear 21")) << "job B in its own order";
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 10"), 0) << "job A still waits for its rank 1";
  Client& a1 = connect(101, 1, 2, job_a);
  setup_window(a1, 1);
  one_ordered_frame(a1, 1, 11);
  serve_until(*this, "clear 11");
  EXPECT_LT(index_of("clear 10"), index_of("clear 11")) << "job A in its own order";
  for (const char* call : {"clear 10", "clear 11", "clear 20", "clear 21"}) EXPECT_EQ(std::count(log.begin(), log.end(), call), 1) << call;
  EXPECT_FALSE(logged("released from")) << "no job was taken for deadlocked";
  EXPECT_FALSE(logged("taken for dead"));
}

// A rank that connects after the rank wait took it for dead is re-added (docs/network.md
// §7): the barrier rounds released without it stay released, and from its first
// glBarrierExecCR on the barrier counts it again, so the others wait for it.
TEST_F(SerializerTest, ALateRankIsReAddedFromItsNextBarrierOn) {
  start(true, 300ms);
  const net::JobId job{7, 7};
  Client& a = connect(100, 0, 2, job);
  setup_window(a, 1);
  a.gl.glBarrierCreateCR(7, 2);
  a.gl.glBarrierExecCR(7);  // released once rank 1 is taken for dead
  a.gl.glClear(1);
  a.gl.glBarrierExecCR(7);  // a round of one
  a.gl.glClear(2);
  a.send();
  serve_until(*this, "clear 2");
  ASSERT_EQ(std::count(log.begin(), log.end(), "clear 2"), 1) << fmt::format("{}", fmt::join(server_log, "\n"));
  EXPECT_TRUE(logged("rank 1 of a 2-rank job has not connected within 300 ms"));
  Client& b = connect(200, 1, 2, job);
  EXPECT_TRUE(logged("re-added")) << fmt::format("{}", fmt::join(server_log, "\n"));
  a.use();                  // connect() made b's packer the current one
  a.gl.glBarrierExecCR(7);  // waits for rank 1 again
  a.gl.glClear(3);
  a.send();
  serve_for(300ms);
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 3"), 0) << "the barrier counts the late rank again";
  setup_window(b, 1);
  b.gl.glBarrierCreateCR(7, 2);  // exists: kept
  b.gl.glClear(4);
  b.gl.glBarrierExecCR(7);  // its first round: the one rank 0 waits at
  b.gl.glClear(5);
  b.send();
  serve_until(*this, "clear 5");
  EXPECT_LT(index_of("clear 4"), index_of("clear 3")) << fmt::format("{}\n{}", fmt::join(log, "\n"), fmt::join(server_log, "\n"));
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 3"), 1);
  EXPECT_EQ(std::count(log.begin(), log.end(), "clear 5"), 1);
}

}  // namespace

// Clients that die (docs/network.md §7): a stream that vanishes is not waited for at
// barriers, even one it never reached or one created after it died; the semaphore units
// it held are posted for it; a deadlock left behind by a death is broken.
TEST(SyncObjects, VanishedStreamsAreNotWaitedFor) {
  gls::server::SyncObjects s;
  EXPECT_FALSE(s.barrier_create(1, 7, 3, 3).blocked);
  EXPECT_TRUE(s.barrier_exec(1, 7).blocked);
  // Stream 3 never sent its glBarrierCreateCR: it is not a participant, yet it vanishes.
  EXPECT_TRUE(s.remove_stream(3, true).empty());
  auto last = s.barrier_exec(2, 7);
  EXPECT_FALSE(last.blocked);
  EXPECT_EQ(last.released, std::vector<gls::server::StreamId>{1});
  // A barrier created later with the app's count (3) needs one stream fewer.
  s.barrier_create(1, 8, 3, 2);
  EXPECT_TRUE(s.barrier_exec(1, 8).blocked);
  EXPECT_FALSE(s.barrier_exec(2, 8).blocked);
  // A stream leaving with a goodbye is deducted only where it took part.
  gls::server::SyncObjects clean;
  clean.barrier_create(1, 1, 2, 2);
  EXPECT_TRUE(clean.barrier_exec(1, 1).blocked);
  EXPECT_TRUE(clean.remove_stream(5, false).empty());
  EXPECT_TRUE(clean.break_deadlock().empty()) << "no client vanished: nothing to break";
}

TEST(SyncObjects, HeldSemaphoreUnitsAreGivenBackAndDeadlocksBroken) {
  gls::server::SyncObjects s;
  s.semaphore_create(1, 50, 1);
  EXPECT_FALSE(s.semaphore_p(1, 50).blocked);  // stream 1 holds the unit
  EXPECT_TRUE(s.semaphore_p(2, 50).blocked);
  auto released = s.remove_stream(1, true);
  EXPECT_EQ(released, std::vector<gls::server::StreamId>{2});
  // Stream 2 now holds it; a semaphore only a dead stream would post stays a deadlock
  // until the server breaks it.
  s.semaphore_create(2, 60, 0);
  EXPECT_TRUE(s.semaphore_p(2, 60).blocked);
  auto broken = s.break_deadlock();
  ASSERT_EQ(broken.size(), 1u);
  EXPECT_EQ(broken[0].stream, 2u);
  EXPECT_EQ(broken[0].waited_on, "glSemaphorePCR(60)");
}
