// The server's side of shared memory: opening, checking and mapping a client's segment,
// and turning reference parts into spans of it (glstream/net/shared_memory.h).
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "glstream/net/shared_memory.h"
#include "glstream/wire_format.h"

namespace gls::net {

Result<std::shared_ptr<SharedMapping>> SharedMapping::open(const SharedMemoryOffer& offer, uint32_t peer_pid) {
  if (peer_pid != 0 && peer_pid != offer.pid)
    return Error{fmt::format("the offer names process {}, but the socket's peer is process {}", offer.pid, peer_pid)};
  if (offer.size <= kSharedHeaderBytes || offer.size > kMaxSharedMemoryBytes)
    return Error{fmt::format("a {}-byte segment ({} to {} bytes)", offer.size, kSharedHeaderBytes + 1, kMaxSharedMemoryBytes)};
  // The kernel lets only the process's own user (or root) open its descriptors here:
  // that is the same-user check. O_NONBLOCK: a FIFO named by a hostile peer cannot hang us.
  std::string path = fmt::format("/proc/{}/fd/{}", offer.pid, offer.fd);
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    const char* hint = errno == ENOENT   ? " (a client on another host, or in another pid namespace?)"
                       : errno == EACCES ? " (a client of another user?)"
                                         : "";
    return Error{fmt::format("cannot open {}: {}{}", path, std::strerror(errno), hint)};
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (fstat(fd, &st) != 0) return Error{fmt::format("fstat of {}: {}", path, std::strerror(errno))};
  if (!S_ISREG(st.st_mode) || st.st_uid != geteuid())
    return Error{fmt::format("{} is not a regular file of this server's user (uid {}, owner {})", path, geteuid(), st.st_uid)};
  if (static_cast<uint64_t>(st.st_size) != offer.size)
    return Error{fmt::format("{} has {} bytes, the offer says {}", path, st.st_size, offer.size)};
  int seals = fcntl(fd, F_GET_SEALS);
  if (seals < 0 || !(seals & F_SEAL_SHRINK))
    return Error{fmt::format("{} is not a memfd sealed against shrinking (F_SEAL_SHRINK)", path)};
  void* p = mmap(nullptr, offer.size, PROT_READ, MAP_SHARED | MAP_POPULATE, fd, 0);
  if (p == MAP_FAILED) return Error{fmt::format("mmap of {}: {}", path, std::strerror(errno))};
  std::shared_ptr<SharedMapping> m(new SharedMapping());
  m->base_ = static_cast<const uint8_t*>(p);
  m->size_ = offer.size;
  if (std::memcmp(m->base_, offer.nonce.data(), offer.nonce.size()) != 0)
    return Error{fmt::format("{} does not start with the offer's nonce (another process's descriptor?)", path)};
  return m;
}

SharedMapping::~SharedMapping() {
  if (base_) munmap(const_cast<uint8_t*>(base_), size_);
}

Result<std::span<const uint8_t>> SharedMapping::resolve(std::span<const uint8_t> reference) const {
  if (reference.size() != kSharedReferenceBytes)
    return Error{fmt::format("a shared-memory reference part of {} bytes (not {})", reference.size(), kSharedReferenceBytes)};
  uint64_t offset = wire::get_u64(reference.data()), length = wire::get_u64(reference.data() + 8);
  if (offset > size_ || length > size_ - offset)
    return Error{fmt::format("a shared-memory reference to {} bytes at offset {}, outside the {}-byte segment", length,
                             offset, size_)};
  return std::span<const uint8_t>(base_ + offset, length);
}

bool is_loopback_host(const std::string& host) {
  return host.rfind("127.", 0) == 0 || host == "::1" || host == "[::1]" || host.rfind("::ffff:127.", 0) == 0;
}

bool is_same_host_address(const std::string& address) {
  if (address.rfind("ipc://", 0) == 0) return true;
  if (address.rfind("tcp://", 0) != 0) return false;  // inproc: one process, nothing to share
  const size_t colon = address.rfind(':');
  if (colon == std::string::npos || colon < 6) return false;
  const std::string host = address.substr(6, colon - 6);
  return host == "localhost" || is_loopback_host(host);
}

}  // namespace gls::net
