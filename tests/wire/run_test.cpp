// wire.Run (docs/wire-protocol.md §2a): the Writer folds consecutive calls of one
// fixed-size command into a run, the Decoder expands it into the same calls, and every
// malformed run is a protocol error with a reason.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_run.h"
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
  context().writer = Writer{};
  context().fallback = &recording;
  context().record_done = [](PackContext&) {};  // records accumulate, as in send's messages
  context().record_done_bytes = 0;
  context().unpackable = [](PackContext&, GlsFunctionId fn) {
    ADD_FAILURE() << "packer refused " << gls_function_table[fn].name;
  };
  context().round_trip = nullptr;
  fill_pack_dispatch(&packing);
  recorder().calls.clear();
}

// Part 0 copied out as aligned words, so a test can doctor it.
struct Buffer {
  std::vector<uint64_t> words;
  size_t bytes = 0;
  uint8_t* data() { return reinterpret_cast<uint8_t*>(words.data()); }
  void put(size_t offset, uint32_t v) { put_u32(data() + offset, v); }
  Result<size_t> decode(Decoder& d, size_t offset = 0) {
    const std::span<const uint8_t> parts[1] = {{data(), bytes}};
    return d.decode(InMessage{parts}, offset, nullptr, nullptr);
  }
  std::string error() {
    Decoder d(recording);
    auto r = decode(d);
    return r ? "" : r.error().message;
  }
};

Buffer take_buffer() {
  Buffer b;
  b.bytes = context().writer.size();
  b.words.assign((b.bytes + 7) / 8, 0);
  std::memcpy(b.words.data(), context().writer.data(), b.bytes);
  context().writer.clear();
  return b;
}

uint32_t opcode_of(int fn) { return gls_wire_function_info[fn].opcode; }

TEST(Run, EveryCommandThatMayFormRunsDoesAndDecodesToTheSameCalls) {
  int commands = 0;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn) {
    const uint32_t op = opcode_of(fn);
    const uint32_t block = op ? run_block_bytes(op) : 0;
    if (!block) continue;
    ++commands;
    const char* name = gls_function_table[fn].name;
    setup();
    Rng rng(0x2545F4914F6CDD1Dull * (fn + 1));
    // One call alone stays the plain record, whose arguments the block must hold exactly.
    ASSERT_TRUE(random_call(fn, rng, recording, packing)) << name;
    ASSERT_EQ(context().writer.size(), align8(kHeaderBytes + block)) << name << ": block of " << block << " bytes";
    for (int i = 0; i < 2; ++i) ASSERT_TRUE(random_call(fn, rng, recording, packing)) << name;
    Buffer b = take_buffer();
    ASSERT_EQ(b.bytes, align8(kRunHeaderBytes + 3 * block)) << name;
    EXPECT_EQ(get_u32(b.data()), kOpRun) << name;
    EXPECT_EQ(get_u32(b.data() + 4), b.bytes) << name;
    EXPECT_EQ(get_u32(b.data() + 8), op) << name;
    EXPECT_EQ(get_u32(b.data() + 12), 3u) << name;
    Decoder d(recording);
    auto r = b.decode(d);
    ASSERT_TRUE(r) << name << ": " << r.error().message;
    EXPECT_EQ(d.records_decoded(), 3u) << name;
    // The recorder saw the three direct calls, then the three decoded ones.
    ASSERT_EQ(recorder().calls.size(), 6u) << name;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(recorder().calls[i], recorder().calls[i + 3]) << name << " call " << i;
  }
  // Immediate mode, state setters, draws with scalar arguments: many hundreds.
  EXPECT_GT(commands, 500);
  // Never: arrays, replies, created names, client state, nothing to carry.
  EXPECT_EQ(run_block_bytes(OP_glVertex3fv), 0u);
  EXPECT_EQ(run_block_bytes(OP_glGetError), 0u);
  EXPECT_EQ(run_block_bytes(OP_glFinish), 0u);
  EXPECT_EQ(run_block_bytes(OP_glGenLists), 0u);
  EXPECT_EQ(run_block_bytes(OP_glEnd), 0u);
  EXPECT_EQ(run_block_bytes(kOpRun), 0u);
  EXPECT_EQ(run_block_bytes(GLS_WIRE_OPCODE_COUNT), 0u);
}

