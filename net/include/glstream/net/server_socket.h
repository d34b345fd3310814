// The server end: one ZeroMQ ROUTER that tells client connections apart by routing id
// (docs/network.md). It runs the handshake itself and reports, per connection, that it
// connected (with the client's Hello), each wire message it sent (sequence number plus
// part 0 and blobs), and that it is gone (goodbye, disconnect noticed by the socket
// monitor or heartbeats, or a protocol error, which is answered with wire.Error).
// A dropped connection's later messages are ignored. Single-threaded.
#pragma once
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "glstream/net/curve_keys.h"
#include "glstream/net/envelope.h"
#include "glstream/net/gl_constants.h"
#include "glstream/net/handshake.h"
#include "glstream/net/heartbeat.h"
#include "glstream/result.h"

namespace gls::net {

class SocketMonitor;
class ZapHandler;
class SharedMapping;

struct ServerOptions {
  std::string address;                 // tcp://127.0.0.1:0 picks a free port; see endpoint()
  std::string server_name = "server";  // sent in the HelloReply
  Heartbeat heartbeat;
  CurveServerKeys curve;
  GlConstants constants;  // sent in every HelloReply (the server's GL, gl_constants.h)
  uint64_t max_part_bytes = 1ull << 30;  // a bigger part closes the connection (ZMQ_MAXMSGSIZE)
  size_t max_parts = 4096;               // parts per message
  // Map the shared memory a local client offers (shared_memory.h); false: refuse it.
  bool shared_memory = true;
  std::function<void(const std::string&)> log;  // one line per event worth logging
  zmq::context_t* context = nullptr;            // default: a context of its own
};

using PeerId = std::string;  // the ROUTER's routing id

struct ServerEvent {
  enum class Kind { Connected, Message, Closed };
  Kind kind = Kind::Message;
  PeerId peer;
  Hello hello;                          // Connected
  std::string who;                      // Connected: describe(peer), for logs
  uint64_t sequence = 0;                // Message
  std::vector<zmq::message_t> parts;    // Message: part 0 (records) and the blobs
  std::string reason;                   // Closed
  bool goodbye = false;                 // Closed: the client said goodbye (a clean close)
  // Message: shared[i] != 0 when parts[i] lies in the client's shared-memory segment,
  // which it can still write (wire::InMessage::shared); empty when none does.
  std::vector<uint8_t> shared;
};

class ServerSocket {
 public:
  static Result<std::unique_ptr<ServerSocket>> bind(const ServerOptions& options);
  ~ServerSocket();
  ServerSocket(const ServerSocket&) = delete;
  ServerSocket& operator=(const ServerSocket&) = delete;

  // The bound endpoint with the real port (tcp://127.0.0.1:41234).
  const std::string& endpoint() const { return endpoint_; }
  // Waits up to `timeout` for traffic (or for `wake_fd` to become readable) and appends
  // every event that is ready to `out`.
  void poll(std::chrono::milliseconds timeout, std::vector<ServerEvent>& out, int wake_fd = -1);
  // Every message up to `sequence` of this connection was executed.
  void acknowledge(const PeerId& peer, uint64_t sequence);
  void reply(const PeerId& peer, uint64_t sequence, std::span<const uint8_t> payload);
  // Sends wire.Error(code, reason) and forgets the connection.
  void drop(const PeerId& peer, uint32_t code, const std::string& reason);
  // "client 'glxgears[12]@host' (ipc:///tmp/s, connection 3)"
  std::string describe(const PeerId& peer) const;
  size_t connections() const { return peers_.size(); }

 private:
  ServerSocket(const ServerOptions& options, zmq::context_t& context);
  void receive_all(std::vector<ServerEvent>& out);
  void handle(std::vector<zmq::message_t>& parts, std::vector<ServerEvent>& out);
  void watch_monitor(std::vector<ServerEvent>& out);
  void forget(const PeerId& peer);
  void send_parts(const PeerId& peer, std::initializer_list<std::span<const uint8_t>> parts);
  struct Peer;
  void answer_shared_memory(const PeerId& peer, Peer& p, std::span<const uint8_t> offer);
  // Turns the reference parts of a wire.SharedToken message (parts[3..] are its blobs)
  // into messages over the peer's mapping, flagged in `shared` (one per part from the
  // records on); an error is the reason to drop the peer.
  Result<TokenRecord> resolve_references(Peer& p, std::span<const uint8_t> envelope, std::vector<zmq::message_t>& parts,
                                         std::vector<uint8_t>& shared);

  struct Peer {
    Hello hello;
    std::string address;
    int fd = -1;
    uint64_t generation = 0;
    uint64_t number = 0;
    uint64_t last_sequence = 0;
    bool connected = false;  // the Connected event was reported
    bool offered = false;    // a shared-memory offer was answered
    std::shared_ptr<SharedMapping> shared;  // its segment, when mapped
  };
  std::vector<ServerEvent>* events_ = nullptr;  // during poll()
  ServerOptions options_;
  std::unique_ptr<zmq::context_t> own_context_;
  zmq::context_t& context_;
  std::unique_ptr<ZapHandler> zap_;
  zmq::socket_t socket_;
  std::unique_ptr<SocketMonitor> monitor_;
  std::string endpoint_;
  std::map<PeerId, Peer> peers_;
  std::map<int, uint64_t> accepted_, disconnected_;               // per fd: ACCEPTED / DISCONNECTED events seen
  std::map<std::pair<int, uint64_t>, PeerId> peer_of_connection_;  // (fd, generation)
  std::set<PeerId> dropped_;
  uint64_t connections_seen_ = 0;
};

}  // namespace gls::net
