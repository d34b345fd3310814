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

std::vector<uint8_t> encode_error(const ErrorRecord& e) {
  size_t n = std::min<size_t>(e.reason.size(), kMaxReasonBytes);
  auto r = record(kOpError, 8 + n);
  wire::put_u32(&r[8], e.code);
  wire::put_u32(&r[12], static_cast<uint32_t>(n));
  std::memcpy(&r[16], e.reason.data(), n);
  return r;
}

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

Result<ErrorRecord> decode_error(std::span<const uint8_t> p) {
  if (auto ok = check_header(p, kOpError, "wire.Error", 16); !ok) return ok.error();
  ErrorRecord e;
  e.code = wire::get_u32(&p[8]);
  uint32_t n = wire::get_u32(&p[12]);
  if (n > kMaxReasonBytes || wire::align8(16 + uint64_t{n}) != p.size())
    return Error{fmt::format("wire.Error: a {}-byte reason in a {}-byte record", n, p.size())};
  e.reason.assign(reinterpret_cast<const char*>(&p[16]), n);
  for (char& c : e.reason)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n') c = '?';
  return e;
}

}  // namespace gls::net
