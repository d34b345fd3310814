#include "glstream/net/handshake.h"

#include <cstring>

#include <fmt/format.h>

#include "glstream/wire_format.h"
#include "glstream/wire_model.h"
#include "transport_opcodes.h"

namespace gls::net {
namespace {

// Field offsets of wire.Hello / wire.HelloReply (docs/network.md §Handshake).
constexpr size_t kMagicAt = 8, kVersionAt = 12, kHashAt = 16, kCountAt = 24, kApiHashAt = 32, kLimitsAt = 40,
                 kTokenAt = 72, kRankAt = 80, kRanksAt = 84, kNameLengthAt = 88, kJobAt = 96, kNameAt = 112;

template <class T>
void put(uint8_t* p, T v) {
  std::memcpy(p, &v, sizeof v);
}
template <class T>
T get(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

Hello local_hello(std::string peer_name, uint64_t process_token) {
  Hello h;
  h.opcode_table_hash = GLS_WIRE_OPCODE_TABLE_HASH;
  h.opcode_count = GLS_WIRE_OPCODE_COUNT;
  h.api_hash = GLS_API_HASH;
  h.limits.max_record_bytes = wire::kDefaultMaxRecordBytes;
  h.limits.max_message_bytes = kDefaultMaxMessageBytes;
  h.limits.max_chunk_bytes = wire::kDefaultMaxRecordBytes;
  h.limits.max_names = uint64_t{1} << 24;
  h.process_token = process_token;
  if (peer_name.size() > kMaxPeerNameBytes) peer_name.resize(kMaxPeerNameBytes);
  h.peer_name = std::move(peer_name);
  return h;
}

std::vector<uint8_t> encode_hello(const Hello& h, bool reply) {
  size_t name = std::min<size_t>(h.peer_name.size(), kMaxPeerNameBytes);
  size_t constants_at = wire::align8(kNameAt + name);
  std::vector<uint8_t> constants = reply ? encode_gl_constants(h.constants) : std::vector<uint8_t>{};
  size_t length = constants_at + constants.size();
  std::vector<uint8_t> r(length, 0);
  put<uint32_t>(&r[0], reply ? kOpHelloReply : kOpHello);
  put<uint32_t>(&r[4], static_cast<uint32_t>(length));
  put(&r[kMagicAt], h.magic);
  put(&r[kVersionAt], h.protocol_version);
  put(&r[kHashAt], h.opcode_table_hash);
  put(&r[kCountAt], h.opcode_count);
  put(&r[kApiHashAt], h.api_hash);
  put(&r[kLimitsAt], h.limits.max_record_bytes);
  put(&r[kLimitsAt + 8], h.limits.max_message_bytes);
  put(&r[kLimitsAt + 16], h.limits.max_chunk_bytes);
  put(&r[kLimitsAt + 24], h.limits.max_names);
  put(&r[kTokenAt], h.process_token);
  put(&r[kRankAt], h.rank);
  put(&r[kRanksAt], h.ranks);
  put(&r[kJobAt], h.job.high);
  put(&r[kJobAt + 8], h.job.low);
  put<uint32_t>(&r[kNameLengthAt], static_cast<uint32_t>(name));
  std::memcpy(&r[kNameAt], h.peer_name.data(), name);
  if (!constants.empty()) std::memcpy(&r[constants_at], constants.data(), constants.size());
  return r;
}

Result<Hello> decode_hello(std::span<const uint8_t> r, bool reply) {
  const char* what = reply ? "wire.HelloReply" : "wire.Hello";
  Hello h;
  if (r.size() >= kVersionAt + 4) {
    h.magic = get<uint32_t>(&r[kMagicAt]);
    h.protocol_version = get<uint32_t>(&r[kVersionAt]);
  }
  // The layout after the version is that version's: a peer of another version fails
  // here as often as in check_compatible, and the version is what it must be told.
  auto refuse = [&](std::string why) {
    if (h.magic == kHelloMagic && h.protocol_version != kProtocolVersion)
      return Error{fmt::format("{}: from a peer speaking protocol version {} (this is version {}): run the same glstream "
                               "release on both sides ({})",
                               what, h.protocol_version, kProtocolVersion, why)};
    return Error{fmt::format("{}: {}", what, why)};
  };
  if (r.size() < kNameAt) return refuse(fmt::format("{} bytes, shorter than its {} fixed bytes", r.size(), kNameAt));
  uint32_t opcode = get<uint32_t>(&r[0]), length = get<uint32_t>(&r[4]);
  uint32_t expected = reply ? kOpHelloReply : kOpHello;
  if (opcode != expected) {
    if (h.magic == kHelloMagic && opcode < 16 && h.protocol_version != kProtocolVersion)
      return refuse(fmt::format("opcode {} where {} was expected", opcode, expected));
    return Error{fmt::format("{}: the first record has opcode {}, not {} (not a glstream peer, or not a handshake)", what, opcode, expected)};
  }
  if (length != r.size()) return refuse(fmt::format("record length {} but the message part has {} bytes", length, r.size()));
  h.opcode_table_hash = get<uint64_t>(&r[kHashAt]);
  h.opcode_count = get<uint32_t>(&r[kCountAt]);
  h.api_hash = get<uint64_t>(&r[kApiHashAt]);
  h.limits.max_record_bytes = get<uint64_t>(&r[kLimitsAt]);
  h.limits.max_message_bytes = get<uint64_t>(&r[kLimitsAt + 8]);
  h.limits.max_chunk_bytes = get<uint64_t>(&r[kLimitsAt + 16]);
  h.limits.max_names = get<uint64_t>(&r[kLimitsAt + 24]);
  h.process_token = get<uint64_t>(&r[kTokenAt]);
  h.rank = get<uint32_t>(&r[kRankAt]);
  h.ranks = get<uint32_t>(&r[kRanksAt]);
  h.job = {get<uint64_t>(&r[kJobAt]), get<uint64_t>(&r[kJobAt + 8])};
  if (h.ranks > kMaxRanks) return refuse(fmt::format("a job of {} ranks (at most {})", h.ranks, kMaxRanks));
  if (h.ranks ? h.rank >= h.ranks : h.rank != 0)
    return refuse(fmt::format("rank {} of {} ranks (a rank is 0..ranks-1, and 0 outside a job)", h.rank, h.ranks));
  uint32_t name = get<uint32_t>(&r[kNameLengthAt]);
  if (name > kMaxPeerNameBytes) return refuse(fmt::format("peer name of {} bytes (at most {})", name, kMaxPeerNameBytes));
  size_t constants_at = wire::align8(kNameAt + name);
  // A Hello ends with the name; a HelloReply may go on with the constant GL state.
  if (reply ? constants_at > r.size() : constants_at != r.size())
    return refuse(fmt::format("a {}-byte peer name needs a {}-byte record, not {}", name, constants_at, r.size()));
  h.peer_name.assign(reinterpret_cast<const char*>(&r[kNameAt]), name);
  if (reply) {
    auto constants = decode_gl_constants(r.subspan(constants_at));
    if (!constants) return refuse(constants.error().message);
    h.constants = std::move(*constants);
  }
  for (char& c : h.peer_name)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';  // names go into logs
  return h;
}

Result<void> check_compatible(const Hello& self, const Hello& peer, const char* self_role, const char* peer_role) {
  auto side = [](const char* role, const Hello& h, bool self) {
    return self ? fmt::format("this {}", role) : fmt::format("{} '{}'", role, h.peer_name);
  };
  if (peer.magic != kHelloMagic)
    return Error{fmt::format("{} sent magic {:#010x}, not {:#010x} (\"GLS \"): not a glstream peer", side(peer_role, peer, false),
                             peer.magic, kHelloMagic)};
  if (peer.protocol_version != self.protocol_version)
    return Error{fmt::format("wire protocol version {} ({}) differs from version {} ({}): run the same glstream release on both sides",
                             self.protocol_version, side(self_role, self, true), peer.protocol_version, side(peer_role, peer, false))};
  if (peer.opcode_table_hash != self.opcode_table_hash)
    return Error{fmt::format("opcode table {:016x} ({}, {} opcodes) differs from {:016x} ({}, {} opcodes): rebuild one of them",
                             self.opcode_table_hash, side(self_role, self, true), self.opcode_count, peer.opcode_table_hash,
                             side(peer_role, peer, false), peer.opcode_count)};
  return {};
}

}  // namespace gls::net
