// The interposer's own X connection per display, for watching the app's windows (size
// changes). It is XCB, not Xlib: errors come back as values (a window the app already
// destroyed), never through the process-wide Xlib error handler the app may have set,
// and it is safe to use from any app thread. The app's Display is never used from
// anywhere but the app's own call.
#pragma once
#include <xcb/xcb.h>

#include <vector>
#include <mutex>
#include <string>

namespace gls::interposer {

class XWatcher {
 public:
  // The watcher for a display name (":0"), connected on first use; nullptr if the
  // connection fails (reported once).
  static XWatcher* for_display(const std::string& name);

  // Selects StructureNotify on `window` and reads its size. false if it doesn't exist.
  bool watch(uint32_t window, int* width, int* height);
  void unwatch(uint32_t window);
  // One round trip; false if the window is gone.
  bool geometry(uint32_t window, int* width, int* height);
  struct WindowEvent {
    uint32_t window;
    int width, height;  // -1, -1: the window was destroyed
  };
  // The events that have arrived, without blocking (size changes and destructions).
  std::vector<WindowEvent> poll();
  // A fresh XID from this connection's range: unique on the server, for pbuffers.
  uint32_t new_xid();

 private:
  explicit XWatcher(xcb_connection_t* c) : connection_(c) {}
  xcb_connection_t* connection_;
  std::mutex mutex_;
};

}  // namespace gls::interposer
