// The server's own copies of the blobs a client leaves in shared memory
// (docs/network.md §2a, "References").
//
// The client may write its segment at any time, and the decoder checks contents GL then
// reads again (a string's NUL, client index ranges): so the server copies every
// referenced blob out before the decoder sees it. Copies into fresh heap memory fault
// every page in the first time (the first max_bytes_in_flight of a run, on the server's
// main thread: 3-4x slower buffer uploads in bench/net_send_bench.sh). A SharedCopies is
// memory for those copies, reserved and faulted in once per connection, as large as the
// client's ring: an honest client never has more bytes in flight than its ring holds, and
// it allocates and releases in the same order as the server, so its copies always fit. A
// client that ignores that gets heap copies, as before (correct, only slower).
#pragma once
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>

#include <zmq.hpp>

#include "glstream/net/shared_memory.h"
#include "glstream/result.h"

namespace gls::net {

class SharedCopies : public std::enable_shared_from_this<SharedCopies> {
 public:
  // `bytes` of memory for copies, mapped and faulted in now (MAP_POPULATE).
  static Result<std::shared_ptr<SharedCopies>> create(uint64_t bytes);
  ~SharedCopies();
  SharedCopies(const SharedCopies&) = delete;
  SharedCopies& operator=(const SharedCopies&) = delete;

  // A message of the server's own with the bytes of `blob`: in the reserved memory while
  // it has room (the space comes back when the message is destroyed, on any thread; the
  // memory stays mapped until the last such message is gone), else on the heap.
  zmq::message_t copy(std::span<const uint8_t> blob);

  struct Stats {
    uint64_t reserved = 0;  // copies into the reserved memory
    uint64_t heap = 0;      // copies that found no room there
  };
  Stats stats() const;

 private:
  explicit SharedCopies(uint64_t bytes) : ring_(0, bytes) {}
  static void release(void* data, void* hint);
  mutable std::mutex mutex_;  // messages are destroyed on whichever thread holds them
  uint8_t* base_ = nullptr;
  uint64_t size_ = 0;
  RingSpace ring_;
  Stats stats_;
};

}  // namespace gls::net
