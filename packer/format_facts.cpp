#include "glstream/format_facts.h"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

namespace gls::wire {
namespace {

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  const size_t at = out.size();
  out.resize(at + 4);
  std::memcpy(&out[at], &v, 4);
}
uint32_t get_u32(std::span<const uint8_t> bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, &bytes[at], 4);
  return v;
}

}  // namespace

std::span<const uint32_t> format_fact_pnames(uint32_t kind) {
  switch (kind) {
    case GL_TEXTURE: return kTextureFormatPnames;
    case GL_RENDERBUFFER: return kRenderbufferFormatPnames;
    case GL_FRAMEBUFFER: return kDefaultFramebufferPnames;
    case kAttachmentFactsKind: return kAttachmentFormatPnames;
    default: return {};
  }
}

const int32_t* FormatFacts::value(uint32_t pname) const {
  for (const auto& [p, v] : values)
    if (p == pname) return &v;
  return nullptr;
}

std::vector<uint8_t> encode_format_facts(const FormatFacts& facts) {
  std::vector<uint8_t> out;
  put_u32(out, kFormatFactsVersion);
  put_u32(out, facts.kind);
  put_u32(out, static_cast<uint32_t>(facts.values.size()));
  for (const auto& [pname, value] : facts.values) {
    put_u32(out, pname);
    put_u32(out, static_cast<uint32_t>(value));
  }
  return out;
}

Result<FormatFacts> decode_format_facts(std::span<const uint8_t> bytes, uint32_t kind) {
  const std::span<const uint32_t> pnames = format_fact_pnames(kind);
  if (pnames.empty()) return Error{fmt::format("glsGetFormatFacts reply: no facts of kind {:#x}", kind)};
  if (bytes.size() > kMaxFormatFactsBytes)
    return Error{fmt::format("glsGetFormatFacts reply: {} bytes (at most {})", bytes.size(), kMaxFormatFactsBytes)};
  if (bytes.size() < 12)
    return Error{fmt::format("glsGetFormatFacts reply: {} bytes, shorter than its 12-byte header", bytes.size())};
  if (const uint32_t version = get_u32(bytes, 0); version != kFormatFactsVersion)
    return Error{fmt::format("glsGetFormatFacts reply: version {} (this client reads {})", version, kFormatFactsVersion)};
  FormatFacts facts;
  facts.kind = get_u32(bytes, 4);
  if (facts.kind != kind)
    return Error{fmt::format("glsGetFormatFacts reply: facts of kind {:#x} for a query of kind {:#x}", facts.kind, kind)};
  const uint32_t count = get_u32(bytes, 8);
  // (Compared as 64 bits: a count near 2^32 cannot wrap the product.)
  if (uint64_t(count) * 8 != bytes.size() - 12)
    return Error{fmt::format("glsGetFormatFacts reply: {} pairs announced, {} bytes follow the header", count,
                             bytes.size() - 12)};
  if (count != 0 && count != pnames.size())
    return Error{fmt::format("glsGetFormatFacts reply: {} values for the {} pnames of kind {:#x}", count, pnames.size(),
                             kind)};
  for (uint32_t k = 0; k < count; ++k) {
    const uint32_t pname = get_u32(bytes, 12 + size_t(k) * 8);
    const int32_t value = static_cast<int32_t>(get_u32(bytes, 16 + size_t(k) * 8));
    if (std::find(pnames.begin(), pnames.end(), pname) == pnames.end())
      return Error{fmt::format("glsGetFormatFacts reply: pname {:#x} is not one of kind {:#x}", pname, kind)};
    if (facts.value(pname)) return Error{fmt::format("glsGetFormatFacts reply: pname {:#x} twice", pname)};
    facts.values.emplace_back(pname, value);
  }
  return facts;
}

}  // namespace gls::wire
