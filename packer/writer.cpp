#include <algorithm>
#include <cstring>
#include <utility>

#include "glstream/wire_pack.h"
#include "glstream/wire_run.h"
#include "glstream/wire_part_pool.h"

namespace gls::wire {

namespace {
// A blob's part, in a block from the part pool (glstream/wire_part_pool.h): reused
// blocks are already mapped, a fresh multi-MiB block faults on every page.
std::unique_ptr<PartBuffer> new_part(size_t bytes) {
  auto p = std::make_unique<PartBuffer>();
  // Uninitialised on purpose: the packer writes every byte (records are zeroed by
  // reserve(), blobs are copied over whole).
  p->words = part_pool::take(bytes);
  p->pooled_block = part_pool::block_bytes(bytes);
  p->bytes = bytes;
  return p;
}
}  // namespace

Writer& Writer::operator=(Writer&& o) noexcept {
  if (this == &o) return *this;
  max_record_bytes = o.max_record_bytes;
  blob_threshold = o.blob_threshold;
  words_ = std::move(o.words_);
  capacity_ = std::exchange(o.capacity_, 0);
  size_ = std::exchange(o.size_, 0);
  blobs_ = std::move(o.blobs_);
  o.blobs_.clear();
  blob_bytes_ = std::exchange(o.blob_bytes_, 0);
  borrowed_ = std::exchange(o.borrowed_, 0);
  borrow_threshold = o.borrow_threshold;
  last_at_ = std::exchange(o.last_at_, kNone);
  run_at_ = std::exchange(o.run_at_, kNone);
  run_opcode_ = o.run_opcode_;
  run_count_ = o.run_count_;
  open_opcode_ = std::exchange(o.open_opcode_, 0);
  run_end_ = o.run_end_;
  run_room_ = o.run_room_;
  return *this;
}

void Writer::fold_last() const {
  const size_t at = std::exchange(last_at_, kNone);
  uint8_t* base = reinterpret_cast<uint8_t*>(words_.get());
  const uint32_t opcode = get_u32(base + at);
  const uint32_t length = get_u32(base + at + 4);
  const uint32_t block = run_block_bytes(opcode);
  // Only a region holding exactly one plain record of a command that may form runs.
  if (!block || length != size_ - at || length != align8(kHeaderBytes + block)) {
    run_at_ = kNone;
    return;
  }
  // A run's length is a u32. With blocks of at least 4 bytes this also keeps its count
  // far below 2^32.
  const uint64_t limit = std::min<uint64_t>(max_record_bytes, UINT32_MAX - 7);
  const bool joins = run_at_ != kNone && run_opcode_ == opcode &&
                     kRunHeaderBytes + (uint64_t{run_count_} + 1) * block <= limit;
  if (!joins) {  // it may start a run with the next record
    run_at_ = at;
    run_opcode_ = opcode;
    run_count_ = 1;
    return;
  }
  uint8_t* run = base + run_at_;
  if (run_count_ == 1) {
    // The plain record before becomes a run of one: its arguments move 8 bytes on. They
    // end at most at `at + 8`, where this record's arguments start, so nothing is lost.
    std::memmove(run + kRunHeaderBytes, run + kHeaderBytes, block);
    put_u32(run + 8, opcode);
  }
  // This record's arguments follow the run's blocks. The copy runs forward, 4 bytes at a
  // time (blocks are multiples of 4): the destination lies at least 8 bytes before the
  // source (the run ends where this record starts), so overlapping is safe.
  uint8_t* dst = run + kRunHeaderBytes + uint64_t{run_count_} * block;
  const uint8_t* src = base + at + kHeaderBytes;
  for (uint32_t i = 0; i < block; i += 4) {
    uint32_t word;
    std::memcpy(&word, src + i, 4);
    std::memcpy(dst + i, &word, 4);
  }
  ++run_count_;
  // The run is open: later calls append in place (run_block) while there is room.
  open_opcode_ = opcode;
  run_end_ = run_at_ + kRunHeaderBytes + size_t{run_count_} * block;
  run_room_ = static_cast<size_t>(std::min<uint64_t>(capacity_, run_at_ + limit));
  size_ = static_cast<size_t>(align8(run_end_));
  write_run_header();
}

void Writer::write_run_header() const {
  uint8_t* base = reinterpret_cast<uint8_t*>(words_.get());
  put_header(base + run_at_, kOpRun, static_cast<uint32_t>(size_ - run_at_));
  put_u32(base + run_at_ + 12, run_count_);
  // Padding after the last block (0 or 4 bytes: blocks are multiples of 4) is zero,
  // never leftovers of a moved record or of the uninitialised buffer.
  if (size_ != run_end_) put_u32(base + run_end_, 0);
}

uint8_t* Writer::reserve(uint64_t bytes) {
  seal();
  open_opcode_ = 0;  // this record follows the run: nothing may be appended to it in place
  if (size_ + bytes > capacity_) {
    size_t want = std::max<size_t>(size_ + bytes, capacity_ * 2 + 512);
    want = (want + 7) / 8 * 8;
    std::unique_ptr<uint64_t[]> grown(new uint64_t[want / 8]);
    if (size_) std::memcpy(grown.get(), words_.get(), size_);
    words_ = std::move(grown);
    capacity_ = want;
  }
  uint8_t* p = reinterpret_cast<uint8_t*>(words_.get()) + size_;
  std::memset(p, 0, bytes);
  last_at_ = size_;
  size_ += bytes;
  return p;
}

uint32_t Writer::add_blob(const void* data, uint64_t bytes) {
  std::unique_ptr<PartBuffer> part;
  if (borrow_threshold && bytes >= borrow_threshold) {
    part = std::make_unique<PartBuffer>();
    part->borrowed = static_cast<const uint8_t*>(data);
    part->bytes = bytes;
    ++borrowed_;
  } else {
    part = new_part(bytes);
    if (bytes) std::memcpy(part->words.get(), data, bytes);
  }
  blob_bytes_ += bytes;
  blobs_.push_back(std::move(part));
  return static_cast<uint32_t>(blobs_.size());
}

std::vector<std::span<const uint8_t>> Writer::pending_parts() const {
  seal();
  std::vector<std::span<const uint8_t>> parts;
  parts.reserve(1 + blobs_.size());
  parts.emplace_back(data(), size_);
  for (const auto& b : blobs_) parts.emplace_back(b->data(), b->bytes);
  return parts;
}

OutMessage Writer::take_message() {
  seal();
  reset_runs();
  OutMessage m;
  m.parts_.reserve(1 + blobs_.size());
  auto records = std::make_unique<PartBuffer>();
  records->words = std::move(words_);
  records->bytes = size_;
  m.parts_.push_back({records->data(), records->bytes, records.release()});
  for (auto& b : blobs_) {
    const bool borrowed = b->borrowed != nullptr;
    m.parts_.push_back({b->data(), b->bytes, b.release(), borrowed});
  }
  capacity_ = 0;
  size_ = 0;
  blobs_.clear();
  blob_bytes_ = 0;
  borrowed_ = 0;
  return m;
}

void Writer::clear() {
  reset_runs();
  size_ = 0;
  blobs_.clear();
  blob_bytes_ = 0;
  borrowed_ = 0;
}

OutMessage::OutMessage(OutMessage&& o) noexcept : parts_(std::move(o.parts_)) { o.parts_.clear(); }
OutMessage& OutMessage::operator=(OutMessage&& o) noexcept {
  if (this != &o) {
    this->~OutMessage();
    new (this) OutMessage(std::move(o));
  }
  return *this;
}
OutMessage::~OutMessage() {
  for (auto& p : parts_)
    if (p.owner) delete static_cast<PartBuffer*>(p.owner);
}

std::vector<std::span<const uint8_t>> OutMessage::spans() const {
  std::vector<std::span<const uint8_t>> s;
  s.reserve(parts_.size());
  for (const auto& p : parts_) s.emplace_back(p.data, p.size);
  return s;
}

void* OutMessage::release(size_t i) {
  void* owner = parts_[i].owner;
  parts_[i].owner = nullptr;
  return owner;
}

void OutMessage::free_part(void*, void* owner) { delete static_cast<PartBuffer*>(owner); }

PartBuffer::~PartBuffer() {
  if (pooled_block) part_pool::give_back(std::move(words), pooled_block);
}

const GLubyte* cached_string(PackContext& ctx, const std::string& key) {
  auto it = ctx.returned_strings.find(key);
  return it == ctx.returned_strings.end() ? nullptr : reinterpret_cast<const GLubyte*>(it->second.c_str());
}

const GLubyte* remember_string(PackContext& ctx, const std::string& key, std::span<const uint8_t> reply) {
  // The reply holds the string and its NUL (checked by the caller); node-based storage
  // keeps earlier pointers valid as entries are added.
  auto& s = ctx.returned_strings[key];
  s.assign(reinterpret_cast<const char*>(reply.data()), reply.size() - 1);
  return reinterpret_cast<const GLubyte*>(s.c_str());
}

namespace {
std::atomic<PackContextProvider> provider{nullptr};
}

namespace detail {
thread_local constinit ThreadPackContext thread_pack_context;
std::atomic<uint32_t> provider_generation{0};

PackContext& ask_provider() {
  // The generation first: a provider set while we ask is asked again at the next call.
  const uint32_t generation = provider_generation.load(std::memory_order_acquire);
  PackContext& c = provider.load(std::memory_order_acquire)();
  thread_pack_context = {&c, generation};
  return c;
}
}  // namespace detail

void set_pack_context_provider(PackContextProvider p) {
  provider.store(p, std::memory_order_release);
  detail::provider_generation.fetch_add(1, std::memory_order_acq_rel);
}

}  // namespace gls::wire
