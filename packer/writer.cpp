#include <algorithm>
#include <cstring>
#include <utility>

#include "glstream/wire_pack.h"

namespace gls::wire {

namespace {
std::unique_ptr<PartBuffer> new_part(size_t bytes) {
  auto p = std::make_unique<PartBuffer>();
  // Uninitialised on purpose: the packer writes every byte (records are zeroed by
  // reserve(), blobs are copied over whole).
  p->words.reset(new uint64_t[(bytes + 7) / 8]);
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
  return *this;
}

uint8_t* Writer::reserve(uint64_t bytes) {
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
  size_ += bytes;
  return p;
}

uint32_t Writer::add_blob(const void* data, uint64_t bytes) {
  auto part = new_part(bytes);
  if (bytes) std::memcpy(part->words.get(), data, bytes);
  blob_bytes_ += bytes;
  blobs_.push_back(std::move(part));
  return static_cast<uint32_t>(blobs_.size());
}

std::vector<std::span<const uint8_t>> Writer::pending_parts() const {
  std::vector<std::span<const uint8_t>> parts;
  parts.reserve(1 + blobs_.size());
  parts.emplace_back(data(), size_);
  for (const auto& b : blobs_) parts.emplace_back(b->data(), b->bytes);
  return parts;
}

OutMessage Writer::take_message() {
  OutMessage m;
  m.parts_.reserve(1 + blobs_.size());
  auto records = std::make_unique<PartBuffer>();
  records->words = std::move(words_);
  records->bytes = size_;
  m.parts_.push_back({records->data(), records->bytes, records.release()});
  for (auto& b : blobs_) m.parts_.push_back({b->data(), b->bytes, b.release()});
  capacity_ = 0;
  size_ = 0;
  blobs_.clear();
  blob_bytes_ = 0;
  return m;
}

void Writer::clear() {
  size_ = 0;
  blobs_.clear();
  blob_bytes_ = 0;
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
PackContextProvider provider = nullptr;
}

void set_pack_context_provider(PackContextProvider p) { provider = p; }
PackContext& current_pack_context() { return provider(); }

}  // namespace gls::wire
