// The packer: encodes GL calls as wire records (docs/wire-protocol.md §2-§3).
//
// The generated entries (fill_pack_dispatch) pack into the calling thread's
// PackContext, which the user (a SPU) provides with set_pack_context_provider(). A call
// the packer cannot encode (an enum its size tables lack, a record over the limit, a
// query while no round_trip is set) goes to ctx.fallback after ctx.unpackable() was told,
// so nothing is ever dropped silently.
//
// Pending records and blobs form one MESSAGE: part 0 is the record buffer, parts 1..n
// are blobs (void* arrays of at least blob_threshold bytes, copied once into their own
// heap block and referenced from part 0 by a wire.Blob record).
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/result.h"
#include "glstream/wire_format.h"

namespace gls::wire {

// The memory of one message part: a heap block whose address never changes, or a
// borrowed blob (Writer::borrow_threshold): the caller's own memory, not copied.
struct PartBuffer {
  std::unique_ptr<uint64_t[]> words;  // uint64_t storage keeps every part 8-aligned
  size_t bytes = 0;
  size_t pooled_block = 0;  // a blob's block from glstream/wire_part_pool.h (its size): given back, not freed
  const uint8_t* borrowed = nullptr;  // valid only until the GL call that packed it returns
  const uint8_t* data() const { return borrowed ? borrowed : reinterpret_cast<const uint8_t*>(words.get()); }
  PartBuffer() = default;
  PartBuffer(const PartBuffer&) = delete;
  PartBuffer& operator=(const PartBuffer&) = delete;
  ~PartBuffer();
};

// A finished message, moved out of a Writer: the transport sends it without copying.
// Each part is (data, size, owner); a transport that keeps a part's memory beyond the
// message's life takes it with release(i) and frees it later with
// OutMessage::free_part(data, owner), a zmq_free_fn:
//   zmq_msg_init_data(&m, (void*)p.data, p.size, OutMessage::free_part, msg.release(i));
// Parts not released are freed with the message.
class OutMessage {
 public:
  struct Part {
    const uint8_t* data;
    size_t size;
    void* owner;            // a PartBuffer*
    bool borrowed = false;  // the caller's memory (Writer::borrow_threshold): send before the call returns
  };
  OutMessage() = default;
  OutMessage(OutMessage&&) noexcept;
  OutMessage& operator=(OutMessage&&) noexcept;
  OutMessage(const OutMessage&) = delete;
  OutMessage& operator=(const OutMessage&) = delete;
  ~OutMessage();

  size_t part_count() const { return parts_.size(); }
  const Part& part(size_t i) const { return parts_[i]; }
  // Every part's bytes, part 0 first (for decoding or writing to a file).
  std::vector<std::span<const uint8_t>> spans() const;
  // Hands part i's owner to the caller (see above); the message will not free it.
  void* release(size_t i);
  static void free_part(void* data, void* owner);

 private:
  friend class Writer;
  std::vector<Part> parts_;
};

// Builds one message: records in part 0 (growable, 8-aligned), blobs in parts 1..n.
//
// Runs (wire_run.h, docs/wire-protocol.md §2a): when a record is followed by one of the
// same opcode whose calls may form runs, the two become one wire.Run record, and later
// calls of that opcode join it. The writer does this itself, so the generated pack
// functions stay "reserve a plain record, fill it in": a record is folded into the run
// before it once it is complete, i.e. at the next reserve() or when part 0 is looked at
// (data(), size(), pending_parts(), take_message()). Every record comes from its own
// reserve() call; a region holding anything but exactly one record is left as it is.
//
// Once a run holds two calls it stays open: the generated pack function of a command that
// may form runs first asks run_block() for room for its argument block at the run's end
// (one compare of the opcode, one of the room left, no zeroing, no folding), and only
// when there is none reserves a plain record. The run's header is brought up to date
// when part 0 is looked at or another record is reserved.
class Writer {
 public:
  uint64_t max_record_bytes = kDefaultMaxRecordBytes;
  uint64_t blob_threshold = kDefaultBlobThreshold;
  // Blobs of at least this many bytes are borrowed, not copied: their part points at the
  // caller's memory, which GL lets the application reuse once the call returns, so a
  // transport must have sent them (and the socket let go of them) before it returns:
  // after each record, borrowed_count() > 0 means "send now and wait" (the send SPU's
  // zero_copy_bytes). 0: every blob is copied.
  uint64_t borrow_threshold = 0;

