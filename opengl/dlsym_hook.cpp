// The dlsym hook, for apps that dlopen libGL and look functions up by handle (glmark2):
// such lookups search only libGL and its dependencies, so LD_PRELOAD alone never sees
// them (platform-facts §1, pitfall 1).
//
// A lookup is rewritten to our export only when
//   - the handle is libGL.so*, libGLX.so* or libOpenGL.so* (any version suffix), and
//   - the caller is neither a system GL library (glvnd and Mesa resolve their own
//     internals this way) nor one of glstream's (the render SPU opens the real GL).
// Everything else goes to the real dlsym by a tail jump, so glibc still sees the
// original caller's return address: dlsym(RTLD_NEXT, ...) keeps meaning "next after the
// caller" (checked by opengl_probe). The hook has no side effects: libGLdispatch's
// constructor calls dlsym before anything is initialised (pitfall 3), so it must not
// allocate, dlopen or build anything.
#include <dlfcn.h>
#include <fnmatch.h>
#include <link.h>
#include <limits.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "interposer.h"

namespace {

using DlsymFn = void* (*)(void*, const char*);

DlsymFn real_dlsym_fn = nullptr;
char own_dir[PATH_MAX];  // realpath of the folder holding libglstream_opengl.so, with '/'
size_t own_dir_length = 0;
pthread_once_t init_once = PTHREAD_ONCE_INIT;

void init() {
  // dlsym@GLIBC_2.34 is the current one; 2.2.5 for older glibcs.
  void* f = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.34");
  if (!f) f = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.2.5");
  real_dlsym_fn = reinterpret_cast<DlsymFn>(f);
}

// Found on the first GL-handle lookup, not in init(): sanitizer runtimes call dlsym while
// their own interceptors (realpath among them) are not usable yet.
pthread_once_t own_dir_once = PTHREAD_ONCE_INIT;
void find_own_dir() {
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&init), &info) && info.dli_fname &&
      realpath(info.dli_fname, own_dir)) {
    if (char* slash = strrchr(own_dir, '/')) slash[1] = '\0';
    own_dir_length = strlen(own_dir);
  }
}

const char* base_name(const char* path) {
  const char* slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

bool is_gl_handle(void* handle) {
  if (handle == RTLD_DEFAULT || handle == RTLD_NEXT) return false;
  struct link_map* map = nullptr;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || !map || !map->l_name) return false;
  // Any version suffix: glmark2 tries the development name libGL.so first.
  const char* name = base_name(map->l_name);
  return fnmatch("libGL.so*", name, 0) == 0 || fnmatch("libGLX.so*", name, 0) == 0 ||
         fnmatch("libOpenGL.so*", name, 0) == 0;
}

bool is_system_gl_library(const char* path) {
  static const char* const patterns[] = {"libGL*",      "libGLX*",  "libGLdispatch*", "libEGL*",
                                         "libOpenGL*",  "libglapi*", "*_dri.so",      "libOSMesa*"};
  const char* name = base_name(path);
  for (const char* pattern : patterns)
    if (fnmatch(pattern, name, 0) == 0) return true;
  return false;
}

bool is_glstream_library(const char* path) {
  pthread_once(&own_dir_once, find_own_dir);
  if (own_dir_length == 0) return false;
  char resolved[PATH_MAX];
  if (!realpath(path, resolved)) return false;
  return strncmp(resolved, own_dir, own_dir_length) == 0;
}

bool caller_wants_ours(void* return_address) {
  Dl_info info;
  if (!dladdr(return_address, &info) || !info.dli_fname) return true;  // e.g. JIT code: an app
  return !is_system_gl_library(info.dli_fname) && !is_glstream_library(info.dli_fname);
}

}  // namespace

// glibc declares dlsym's name nonnull; apps still pass NULL now and then.
#pragma GCC diagnostic ignored "-Wnonnull-compare"
GLS_EXPORT void* dlsym(void* handle, const char* name) {
  pthread_once(&init_once, init);
  if (name && is_gl_handle(handle) && caller_wants_ours(__builtin_return_address(0)))
    if (void* ours = gls::interposer::find_export(name)) return ours;
  return real_dlsym_fn(handle, name);  // a sibling call: jmp, not call
}