TEST(Run, BlocksKeepDoublesAligned) {
  EXPECT_EQ(run_block_bytes(OP_glVertex3f), 12u);
  EXPECT_EQ(run_block_bytes(OP_glColor4ub), 4u);
  EXPECT_EQ(run_block_bytes(OP_glColor3ub), 4u);    // 3 bytes, rounded up to 4
  EXPECT_EQ(run_block_bytes(OP_glVertex3d), 24u);
  EXPECT_EQ(run_block_bytes(OP_glTranslated), 24u);
  for (uint32_t op = 0; op < GLS_WIRE_OPCODE_COUNT; ++op) {
    const uint32_t block = run_block_bytes(op);
    ASSERT_EQ(block % 4, 0u) << op;
    ASSERT_LE(block, kMaxRunBlockBytes) << op;
  }
}

TEST(Run, Vertex3fCostsTwelveBytesPerCallPlusOneHeader) {
  setup();
  constexpr int kCalls = 1000;
  for (int i = 0; i < kCalls; ++i) packing.glVertex3f(float(i), 2.0f * i, 3.0f * i);
  const size_t bytes = context().writer.size();
  EXPECT_EQ(bytes, align8(kRunHeaderBytes + 12 * kCalls));
  EXPECT_LE(double(bytes) / kCalls, 16.0);
  Buffer b = take_buffer();
  recorder().calls.clear();
  auto r = decode_buffer(b.data(), b.bytes, recording);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), size_t{kCalls});
  ASSERT_EQ(recorder().calls.size(), size_t{kCalls});
  float xyz[3];
  std::memcpy(xyz, recorder().calls[kCalls - 1].data() + 4, 12);  // after the opcode
  EXPECT_EQ(xyz[0], float(kCalls - 1));
  EXPECT_EQ(xyz[2], 3.0f * (kCalls - 1));
}

void triangles(const GlsDispatch& gl) {
  gl.glBegin(GL_TRIANGLES);
  gl.glVertex3f(1, 2, 3);
  gl.glVertex3f(4, 5, 6);
  gl.glColor3f(0.5f, 0.25f, 1);
  gl.glVertex3f(7, 8, 9);
  gl.glVertex3f(10, 11, 12);
  gl.glVertex3f(13, 14, 15);
  gl.glEnd();
}

TEST(Run, OtherRecordsEndARunAndOrderIsKept) {
  setup();
  triangles(recording);
  const std::vector<std::vector<uint8_t>> direct = recorder().calls;
  ASSERT_EQ(direct.size(), 8u);
  triangles(packing);
  const size_t bytes = context().writer.size();
  Buffer b = take_buffer();
  // glBegin 16, run of 2 (40), glColor3f 24, run of 3 (56), glEnd 8.
  ASSERT_EQ(bytes, 16u + 40u + 24u + 56u + 8u);
  EXPECT_EQ(get_u32(b.data() + 16), kOpRun);
  EXPECT_EQ(get_u32(b.data() + 16 + 12), 2u);
  EXPECT_EQ(get_u32(b.data() + 56), OP_glColor3f);
  EXPECT_EQ(get_u32(b.data() + 80), kOpRun);
  EXPECT_EQ(get_u32(b.data() + 80 + 12), 3u);
  EXPECT_EQ(get_u32(b.data() + 136), OP_glEnd);

  recorder().calls.clear();
  auto r = decode_buffer(b.data(), b.bytes, recording);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), 8u);
  EXPECT_EQ(recorder().calls, direct);
}

