#include "client_ids.h"

namespace gls::server {

std::optional<uint32_t> ClientIds::add_context(uint64_t process, uint32_t id) {
  auto& p = processes_[process];
  if (id == 0 || p.contexts.count(id)) return std::nullopt;
  return p.contexts[id] = next_context_++;
}

std::optional<uint32_t> ClientIds::context(uint64_t process, uint32_t id) const {
  if (id == 0) return 0u;
  auto p = processes_.find(process);
  if (p == processes_.end()) return std::nullopt;
  auto c = p->second.contexts.find(id);
  if (c == p->second.contexts.end()) return std::nullopt;
  return c->second;
}

void ClientIds::remove_context(uint64_t process, uint32_t id) {
  auto p = processes_.find(process);
  if (p != processes_.end()) p->second.contexts.erase(id);
}

std::optional<ClientIds::WindowAdded> ClientIds::add_window(uint64_t process, uint32_t id, uint64_t job) {
  auto& p = processes_[process];
  if (id == 0 || p.windows.count(id)) return std::nullopt;
  p.job = job;
  if (shared_window_) {
    SharedWindow& shared = shared_windows_[job];
    bool create = shared.users++ == 0;
    if (create) shared.server_id = next_window_++;
    p.windows[id] = shared.server_id;
    return WindowAdded{shared.server_id, create};
  }
  uint32_t server_id = next_window_++;
  p.windows[id] = server_id;
  return WindowAdded{server_id, true};
}

std::optional<uint32_t> ClientIds::window(uint64_t process, uint32_t id) const {
  if (id == 0) return 0u;
  auto p = processes_.find(process);
  if (p == processes_.end()) return std::nullopt;
  auto w = p->second.windows.find(id);
  if (w == p->second.windows.end()) return std::nullopt;
  return w->second;
}

std::optional<std::pair<uint32_t, bool>> ClientIds::remove_window(uint64_t process, uint32_t id) {
  auto p = processes_.find(process);
  if (p == processes_.end()) return std::nullopt;
  auto w = p->second.windows.find(id);
  if (w == p->second.windows.end()) return std::nullopt;
  uint32_t server_id = w->second;
  p->second.windows.erase(w);
  if (shared_window_) {
    auto shared = shared_windows_.find(p->second.job);
    bool last = shared != shared_windows_.end() && --shared->second.users == 0;
    if (last) shared_windows_.erase(shared);
    return std::make_pair(server_id, last);
  }
  return std::make_pair(server_id, true);
}

std::vector<uint32_t> ClientIds::contexts_of(uint64_t process) const {
  std::vector<uint32_t> out;
  if (auto p = processes_.find(process); p != processes_.end())
    for (auto [client, server] : p->second.contexts) out.push_back(server);
  return out;
}

std::vector<uint32_t> ClientIds::client_windows_of(uint64_t process) const {
  std::vector<uint32_t> out;
  if (auto p = processes_.find(process); p != processes_.end())
    for (auto [client, server] : p->second.windows) out.push_back(client);
  return out;
}

void ClientIds::forget_process(uint64_t process) { processes_.erase(process); }

}  // namespace gls::server
