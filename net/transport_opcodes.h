// Transport records' opcodes (docs/wire-protocol.md §3) and the message-size default.
#pragma once
#include <cstdint>

namespace gls::net {

constexpr uint32_t kOpNop = 1;
constexpr uint32_t kOpToken = 4;       // client: sequence number of a message; server: its ack
constexpr uint32_t kOpHello = 5;
constexpr uint32_t kOpHelloReply = 6;
constexpr uint32_t kOpError = 7;       // code + reason; code 0 is a clean goodbye
constexpr uint32_t kOpReply = 8;       // server: {sequence, bytes}, the payload is the next part
constexpr uint32_t kOpSharedMemoryOffer = 10;  // client: a memfd to map (shared_memory.h)
constexpr uint32_t kOpSharedMemoryAnswer = 11;  // server: code 0 mapped, else refused + reason
constexpr uint32_t kOpSharedToken = 12;         // client: wire.Token + the parts that are references
constexpr uint64_t kDefaultMaxMessageBytes = 1ull << 30;

}  // namespace gls::net
