// Messages: large void* arrays travel as blobs (separate parts referenced by wire.Blob
// records), take_message() hands the parts over without copying, the Decoder checks
// every blob reference, answers queries through its reply callback, and pauses and
// resumes between records.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_pack_records.h"
#include "wire_test_support.h"

namespace gls::wire::test {
namespace {

GlsDispatch recording{};
GlsDispatch packing{};

PackContext& context() {
  static PackContext ctx;
  return ctx;
}

void setup() {
  fill_recorder(&recording);
  set_pack_context_provider(context);
  context().writer.clear();
  context().writer.blob_threshold = kDefaultBlobThreshold;
  context().fallback = &recording;
  context().record_done = [](PackContext&) {};
  context().unpackable = [](PackContext&, GlsFunctionId fn) {
    ADD_FAILURE() << "packer refused " << gls_function_table[fn].name;
  };
  context().round_trip = nullptr;
  fill_pack_dispatch(&packing);
  recorder().calls.clear();
}

// A message as a test can doctor it: part 0 as 8-aligned words, blobs as bytes.
struct Message {
  std::vector<uint64_t> records;
  size_t record_bytes = 0;
  std::vector<std::vector<uint8_t>> blobs;

  uint8_t* bytes() { return reinterpret_cast<uint8_t*>(records.data()); }
  Result<size_t> decode(Decoder& d, size_t offset = 0, ReplyFn reply = nullptr, void* user = nullptr) {
    std::vector<std::span<const uint8_t>> parts{{bytes(), record_bytes}};
    for (auto& b : blobs) parts.emplace_back(b.data(), b.size());
    return d.decode(InMessage{parts}, offset, reply, user);
  }
  std::string error() {
    Decoder d(recording);
    auto r = decode(d);
    return r ? "" : r.error().message;
  }
};

Message take(Writer& w) {
  OutMessage out = w.take_message();
  Message m;
  m.record_bytes = out.part(0).size;
  m.records.resize((m.record_bytes + 7) / 8);
  std::memcpy(m.records.data(), out.part(0).data, m.record_bytes);
  for (size_t i = 1; i < out.part_count(); ++i)
    m.blobs.emplace_back(out.part(i).data, out.part(i).data + out.part(i).size);
  return m;
}

std::vector<uint8_t> pattern(size_t n) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(i * 7 + 3);
  return v;
}

TEST(Messages, LargeArraysTravelAsBlobsAndDecodeToTheSameCall) {
  setup();
  auto big = pattern(200000);
  auto small = pattern(100);
  packing.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(big.size()), big.data(), GL_STATIC_DRAW);
  packing.glBufferSubData(GL_ARRAY_BUFFER, 8, static_cast<GLsizeiptr>(small.size()), small.data());
  Writer& w = context().writer;
  EXPECT_EQ(w.blob_count(), 1u);
  // The big array is not copied into part 0: one Blob record, two small command records.
  EXPECT_LT(w.size(), 256u);
  EXPECT_EQ(w.pending_bytes(), w.size() + big.size());
  Message m = take(w);
  EXPECT_EQ(w.pending_bytes(), 0u);
  EXPECT_EQ(w.size(), 0u);
  ASSERT_EQ(m.blobs.size(), 1u);
  EXPECT_EQ(m.blobs[0], big);
  EXPECT_EQ(get_u32(m.bytes()), OP_wire_Blob);

  recorder().calls.clear();
  recording.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(big.size()), big.data(), GL_STATIC_DRAW);
  recording.glBufferSubData(GL_ARRAY_BUFFER, 8, static_cast<GLsizeiptr>(small.size()), small.data());
  Decoder d(recording);
  auto r = m.decode(d);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), m.record_bytes);
  EXPECT_EQ(d.records_decoded(), 2u);
  ASSERT_EQ(recorder().calls.size(), 4u);
  EXPECT_EQ(recorder().calls[0], recorder().calls[2]);
  EXPECT_EQ(recorder().calls[1], recorder().calls[3]);
}

