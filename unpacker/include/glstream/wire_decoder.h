// The server side of the wire (docs/wire-protocol.md §3, §6): decodes messages (part 0
// = records, parts 1..n = blobs) into a dispatch table, answers queries through a reply
// callback, and can stop after any record (pause) to resume later from the offset it
// returned, e.g. when a barrier or semaphore blocks the stream.
//
//   gls::wire::Decoder decoder(next_spu_table, names);
//   auto r = decoder.decode({parts}, 0, send_reply, connection);
//   if (!r) drop the connection, logging r.error().message (protocol errors are sticky);
//   else if (*r < parts[0].size()) the stream was paused: call decode(..., *r, ...) later.
//
// One Decoder per stream (connection); not thread-safe.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/result.h"
#include "glstream/wire_unpack.h"

namespace gls::wire {

struct InMessage {
  // parts[0]: the record buffer, 8-aligned (a transport copies it if its buffer is not);
  // parts[1..n]: blobs, any alignment.
  std::span<const std::span<const uint8_t>> parts;
  // shared[i] != 0: parts[i] lies in memory the client can still write (its shared-memory
  // segment, docs/network.md §2a). The decoder copies such a blob before a record uses
  // it, unless the record's parameter is opaque (GL only copies its bytes): the decoder
  // and GL must not read twice what the client may change in between. Shorter than
  // parts (or empty): the parts after it are the receiver's own.
  std::span<const uint8_t> shared = {};
  bool is_shared(size_t part) const { return part < shared.size() && shared[part]; }
};

// Object names of one client process (all its connections): share groups and, per scope
// and object type, client name -> server name where the server's GL chose another name
// than the client (wire_names.h; docs/decisions.md "Object names"). Shared by the
// process's Decoders; thread-safe.
class NameSpaces {
 public:
  ContextGroups& groups() { return groups_; }
  uint32_t to_server(uint32_t context, NameType type, uint32_t client) const;
  // The client's name for a name the server's GL answered (a query's output). Identity
  // where nothing was renamed; 0 for an object the server made itself whose number is a
  // renamed client name of another object (the client has no name for it).
  uint32_t to_client(uint32_t context, NameType type, uint32_t server) const;
  void bind(uint32_t context, NameType type, uint32_t client, uint32_t server);
  GLsync sync(uint64_t id) const;
  void bind_sync(uint64_t id, GLsync server);

 private:
  ContextGroups groups_;
  mutable std::mutex mutex_;
  // Only names that differ are stored: the common case (a fresh server share group
  // allocating like the client) costs one relaxed load per name.
  std::atomic<bool> any_renamed_{false};
  std::map<std::pair<uint64_t, NameType>, std::unordered_map<uint32_t, uint32_t>> renamed_;
  // The same pairs the other way (server -> client), kept in step by bind().
  std::map<std::pair<uint64_t, NameType>, std::unordered_map<uint32_t, uint32_t>> client_of_;
  std::unordered_map<uint64_t, GLsync> syncs_;
};

class Decoder {
 public:
  Decoder(const GlsDispatch& target, std::shared_ptr<NameSpaces> names = nullptr, DecodeLimits limits = {});

  // Decodes part 0 from `offset` (a record boundary: 0 or a value decode returned). Each
  // query record is executed and its reply passed to reply(user, payload). Returns the
  // offset reached: the end of part 0, or less when pause() was called while the last
  // record executed. A pause during a call inside a wire.Run returns the offset of the
  // run's next call (inside the run, maybe not 8-aligned); decoding the same part 0 from
  // that offset continues the run there. It is valid only for the message it came from.
  Result<size_t> decode(const InMessage& message, size_t offset, ReplyFn reply, void* user);

  // Called (by a SPU of the target chain, during a record's execution) to stop decode()
  // after the current record.
  void pause() { pause_requested_ = true; }

  // Records executed since construction (wire.Nop and wire.Blob records not counted).
  uint64_t records_decoded() const { return records_; }
  // Probed queries that were run a second time (docs §3a) since construction.
  uint64_t probe_second_runs() const { return record_.second_runs; }
  const std::shared_ptr<NameSpaces>& names() const { return names_; }
  // Blobs in shared memory (InMessage::shared) copied before their record was decoded,
  // and those GL read in place (opaque parameters).
  uint64_t shared_blobs_copied() const { return blobs_copied_; }
  uint64_t shared_blobs_in_place() const { return blobs_in_place_; }

 private:
  const GlsDispatch* target_;
  std::shared_ptr<NameSpaces> names_;
  DecodeLimits limits_;
  RecordContext record_;
  bool pause_requested_ = false;
  uint64_t records_ = 0;
  // Bit k: blobs[k] of the record being gathered lies in shared memory.
  uint32_t shared_blob_mask_ = 0;
  // Private copies of the shared blobs a record interprets, one per parameter, reused
  // (faulted in once, not per record).
  std::vector<uint8_t> private_blobs_[kMaxBlobParams];
  uint64_t blobs_copied_ = 0, blobs_in_place_ = 0;
  void copy_shared_blobs(uint32_t opcode, const uint8_t* r, uint32_t len);

  // Expands the wire.Run record r (its header checked against the buffer) from call
  // `first`. Returns a protocol error's reason, or "" with *next = the index of the call
  // after the one that paused, or the run's count when none did.
  std::string decode_run(const uint8_t* r, uint32_t len, uint32_t first, uint32_t* next);
  // Where a pause inside a run left off: the part 0 it was in, the offset decode()
  // returned, the run's offset and the next call's index.
  struct RunResume {
    const uint8_t* data = nullptr;
    size_t offset = 0;
    size_t run_at = 0;
    uint32_t next = 0;
  };
  RunResume resume_;
};

}  // namespace gls::wire
