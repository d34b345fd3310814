// print: one line per call, with enums and bitfields decoded, to a file or stderr.
// Built on the host's generic interception (a libffi closure per slot), so it covers every
// command in the API model without per-function code.
#include <fmt/format.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <pthread.h>
#include <set>
#include <string>
#include <vector>

#include "format_call.h"
#include "glstream/gl_api_info.h"
#include "glstream/spu.h"

namespace {

struct State {
  const GlsHost* host = nullptr;
  GlsDispatch forward;  // the slots as they were before interception: where calls go on
  std::FILE* out = stderr;
  bool owns_file = false;
  bool flush_every_call = false;
  bool thread_ids = false;
  int max_array_elements = 16;
  std::mutex mutex;
  uint64_t calls = 0;
} state;

std::vector<std::string> split_names(const char* list) {
  std::vector<std::string> names;
  std::string item;
  for (const char* c = list;; ++c) {
    if (*c == ',' || *c == ' ' || *c == '\0') {
      if (!item.empty()) names.push_back(item);
      item.clear();
      if (!*c) break;
    } else {
      item += *c;
    }
  }
  return names;
}

void print_call(void*, const GlsCall* call) {
  std::string line = gls::print::format_call(*call, state.max_array_elements);
  state.host->forward(&state.forward, call);
  gls::print::append_result(line, *call);
  bool frame_end = call->function == GLS_FN_glsSwapBuffers;
  std::lock_guard lock(state.mutex);
  ++state.calls;
  if (state.thread_ids) std::fprintf(state.out, "[%lx] ", static_cast<unsigned long>(pthread_self()));
  std::fputs(line.c_str(), state.out);
  std::fputc('\n', state.out);
  if (state.flush_every_call || frame_end) std::fflush(state.out);
}

int create(const GlsSpuCreateArgs* args, char* error, size_t error_size) {
  state.host = args->host;
  const GlsOptions* o = args->options;
  state.flush_every_call = args->host->option_bool(o, "flush_every_call");
  state.thread_ids = args->host->option_bool(o, "thread_ids");
  state.max_array_elements = static_cast<int>(args->host->option_int(o, "max_array_elements"));
  const char* file = args->host->option_string(o, "file");
  if (*file) {
    state.out = std::fopen(file, "w");
    if (!state.out) {
      std::snprintf(error, error_size, "option 'file': cannot open '%s' for writing: %s", file, std::strerror(errno));
      return 1;
    }
    state.owns_file = true;
  }

  std::vector<std::string> names = split_names(args->host->option_string(o, "only"));
  std::set<std::string> skip;
  for (auto& n : split_names(args->host->option_string(o, "skip"))) {
    if (gls_function_lookup(n.c_str()) < 0) {
      std::snprintf(error, error_size, "option 'skip': '%s' is not a command of the GL registry", n.c_str());
      return 1;
    }
    skip.insert(n);
  }
  if (names.empty())
    for (int i = 0; i < GLS_FUNCTION_COUNT; ++i) names.emplace_back(gls_function_table[i].name);
  std::vector<const char*> wanted;
  for (const auto& n : names) {
    if (gls_function_lookup(n.c_str()) < 0) {
      std::snprintf(error, error_size, "option 'only': '%s' is not a command of the GL registry", n.c_str());
      return 1;
    }
    if (!skip.count(n)) wanted.push_back(n.c_str());
  }
  wanted.push_back(nullptr);
  if (args->host->intercept(args->self, wanted.data(), print_call, nullptr, &state.forward) < 0) {
    std::snprintf(error, error_size, "could not intercept the requested functions (see the log above)");
    return 1;
  }
  return 0;
}

void destroy() {
  std::lock_guard lock(state.mutex);
  std::fflush(state.out);
  if (state.owns_file) std::fclose(state.out);
  state.out = stderr;
  state.owns_file = false;
  state.host->log(GLS_LOG_INFO, "print", fmt::format("{} calls printed", state.calls).c_str());
}

const GlsOptionDecl options[] = {
    {.name = "file", .type = GLS_OPTION_STRING, .default_value = "\"\"",
     .help = "write to this file instead of stderr"},
    {.name = "only", .type = GLS_OPTION_STRING, .default_value = "\"\"",
     .help = "comma-separated commands to print (default: every command)"},
    {.name = "skip", .type = GLS_OPTION_STRING, .default_value = "\"\"",
     .help = "comma-separated commands not to print"},
    {.name = "max_array_elements", .type = GLS_OPTION_INT, .default_value = "16",
     .help = "elements shown of a constant-length array argument", .min_value = 0, .max_value = 1 << 20},
    {.name = "flush_every_call", .type = GLS_OPTION_BOOL, .default_value = "false",
     .help = "flush after every line (default: at each SwapBuffers and at exit)"},
    {.name = "thread_ids", .type = GLS_OPTION_BOOL, .default_value = "false",
     .help = "prefix each line with the calling thread's id"},
};

const GlsSpuDescriptor descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .api_hash = GLS_API_HASH,
    .name = "print",
    .super_name = "passthrough",
    .summary = "prints every call, with decoded enums and values, then passes it on",
    .options = options,
    .option_count = sizeof options / sizeof options[0],
    .create = create,
    .destroy = destroy,
    .flags = 0,
};

}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &descriptor; }