TEST(Messages, ReleasedPartsOutliveTheMessage) {
  setup();
  auto big = pattern(kDefaultBlobThreshold);
  packing.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(big.size()), big.data(), GL_STATIC_DRAW);
  void* owner;
  const uint8_t* data;
  {
    OutMessage out = context().writer.take_message();
    ASSERT_EQ(out.part_count(), 2u);
    data = out.part(1).data;
    owner = out.release(1);
  }
  EXPECT_EQ(std::vector<uint8_t>(data, data + big.size()), big);  // ASan: still alive
  OutMessage::free_part(const_cast<uint8_t*>(data), owner);
}

// Blob blocks are reused (glstream/wire_part_pool.h): the block ZeroMQ freed carries the next
// blob of its size class, with that blob's bytes; blobs of other sizes get blocks that
// hold them whole.
TEST(Messages, AFreedBlobBlockCarriesTheNextBlobOfItsSize) {
  setup();
  auto send_blob = [](const std::vector<uint8_t>& bytes, const uint8_t** data) {
    packing.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(), GL_STREAM_DRAW);
    OutMessage out = context().writer.take_message();
    EXPECT_EQ(out.part_count(), 2u);
    *data = out.part(1).data;
    EXPECT_EQ(std::vector<uint8_t>(*data, *data + out.part(1).size), bytes);
    OutMessage::free_part(const_cast<uint8_t*>(*data), out.release(1));  // as ZeroMQ does once sent
  };
  auto first = pattern(3u << 20), second = first;
  std::reverse(second.begin(), second.end());
  const uint8_t *first_block = nullptr, *second_block = nullptr, *other = nullptr;
  send_blob(first, &first_block);
  send_blob(second, &second_block);
  EXPECT_EQ(second_block, first_block);
  for (size_t n : {size_t{kDefaultBlobThreshold}, size_t{(3u << 20) + 1}, size_t{5u << 20}, size_t{(3u << 20) - 4096}}) {
    SCOPED_TRACE(n);
    send_blob(pattern(n), &other);  // ASan: a block shorter than the blob would be caught here
  }
}

Message blob_message() {
  setup();
  auto big = pattern(100000);
  packing.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(big.size()), big.data(), GL_STATIC_DRAW);
  Message m = take(context().writer);
  EXPECT_EQ(m.error(), "");
  return m;
}

void put32(Message& m, size_t offset, uint32_t v) { put_u32(m.bytes() + offset, v); }
void put64(Message& m, size_t offset, uint64_t v) { put_u64(m.bytes() + offset, v); }

TEST(Messages, BadBlobReferencesAreProtocolErrors) {
  auto expect = [](Message m, const char* what) {
    std::string e = m.error();
    EXPECT_NE(e.find(what), std::string::npos) << "expected '" << what << "', got: " << e;
  };
  {
    Message m = blob_message();
    put32(m, 8, 0);  // part 0 is the record buffer itself
    expect(m, "names part 0");
    put32(m, 8, 2);  // there is one blob
    expect(m, "names part 2");
  }
  {
    Message m = blob_message();
    put64(m, 16, 8);  // the range runs past the part
    expect(m, "outside part 1");
    put64(m, 16, ~uint64_t{0} - 4);  // offset + size overflows
    expect(m, "outside part 1");
  }
  {
    Message m = blob_message();
    put64(m, 24, 99999);  // shorter than the record's byte count for data
    expect(m, "has 99999 bytes but the record says 100000");
  }
  {
    Message m = blob_message();
    put32(m, 12, 0);  // parameter 0 of glBufferData is the target, not an array
    expect(m, "names parameter 0");
    put32(m, 12, 40);
    expect(m, "parameter 40");
  }
  {
    Message m = blob_message();
    put32(m, 4, 24);
    expect(m, "wire.Blob has length 24");
  }
  {
    Message m = blob_message();  // the blob record alone, its record cut off
    m.record_bytes = kBlobRecordBytes;
    expect(m, "not followed by the record");
  }
  {
    Message m = blob_message();  // two blob records for one parameter
    std::vector<uint64_t> doubled(m.records.begin(), m.records.begin() + kBlobRecordBytes / 8);
    doubled.insert(doubled.end(), m.records.begin(), m.records.end());
    m.records = doubled;
    m.record_bytes += kBlobRecordBytes;
    expect(m, "a second wire.Blob for parameter 2");
  }
  {
    Message m = blob_message();  // decode_buffer knows no blobs
    auto r = decode_buffer(m.bytes(), m.record_bytes, recording);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("names part 1"), std::string::npos) << r.error().message;
  }
}