TEST(Run, ARunNeverOutgrowsTheRecordLimit) {
  setup();
  context().writer.max_record_bytes = kRunHeaderBytes + 4 * 12;  // four vertices
  for (int i = 0; i < 9; ++i) packing.glVertex3f(float(i), 0, 0);
  Buffer b = take_buffer();
  // Runs of 4, 4, then a plain record.
  ASSERT_EQ(b.bytes, 64u + 64u + 24u);
  EXPECT_EQ(get_u32(b.data() + 12), 4u);
  EXPECT_EQ(get_u32(b.data() + 64 + 12), 4u);
  EXPECT_EQ(get_u32(b.data() + 128), OP_glVertex3f);
  DecodeLimits limits;
  limits.max_record_bytes = 64;
  auto r = decode_buffer(b.data(), b.bytes, recording, limits);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), 9u);
}

TEST(Run, MessagesAndClearStartAfresh) {
  setup();
  packing.glVertex3f(1, 2, 3);
  OutMessage m = context().writer.take_message();
  EXPECT_EQ(m.part(0).size, 24u);
  packing.glVertex3f(4, 5, 6);  // a new message: a plain record, not a run with the old
  EXPECT_EQ(context().writer.size(), 24u);
  EXPECT_EQ(get_u32(context().writer.data()), OP_glVertex3f);
  context().writer.clear();
  packing.glVertex3f(7, 8, 9);
  EXPECT_EQ(context().writer.size(), 24u);
  context().writer.clear();
}

TEST(Run, NamesInsideARunAreTranslated) {
  setup();
  packing.glBindTexture(GL_TEXTURE_2D, 5);
  packing.glBindTexture(GL_TEXTURE_2D, 6);
  packing.glBindTexture(GL_TEXTURE_2D, 0);
  Buffer b = take_buffer();
  ASSERT_EQ(get_u32(b.data()), kOpRun);
  auto names = std::make_shared<NameSpaces>();
  names->bind(0, NameType::kTexture, 6, 60);  // the server's GL chose 60 for client 6
  Decoder d(recording, names);
  auto r = b.decode(d);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(recorder().calls.size(), 3u);
  GLuint texture[3];
  for (int i = 0; i < 3; ++i) std::memcpy(&texture[i], recorder().calls[i].data() + 8, 4);  // opcode, target
  EXPECT_EQ(texture[0], 5u);
  EXPECT_EQ(texture[1], 60u);
  EXPECT_EQ(texture[2], 0u);
}

// The in-place fast path (Writer::run_block) writes into a buffer that clear() keeps:
// every padding byte of a run (between and after arguments, after the last block) must
// still be zero, never what an earlier message left there.
TEST(Run, PaddingInARunIsZeroEvenOverOldBytes) {
  setup();
  for (int i = 0; i < 2000; ++i) packing.glClearColor(-1.0f, -1.0f, -1.0f, -1.0f);  // 0xBF800000 words
  context().writer.clear();
  // glColor3ub: 3 bytes + 1 of padding per block; glVertexAttribL1d(index, x): a 4-byte
  // gap before the double; glTexCoord1f: 4-byte blocks, so odd counts leave 4 bytes of
  // padding after the last block.
  for (int i = 0; i < 301; ++i) packing.glColor3ub(1, 2, 3);
  for (int i = 0; i < 301; ++i) packing.glVertexAttribL1d(7, 0.5);
  for (int i = 0; i < 301; ++i) packing.glTexCoord1f(0.25f);
  Buffer b = take_buffer();
  const size_t colors = align8(kRunHeaderBytes + 301 * 4), attribs = kRunHeaderBytes + 301 * 16;
  ASSERT_EQ(b.bytes, colors + attribs + align8(kRunHeaderBytes + 301 * 4));
  for (int i = 0; i < 301; ++i) {
    EXPECT_EQ(b.data()[kRunHeaderBytes + 4 * i + 3], 0) << "glColor3ub call " << i;
    EXPECT_EQ(get_u32(b.data() + colors + kRunHeaderBytes + 16 * i + 4), 0u) << "glVertexAttribL1d call " << i;
  }
  EXPECT_EQ(get_u32(b.data() + colors - 4), 0u);   // after the 301st glColor3ub block
  EXPECT_EQ(get_u32(b.data() + b.bytes - 4), 0u);  // after the 301st glTexCoord1f block
  auto r = decode_buffer(b.data(), b.bytes, recording);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), 903u);
}

