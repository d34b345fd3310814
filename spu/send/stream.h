// One application thread's stream: its PackContext (the packer writes records there) and
// its own connection to the server, opened at the first flush. Used only by its thread,
// except at teardown (destroy), when the app's threads are done.
#pragma once
#include <deque>
#include <memory>
#include <span>
#include <string>

#include "glstream/net/client_connection.h"
#include "glstream/result.h"
#include "glstream/wire_pack.h"
#include "send_options.h"

namespace gls::send {

struct StreamStats {
  uint64_t calls = 0;        // records packed
  uint64_t frames = 0;       // swaps
  uint64_t round_trips = 0;  // queries answered by the server
  uint64_t round_trips_this_frame = 0, max_round_trips_per_frame = 0;
};

class Stream {
 public:
  Stream(const Settings& settings, int number);
  ~Stream();

  wire::PackContext context;
  int number() const { return number_; }
  const StreamStats& stats() const { return stats_; }
  const net::ClientConnection* connection() const { return connection_.get(); }

  // After each packed record: count it, send a message once past flush_bytes.
  void record_packed();
  // Sends what is pending as one message (nothing when nothing is).
  void flush();
  // After a frame's last record (glsSwapBuffers): flush, then keep at most
  // max_frames_in_flight frames unexecuted on the server.
  void frame_end();
  // The contract's round trip: send everything, wait for this request's reply.
  Result<std::span<const uint8_t>> round_trip();
  // The server's constant GL state from the handshake (opens the connection if needed).
  const net::GlConstants& server_constants() { return connection().server_hello().constants; }
  // Flushes and waits until the server has executed everything, then says goodbye.
  void close();

 private:
  net::ClientConnection& connection();
  uint64_t send_pending();

  const Settings& settings_;
  int number_;
  std::unique_ptr<net::ClientConnection> connection_;
  std::deque<uint64_t> frame_messages_;  // sequence number of each unexecuted frame's last message
  StreamStats stats_;
};

// Reports a lost server (or another transport failure) with the statistics and ends the
// process with status 1: the app cannot go on without its server. Defined in send.cpp.
[[noreturn]] void transport_lost(const std::string& message);

}  // namespace gls::send
