// glsGetFormatFacts's reply (glstream/format_facts.h): what the server encodes decodes to
// the same facts for every kind, and every malformed reply (truncated at any byte, a count
// past its end or short of the kind's pnames, trailing bytes, a pname not of the kind or
// twice, another kind or version, over the limit) is an error with a reason, never a read
// past the reply (ASan build).
#include <gtest/gtest.h>

#include <cstring>

#include "glstream/format_facts.h"

namespace {

using gls::wire::FormatFacts;

FormatFacts sample(uint32_t kind) {
  FormatFacts f;
  f.kind = kind;
  int32_t v = 1;
  for (uint32_t pname : gls::wire::format_fact_pnames(kind)) f.values.emplace_back(pname, v++);
  return f;
}

void put(std::vector<uint8_t>& bytes, size_t at, uint32_t v) { std::memcpy(&bytes[at], &v, 4); }

void expect_refused(const std::vector<uint8_t>& bytes, uint32_t kind, const char* what) {
  auto r = gls::wire::decode_format_facts(bytes, kind);
  ASSERT_FALSE(r) << what;
  EXPECT_NE(r.error().message.find("glsGetFormatFacts reply"), std::string::npos) << r.error().message;
}

TEST(FormatFacts, EveryKindRoundTrips) {
  for (uint32_t kind : {uint32_t(GL_TEXTURE), uint32_t(GL_RENDERBUFFER), uint32_t(GL_FRAMEBUFFER),
                        gls::wire::kAttachmentFactsKind}) {
    const FormatFacts f = sample(kind);
    ASSERT_FALSE(f.values.empty());
    auto r = gls::wire::decode_format_facts(gls::wire::encode_format_facts(f), kind);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->kind, kind);
    EXPECT_EQ(r->values, f.values);
    EXPECT_EQ(*r->value(f.values.back().first), f.values.back().second);
  }
  // No facts (a GL that cannot answer them all): accepted, empty.
  auto none = gls::wire::decode_format_facts(gls::wire::encode_format_facts({GL_TEXTURE, {}}), GL_TEXTURE);
  ASSERT_TRUE(none) << none.error().message;
  EXPECT_TRUE(none->values.empty());
}

TEST(FormatFacts, MalformedRepliesAreRefused) {
  const std::vector<uint8_t> good = gls::wire::encode_format_facts(sample(GL_TEXTURE));
  for (size_t n = 0; n < good.size(); ++n)
    expect_refused(std::vector<uint8_t>(good.begin(), good.begin() + long(n)), GL_TEXTURE, "truncated");
  std::vector<uint8_t> longer = good;
  longer.push_back(0);
  expect_refused(longer, GL_TEXTURE, "a trailing byte");
  longer.insert(longer.end(), 7, 0);
  expect_refused(longer, GL_TEXTURE, "a trailing pair");
  std::vector<uint8_t> b = good;
  put(b, 0, 2);
  expect_refused(b, GL_TEXTURE, "another version");
  expect_refused(good, GL_RENDERBUFFER, "another kind than asked");
  expect_refused(good, 0x1234, "an unknown kind");
  b = good;
  put(b, 8, 0xFFFFFFFFu);
  expect_refused(b, GL_TEXTURE, "a count past the end");
  b = good;
  put(b, 8, 0x20000001u);  // (times 8 wraps to 8 in 32 bits)
  expect_refused(b, GL_TEXTURE, "a count whose byte size wraps");
  b = good;
  put(b, 12 + 8, GL_TEXTURE_RED_SIZE);  // the second pair repeats the first pname
  expect_refused(b, GL_TEXTURE, "a pname twice");
  b = good;
  put(b, 12, GL_RENDERBUFFER_RED_SIZE);
  expect_refused(b, GL_TEXTURE, "a pname of another kind");
  // One pair fewer than the kind's pnames, consistently counted.
  b.assign(good.begin(), good.end() - 8);
  put(b, 8, uint32_t(gls::wire::format_fact_pnames(GL_TEXTURE).size() - 1));
  expect_refused(b, GL_TEXTURE, "a pname missing");
  expect_refused(std::vector<uint8_t>(gls::wire::kMaxFormatFactsBytes + 4, 0), GL_TEXTURE, "over the limit");
}

// An attachment's facts: the same checks, against the attachment pnames.
TEST(FormatFacts, MalformedAttachmentRepliesAreRefused) {
  const uint32_t kind = gls::wire::kAttachmentFactsKind;
  const std::vector<uint8_t> good = gls::wire::encode_format_facts(sample(kind));
  ASSERT_TRUE(gls::wire::decode_format_facts(good, kind));
  for (size_t n = 0; n < good.size(); ++n)
    expect_refused(std::vector<uint8_t>(good.begin(), good.begin() + long(n)), kind, "truncated");
  expect_refused(good, GL_RENDERBUFFER, "an attachment's facts for a renderbuffer's query");
  expect_refused(gls::wire::encode_format_facts(sample(GL_RENDERBUFFER)), kind,
                 "a renderbuffer's facts for an attachment's query");
  std::vector<uint8_t> b = good;
  put(b, 12, GL_TEXTURE_RED_SIZE);
  expect_refused(b, kind, "a texture pname in an attachment's facts");
  b = good;
  put(b, 12 + 8, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE);  // (the first pair's pname)
  expect_refused(b, kind, "a pname twice");
  b.assign(good.begin(), good.end() - 8);
  put(b, 8, uint32_t(gls::wire::format_fact_pnames(kind).size() - 1));
  expect_refused(b, kind, "a pname missing");
  b = good;
  put(b, 8, 0x20000001u);
  expect_refused(b, kind, "a count whose byte size wraps");
  // A server older than the kind answers it as an unknown kind: count 0, GL answers.
  auto none = gls::wire::decode_format_facts(gls::wire::encode_format_facts({kind, {}}), kind);
  ASSERT_TRUE(none) << none.error().message;
  EXPECT_TRUE(none->values.empty());
}

}  // namespace
