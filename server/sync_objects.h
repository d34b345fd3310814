// The parallel API's barriers and semaphores (glBarrier*CR, glSemaphore*CR), executed by
// the server's serializer with Chromium's semantics: they order the streams of several
// clients on the server; the applications never wait for them.
//
//   glBarrierCreateCR(name, count)  a barrier for `count` streams (0: every stream
//                                   connected now); creating an existing one keeps it
//   glBarrierExecCR(name)           the stream waits until `count` streams arrived
//   glSemaphoreCreateCR(name, n)    a counting semaphore with value n (kept if it exists)
//   glSemaphorePCR(name)            value > 0: decrement; else the stream waits
//   glSemaphoreVCR(name)            wake the first waiting stream, else increment
//   gl*DestroyCR(name)              remove; streams still waiting on it continue
//
// A stream that goes away (client killed or dropped) leaves every barrier it took part
// in, which then needs one stream fewer: the others are served to the end. One that never
// reached a barrier cannot be told from a late one, so it is still waited for.
#pragma once
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace gls::server {

using StreamId = uint64_t;

class SyncObjects {
 public:
  // Each returns the streams that may continue now (besides the caller); `blocked` tells
  // whether the calling stream must wait. Unknown names are reported in `problem`.
  struct Outcome {
    bool blocked = false;
    std::vector<StreamId> released;
    std::string problem;
  };
  Outcome barrier_create(StreamId s, uint32_t name, uint32_t count, size_t streams_connected);
  Outcome barrier_exec(StreamId s, uint32_t name);
  Outcome barrier_destroy(StreamId s, uint32_t name);
  Outcome semaphore_create(StreamId s, uint32_t name, uint32_t count);
  Outcome semaphore_p(StreamId s, uint32_t name);
  Outcome semaphore_v(StreamId s, uint32_t name);
  Outcome semaphore_destroy(StreamId s, uint32_t name);
  // The stream is gone: released streams may continue.
  std::vector<StreamId> remove_stream(StreamId s);

 private:
  struct Barrier {
    uint32_t count = 0;
    std::vector<StreamId> waiting;
    std::set<StreamId> participants;
  };
  struct Semaphore {
    uint64_t value = 0;
    std::deque<StreamId> waiting;
  };
  static std::vector<StreamId> release_if_complete(Barrier& b);
  std::map<uint32_t, Barrier> barriers_;
  std::map<uint32_t, Semaphore> semaphores_;
};

}  // namespace gls::server