  Writer() = default;
  Writer(Writer&& o) noexcept { *this = std::move(o); }
  Writer& operator=(Writer&& o) noexcept;

  // `bytes` (a multiple of 8) zeroed bytes at the end of part 0; the pointer is valid
  // until the next reserve(). Zeroing means padding never leaks memory contents.
  uint8_t* reserve(uint64_t bytes);
  // The per-call fast path of commands that may form runs: where the next `block` bytes
  // (run_block_bytes(opcode)) of the open wire.Run of `opcode` go, or nullptr when no run
  // of that opcode is open at the end of part 0 or it has no room left (capacity, record
  // limit). The caller writes every byte of the block, padding included, before the
  // writer is used again.
  [[gnu::always_inline]] uint8_t* run_block(uint32_t opcode, uint32_t block) {
    if (opcode != open_opcode_ || run_room_ - run_end_ < block) return nullptr;
    uint8_t* p = reinterpret_cast<uint8_t*>(words_.get()) + run_end_;
    run_end_ += block;
    size_ = static_cast<size_t>(align8(run_end_));
    ++run_count_;
    return p;
  }
  // Part 0 so far (runs formed).
  const uint8_t* data() const {
    seal();
    return reinterpret_cast<const uint8_t*>(words_.get());
  }
  size_t size() const {
    finish_record();  // the size only changes by folding; headers may wait
    return size_;
  }
  // The record reserved last is complete: fold it into the run before it now (so that
  // the next call of its command may append in place) rather than at the next reserve().
  void finish_record() const {
    if (last_at_ != kNone) fold_last();
  }
  // Copies `bytes` bytes into a new part (or borrows them, see borrow_threshold); returns
  // its part number (1..n).
  uint32_t add_blob(const void* data, uint64_t bytes);
  size_t blob_count() const { return blobs_.size(); }
  // Borrowed blobs pending since the last take_message()/clear().
  size_t borrowed_count() const { return borrowed_; }
  // Part 0 and the blobs' bytes, pending since the last take_message()/clear().
  size_t pending_bytes() const { return size() + blob_bytes_; }
  // The pending message, viewed in place (valid until the next change of the writer).
  std::vector<std::span<const uint8_t>> pending_parts() const;
  // Moves the pending records and blobs out; the writer is left empty.
  OutMessage take_message();
  // Drops everything pending.
  void clear();

 private:
  static constexpr size_t kNone = ~size_t{0};
  // Folds the record reserved last into the run before it, then brings the open run's
  // header up to date. Logically const: part 0 holds the same calls before and after.
  void seal() const {
    if (last_at_ != kNone) fold_last();
    if (open_opcode_) write_run_header();
  }
  // Folds the record reserved last into the run (or plain record) before it, when it can.
  void fold_last() const;
  // The open run's length, count and trailing padding, from run_end_ and run_count_.
  void write_run_header() const;
  void reset_runs() const {
    last_at_ = run_at_ = kNone;
    open_opcode_ = 0;
  }

  std::unique_ptr<uint64_t[]> words_;
  size_t capacity_ = 0;  // bytes
  mutable size_t size_ = 0;
  std::vector<std::unique_ptr<PartBuffer>> blobs_;
  size_t blob_bytes_ = 0;
  size_t borrowed_ = 0;
  // Run forming: the record reserved last (maybe still being filled in), and the record
  // that ends where it starts, when calls of its opcode may join it: a plain record
  // (run_count_ 1) or a wire.Run of run_count_ calls of run_opcode_.
  mutable size_t last_at_ = kNone;
  mutable size_t run_at_ = kNone;
  mutable uint32_t run_opcode_ = 0;
  mutable uint32_t run_count_ = 0;
  // The open run (run_block): a wire.Run of run_opcode_ at run_at_ that ends part 0, with
  // no record reserved after it; 0 when there is none (GL opcodes are never 0).
  mutable uint32_t open_opcode_ = 0;
  mutable size_t run_end_ = 0;   // where its next block goes: the end of its blocks
  mutable size_t run_room_ = 0;  // how far its blocks may reach: capacity, record limit
};

struct PackContext {
  Writer writer;
  const GlsDispatch* fallback = nullptr;          // receives calls that cannot be packed
  void (*record_done)(PackContext&) = nullptr;    // after each packed sink record...
  // ...once the pending message (part 0 and blobs) has at least this many bytes: a
  // transport that only acts on full messages spares every other call an indirect call.
  // 0: after every record.
  uint64_t record_done_bytes = 0;
  void (*unpackable)(PackContext&, GlsFunctionId) = nullptr;  // before a fallback call

