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
  if (created && count) {
    uint32_t gone = vanished_ + absent_;
    it->second.count = count > gone ? count - gone : 1;
    it->second.lowered_for_absent = std::min(absent_, count - it->second.count);
  } else if (created) {
    it->second.count = static_cast<uint32_t>(streams_connected);
  }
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
    it->second.held[s]++;
    return o;
  }
  it->second.waiting.push_back(s);
  o.blocked = true;
  return o;
}

void SyncObjects::post(Semaphore& sem, std::vector<StreamId>& released) {
  if (!sem.waiting.empty()) {
    StreamId r = sem.waiting.front();
    sem.waiting.pop_front();
    sem.held[r]++;
    released.push_back(r);
  } else {
    sem.value++;
  }
}

SyncObjects::Outcome SyncObjects::semaphore_v(StreamId s, uint32_t name) {
  Outcome o;
  auto it = semaphores_.find(name);
  if (it == semaphores_.end()) {
    o.problem = fmt::format("glSemaphoreVCR({}): no such semaphore (glSemaphoreCreateCR first)", name);
    return o;
  }
  if (auto h = it->second.held.find(s); h != it->second.held.end() && --h->second == 0) it->second.held.erase(h);
  post(it->second, o.released);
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

void SyncObjects::lower(Barrier& b, bool absent) {
  if (b.count == 0) return;
  b.count--;
  if (absent) b.lowered_for_absent++;
}

std::vector<StreamId> SyncObjects::stream_never_connected() {
  std::vector<StreamId> released;
  absent_++;
  for (auto& [name, b] : barriers_) {
    lower(b, true);
    for (StreamId r : release_if_complete(b)) released.push_back(r);
  }
  return released;
}

void SyncObjects::late_stream_connected() {
  if (absent_ == 0) return;
  absent_--;
  for (auto& [name, b] : barriers_) {
    if (b.lowered_for_absent == 0) continue;
    b.lowered_for_absent--;
    b.count++;
  }
}

std::vector<StreamId> SyncObjects::remove_stream(StreamId s, bool abnormal) {
  std::vector<StreamId> released;
  if (abnormal) vanished_++;
  for (auto& [name, b] : barriers_) {
    bool took_part = b.participants.erase(s) > 0;
    if (!took_part && !abnormal) continue;
    b.waiting.erase(std::remove(b.waiting.begin(), b.waiting.end(), s), b.waiting.end());
    lower(b, false);
    for (StreamId r : release_if_complete(b)) released.push_back(r);
  }
  for (auto& [name, sem] : semaphores_) {
    sem.waiting.erase(std::remove(sem.waiting.begin(), sem.waiting.end(), s), sem.waiting.end());
    auto h = sem.held.find(s);
    if (h == sem.held.end()) continue;
    uint64_t units = h->second;
    sem.held.erase(h);
    for (uint64_t k = 0; k < units; ++k) post(sem, released);
  }
  return released;
}

std::vector<SyncObjects::Release> SyncObjects::break_deadlock() {
  std::vector<Release> out;
  if (vanished_ == 0 && absent_ == 0) return out;
  for (auto& [name, b] : barriers_) {
    for (StreamId r : b.waiting) out.push_back({r, fmt::format("glBarrierExecCR({})", name)});
    b.waiting.clear();
  }
  for (auto& [name, sem] : semaphores_) {
    for (StreamId r : sem.waiting) out.push_back({r, fmt::format("glSemaphorePCR({})", name)});
    sem.waiting.clear();
  }
  return out;
}

}  // namespace gls::server
