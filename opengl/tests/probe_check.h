// The failure counter the probe programs share: each check prints what failed and the
// program exits non-zero if any did (return probe::finish("name") from main).
#pragma once
#include <cstdio>

namespace probe {

inline int failures = 0;

inline void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "FAIL: %s\n", what);
    ++failures;
  }
}

// Prints "NAME: ok" or "NAME: FAILED" and returns the exit code.
inline int finish(const char* name) {
  std::printf("%s: %s\n", name, failures ? "FAILED" : "ok");
  return failures ? 1 : 0;
}

}  // namespace probe
