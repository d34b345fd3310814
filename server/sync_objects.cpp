#include "sync_objects.h"

#include <algorithm>

#include <fmt/format.h>

namespace gls::server {

std::vector<StreamId> SyncObjects::release_if_complete(Barrier& b) {
  if (b.waiting.empty() || b.waiting.size() < b.count) return {};
  std::vector<StreamId> out;
  out.swap(b.waiting);
  return out;
}

SyncObjects::Outcome SyncObjects::barrier_create(StreamId s, uint32_t name, uint32_t count, size_t streams_connected) {
  Outcome o;
  auto [it, created] = barriers_.try_emplace(name);
  if (created) it->second.count = count ? count : static_cast<uint32_t>(streams_connected);
  it->second.participants.insert(s);
  return o;
}

SyncObjects::Outcome SyncObjects::barrier_exec(StreamId s, uint32_t name) {
  Outcome o;
  auto it = barriers_.find(name);
  if (it == barriers_.end()) {
    o.problem = fmt::format("glBarrierExecCR({}): no such barrier (glBarrierCreateCR first); the stream continues", name);
    return o;
  }
  Barrier& b = it->second;
  b.participants.insert(s);
  b.waiting.push_back(s);
  auto released = release_if_complete(b);
  if (released.empty()) {
    o.blocked = true;
    return o;
  }
  for (StreamId r : released)
    if (r != s) o.released.push_back(r);
  return o;
}

SyncObjects::Outcome SyncObjects::barrier_destroy(StreamId, uint32_t name) {
  Outcome o;
  auto it = barriers_.find(name);
  if (it == barriers_.end()) return o;
  o.released = it->second.waiting;
  barriers_.erase(it);
  return o;
}

SyncObjects::Outcome SyncObjects::semaphore_create(StreamId, uint32_t name, uint32_t count) {
  auto [it, created] = semaphores_.try_emplace(name);
  if (created) it->second.value = count;
  return {};
}

SyncObjects::Outcome SyncObjects::semaphore_p(StreamId s, uint32_t name) {
  Outcome o;
  auto it = semaphores_.find(name);
  if (it == semaphores_.end()) {
    o.problem = fmt::format("glSemaphorePCR({}): no such semaphore (glSemaphoreCreateCR first); the stream continues", name);
    return o;
  }
  if (it->second.value > 0) {
    it->second.value--;
    return o;
  }
  it->second.waiting.push_back(s);
  o.blocked = true;
  return o;
}

SyncObjects::Outcome SyncObjects::semaphore_v(StreamId, uint32_t name) {
  Outcome o;
  auto it = semaphores_.find(name);
  if (it == semaphores_.end()) {
    o.problem = fmt::format("glSemaphoreVCR({}): no such semaphore (glSemaphoreCreateCR first)", name);
    return o;
  }
  if (!it->second.waiting.empty()) {
    o.released.push_back(it->second.waiting.front());
    it->second.waiting.pop_front();
  } else {
    it->second.value++;
  }
  return o;
}

SyncObjects::Outcome SyncObjects::semaphore_destroy(StreamId, uint32_t name) {
  Outcome o;
  auto it = semaphores_.find(name);
  if (it == semaphores_.end()) return o;
  o.released.assign(it->second.waiting.begin(), it->second.waiting.end());
  semaphores_.erase(it);
  return o;
}

std::vector<StreamId> SyncObjects::remove_stream(StreamId s) {
  std::vector<StreamId> released;
  for (auto& [name, b] : barriers_) {
    if (!b.participants.erase(s)) continue;
    b.waiting.erase(std::remove(b.waiting.begin(), b.waiting.end(), s), b.waiting.end());
    if (b.count > 0) b.count--;
    for (StreamId r : release_if_complete(b)) released.push_back(r);
  }
  for (auto& [name, sem] : semaphores_) sem.waiting.erase(std::remove(sem.waiting.begin(), sem.waiting.end(), s), sem.waiting.end());
  return released;
}

}  // namespace gls::server