// Blobs flagged as shared memory (InMessage::shared, memory the client can still write):
// the parameters wire.toml [opaque] lists reach the table in place, every other one as a
// private copy taken before the record was decoded (the bytes as they were then).
struct SeenBlob {
  const void* data = nullptr;
  std::vector<uint8_t> bytes;
};
SeenBlob seen;
void remember(const void* data, size_t bytes) {
  seen.data = data;
  seen.bytes.assign(static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + bytes);
}

TEST(Decoder, SharedBlobsThatGlOnlyCopiesAreReadInPlaceTheOthersFromACopy) {
  setup();
  GlsDispatch seeing = recording;
  seeing.glBufferData = [](GLenum, GLsizeiptr size, const void* data, GLenum) { remember(data, size_t(size)); };
  seeing.glCallLists = [](GLsizei n, GLenum, const void* lists) { remember(lists, size_t(n)); };
  seeing.glsPixelUpload = [](GLuint, GLuint, GLenum, GLint, GLint, GLint, GLint, GLint, GLsizei, GLsizei, GLsizei, GLint,
                             GLenum, GLenum, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, GLuint64, GLsizeiptr bytes,
                             const void* pixels) { remember(pixels, size_t(bytes)); };
  const auto image = pattern(256 * 256 * 4);
  struct Case {
    const char* call;
    bool in_place;
    std::function<bool(Writer&)> pack;
  };
  const Case cases[] = {
      {"glBufferData", true,
       [&](Writer& w) { return pack_glBufferData(w, GL_ARRAY_BUFFER, GLsizeiptr(image.size()), image.data(), GL_STATIC_DRAW); }},
      {"glsPixelUpload(glTexImage2D)", true,
       [&](Writer& w) {
         return pack_glsPixelUpload(w, OP_glTexImage2D, 0, GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 0, 256, 256, 1, 0, GL_RGBA,
                                    GL_UNSIGNED_BYTE, 0, 0, 0, 0, 0, 0, GLsizeiptr(image.size()), image.data());
       }},
      // Mesa decodes compressed blocks in software; list names are GL's to look up.
      {"glsPixelUpload(glCompressedTexImage2D)", false,
       [&](Writer& w) {
         return pack_glsPixelUpload(w, OP_glCompressedTexImage2D, 0, GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
                                    0, 0, 0, 256, 256, 1, 0, 0, 0, GLsizei(image.size()), 0, 0, 0, 0, 0,
                                    GLsizeiptr(image.size()), image.data());
       }},
      {"glCallLists", false,
       [&](Writer& w) { return pack_glCallLists(w, GLsizei(image.size()), GL_UNSIGNED_BYTE, image.data()); }},
  };
  for (const Case& c : cases) {
    ASSERT_TRUE(c.pack(context().writer)) << c.call;
    Message m = take(context().writer);
    ASSERT_EQ(m.blobs.size(), 1u) << c.call;
    std::vector<std::span<const uint8_t>> parts{{m.bytes(), m.record_bytes}, {m.blobs[0].data(), m.blobs[0].size()}};
    for (const uint8_t shared : {0, 1}) {
      const uint8_t flags[2] = {0, shared};
      seen = {};
      Decoder d(seeing);
      auto r = d.decode(InMessage{parts, flags}, 0, nullptr, nullptr);
      ASSERT_TRUE(r) << c.call << ": " << r.error().message;
      EXPECT_EQ(seen.bytes, image) << c.call;
      const bool read_in_place = seen.data == m.blobs[0].data();
      EXPECT_EQ(read_in_place, !shared || c.in_place) << c.call << (shared ? " from shared memory" : " from the socket");
      EXPECT_EQ(d.shared_blobs_in_place(), shared && c.in_place ? 1u : 0u) << c.call;
      EXPECT_EQ(d.shared_blobs_copied(), shared && !c.in_place ? 1u : 0u) << c.call;
    }
  }
}

