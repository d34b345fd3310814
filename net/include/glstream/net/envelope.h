// The envelope: the first ZeroMQ part of every message on a glstream connection says
// what the rest is (docs/network.md §Messages). One small transport record:
//   client -> server: wire.Hello (handshake), wire.Token{seq} (a wire message follows:
//                     part 0 = records, parts 1..n = blobs), wire.Error (goodbye/abort)
//   server -> client: wire.HelloReply, wire.Token{seq} (every message up to seq was
//                     executed), wire.Reply{seq, bytes} (the payload follows as one part),
//                     wire.Error (why the connection is dropped)
// Shared memory on the same host (shared_memory.h), after the handshake:
//   client -> server: wire.SharedMemoryOffer (one part), wire.SharedToken{seq, parts}
//                     (a wire message whose listed blob parts are references into the
//                     segment)
//   server -> client: wire.SharedMemoryAnswer{code, reason} (code 0: mapped)
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "glstream/net/shared_memory.h"
#include "glstream/result.h"

namespace gls::net {

struct TokenRecord {
  uint64_t sequence = 0;
};
struct ReplyRecord {
  uint64_t sequence = 0;  // the request message's sequence number
  uint64_t bytes = 0;     // the payload part's size
};
struct ErrorRecord {
  uint32_t code = 0;  // kGoodbye, kProtocolError, kRefused, kServerStopping
  std::string reason;
};
constexpr uint32_t kGoodbye = 0;
constexpr uint32_t kProtocolError = 1;
constexpr uint32_t kRefused = 2;
constexpr uint32_t kServerStopping = 3;
constexpr uint32_t kMaxReasonBytes = 4096;
struct SharedTokenRecord {
  uint64_t sequence = 0;
  std::vector<uint32_t> parts;  // blob parts (1..n) that are references, ascending
};

std::vector<uint8_t> encode_token(const TokenRecord&);
std::vector<uint8_t> encode_reply(const ReplyRecord&);
std::vector<uint8_t> encode_error(const ErrorRecord&);

// The opcode of an envelope (0 when it is shorter than a header).
uint32_t envelope_opcode(std::span<const uint8_t> part);
Result<TokenRecord> decode_token(std::span<const uint8_t> part);
Result<ReplyRecord> decode_reply(std::span<const uint8_t> part);
Result<ErrorRecord> decode_error(std::span<const uint8_t> part);

std::vector<uint8_t> encode_shared_memory_offer(const SharedMemoryOffer&);
Result<SharedMemoryOffer> decode_shared_memory_offer(std::span<const uint8_t> part);
std::vector<uint8_t> encode_shared_memory_answer(const ErrorRecord&);  // code 0: accepted
Result<ErrorRecord> decode_shared_memory_answer(std::span<const uint8_t> part);
std::vector<uint8_t> encode_shared_token(const SharedTokenRecord&);
// `blob_parts`: the message's blob count; every listed part must be one of them.
Result<SharedTokenRecord> decode_shared_token(std::span<const uint8_t> part, size_t blob_parts);

}  // namespace gls::net
