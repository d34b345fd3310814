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
// A stream that goes away (docs/network.md §7 "Clients that die"):
// - leaves every barrier it took part in, which then needs one stream fewer;
// - if it vanished without a goodbye (killed, crashed, dropped), it is deducted from the
//   barriers it never reached too: existing ones need one stream fewer, and one created
//   later with an explicit count starts one lower per such stream (its
//   glBarrierCreateCR may never have reached the server: the send SPU flushes at
//   glBarrierExecCR);
// - gives back the semaphore units it holds (each P it did not balance with a V is
//   posted for it).
// And when every remaining stream is blocked after such a departure (a semaphore only the
// dead stream would have posted), break_deadlock() lets them all continue: the picture
// may then differ, but no client waits forever.
//
// The server keeps one SyncObjects per job (net/job_id.h): names are the job's own, and
// only the job's streams are counted, deducted and released here.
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
  // The stream is gone (`abnormal`: without a goodbye): released streams may continue.
  std::vector<StreamId> remove_stream(StreamId s, bool abnormal);
  // A stream the server expected (a rank of a parallel job) has not come within the rank
  // wait: it counts as one that vanished before it took part anywhere.
  std::vector<StreamId> stream_never_connected();
  // ... and then came after all (a late rank): the barriers that were lowered for it, and
  // those created since with one stream fewer for it, count it again, so it takes part
  // from its next glBarrierExecCR on. A barrier round released without it stays released.
  void late_stream_connected();
  // Every live stream is blocked and one went away abnormally before: empties every
  // barrier and semaphore queue; returns the streams released (with what they waited on).
  struct Release {
    StreamId stream;
    std::string waited_on;
  };
  std::vector<Release> break_deadlock();

 private:
  struct Barrier {
    uint32_t count = 0;
    std::vector<StreamId> waiting;
    std::set<StreamId> participants;
    uint32_t lowered_for_absent = 0;  // of `count`'s deductions, those for streams never connected
  };
  struct Semaphore {
    uint64_t value = 0;
    std::deque<StreamId> waiting;
    std::map<StreamId, uint64_t> held;  // P's not yet balanced by a V of the same stream
  };
  // Posts one unit: wakes the first waiting stream (which then holds it), else increments.
  static void post(Semaphore& sem, std::vector<StreamId>& released);
  static std::vector<StreamId> release_if_complete(Barrier& b);
  // One stream fewer for `b` (absent: for a stream that never connected).
  static void lower(Barrier& b, bool absent);
  std::map<uint32_t, Barrier> barriers_;
  std::map<uint32_t, Semaphore> semaphores_;
  uint32_t vanished_ = 0;  // streams gone without a goodbye (deducted from later barriers)
  uint32_t absent_ = 0;    // expected streams never connected (deducted likewise, until they come)
};

}  // namespace gls::server
