// The envelope: the first ZeroMQ part of every message on a glstream connection says
// what the rest is (docs/network.md §Messages). One small transport record:
//   client -> server: wire.Hello (handshake), wire.Token{seq} (a wire message follows:
//                     part 0 = records, parts 1..n = blobs), wire.Error (goodbye/abort)
//   server -> client: wire.HelloReply, wire.Token{seq} (every message up to seq was
//                     executed), wire.Reply{seq, bytes} (the payload follows as one part),
//                     wire.Error (why the connection is dropped)
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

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

std::vector<uint8_t> encode_token(const TokenRecord&);
std::vector<uint8_t> encode_reply(const ReplyRecord&);
std::vector<uint8_t> encode_error(const ErrorRecord&);

// The opcode of an envelope (0 when it is shorter than a header).
uint32_t envelope_opcode(std::span<const uint8_t> part);
Result<TokenRecord> decode_token(std::span<const uint8_t> part);
Result<ReplyRecord> decode_reply(std::span<const uint8_t> part);
Result<ErrorRecord> decode_error(std::span<const uint8_t> part);

}  // namespace gls::net
