// Context and window ids are allocated by each client process (the interposer's GLX), so
// two clients both say "context 1". The server gives every (process, id) its own server
// id. With a shared window (parallel clients, Chromium's mural), every client window of a
// job maps to the job's one server window, created by the first and destroyed with the
// last (two jobs on one server draw two pictures).
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace gls::server {

class ClientIds {
 public:
  explicit ClientIds(bool shared_window) : shared_window_(shared_window) {}

  // A new context id for (process, client id); nullopt if the client already uses it.
  std::optional<uint32_t> add_context(uint64_t process, uint32_t id);
  // The server id, or nullopt for an unknown id; 0 maps to 0.
  std::optional<uint32_t> context(uint64_t process, uint32_t id) const;
  void remove_context(uint64_t process, uint32_t id);

  struct WindowAdded {
    uint32_t server_id;
    bool create;  // false: the shared window exists already; do not create it again
  };
  // `job`: the server's number for the process's job (which shared window it draws in).
  std::optional<WindowAdded> add_window(uint64_t process, uint32_t id, uint64_t job);
  std::optional<uint32_t> window(uint64_t process, uint32_t id) const;
  // Returns the server id and whether the server window is to be destroyed now.
  std::optional<std::pair<uint32_t, bool>> remove_window(uint64_t process, uint32_t id);

  // What a process still holds, to clean up when it is gone: server context ids, client window ids.
  std::vector<uint32_t> contexts_of(uint64_t process) const;
  std::vector<uint32_t> client_windows_of(uint64_t process) const;  // client ids
  void forget_process(uint64_t process);

 private:
  struct Process {
    std::map<uint32_t, uint32_t> contexts, windows;
    uint64_t job = 0;
  };
  struct SharedWindow {
    uint32_t server_id = 0, users = 0;
  };
  bool shared_window_;
  std::map<uint64_t, Process> processes_;
  uint32_t next_context_ = 1, next_window_ = 1;
  std::map<uint64_t, SharedWindow> shared_windows_;  // by job
};

}  // namespace gls::server
