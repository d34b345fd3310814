// The client's side of shared memory: a sealed memfd and the ring blobs are copied into
// (glstream/net/shared_memory.h).
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "glstream/net/shared_memory.h"

namespace gls::net {
namespace {

uint64_t round_up(uint64_t n, uint64_t to) { return (n + to - 1) / to * to; }

}  // namespace

Result<std::unique_ptr<SharedSegment>> SharedSegment::create(uint64_t ring_bytes) {
  std::unique_ptr<SharedSegment> s(new SharedSegment());
  const uint64_t size = kSharedHeaderBytes + round_up(ring_bytes, 4096);
  if (ring_bytes == 0 || size > kMaxSharedMemoryBytes)
    return Error{fmt::format("a {}-byte shared-memory ring (1 byte to {} bytes)", ring_bytes,
                             kMaxSharedMemoryBytes - kSharedHeaderBytes)};
  auto failed = [&](const char* what) { return Error{fmt::format("{}: {}", what, std::strerror(errno))}; };
  // A memfd rather than a name in /dev/shm: nothing is left behind when the app dies,
  // and the seals keep it from shrinking under the server's mapping (which would turn
  // the server's reads into SIGBUS).
  s->fd_ = memfd_create("glstream-blobs", MFD_CLOEXEC | MFD_ALLOW_SEALING);
  if (s->fd_ < 0) return failed("memfd_create");
  if (fchmod(s->fd_, 0600) != 0) return failed("fchmod of the memfd");
  if (ftruncate(s->fd_, static_cast<off_t>(size)) != 0) return failed("ftruncate of the memfd");
  if (fcntl(s->fd_, F_ADD_SEALS, F_SEAL_SHRINK | F_SEAL_GROW | F_SEAL_SEAL) != 0) return failed("sealing the memfd");
  void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_POPULATE, s->fd_, 0);
  if (p == MAP_FAILED) return failed("mmap of the memfd");
  s->base_ = static_cast<uint8_t*>(p);
  s->offer_.size = size;
  s->offer_.pid = static_cast<uint32_t>(getpid());
  s->offer_.fd = static_cast<uint32_t>(s->fd_);
  if (getrandom(s->offer_.nonce.data(), s->offer_.nonce.size(), 0) != static_cast<ssize_t>(s->offer_.nonce.size()))
    return failed("getrandom");
  std::memcpy(s->base_, s->offer_.nonce.data(), s->offer_.nonce.size());
  s->ring_.emplace(kSharedHeaderBytes, size);
  return s;
}

SharedSegment::~SharedSegment() {
  close_descriptor();
  if (base_) munmap(base_, offer_.size);
}

void SharedSegment::close_descriptor() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool RingSpace::could_ever_fit(uint64_t bytes) const {
  return bytes <= end_ - begin_ && round_up(bytes, kSharedAlignment) <= end_ - begin_;
}

std::optional<uint64_t> RingSpace::allocate(uint64_t bytes) {
  if (bytes == 0 || !could_ever_fit(bytes)) return std::nullopt;
  const uint64_t n = round_up(bytes, kSharedAlignment);
  std::optional<uint64_t> at;
  if (blocks_.empty()) {
    at = begin_;
  } else {
    const uint64_t tail = blocks_.front().offset;
    if (head_ > tail) {  // live bytes are [tail, head): room after head, or before tail
      if (end_ - head_ >= n) at = head_;
      else if (tail - begin_ >= n) at = begin_;
    } else if (tail - head_ >= n) {  // wrapped: the room is [head, tail)
      at = head_;
    }
  }
  if (!at) return std::nullopt;
  blocks_.push_back({*at, n, 0, false});
  head_ = *at + n;
  return at;
}

void RingSpace::assign_to(uint64_t sequence) {
  for (auto it = blocks_.rbegin(); it != blocks_.rend() && it->sequence == 0; ++it) it->sequence = sequence;
}

void RingSpace::release_through(uint64_t sequence) {
  for (auto& b : blocks_) {
    if (b.sequence == 0 || b.sequence > sequence) break;
    b.released = true;
  }
  pop_released();
}

void RingSpace::pop_released() {
  while (!blocks_.empty() && blocks_.front().released) blocks_.pop_front();
  if (blocks_.empty()) head_ = begin_;
}

}  // namespace gls::net
