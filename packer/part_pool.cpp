#include "glstream/wire_part_pool.h"

#include <algorithm>
#include <bit>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

namespace gls::wire::part_pool {
namespace {

struct Pool {
  std::mutex mutex;
  std::vector<std::pair<size_t, std::unique_ptr<uint64_t[]>>> idle;  // (block bytes, block), oldest first
  size_t idle_bytes = 0;
  size_t max_idle_bytes = kDefaultMaxIdleBytes;
};

// Never destroyed: ZeroMQ's I/O thread may give blocks back while the process exits,
// after static destructors ran.
Pool& pool() {
  static Pool* p = new Pool;
  return *p;
}

}  // namespace

void set_max_idle_bytes(size_t bytes) {
  Pool& p = pool();
  std::lock_guard lock(p.mutex);
  p.max_idle_bytes = bytes;
}

size_t max_idle_bytes() {
  Pool& p = pool();
  std::lock_guard lock(p.mutex);
  return p.max_idle_bytes;
}

size_t block_bytes(size_t bytes) {
  // Eight classes per power of two, in whole pages: at most 1/8 over the request.
  const size_t step = std::max<size_t>(4096, std::bit_floor(std::max<size_t>(bytes, 1)) / 8);
  return (bytes + step - 1) / step * step;
}

std::unique_ptr<uint64_t[]> take(size_t bytes) {
  // As new[] of that size would: the rounding below must not wrap around.
  if (bytes > (size_t{1} << 56)) throw std::bad_alloc();
  const size_t block = block_bytes(bytes);
  {
    Pool& p = pool();
    std::lock_guard lock(p.mutex);
    // The newest block of the class: the likeliest to be in the cache still.
    for (size_t i = p.idle.size(); i-- > 0;) {
      if (p.idle[i].first != block) continue;
      auto words = std::move(p.idle[i].second);
      p.idle.erase(p.idle.begin() + static_cast<std::ptrdiff_t>(i));
      p.idle_bytes -= block;
      return words;
    }
  }
  return std::unique_ptr<uint64_t[]>(new uint64_t[block / 8]);
}

void give_back(std::unique_ptr<uint64_t[]> words, size_t block) {
  if (!words || block == 0) return;  // freed here
  std::vector<std::unique_ptr<uint64_t[]>> evicted;  // freed after the lock is released
  Pool& p = pool();
  std::lock_guard lock(p.mutex);
  if (block > p.max_idle_bytes) {
    evicted.push_back(std::move(words));
    return;
  }
  while (p.idle_bytes + block > p.max_idle_bytes && !p.idle.empty()) {
    // The oldest block makes room: a class no longer asked for does not stay forever.
    p.idle_bytes -= p.idle.front().first;
    evicted.push_back(std::move(p.idle.front().second));
    p.idle.erase(p.idle.begin());
  }
  p.idle.emplace_back(block, std::move(words));
  p.idle_bytes += block;
}

}  // namespace gls::wire::part_pool
