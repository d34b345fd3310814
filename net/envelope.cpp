#include "glstream/net/envelope.h"

#include <cstring>

#include <fmt/format.h>

#include "glstream/wire_format.h"
#include "transport_opcodes.h"

namespace gls::net {
namespace {

std::vector<uint8_t> record(uint32_t opcode, size_t payload) {
  size_t length = wire::align8(8 + payload);
  std::vector<uint8_t> r(length, 0);
  wire::put_header(r.data(), opcode, static_cast<uint32_t>(length));
  return r;
}

Result<void> check_header(std::span<const uint8_t> p, uint32_t opcode, const char* name, size_t min_length) {
  if (p.size() < 8) return Error{fmt::format("{}: {} bytes, shorter than a record header", name, p.size())};
  uint32_t op = wire::get_u32(p.data()), length = wire::get_u32(p.data() + 4);
  if (op != opcode) return Error{fmt::format("expected {} (opcode {}), got opcode {}", name, opcode, op)};
  if (length != p.size() || length % 8 != 0 || length < min_length)
    return Error{fmt::format("{}: record length {} in a {}-byte part", name, length, p.size())};
  return {};
}

uint64_t get_u64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// wire.Error and wire.SharedMemoryAnswer: {u32 code, u32 length} + reason.
std::vector<uint8_t> encode_code_and_reason(uint32_t opcode, const ErrorRecord& e) {
  size_t n = std::min<size_t>(e.reason.size(), kMaxReasonBytes);
  auto r = record(opcode, 8 + n);
  wire::put_u32(&r[8], e.code);
  wire::put_u32(&r[12], static_cast<uint32_t>(n));
  std::memcpy(&r[16], e.reason.data(), n);
  return r;
}

Result<ErrorRecord> decode_code_and_reason(std::span<const uint8_t> p, uint32_t opcode, const char* name) {
  if (auto ok = check_header(p, opcode, name, 16); !ok) return ok.error();
  ErrorRecord e;
  e.code = wire::get_u32(&p[8]);
  uint32_t n = wire::get_u32(&p[12]);
  if (n > kMaxReasonBytes || wire::align8(16 + uint64_t{n}) != p.size())
    return Error{fmt::format("{}: a {}-byte reason in a {}-byte record", name, n, p.size())};
  e.reason.assign(reinterpret_cast<const char*>(&p[16]), n);
  for (char& c : e.reason)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n') c = '?';
  return e;
}

}  // namespace

std::vector<uint8_t> encode_token(const TokenRecord& t) {
  auto r = record(kOpToken, 8);
  std::memcpy(&r[8], &t.sequence, 8);
  return r;
}

std::vector<uint8_t> encode_reply(const ReplyRecord& t) {
  auto r = record(kOpReply, 16);
  std::memcpy(&r[8], &t.sequence, 8);
  std::memcpy(&r[16], &t.bytes, 8);
  return r;
}

std::vector<uint8_t> encode_error(const ErrorRecord& e) { return encode_code_and_reason(kOpError, e); }

uint32_t envelope_opcode(std::span<const uint8_t> part) { return part.size() < 8 ? 0 : wire::get_u32(part.data()); }

Result<TokenRecord> decode_token(std::span<const uint8_t> p) {
  if (auto ok = check_header(p, kOpToken, "wire.Token", 16); !ok) return ok.error();
  if (p.size() != 16) return Error{fmt::format("wire.Token: {} bytes, not 16", p.size())};
  return TokenRecord{get_u64(&p[8])};
}

Result<ReplyRecord> decode_reply(std::span<const uint8_t> p) {
  if (auto ok = check_header(p, kOpReply, "wire.Reply", 24); !ok) return ok.error();
  if (p.size() != 24) return Error{fmt::format("wire.Reply: {} bytes, not 24", p.size())};
  return ReplyRecord{get_u64(&p[8]), get_u64(&p[16])};
}

Result<ErrorRecord> decode_error(std::span<const uint8_t> p) { return decode_code_and_reason(p, kOpError, "wire.Error"); }

// wire.SharedMemoryOffer: {u32 pid, u32 fd, u64 size, 16-byte nonce}, 40 bytes.
std::vector<uint8_t> encode_shared_memory_offer(const SharedMemoryOffer& o) {
  auto r = record(kOpSharedMemoryOffer, 32);
  wire::put_u32(&r[8], o.pid);
  wire::put_u32(&r[12], o.fd);
  wire::put_u64(&r[16], o.size);
  std::memcpy(&r[24], o.nonce.data(), o.nonce.size());
  return r;
}

Result<SharedMemoryOffer> decode_shared_memory_offer(std::span<const uint8_t> p) {
  if (auto ok = check_header(p, kOpSharedMemoryOffer, "wire.SharedMemoryOffer", 40); !ok) return ok.error();
  if (p.size() != 40) return Error{fmt::format("wire.SharedMemoryOffer: {} bytes, not 40", p.size())};
  SharedMemoryOffer o;
  o.pid = wire::get_u32(&p[8]);
  o.fd = wire::get_u32(&p[12]);
  o.size = get_u64(&p[16]);
  std::memcpy(o.nonce.data(), &p[24], o.nonce.size());
  return o;
}

std::vector<uint8_t> encode_shared_memory_answer(const ErrorRecord& e) {
  return encode_code_and_reason(kOpSharedMemoryAnswer, e);
}

Result<ErrorRecord> decode_shared_memory_answer(std::span<const uint8_t> p) {
  return decode_code_and_reason(p, kOpSharedMemoryAnswer, "wire.SharedMemoryAnswer");
}

// wire.SharedToken: {u64 sequence, u32 count, u32 0} + count u32 part numbers, padded to 8.
std::vector<uint8_t> encode_shared_token(const SharedTokenRecord& t) {
  auto r = record(kOpSharedToken, 16 + 4 * t.parts.size());
  std::memcpy(&r[8], &t.sequence, 8);
  wire::put_u32(&r[16], static_cast<uint32_t>(t.parts.size()));
  for (size_t i = 0; i < t.parts.size(); ++i) wire::put_u32(&r[24 + 4 * i], t.parts[i]);
  return r;
}

Result<SharedTokenRecord> decode_shared_token(std::span<const uint8_t> p, size_t blob_parts) {
  if (auto ok = check_header(p, kOpSharedToken, "wire.SharedToken", 24); !ok) return ok.error();
  SharedTokenRecord t;
  t.sequence = get_u64(&p[8]);
  uint32_t count = wire::get_u32(&p[16]);
  if (count == 0 || count > blob_parts || wire::align8(24 + 4 * uint64_t{count}) != p.size())
    return Error{fmt::format("wire.SharedToken: {} references in a {}-byte record, for a message of {} blobs", count,
                             p.size(), blob_parts)};
  t.parts.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    uint32_t part = wire::get_u32(&p[24 + 4 * i]);
    if (part == 0 || part > blob_parts || (!t.parts.empty() && part <= t.parts.back()))
      return Error{fmt::format("wire.SharedToken: reference {} names part {} (blob parts are 1..{}, ascending)", i, part,
                               blob_parts)};
    t.parts.push_back(part);
  }
  return t;
}

}  // namespace gls::net