// Runs grow in place across the buffer's growth, and each message starts its own.
TEST(Run, AnOpenRunSurvivesTheBufferGrowingAndEndsWithTheMessage) {
  setup();
  recorder().calls.clear();
  for (int i = 0; i < 100000; ++i) packing.glVertex2i(i, -i);  // 800 KB: the buffer grows ~11 times
  ASSERT_EQ(context().writer.size(), align8(kRunHeaderBytes + 8 * 100000));
  OutMessage m = context().writer.take_message();
  packing.glVertex2i(1, 2);  // a plain record of the next message
  packing.glVertex2i(3, 4);
  packing.glVertex2i(5, 6);
  Buffer next = take_buffer();
  EXPECT_EQ(next.bytes, 40u);
  EXPECT_EQ(get_u32(next.data() + 12), 3u);
  const auto spans = m.spans();
  auto r = decode_buffer(spans[0].data(), spans[0].size(), recording);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r.value(), 100000u);
  for (int i : {0, 1, 511, 99999}) {
    GLint xy[2];
    std::memcpy(xy, recorder().calls[i].data() + 4, 8);
    EXPECT_EQ(xy[0], i);
    EXPECT_EQ(xy[1], -i);
  }
}

// record_done_bytes: the transport is told only once the pending message is that big.
TEST(Run, RecordDoneWaitsForRecordDoneBytes) {
  setup();
  static int told;
  told = 0;
  context().record_done = [](PackContext&) { ++told; };
  context().record_done_bytes = 1000;
  for (int i = 0; i < 100; ++i) packing.glVertex3f(1, 2, 3);  // 16 + 1200 bytes
  // Pending reaches 1000 bytes at call 82 (16 + 82 * 12 = 1000): told from then on.
  EXPECT_EQ(told, 100 - 81);
  context().record_done_bytes = 0;
  told = 0;
  packing.glClear(GL_COLOR_BUFFER_BIT);
  packing.glVertex3f(1, 2, 3);
  EXPECT_EQ(told, 2);
  context().writer.clear();
}

// The packer keeps each thread's context until the provider is set again.
PackContext other;
TEST(Run, ANewProviderIsAskedAgain) {
  setup();
  packing.glVertex3f(1, 2, 3);
  EXPECT_EQ(context().writer.size(), 24u);
  other.record_done = [](PackContext&) {};
  set_pack_context_provider([]() -> PackContext& { return other; });
  packing.glVertex3f(4, 5, 6);
  EXPECT_EQ(other.writer.size(), 24u);
  EXPECT_EQ(context().writer.size(), 24u);
  other.writer.clear();
  setup();
  packing.glVertex3f(7, 8, 9);
  EXPECT_EQ(context().writer.size(), 24u);
  EXPECT_EQ(other.writer.size(), 0u);
  context().writer.clear();
}

// A stream with a run of three glVertex3f at offset 0 (length 56).
Buffer three_vertices() {
  setup();
  packing.glVertex3f(1, 2, 3);
  packing.glVertex3f(4, 5, 6);
  packing.glVertex3f(7, 8, 9);
  Buffer b = take_buffer();
  EXPECT_EQ(b.bytes, 56u);
  return b;
}

