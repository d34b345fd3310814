// Host services handed to every SPU (GlsHost): logging and option access live here;
// interception lives in intercept.cpp.
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "glstream/chain.h"
#include "loader_internal.h"

namespace gls {
namespace {

GlsLogLevel threshold() {
  static const GlsLogLevel level = [] {
    const char* v = std::getenv("GLSTREAM_LOG");
    if (!v) return GLS_LOG_INFO;
    std::string s(v);
    if (s == "debug") return GLS_LOG_DEBUG;
    if (s == "warning") return GLS_LOG_WARNING;
    if (s == "error") return GLS_LOG_ERROR;
    return GLS_LOG_INFO;
  }();
  return level;
}

void host_log(GlsLogLevel level, const char* spu_name, const char* message) {
  if (level < threshold()) return;
  static std::mutex mutex;
  static const char* const names[] = {"debug", "info", "warning", "error"};
  std::lock_guard lock(mutex);
  std::fprintf(stderr, "glstream %s [%s]: %s\n", names[level], spu_name ? spu_name : "host", message);
}

const GlsHost host = {
    GLS_SPU_ABI_VERSION,
    host_log,
    options_bool,
    options_int,
    options_float,
    options_string,
    options_ints,
    options_floats,
    intercept_slots,
    forward_call,
    GLSTREAM_DATA_DIR,
};

}  // namespace

const GlsHost* host_services() { return &host; }

void log_message(GlsLogLevel level, const std::string& message) { host_log(level, nullptr, message.c_str()); }

}  // namespace gls
