// Run with the interposer preloaded and no chain-building call: checks that
// GetProcAddress and the dlsym hook hand out the interposer's entry points, that
// dlsym(RTLD_NEXT) still means "after the caller", and that unknown names get
// non-NULL stubs returning 0. Links no GL library (like glmark2).
#include <dlfcn.h>

#include <cstdio>
#include <cstring>

#include "probe_check.h"

namespace {
using probe::check;

bool in_interposer(void* p) {
  Dl_info info;
  return p && dladdr(p, &info) && info.dli_fname && std::strstr(info.dli_fname, "libglstream_opengl");
}

using Gpa = void* (*)(const unsigned char*);
using NoArgs = long (*)();
}  // namespace

int main() {
  void* clear = dlsym(RTLD_DEFAULT, "glClear");
  check(in_interposer(clear), "dlsym(RTLD_DEFAULT, glClear) is the interposer's");
  // From the main program, "next" starts after it: the preloaded interposer is next.
  // If the hook broke the caller address, glibc would search after the interposer and
  // find nothing (no libGL is loaded yet).
  check(dlsym(RTLD_NEXT, "glClear") == clear, "dlsym(RTLD_NEXT, glClear) from main finds the interposer");

  void* gl = dlopen("libGL.so.1", RTLD_NOW | RTLD_LOCAL);
  check(gl != nullptr, "dlopen(libGL.so.1)");
  check(dlsym(gl, "glClear") == clear, "dlsym(libGL handle, glClear) is rewritten to ours");
  auto gpa = reinterpret_cast<Gpa>(dlsym(gl, "glXGetProcAddressARB"));
  check(in_interposer(reinterpret_cast<void*>(gpa)), "dlsym(libGL handle, glXGetProcAddressARB) is ours");
  check(dlsym(gl, "glXGetProcAddress") == dlsym(RTLD_DEFAULT, "glXGetProcAddress"), "glXGetProcAddress via handle");
  if (!gpa) return 1;
  auto name = [](const char* s) { return reinterpret_cast<const unsigned char*>(s); };

  check(gpa(name("glClear")) == clear, "GPA(glClear) is our export");
  check(gpa(name("glVertex3f")) == dlsym(RTLD_DEFAULT, "glVertex3f"), "GPA(glVertex3f)");
  check(in_interposer(gpa(name("glDrawElementsInstancedBaseVertexBaseInstance"))), "GPA of a 4.2 function");
  check(gpa(name("glBarrierExecCR")) == dlsym(RTLD_DEFAULT, "glBarrierExecCR") &&
            in_interposer(gpa(name("glBarrierExecCR"))),
        "GPA(glBarrierExecCR) is the exported parallel API entry");
  check(gpa(name("glXSwapBuffers")) == dlsym(RTLD_DEFAULT, "glXSwapBuffers"), "GPA(glXSwapBuffers) is ours");
  check(gpa(name("glXCreateContextAttribsARB")) == dlsym(RTLD_DEFAULT, "glXCreateContextAttribsARB"),
        "GPA(glXCreateContextAttribsARB)");

  // A glx.xml command we don't implement: our reporting stub, never the real GLX.
  void* unsupported = gpa(name("glXImportContextEXT"));
  check(in_interposer(unsupported), "GPA(glXImportContextEXT) is our stub");
  check(reinterpret_cast<NoArgs>(unsupported)() == 0, "the unsupported stub returns 0");
  check(dlsym(gl, "glXImportContextEXT") == unsupported, "dlsym(libGL handle) agrees for unsupported glX");

  // Names in no registry: non-NULL (as real GLX), the same stub each time, returning 0.
  void* bogus = gpa(name("glTotallyBogusFunctionXYZ"));
  check(bogus != nullptr, "GPA(bogus) is non-NULL");
  check(gpa(name("glTotallyBogusFunctionXYZ")) == bogus, "GPA(bogus) is stable");
  check(reinterpret_cast<NoArgs>(bogus)() == 0 && reinterpret_cast<NoArgs>(bogus)() == 0, "bogus returns 0");
  check(gpa(name("glsWindowCreate")) != dlsym(RTLD_DEFAULT, "glsWindowCreate"), "protocol names stay private");
  check(dlsym(RTLD_DEFAULT, "glsWindowCreate") == nullptr, "glsWindowCreate is not exported");
  check(dlsym(gl, "glTotallyBogusFunctionXYZ") == nullptr, "dlsym of a bogus name stays NULL");

  // Before any context: the stub reports once and returns 0.
  using GetError = unsigned (*)();
  auto get_error = reinterpret_cast<GetError>(gpa(name("glGetError")));
  check(get_error() == 0 && get_error() == 0, "glGetError without a context returns 0");

  return probe::finish("proc_address_probe");
}