// A table whose glClear pauses the decoder, as a server's barrier would.
Decoder* pausing_decoder;
void GLAPIENTRY clear_and_pause(GLbitfield mask) {
  recording.glClear(mask);
  pausing_decoder->pause();
}

TEST(Decoder, PausesAfterTheRecordAndResumesFromTheOffset) {
  setup();
  packing.glClearColor(0, 0, 0, 1);
  packing.glClear(GL_COLOR_BUFFER_BIT);
  const size_t after_clear = context().writer.size();
  packing.glClearDepth(1.0);
  packing.glClear(GL_DEPTH_BUFFER_BIT);
  Message m = take(context().writer);
  GlsDispatch pausing = recording;
  pausing.glClear = clear_and_pause;
  Decoder d(pausing);
  pausing_decoder = &d;
  recorder().calls.clear();
  auto r = m.decode(d);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), after_clear);
  EXPECT_EQ(recorder().calls.size(), 2u);
  r = m.decode(d, r.value());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), m.record_bytes - 0);
  EXPECT_EQ(recorder().calls.size(), 4u);
  r = m.decode(d, m.record_bytes);  // resuming at the end decodes nothing
  ASSERT_TRUE(r);
  EXPECT_EQ(r.value(), m.record_bytes);
  r = m.decode(d, 4);
  EXPECT_FALSE(r);  // not a record boundary
}

struct Replies {
  std::vector<std::vector<uint8_t>> payloads;
};
void collect(void* user, std::span<const uint8_t> p) {
  static_cast<Replies*>(user)->payloads.emplace_back(p.begin(), p.end());
}

TEST(Decoder, QueriesAreAnsweredInRecordOrder) {
  setup();
  // Without round_trip a query goes to the fallback; pack the records directly instead.
  GLfloat viewport[4];
  GLint one;
  ASSERT_TRUE(pack_glGetFloatv(context().writer, GL_VIEWPORT, viewport));
  ASSERT_TRUE(pack_glGetIntegerv(context().writer, GL_DEPTH_FUNC, &one));
  ASSERT_TRUE(pack_glGetError(context().writer));
  ASSERT_TRUE(pack_glGetString(context().writer, GL_VENDOR));
  ASSERT_TRUE(pack_glGetFloatv(context().writer, GL_VIEWPORT, nullptr));
  Message m = take(context().writer);
  Decoder d(recording);
  Replies replies;
  auto r = m.decode(d, 0, collect, &replies);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(replies.payloads.size(), 5u);
  // Probed queries (§3a) end with their written map, 8-aligned: one bit per value.
  EXPECT_EQ(replies.payloads[0].size(), 17u);  // 4 floats, their map byte
  EXPECT_EQ(replies.payloads[1].size(), 9u);   // 1 int, padding to 8, its map byte
  EXPECT_EQ(replies.payloads[2].size(), 4u);   // GLenum
  EXPECT_EQ(replies.payloads[4].size(), 0u);   // NULL output: nothing comes back, no map
}

TEST(Decoder, QueryCapacityIsRechecked) {
  setup();
  GLfloat v[4];
  ASSERT_TRUE(pack_glGetFloatv(context().writer, GL_VIEWPORT, v));
  Message m = take(context().writer);
  put32(m, 12, 64);  // claims room for 16 floats where GL_VIEWPORT has 4
  EXPECT_NE(m.error().find("glGetFloatv: data carries 64 bytes but its arguments need 16"), std::string::npos)
      << m.error();
}

}  // namespace
}  // namespace gls::wire::test
