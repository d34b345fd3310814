// Reserved, pre-faulted memory for the server's copies of shared-memory blobs
// (glstream/net/shared_copies.h).
#include "glstream/net/shared_copies.h"

#include <sys/mman.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

namespace gls::net {
namespace {

// What a reserved copy's message carries to its free function: the copies it came from,
// kept alive by the message.
struct Hint {
  std::shared_ptr<SharedCopies> copies;
};

}  // namespace

Result<std::shared_ptr<SharedCopies>> SharedCopies::create(uint64_t bytes) {
  if (bytes == 0 || bytes > kMaxSharedMemoryBytes)
    return Error{fmt::format("{} bytes for copies of shared-memory blobs (1 byte to {} bytes)", bytes, kMaxSharedMemoryBytes)};
  std::shared_ptr<SharedCopies> c(new SharedCopies(bytes));
  // Faulted in now, in one go: page by page under the copies it costs more than the copies.
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
  if (p == MAP_FAILED)
    return Error{fmt::format("cannot map {} bytes for copies of shared-memory blobs: {}", bytes, std::strerror(errno))};
  c->base_ = static_cast<uint8_t*>(p);
  c->size_ = bytes;
  return c;
}

SharedCopies::~SharedCopies() {
  if (base_) munmap(base_, size_);
}

zmq::message_t SharedCopies::copy(std::span<const uint8_t> blob) {
  if (blob.empty()) return zmq::message_t();
  std::optional<uint64_t> at;
  {
    std::lock_guard lock(mutex_);
    at = ring_.allocate(blob.size());
    (at ? stats_.reserved : stats_.heap)++;
  }
  if (!at) return zmq::message_t(blob.data(), blob.size());
  std::memcpy(base_ + *at, blob.data(), blob.size());
  return zmq::message_t(base_ + *at, blob.size(), &SharedCopies::release, new Hint{shared_from_this()});
}

void SharedCopies::release(void* data, void* hint) {
  std::unique_ptr<Hint> h(static_cast<Hint*>(hint));
  SharedCopies& c = *h->copies;
  std::lock_guard lock(c.mutex_);
  c.ring_.release(static_cast<uint64_t>(static_cast<uint8_t*>(data) - c.base_));
}

SharedCopies::Stats SharedCopies::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace gls::net
