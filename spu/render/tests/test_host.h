// A minimal SPU host for testing the render SPU without the loader or the interposer:
// options as a name -> value map, logging to a vector, and the SPU opened with dlopen.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "glstream/spu.h"

struct GlsOptions {
  std::map<std::string, std::string> strings;
  std::map<std::string, int64_t> ints;
  std::vector<int64_t> geometry{0, 0, 0, 0};
};

namespace render_test {

struct LoadedSpu {
  void* handle = nullptr;
  const GlsSpuDescriptor* descriptor = nullptr;
  GlsDispatch table{};
  std::string error;
};

const GlsHost* test_host();
std::vector<std::string>& log_lines();
// Options with the SPU's declared defaults.
GlsOptions default_options();
// dlopen()s the SPU and runs create(); error says why on failure.
bool create_spu(const GlsOptions& options, LoadedSpu& spu);

// Starts a private Xvfb (-displayfd); returns ":N" or "" with a reason.
std::string start_xvfb(int& pid, std::string& error);
void stop_xvfb(int pid);

struct Png {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};
bool read_png(const std::string& path, Png& out);

}  // namespace render_test
