// A private X server for runs without $DISPLAY: started with -displayfd (Xvfb picks a
// free display and writes its number once it accepts connections, so no sleeps), in
// its own process group so a Ctrl-C on the terminal reaches the app, not the server.
#pragma once
#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>

#include "glstream/result.h"

namespace gls::launcher {

class PrivateXServer {
 public:
  // Waits at most `timeout` for Xvfb to report its display.
  static Result<std::unique_ptr<PrivateXServer>> start(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  ~PrivateXServer();  // stops the server (SIGTERM, then SIGKILL after 5 s)
  PrivateXServer(const PrivateXServer&) = delete;
  PrivateXServer& operator=(const PrivateXServer&) = delete;

  const std::string& display() const { return display_; }  // ":N"
  pid_t pid() const { return pid_; }

 private:
  PrivateXServer(pid_t pid, std::string display, std::string log_path)
      : pid_(pid), display_(std::move(display)), log_path_(std::move(log_path)) {}
  pid_t pid_;
  std::string display_;
  std::string log_path_;  // Xvfb's stderr, shown when it fails to start
};

// The launcher's rule for runs without a display: with $DISPLAY set, nullptr (use it);
// without, a private X server, announced on stderr.
Result<std::unique_ptr<PrivateXServer>> start_unless_display_set();

// Waits up to `timeout` for `pid` to exit; returns true (and fills *status) if it did.
bool wait_for_exit(pid_t pid, std::chrono::milliseconds timeout, int* status);

}  // namespace gls::launcher