TEST(Run, MalformedRunsAreRefusedWithAReason) {
  {
    Buffer b = three_vertices();
    EXPECT_EQ(b.error(), "");
    b.put(12, 0);
    EXPECT_NE(b.error().find("with count 0"), std::string::npos) << b.error();
    b.put(12, 1);
    EXPECT_NE(b.error().find("with count 1"), std::string::npos) << b.error();
    b.put(12, 4);  // four calls claimed, three carried
    EXPECT_NE(b.error().find("needs length 64, its length is 56"), std::string::npos) << b.error();
    b.put(12, 0xFFFFFFFFu);  // no overflow, no read past the record
    EXPECT_NE(b.error().find("needs length"), std::string::npos) << b.error();
  }
  {
    Buffer b = three_vertices();
    b.put(8, OP_glLightfv);  // has an array: never in a run
    EXPECT_NE(b.error().find("cannot form runs"), std::string::npos) << b.error();
    b.put(8, OP_glGetError);  // has a reply
    EXPECT_NE(b.error().find("cannot form runs"), std::string::npos) << b.error();
    b.put(8, kOpRun);  // runs do not nest
    EXPECT_NE(b.error().find("cannot form runs"), std::string::npos) << b.error();
    b.put(8, 0xFFFFFF);
    EXPECT_NE(b.error().find("no command"), std::string::npos) << b.error();
    b.put(8, OP_glVertex4f);  // 16-byte blocks: 3 of them do not fit 56 bytes
    EXPECT_NE(b.error().find("needs length 64"), std::string::npos) << b.error();
  }
  {
    Buffer b = three_vertices();
    b.put(4, 8);  // a bare header
    b.bytes = 8;
    EXPECT_NE(b.error().find("its header needs 16"), std::string::npos) << b.error();
  }
  {
    Buffer b = three_vertices();  // the buffer ends inside the run
    for (size_t cut = 8; cut < b.bytes; cut += 8) {
      Buffer c = b;
      c.bytes = cut;
      EXPECT_NE(c.error().find("remain"), std::string::npos) << cut << ": " << c.error();
    }
  }
  {
    // A wire.Blob record before a run: runs carry no arrays.
    Buffer v = three_vertices();
    Buffer b;
    b.bytes = kBlobRecordBytes + v.bytes;
    b.words.assign(b.bytes / 8, 0);
    put_header(b.data(), OP_wire_Blob, kBlobRecordBytes);
    std::memcpy(b.data() + kBlobRecordBytes, v.data(), v.bytes);
    std::vector<uint8_t> blob(4);
    put_u32(b.data() + 8, 1);
    put_u64(b.data() + 24, 4);
    const std::span<const uint8_t> parts[2] = {{b.data(), b.bytes}, {blob.data(), blob.size()}};
    Decoder d(recording);
    auto r = d.decode(InMessage{parts}, 0, nullptr, nullptr);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("followed by a wire.Run"), std::string::npos) << r.error().message;
  }
}

// A table whose glVertex3f pauses the decoder at the second call, as a barrier would.
Decoder* pausing_decoder;
int vertices_seen;
void GLAPIENTRY vertex_and_pause(GLfloat x, GLfloat y, GLfloat z) {
  recording.glVertex3f(x, y, z);
  if (++vertices_seen == 2) pausing_decoder->pause();
}

TEST(Run, APauseInsideARunResumesAtItsNextCall) {
  Buffer b = three_vertices();
  GlsDispatch pausing = recording;
  pausing.glVertex3f = vertex_and_pause;
  Decoder d(pausing);
  pausing_decoder = &d;
  vertices_seen = 0;
  recorder().calls.clear();
  auto r = b.decode(d);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), kRunHeaderBytes + 2 * 12);  // the third call's block
  EXPECT_EQ(recorder().calls.size(), 2u);
  r = b.decode(d, r.value());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), b.bytes);
  ASSERT_EQ(recorder().calls.size(), 3u);
  float x;
  std::memcpy(&x, recorder().calls[2].data() + 4, 4);
  EXPECT_EQ(x, 7.0f);
  // The offset is only a place to resume for the message the pause came from.
  Buffer other = b;
  EXPECT_FALSE(other.decode(d, kRunHeaderBytes + 2 * 12));
}

TEST(Run, APauseAtARunsLastCallEndsAfterTheRun) {
  setup();
  packing.glVertex3f(1, 2, 3);
  packing.glVertex3f(4, 5, 6);
  packing.glClear(GL_COLOR_BUFFER_BIT);
  Buffer b = take_buffer();
  GlsDispatch pausing = recording;
  pausing.glVertex3f = vertex_and_pause;
  Decoder d(pausing);
  pausing_decoder = &d;
  vertices_seen = 0;
  recorder().calls.clear();
  auto r = b.decode(d);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), 40u);  // the run's end, a record boundary
  EXPECT_EQ(recorder().calls.size(), 2u);
  r = b.decode(d, r.value());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value(), b.bytes);
  EXPECT_EQ(recorder().calls.size(), 3u);
}

}  // namespace
}  // namespace gls::wire::test
