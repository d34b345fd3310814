// Blocks for blob parts, reused across messages (docs/performance.md §Network end to end).
//
// A blob is copied once into its own block, which ZeroMQ's I/O thread frees once the
// part has been written to the socket. A fresh multi-MiB block per call costs a page
// fault per 4 KiB (glibc returns freed top-of-heap memory to the kernel and maps it
// again): up to half of the app's time in bulk uploads through send went to those
// faults. Blocks given back here are handed out again instead, already mapped.
//
// Blocks come in size classes (at most 1/8 over the request) and are matched by class;
// at most max_idle_bytes() of idle blocks are kept per process (the oldest go first).
// Thread-safe: blocks are taken by application threads and given back by ZeroMQ's I/O
// thread.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

namespace gls::wire::part_pool {

// The default bound on idle blocks. A transport that lets more bytes wait unsent (send's
// max_bytes_in_flight) sets its own: blocks come back in bursts of up to that many bytes,
// and a smaller pool would free, and later fault in again, the rest of each burst.
constexpr size_t kDefaultMaxIdleBytes = size_t{32} << 20;
void set_max_idle_bytes(size_t bytes);
size_t max_idle_bytes();

// The capacity of the block take(bytes) returns: `bytes` rounded up to its size class.
size_t block_bytes(size_t bytes);
// An 8-aligned block of block_bytes(bytes) bytes, uninitialised: a given-back one of
// that class if there is one, else a new one.
std::unique_ptr<uint64_t[]> take(size_t bytes);
// Keeps a block from take() (capacity `block`) for reuse, or frees it when the pool is full.
void give_back(std::unique_ptr<uint64_t[]> words, size_t block);

}  // namespace gls::wire::part_pool
