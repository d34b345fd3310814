// The unpacker: decodes wire records into any GlsDispatch (docs/wire-protocol.md §2-§6).
//
// Untrusted input: every record's header and length, every array's byte count (recomputed
// with the size functions the packer used, overflow-checked), every blob reference, every
// enum that decides a size and every string's terminator are checked before the table is
// called. A protocol error comes back as a value naming the record's offset, opcode and
// what was wrong; the decoder never reads outside the message and never aborts. Protocol
// errors are sticky for a connection: the caller drops it (§6).
//
// gls::wire::Decoder (wire_decoder.h) is the full decoder (messages with blobs, replies,
// pause/resume); decode_buffer() below is the one-shot form for a lone record buffer.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/result.h"
#include "glstream/wire_format.h"
#include "glstream/wire_names.h"
#include "glstream/wire_written.h"

namespace gls::wire {

class NameSpaces;

struct DecodeStatus {
  std::string error;  // empty: fine
  bool ok() const { return error.empty(); }
};

struct DecodeLimits {
  uint64_t max_record_bytes = kDefaultMaxRecordBytes;
  // The largest reply a query may ask for (its outputs are allocated on this side).
  uint64_t max_reply_bytes = kDefaultMaxRecordBytes;
};

// Receives the reply of each query record (get/sync class), in record order. The
// payload (docs §3a) is valid only during the call.
using ReplyFn = void (*)(void* user, std::span<const uint8_t> payload);

// What one record's decoding needs besides its bytes: the blobs wire.Blob records handed
// to it, and where its reply goes. Owned by the Decoder; used by the generated cases.
class RecordContext {
 public:
  uint32_t blob_mask = 0;  // bit k: parameter k's array is blobs[k]
  std::span<const uint8_t> blobs[kMaxBlobParams];
  ReplyFn reply = nullptr;  // nullptr: replies are dropped (decode_buffer)
  void* reply_user = nullptr;
  uint64_t max_reply_bytes = kDefaultMaxRecordBytes;

  // `bytes` zeroed, 8-aligned bytes for a reply being built, valid until the next call;
  // nullptr when over max_reply_bytes. A few KiB of slack follow, so a GL query that
  // writes more than our size table says cannot write outside the buffer.
  uint8_t* reply_space(uint64_t bytes);
  void send_reply(uint64_t bytes);

  // A probed query (docs §3a, glstream/wire_written.h), whose outputs lie in the first
  // `payload` bytes of the reply: probe_space() is reply_space() for the payload and its
  // written map, with the outputs filled with the first pattern; after the call,
  // probe_again() gives a second buffer of the payload's size, outputs filled with the
  // second pattern, when some unit of an output still holds the first (else nullptr:
  // the call is made once); send_probed_reply() writes the map from both runs, zeroes
  // what GL did not write and sends the reply.
  uint8_t* probe_space(uint64_t payload, std::span<const ProbedOutput> outputs);
  uint8_t* probe_again(std::span<const ProbedOutput> outputs);
  void send_probed_reply(uint64_t payload, std::span<const ProbedOutput> outputs);
  // send_probed_reply() in two steps, for a query whose outputs are changed after GL's
  // call (names translated): the map written and the reply's size returned, then
  // send_reply(size).
  uint64_t finish_probe(uint64_t payload, std::span<const ProbedOutput> outputs);
  // How many probed queries needed their second run (tests; statistics).
  uint64_t second_runs = 0;

  // Object names (wire_names.h). Without NameSpaces (decode_buffer, tests) names pass
  // verbatim and GLsync ids become the pointer of the same value.
  NameSpaces* names = nullptr;
  uint32_t current_context = 0;  // the client context of the last glsMakeCurrent

  uint32_t name(NameType type, uint32_t client) const;
  // `count` client names translated (into `scratch` when any differs).
  const GLuint* names_array(NameType type, const GLuint* client, uint64_t count, std::vector<GLuint>& scratch) const;
  GLsync sync(uint64_t id) const;
  // A query's output values that are names of `type`, turned from the server's names into
  // the client's in place (wire.toml [names_out]; NameSpaces::to_client). Each value is
  // read as GL converted the name (a float or double holds it exactly) and written back
  // the same way; a value that is not a name (negative, fractional) is left alone.
  void names_to_client(NameType type, GLuint* values, uint64_t count) const;
  void names_to_client(NameType type, GLint* values, uint64_t count) const;
  void names_to_client(NameType type, GLint64* values, uint64_t count) const;
  void names_to_client(NameType type, GLfloat* values, uint64_t count) const;
  void names_to_client(NameType type, GLdouble* values, uint64_t count) const;
  // A create record executed: GL's names for the client's.
  void created(NameType type, const GLuint* client, const GLuint* server, uint64_t count);
  void sync_created(uint64_t id, GLsync server);
  // glGenLists: lists are used verbatim (decisions.md); when the server's range differs,
  // the client's names are made lists too (empty ones, as glGenLists makes them).
  void lists_created(const GlsDispatch& d, GLuint client_base, GLuint server_base, GLsizei range);
  void context_created(uint32_t context, uint32_t share_context);
  void context_destroyed(uint32_t context);
  void make_current(uint32_t context) { current_context = context; }

 private:
  std::vector<uint64_t> reply_;
  std::vector<uint64_t> second_;  // probe_again's buffer
  bool second_used_ = false;
};

// Decodes one record's payload (header already checked: len >= 8, len % 8 == 0, the
// whole record inside the buffer, r 8-aligned). Generated (wire_unpack.cpp).
DecodeStatus decode_record(uint32_t opcode, const uint8_t* r, uint32_t len, const GlsDispatch& d, RecordContext& rc);

// The calls first..count-1 of a wire.Run of `opcode` (a command run_block_bytes() gives a
// block size for; its header already checked against the record), whose blocks start at
// `blocks`. Stops after a call during which `pause` became true. Returns the index after
// the last call made: count, or less when paused. Generated (wire_unpack.cpp).
uint32_t decode_run_calls(uint32_t opcode, const uint8_t* blocks, uint32_t first, uint32_t count, const GlsDispatch& d,
                          RecordContext& rc, const bool& pause);

// Decodes every record in [data, data + size) into d, in order; returns how many. data
// must be 8-aligned. A message's blobs and the replies of queries need the Decoder;
// here a wire.Blob record is a protocol error and replies are dropped. On error, calls
// before the bad record have been made; none after it.
Result<size_t> decode_buffer(const uint8_t* data, size_t size, const GlsDispatch& d,
                             const DecodeLimits& limits = {});

}  // namespace gls::wire
