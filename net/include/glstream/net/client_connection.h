// The client end of a glstream connection: one ZeroMQ DEALER per application thread
// (docs/network.md). Not thread-safe: one thread uses a connection at a time.
//
// open() connects, sends wire.Hello and waits (connect_timeout) for wire.HelloReply; an
// incompatible server is refused with both sides' versions and hashes named. send()
// numbers each message; the server acknowledges each once it has executed it, and at
// most max_bytes_in_flight unacknowledged bytes are allowed: beyond that send() waits
// (reply_timeout), so a slow server slows the app instead of growing memory. Every wait
// is bounded and fails at once when the server goes away (socket monitor, heartbeats).
// After the first failure every call returns the same error (sticky).
//
// On a local address (ipc://, tcp to 127.0.0.1) open() also offers the server a shared
// memory segment (shared_memory.h); if it maps it, send() copies large blobs into the
// segment instead of handing them to the socket, and returns at once. A refusal or any
// failure leaves the socket path, with one log line saying why.
#pragma once
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include <zmq.hpp>

#include "glstream/net/curve_keys.h"
#include "glstream/net/handshake.h"
#include "glstream/net/heartbeat.h"
#include "glstream/net/message.h"
#include "glstream/result.h"

namespace gls::net {

class SocketMonitor;
struct BorrowedParts;
class SharedSegment;

struct ClientOptions {
  std::string address;                 // tcp://HOST:PORT, ipc://PATH, inproc://NAME
  std::string server_name = "server";  // how errors name the peer: "server 'render'"
  std::string client_name;             // sent in the Hello, shown in the server's logs
  uint64_t process_token = 0;          // groups a process's connections on the server
  uint32_t rank = 0, ranks = 0;        // a parallel job's rank and rank count (Hello); ranks 0: none
  JobId job;                           // the job it belongs to (Hello; job_id.h)
  std::chrono::milliseconds connect_timeout{10000};
  std::chrono::milliseconds reply_timeout{60000};
  Heartbeat heartbeat;
  uint64_t max_bytes_in_flight = 64ull << 20;
  CurveClientKeys curve;
  zmq::context_t* context = nullptr;  // default: process_context()
  // Offer shared memory when the address is on this host (is_same_host_address); false: never.
  bool shared_memory = true;
  // Its ring (at most max_bytes_in_flight): blobs larger than this take the socket. A
  // small ring stays in the caches and costs few first-touch faults on both sides; two
  // or three blobs in flight keep the server busy (docs/performance.md: 4-8 MiB ran
  // 3-7x faster than 64 MiB), it need not hold the whole window.
  uint64_t shared_memory_bytes = 8ull << 20;
  std::function<void(const std::string&)> log;  // one line on why shared memory is not used
};

struct ClientStats {
  uint64_t messages = 0, bytes = 0;        // sent
  uint64_t replies = 0, reply_bytes = 0;   // received
  uint64_t flow_control_waits = 0;         // send() had to wait for acknowledgements
  uint64_t borrowed_parts = 0, borrowed_bytes = 0;  // sent without a copy, waited for
  uint64_t shared_parts = 0, shared_bytes = 0;      // copied into shared memory
  uint64_t shared_waits = 0;                        // a blob waited for room in it
};

class ClientConnection {
 public:
  static Result<std::unique_ptr<ClientConnection>> open(const ClientOptions& options);
  ~ClientConnection();
  ClientConnection(const ClientConnection&) = delete;
  ClientConnection& operator=(const ClientConnection&) = delete;

  // Sends one wire message; returns its sequence number (1, 2, ...). With borrowed parts
  // (message.h) it returns once ZeroMQ has let go of them (at most reply_timeout; after
  // a failure ZeroMQ may still hold them: the caller must not reuse that memory).
  Result<uint64_t> send(OutgoingMessage&& message);
  // Waits until the server has executed every message up to `sequence`.
  Result<void> wait_executed(uint64_t sequence);
  // Waits for the reply to message `sequence` (replies come in request order). The
  // payload stays valid until the next call on this connection.
  Result<std::span<const uint8_t>> wait_reply(uint64_t sequence);
  // Waits until everything sent was executed, then says goodbye. Idempotent.
  Result<void> close();

  uint64_t last_sent() const { return next_sequence_ - 1; }
  uint64_t executed() const { return executed_; }
  uint64_t bytes_in_flight() const { return bytes_in_flight_; }
  const Hello& server_hello() const { return server_hello_; }
  const ClientStats& stats() const { return stats_; }
  // Whether blobs go through shared memory; if not, why (empty while it does).
  bool shared_memory() const { return shared_ != nullptr; }
  const std::string& shared_memory_refusal() const { return shared_refusal_; }
  // "server 'render' at ipc:///tmp/x"
  std::string describe_server() const;

 private:
  explicit ClientConnection(const ClientOptions& options);
  Result<void> handshake();
  Hello own_hello() const;
  // Receives what is queued; returns false once the connection failed.
  bool drain();
  void handle(std::vector<zmq::message_t>& parts);
  void fail(std::string reason);
  Error send_failed(const zmq::error_t& e, std::chrono::milliseconds waited);
  Result<void> wait_until(std::chrono::milliseconds timeout, const char* waiting_for, const auto& done);
  // As wait_until, but running out of time is no failure: the result says whether `done`.
  Result<bool> wait_for(std::chrono::milliseconds timeout, const auto& done);
  void offer_shared_memory();
  void no_shared_memory(std::string why);
  // Copies large blobs into the segment; returns the parts that became references.
  Result<std::vector<uint32_t>> place_in_shared_memory(OutgoingMessage& message);

  ClientOptions options_;
  zmq::socket_t socket_;
  std::unique_ptr<SocketMonitor> monitor_;
  std::shared_ptr<BorrowedParts> borrowed_;  // shared with ZeroMQ's free callbacks
  bool hello_received_ = false;
  Hello server_hello_;
  uint64_t next_sequence_ = 1;
  uint64_t executed_ = 0;
  uint64_t bytes_in_flight_ = 0;
  std::deque<std::pair<uint64_t, uint64_t>> in_flight_;  // (sequence, bytes)
  struct Reply {
    uint64_t sequence;
    zmq::message_t payload;
  };
  std::deque<Reply> replies_;
  zmq::message_t current_reply_;
  std::unique_ptr<SharedSegment> shared_;  // set while the server maps it
  bool shared_answered_ = false;
  std::string shared_refusal_;
  std::string failure_;  // sticky; empty while healthy
  bool closed_ = false;
  ClientStats stats_;
};

}  // namespace gls::net