  // Queries (get/sync classes): the entry writes its record, then calls round_trip,
  // which sends everything pending (take_message), waits WITH A TIMEOUT for the reply
  // to this request (replies come back in request order, one outstanding request per
  // stream) and returns its payload, valid until the next call. Without round_trip,
  // queries go to the fallback like unpackable calls. On an error the entry writes
  // zeros to the outputs, returns 0 and calls transport_failed (the SPU reports; it may
  // exit).
  Result<std::span<const uint8_t>> (*round_trip)(PackContext&) = nullptr;
  void (*transport_failed)(PackContext&, const Error&) = nullptr;
  void* transport = nullptr;

  // The client context id of the last glsMakeCurrent packed on this thread.
  uint32_t current_context = 0;
  // glGetString / glGetStringi answers per (context, query): the returned pointer must
  // stay valid (GL promises it for the context's life), so the strings are kept here.
  std::unordered_map<std::string, std::string> returned_strings;

  void* user = nullptr;

  // What the generated entries call after packing a sink record.
  [[gnu::always_inline]] void record_packed() {
    if (writer.pending_bytes() >= record_done_bytes) record_done(*this);
  }
};

// The calling thread's PackContext, from the provider. The answer is kept per thread (one
// thread-local read per call instead of a call to the provider) until the provider is
// set again: a provider whose answer for a thread changes must be set again too.
using PackContextProvider = PackContext& (*)();
void set_pack_context_provider(PackContextProvider provider);

namespace detail {
// Hidden: each shared object that links the packer (every SPU that packs) keeps its own
// provider, so it must keep its own answers too, never bind to another's copy.
struct ThreadPackContext {
  PackContext* context = nullptr;
  uint32_t generation = 0;  // the provider generation it came from
};
[[gnu::visibility("hidden")]] extern thread_local constinit ThreadPackContext thread_pack_context;
[[gnu::visibility("hidden")]] extern std::atomic<uint32_t> provider_generation;  // bumped by set_pack_context_provider
[[gnu::visibility("hidden")]] PackContext& ask_provider();  // asks, and keeps the answer
}  // namespace detail

[[gnu::always_inline]] inline PackContext& current_pack_context() {
  const detail::ThreadPackContext& t = detail::thread_pack_context;
  if (t.context && t.generation == detail::provider_generation.load(std::memory_order_acquire)) [[likely]]
    return *t.context;
  return detail::ask_provider();
}

// Sets every slot the packer handles to its packing entry; returns how many.
size_t fill_pack_dispatch(GlsDispatch* table);

// For the generated pack functions: copies `bytes` of `data` into a new part and writes
// the wire.Blob record that hands it to parameter `param` of the record that follows.
inline void put_blob_record(Writer& w, uint32_t param, const void* data, uint64_t bytes) {
  const uint32_t part = w.add_blob(data, bytes);
  uint8_t* b = w.reserve(kBlobRecordBytes);
  put_header(b, OP_wire_Blob, kBlobRecordBytes);
  put_u32(b + 8, part);
  put_u32(b + 12, param);
  put_u64(b + 16, 0);
  put_u64(b + 24, bytes);
}

// For the generated glGetString/glGetStringi entries: the cached answer for `key`, or
// nullptr; remember_string stores a reply (a NUL-terminated string) and returns it.
const GLubyte* cached_string(PackContext& ctx, const std::string& key);
const GLubyte* remember_string(PackContext& ctx, const std::string& key, std::span<const uint8_t> reply);

}  // namespace gls::wire
