#include "x_connection.h"

#include <cstdio>
#include <cstdlib>
#include <map>

namespace gls::interposer {

XWatcher* XWatcher::for_display(const std::string& name) {
  static std::mutex mutex;
  static auto& watchers = *new std::map<std::string, XWatcher*>;  // never destroyed
  std::lock_guard lock(mutex);
  if (auto it = watchers.find(name); it != watchers.end()) return it->second;
  xcb_connection_t* c = xcb_connect(name.empty() ? nullptr : name.c_str(), nullptr);
  XWatcher* watcher = nullptr;
  if (xcb_connection_has_error(c)) {
    std::fprintf(stderr, "glstream: cannot open display '%s' to follow window sizes; sizes stay as created\n",
                 name.c_str());
    xcb_disconnect(c);
  } else {
    watcher = new XWatcher(c);
  }
  watchers[name] = watcher;
  return watcher;
}

bool XWatcher::geometry(uint32_t window, int* width, int* height) {
  std::lock_guard lock(mutex_);
  xcb_generic_error_t* error = nullptr;
  auto* reply = xcb_get_geometry_reply(connection_, xcb_get_geometry(connection_, window), &error);
  free(error);
  if (!reply) return false;
  *width = reply->width;
  *height = reply->height;
  free(reply);
  return true;
}

bool XWatcher::watch(uint32_t window, int* width, int* height) {
  {
    std::lock_guard lock(mutex_);
    uint32_t mask = XCB_EVENT_MASK_STRUCTURE_NOTIFY;
    auto cookie = xcb_change_window_attributes_checked(connection_, window, XCB_CW_EVENT_MASK, &mask);
    if (xcb_generic_error_t* error = xcb_request_check(connection_, cookie)) {
      free(error);
      return false;
    }
  }
  // After selecting: a resize from now on either shows in this reply or as an event.
  return geometry(window, width, height);
}

void XWatcher::unwatch(uint32_t window) {
  std::lock_guard lock(mutex_);
  uint32_t mask = 0;
  // Unchecked: the window may be gone already, and the error is then just dropped.
  xcb_change_window_attributes(connection_, window, XCB_CW_EVENT_MASK, &mask);
  xcb_flush(connection_);
}

uint32_t XWatcher::new_xid() {
  std::lock_guard lock(mutex_);
  return xcb_generate_id(connection_);
}

std::vector<XWatcher::WindowEvent> XWatcher::poll() {
  std::vector<WindowEvent> events;
  std::lock_guard lock(mutex_);
  while (xcb_generic_event_t* event = xcb_poll_for_event(connection_)) {
    switch (event->response_type & 0x7f) {
      case XCB_CONFIGURE_NOTIFY: {
        auto* e = reinterpret_cast<xcb_configure_notify_event_t*>(event);
        if (e->window == e->event) events.push_back({e->window, e->width, e->height});
        break;
      }
      case XCB_DESTROY_NOTIFY: {
        auto* e = reinterpret_cast<xcb_destroy_notify_event_t*>(event);
        if (e->window == e->event) events.push_back({e->window, -1, -1});
        break;
      }
      default:
        break;  // errors of unchecked requests and other events: nothing to do
    }
    free(event);
  }
  return events;
}

}  // namespace gls::interposer
