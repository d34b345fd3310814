// The decoder on hostile input: truncated, corrupted and crafted buffers return a
// protocol error naming what is wrong; they never crash or read outside the buffer
// (run under GLS_SANITIZE=ON, ASan checks the latter).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "glstream/wire_pack.h"
#include "glstream/wire_unpack.h"
#include "wire_test_support.h"

namespace gls::wire::test {
namespace {

GlsDispatch recording{};
GlsDispatch packing{};

PackContext& context() {
  static PackContext ctx;
  return ctx;
}

// Packs a few typical records (scalars, a pname-sized array, a typed name array, a string,
// a run).
std::vector<uint64_t> sample_stream(size_t* bytes, std::vector<size_t>* boundaries) {
  fill_recorder(&recording);
  set_pack_context_provider(context);
  context().writer.clear();
  context().fallback = &recording;
  context().record_done = [](PackContext& c) {};
  context().unpackable = [](PackContext&, GlsFunctionId) { ADD_FAILURE() << "packer refused a valid call"; };
  fill_pack_dispatch(&packing);
  const GLfloat position[4] = {1, 2, 3, 0};
  const GLubyte lists[3] = {1, 2, 3};
  auto mark = [&] { boundaries->push_back(context().writer.size()); };
  packing.glClearColor(0.25f, 0.5f, 0.75f, 1.0f); mark();
  packing.glLightfv(GL_LIGHT0, GL_POSITION, position); mark();
  packing.glCallLists(3, GL_UNSIGNED_BYTE, lists); mark();
  packing.glBindAttribLocation(7, 2, "position"); mark();
  packing.glClearDepth(0.5); mark();
  // A wire.Run (three calls; only its end is a record boundary).
  packing.glVertex3f(1, 2, 3);
  packing.glVertex3f(4, 5, 6);
  packing.glVertex3f(7, 8, 9); mark();
  *bytes = context().writer.size();
  std::vector<uint64_t> copy((*bytes + 7) / 8);
  std::memcpy(copy.data(), context().writer.data(), *bytes);
  context().writer.clear();
  return copy;
}

Result<size_t> decode(const std::vector<uint64_t>& words, size_t bytes) {
  return decode_buffer(reinterpret_cast<const uint8_t*>(words.data()), bytes, recording);
}

TEST(Decoder, DecodesAValidStream) {
  size_t n;
  std::vector<size_t> ends;
  auto s = sample_stream(&n, &ends);
  recorder().calls.clear();
  auto r = decode(s, n);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), 8u);
  EXPECT_EQ(recorder().calls.size(), 8u);
}

TEST(Decoder, EveryTruncationIsAnErrorOrAWholeRecordPrefix) {
  size_t n;
  std::vector<size_t> ends;
  auto s = sample_stream(&n, &ends);
  for (size_t cut = 0; cut < n; ++cut) {
    auto words = std::vector<uint64_t>(s.begin(), s.begin() + (cut + 7) / 8);
    auto r = decode(words, cut);
    bool at_boundary = cut == 0 || std::find(ends.begin(), ends.end(), cut) != ends.end();
    EXPECT_EQ(bool(r), at_boundary) << "cut at " << cut << (r ? "" : ": " + r.error().message);
  }
}

TEST(Decoder, CorruptedBytesNeverCrash) {
  size_t n;
  std::vector<size_t> ends;
  auto s = sample_stream(&n, &ends);
  Rng rng(42);
  int errors = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    auto c = s;
    auto* b = reinterpret_cast<uint8_t*>(c.data());
    int flips = 1 + static_cast<int>(rng.next() % 4);
    for (int f = 0; f < flips; ++f) b[rng.next() % n] = static_cast<uint8_t>(rng.next());
    if (!decode(c, n)) ++errors;
  }
  EXPECT_GT(errors, 1000);  // most corruption is caught (payload bytes may legally change)
}

std::vector<uint64_t> one_record(void (*call)(), size_t* bytes) {
  fill_recorder(&recording);
  set_pack_context_provider(context);
  context().writer.clear();
  context().record_done = [](PackContext&) {};
  fill_pack_dispatch(&packing);
  call();
  *bytes = context().writer.size();
  std::vector<uint64_t> copy((*bytes + 7) / 8);
  std::memcpy(copy.data(), context().writer.data(), *bytes);
  context().writer.clear();
  return copy;
}

