// Shared memory for blobs between a client and a server on the same host
// (docs/network.md §Shared memory, docs/wire-protocol.md §3).
//
// The client creates a sealed memfd (SharedSegment) and offers it after the handshake
// (wire.SharedMemoryOffer: its pid, the descriptor's number, the size and a random
// nonce); the server opens /proc/PID/fd/N, which the kernel lets only the same user (or
// root) do, checks that it is a memfd sealed against shrinking of exactly that size and
// carries the nonce, maps it read-only (SharedMapping) and answers. From then on a large
// blob is copied once into the segment's ring and travels as a 16-byte reference part
// {offset, length}, listed by the message's envelope (wire.SharedToken); its space is
// reused once the server has acknowledged the message.
//
// The client may write into the segment at any time: the server takes no length, offset
// or count from it, only from the message, and checks each reference against the size
// it mapped (which the seals keep from shrinking under it). The decoder copies a blob out
// before a record reads it, unless GL only copies its bytes (wire.toml [opaque]: texels,
// buffer contents), which GL then reads from the segment (docs/network.md §2a).
#pragma once
#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "glstream/result.h"

namespace gls::net {

constexpr uint64_t kSharedHeaderBytes = 4096;            // the segment's first page: magic and nonce
constexpr uint64_t kMaxSharedMemoryBytes = 4ull << 30;   // a server maps no bigger segment
constexpr uint64_t kSharedReferenceBytes = 16;           // a reference part: offset u64, length u64
constexpr uint64_t kSharedMinBlobBytes = 16u << 10;      // smaller blobs stay on the socket
constexpr uint64_t kSharedAlignment = 64;                // each blob starts on a cache line

struct SharedMemoryOffer {
  uint32_t pid = 0;  // the client process
  uint32_t fd = 0;   // its descriptor of the segment (/proc/PID/fd/FD)
  uint64_t size = 0;
  std::array<uint8_t, 16> nonce{};  // also at the segment's start: proves it is the offered one
};

// Space in [begin, end) handed out in order, in blocks of kSharedAlignment, and taken
// back in order: a block's space is reused only once every older block was released
// too, so one write position is enough. The client's segment releases by message
// (acknowledgements come in sequence order).
class RingSpace {
 public:
  RingSpace(uint64_t begin, uint64_t end) : begin_(begin), end_(end), head_(begin) {}
  // An offset where `bytes` may be written now, or none while the ring is too full.
  std::optional<uint64_t> allocate(uint64_t bytes);
  // Whether `bytes` could fit at all (once everything was given back).
  bool could_ever_fit(uint64_t bytes) const;
  // What was allocated since the last call belongs to message `sequence`.
  void assign_to(uint64_t sequence);
  // Every message up to `sequence` was executed: its blocks are free again.
  void release_through(uint64_t sequence);

 private:
  struct Block {
    uint64_t offset = 0, bytes = 0, sequence = 0;  // sequence 0: not sent yet
    bool released = false;
  };
  void pop_released();
  uint64_t begin_, end_;
  uint64_t head_;             // next write position
  std::deque<Block> blocks_;  // live, oldest first
};

// The client's segment and its ring.
class SharedSegment {
 public:
  // A segment with `ring_bytes` of ring after the header page.
  static Result<std::unique_ptr<SharedSegment>> create(uint64_t ring_bytes);
  ~SharedSegment();
  SharedSegment(const SharedSegment&) = delete;
  SharedSegment& operator=(const SharedSegment&) = delete;

  const SharedMemoryOffer& offer() const { return offer_; }
  // The server has answered (it opened its own descriptor, or refused): ours can go.
  void close_descriptor();
  // The ring after the header page (offsets from the segment's start).
  RingSpace& ring() { return *ring_; }
  uint8_t* at(uint64_t offset) { return base_ + offset; }

 private:
  SharedSegment() = default;
  SharedMemoryOffer offer_;
  int fd_ = -1;
  uint8_t* base_ = nullptr;
  std::optional<RingSpace> ring_;
};

// The server's read-only mapping of a client's segment. Shared by the messages that
// point into it, so it stays mapped until the last of them was executed.
class SharedMapping {
 public:
  // Opens and checks the offered segment; `peer_pid` is the peer's pid from the socket
  // (SO_PEERCRED on ipc) or 0 where the socket cannot tell (tcp to 127.0.0.1).
  static Result<std::shared_ptr<SharedMapping>> open(const SharedMemoryOffer& offer, uint32_t peer_pid);
  ~SharedMapping();
  SharedMapping(const SharedMapping&) = delete;
  SharedMapping& operator=(const SharedMapping&) = delete;
  // The bytes a reference part names, checked against the mapping.
  Result<std::span<const uint8_t>> resolve(std::span<const uint8_t> reference) const;
  uint64_t size() const { return size_; }

 private:
  SharedMapping() = default;
  const uint8_t* base_ = nullptr;
  uint64_t size_ = 0;
};

// Whether a peer's address (ZeroMQ's Peer-Address: "127.0.0.1", "::1") is this host's loopback.
bool is_loopback_host(const std::string& host);
// Whether a client address names a server on this host that the client can tell from the
// address alone: ipc://, or tcp:// to a loopback address or "localhost". Only those are
// offered shared memory (a tcp address of this host's own interface takes the socket).
bool is_same_host_address(const std::string& address);

}  // namespace gls::net
