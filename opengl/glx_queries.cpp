// GLX version, extension and client/server strings, and the small synchronisation calls.
#include <atomic>
#include <cstdio>

#include "glx_state.h"

namespace {
// What we implement, and only that.
constexpr const char* kExtensions =
    "GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address "
    "GLX_ARB_multisample GLX_EXT_swap_control GLX_EXT_visual_info GLX_MESA_swap_control "
    "GLX_SGI_swap_control";
constexpr const char* kVendor = "glstream";
constexpr const char* kVersion = "1.4";

const char* glx_string(int name) {
  switch (name) {
    case GLX_VENDOR: return kVendor;
    case GLX_VERSION: return kVersion;
    case GLX_EXTENSIONS: return kExtensions;
    default: return nullptr;
  }
}
}  // namespace

GLS_EXPORT Bool glXQueryExtension(Display* dpy, int* error_base, int* event_base) {
  // Our GLX needs no server support; report the server's bases when it has GLX so
  // apps decoding GLX errors and events see real numbers.
  int major_opcode = 0, first_event = 0, first_error = 0;
  if (!XQueryExtension(dpy, "GLX", &major_opcode, &first_event, &first_error)) first_event = first_error = 0;
  if (error_base) *error_base = first_error;
  if (event_base) *event_base = first_event;
  return True;
}

GLS_EXPORT Bool glXQueryVersion(Display* dpy, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return True;
}

GLS_EXPORT const char* glXQueryExtensionsString(Display* dpy, int screen) { return kExtensions; }
GLS_EXPORT const char* glXGetClientString(Display* dpy, int name) { return glx_string(name); }
GLS_EXPORT const char* glXQueryServerString(Display* dpy, int screen, int name) { return glx_string(name); }

GLS_EXPORT void glXWaitGL(void) {
  if (gls::interposer::current().context) gls_head->glFinish();
}

GLS_EXPORT void glXWaitX(void) {
  // Called by the app on its own thread, so its Display is ours to use here.
  if (Display* dpy = gls::interposer::current().display) XSync(dpy, False);
}

GLS_EXPORT void glXUseXFont(Font font, int first, int count, int list_base) {
  static std::atomic<bool> reported{false};
  if (!reported.exchange(true))
    std::fprintf(stderr, "glstream: glXUseXFont is not supported by glstream's GLX; no display lists made\n");
}