void put(std::vector<uint64_t>& w, size_t offset, uint32_t v) {
  std::memcpy(reinterpret_cast<uint8_t*>(w.data()) + offset, &v, 4);
}

std::string error_of(const std::vector<uint64_t>& w, size_t n) {
  auto r = decode(w, n);
  return r ? "" : r.error().message;
}

void light_position() {
  static const GLfloat p[4] = {1, 2, 3, 4};
  packing.glLightfv(GL_LIGHT1, GL_POSITION, p);
}

TEST(Decoder, SizeDecidingEnumIsRechecked) {
  size_t n;
  auto w = one_record(light_position, &n);
  ASSERT_EQ(error_of(w, n), "");
  put(w, 12, GL_SPOT_DIRECTION);  // 3 floats, but the record carries 4
  EXPECT_NE(error_of(w, n).find("glLightfv: params carries 16 bytes but its arguments need 12"), std::string::npos)
      << error_of(w, n);
  put(w, 12, 0x1234);  // no such light parameter
  EXPECT_NE(error_of(w, n).find("does not decide a size"), std::string::npos) << error_of(w, n);
}

TEST(Decoder, ArrayClaimingMoreThanTheRecordIsRefused) {
  size_t n;
  auto w = one_record(light_position, &n);
  put(w, 16, 0xFFFFFFF0u);
  EXPECT_NE(error_of(w, n).find("only"), std::string::npos) << error_of(w, n);
}

TEST(Decoder, HeadersAreChecked) {
  size_t n;
  auto w = one_record(light_position, &n);
  put(w, 4, 0);
  EXPECT_NE(error_of(w, n).find("length 0"), std::string::npos) << error_of(w, n);
  put(w, 4, 12);
  EXPECT_NE(error_of(w, n).find("multiple of 8"), std::string::npos);
  put(w, 4, 4096);
  EXPECT_NE(error_of(w, n).find("remain"), std::string::npos);
  put(w, 4, static_cast<uint32_t>(n));
  put(w, 0, 0xFFFFFF);
  EXPECT_NE(error_of(w, n).find("unknown opcode"), std::string::npos);
  put(w, 0, OP_glMapBuffer);  // class map: not packed, so not decodable
  EXPECT_NE(error_of(w, n).find("not decodable"), std::string::npos) << error_of(w, n);
  put(w, 0, OP_wire_Hello);
  EXPECT_NE(error_of(w, n).find("transport"), std::string::npos);
  put(w, 0, OP_wire_Nop);
  EXPECT_EQ(error_of(w, n), "");  // Nop records are skipped whatever they hold
}

void attrib_location() { packing.glBindAttribLocation(1, 2, "abc"); }

TEST(Decoder, StringsMustEndWhereTheirLengthSays) {
  size_t n;
  auto w = one_record(attrib_location, &n);
  ASSERT_EQ(error_of(w, n), "");
  auto* b = reinterpret_cast<uint8_t*>(w.data());
  b[n - 8 + 3] = 'd';  // overwrite the NUL of "abc" (the string starts at offset 24)
  EXPECT_NE(error_of(w, n).find("not a string"), std::string::npos) << error_of(w, n);
}

TEST(Decoder, MisalignedBufferIsRefused) {
  std::vector<uint64_t> w(4);
  auto r = decode_buffer(reinterpret_cast<const uint8_t*>(w.data()) + 4, 8, recording);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("aligned"), std::string::npos);
}

TEST(Packer, UnknownSizeEnumIsRefusedNotGuessed) {
  static GlsFunctionId refused;
  refused = GLS_FN_COUNT;
  fill_recorder(&recording);
  set_pack_context_provider(context);
  context().writer.clear();
  context().fallback = &recording;
  context().unpackable = [](PackContext&, GlsFunctionId fn) { refused = fn; };
  fill_pack_dispatch(&packing);
  const GLfloat v[4] = {};
  packing.glLightfv(GL_LIGHT0, 0x1234, v);
  EXPECT_EQ(refused, GLS_FN_glLightfv);
  EXPECT_EQ(context().writer.size(), 0u);
}

}  // namespace
}  // namespace gls::wire::test
