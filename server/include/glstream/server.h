// The glstream server (docs/network.md §Server): accepts any number of clients on one
// ZeroMQ ROUTER, runs the handshake, and serializes their streams into one SPU chain.
//
// Serializer (Chromium's semantics): it runs one connection's stream until that stream
// blocks on glBarrierExecCR / glSemaphorePCR or has nothing more queued, then switches
// to another runnable connection, binding that connection's context first
// (glsMakeCurrent into the chain). Each connection is one application thread; the
// connections of one process (same Hello token) share its context and window ids, which
// are translated to server ids. Every message is acknowledged once executed (the
// clients' flow control). A connection that breaks the protocol is dropped with a logged
// reason naming the client; the others continue.
#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "glstream/gl_api.h"
#include "glstream/net/server_socket.h"
#include "glstream/result.h"

namespace gls::server {

struct ServerConfig {
  net::ServerOptions net;
  // Every client window is the server's one window (parallel clients drawing parts of
  // one picture, as in Chromium). Off: each client window gets a server window.
  bool shared_window = false;
  // Stop once the last client has gone (after at least one came).
  bool exit_when_idle = false;
  // A connection may queue at most this many unexecuted bytes (a client ignoring flow
  // control is dropped).
  uint64_t max_queued_bytes = 2ull << 30;
  // A parallel job's ranks (the clients' Hello says rank and rank count) are waited for
  // this long after the job's first rank connected; a rank still missing then is taken
  // for dead (it exited before it connected). Until then a rank that is only late is not
  // mistaken for a dead one: the deadlock breaker waits (docs/network.md §7). The default
  // is the send SPU's connect_timeout_ms: a rank later than that has failed anyway.
  std::chrono::milliseconds rank_wait{10000};
  std::function<void(const std::string&)> log;  // default: stderr, "glstream server: ..."
};

struct ServerStats {
  uint64_t connections = 0, messages = 0, bytes = 0, switches = 0, dropped = 0;
};

class Server {
 public:
  // `chain` is the head of the SPU chain the streams run into; it must outlive the server.
  static Result<std::unique_ptr<Server>> start(const ServerConfig& config, const GlsDispatch& chain);
  ~Server();
  const std::string& endpoint() const;
  // Serves until `stop_fd` becomes readable (-1: never) or, with exit_when_idle, the
  // last client has gone.
  void run(int stop_fd);
  // One round: wait up to `timeout` for traffic and execute what can run. Tests use it.
  void step(std::chrono::milliseconds timeout);
  bool idle_exit_due() const;
  const ServerStats& stats() const;

 private:
  Server() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gls::server
