// The send SPU's options (README.md documents each).
#pragma once
#include <cstddef>
#include <string>

#include "glstream/net/client_connection.h"
#include "glstream/spu.h"

namespace gls::send {

extern const GlsOptionDecl kOptions[];
extern const size_t kOptionCount;

struct Settings {
  net::ClientOptions connection;  // address, timeouts, heartbeat, in-flight limit, CURVE
  uint64_t flush_bytes = 1 << 20;
  uint64_t zero_copy_bytes = 1 << 20;  // blobs this big are sent from the app's memory (0: never)
  int max_frames_in_flight = 2;
  bool statistics = true;
  bool local_queries = true;
  uint64_t exit_after_frames = 0;
};

// Reads and checks the options (CURVE key files are read here, so a bad file fails at
// chain build). `node` names this client in the server's logs.
Result<Settings> read_settings(const GlsHost& host, const GlsOptions* options, const char* node);

}  // namespace gls::send
