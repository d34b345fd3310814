// send: packs the stream of every application thread into the wire protocol and sends
// it to one server over its own ZeroMQ connection (README.md, docs/network.md). The last
// SPU of an app node's chain; the server runs the rest.
//
// Flushes: when a thread's pending message passes flush_bytes, at glsSwapBuffers (then at
// most max_frames_in_flight frames are unexecuted on the server), glFlush, glFinish, the
// parallel API's glBarrierExecCR/glSemaphorePCR/glSemaphoreVCR, and every query. Calls the packer cannot encode are reported once by name
// and reason and not executed: the server never sees them, and the app gets zeros.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "glstream/client_memory.h"
#include "glstream/gl_api_info.h"
#include "glstream/spu.h"
#include "glstream/wire_model.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_part_pool.h"
#include "local_state.h"
#include "send_options.h"
#include "statistics.h"
#include "stream.h"

namespace gls::send {
namespace {

const GlsHost* host = nullptr;
Settings settings;
GlsDispatch packed;     // the packer's entries, before our frame-end wrappers
GlsDispatch not_sent;   // the packer's fallback: every slot reports and does nothing
GlsDispatch unused;     // intercept() wants somewhere to put the replaced slots
std::array<std::atomic<bool>, GLS_FUNCTION_COUNT> reported{};
std::atomic<bool> statistics_requested{false};

std::mutex streams_mutex;
std::vector<std::unique_ptr<Stream>> streams;
thread_local Stream* this_thread = nullptr;

std::vector<const Stream*> all_streams() {
  std::lock_guard lock(streams_mutex);
  std::vector<const Stream*> out;
  for (const auto& s : streams) out.push_back(s.get());
  return out;
}

void print_statistics() {
  std::string text = format_statistics(all_streams(), fmt::format("{} at {}", settings.connection.server_name,
                                                                  settings.connection.address));
  if (settings.local_queries) {
    LocalStats l = local_stats();
    text += fmt::format("; {} queries answered locally, {} context(s) not tracked, {} lost tracking{}{}", l.local_answers,
                        l.untracked_contexts, l.lost_sync, l.first_lost_sync ? " (first at " : "",
                        l.first_lost_sync ? fmt::format("{})", l.first_lost_sync) : "");
  }
  std::fprintf(stderr, "glstream send: %s\n", text.c_str());
}

void report_once(GlsFunctionId fn, const std::string& why) {
  if (fn < 0 || fn >= GLS_FUNCTION_COUNT || reported[fn].exchange(true)) return;
  std::string m = fmt::format("{} is not sent to the server ({}); the call was not executed", gls_function_table[fn].name, why);
  host->log(GLS_LOG_WARNING, "send", m.c_str());
}

void not_sent_handler(void*, const GlsCall* call) {
  const char* why = gls_wire_function_info[call->function].reason;
  report_once(call->function, why && *why ? why : "the wire protocol does not carry it yet");
}

void cannot_pack(wire::PackContext&, GlsFunctionId fn) {
  report_once(fn, "its arguments: an enum the size tables lack, or a record over the size limit");
}

Stream& thread_stream();

void record_done(wire::PackContext& c) { static_cast<Stream*>(c.user)->record_packed(); }

Result<std::span<const uint8_t>> round_trip(wire::PackContext& c) { return static_cast<Stream*>(c.user)->round_trip(); }

void transport_failed(wire::PackContext&, const Error& e) { transport_lost(e.message); }

Stream& thread_stream() {
  if (this_thread) return *this_thread;
  std::lock_guard lock(streams_mutex);
  auto s = std::make_unique<Stream>(settings, static_cast<int>(streams.size()) + 1);
  s->context.fallback = &not_sent;
  s->context.writer.borrow_threshold = settings.zero_copy_bytes;
  s->context.record_done = record_done;
  s->context.unpackable = cannot_pack;
  s->context.user = s.get();
  s->context.round_trip = round_trip;
  s->context.transport_failed = transport_failed;
  s->context.transport = s.get();
  this_thread = s.get();
  streams.push_back(std::move(s));
  return *this_thread;
}

wire::PackContext& pack_context() { return thread_stream().context; }

void maybe_print_requested_statistics() {
  if (statistics_requested.exchange(false)) print_statistics();
}

void GLAPIENTRY send_SwapBuffers(GLuint window) {
  packed.glsSwapBuffers(window);
  Stream& s = thread_stream();
  s.frame_end();
  maybe_print_requested_statistics();
  if (settings.exit_after_frames && s.stats().frames >= settings.exit_after_frames) {
    // As render's option of the same name, for apps that never stop (glxgears): the
    // server has executed every frame when exit()'s teardown (destroy) returns.
    std::exit(0);
  }
}

void GLAPIENTRY send_Flush() {
  packed.glFlush();
  thread_stream().flush();
}

// The parallel API orders streams on the server: what a stream packed before a barrier
// or semaphore must reach the server now, or the other clients would wait for it forever.
void GLAPIENTRY send_BarrierExecCR(GLuint name) {
  packed.glBarrierExecCR(name);
  thread_stream().flush();
}
void GLAPIENTRY send_SemaphorePCR(GLuint name) {
  packed.glSemaphorePCR(name);
  thread_stream().flush();
}
void GLAPIENTRY send_SemaphoreVCR(GLuint name) {
  packed.glSemaphoreVCR(name);
  thread_stream().flush();
}

void on_sigusr1(int) { statistics_requested = true; }

uint64_t new_process_token() {
  std::random_device random;
  uint64_t t = (uint64_t{random()} << 32) ^ random() ^ static_cast<uint64_t>(getpid());
  return t ? t : 1;
}

int create(const GlsSpuCreateArgs* args, char* error, size_t error_size) {
  host = args->host;
  auto read = read_settings(*host, args->options, args->node_name);
  if (!read) {
    std::snprintf(error, error_size, "%s", read.error().message.c_str());
    return 1;
  }
  settings = read.value();
  settings.connection.process_token = new_process_token();
  // Blob blocks come back from ZeroMQ in bursts of up to max_bytes_in_flight: keep that
  // many for reuse (wire_part_pool.h), so steady uploads never fault fresh pages in.
  wire::part_pool::set_max_idle_bytes(static_cast<size_t>(
      std::max<uint64_t>(settings.connection.max_bytes_in_flight, wire::part_pool::kDefaultMaxIdleBytes)));
  if (args->child)
    host->log(GLS_LOG_WARNING, "send", "send ends an app node's chain: the SPUs after it are not used (put them on the server node)");

  const char* all[] = {"*", nullptr};
  if (host->intercept(&not_sent, all, not_sent_handler, nullptr, &unused) < 0) {
    std::snprintf(error, error_size, "cannot build the table for calls that are not sent");
    return 1;
  }
  wire::set_pack_context_provider(pack_context);
  wire::fill_pack_dispatch(args->self);
  client_memory::fill_client_memory_dispatch(args->self);
  std::vector<const char*> unpacked;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn)
    if (!gls_wire_function_info[fn].packable &&
        !client_memory::handles_function(GlsFunctionId(fn)))
      unpacked.push_back(gls_function_table[fn].name);
  unpacked.push_back(nullptr);
  if (unpacked.size() > 1 && host->intercept(args->self, unpacked.data(), not_sent_handler, nullptr, &unused) < 0) {
    std::snprintf(error, error_size, "cannot intercept the commands the packer does not handle");
    return 1;
  }
  packed = *args->self;
  args->self->glsSwapBuffers = send_SwapBuffers;
  args->self->glFlush = send_Flush;
  args->self->glBarrierExecCR = send_BarrierExecCR;
  args->self->glSemaphorePCR = send_SemaphorePCR;
  args->self->glSemaphoreVCR = send_SemaphoreVCR;
  if (settings.local_queries) {
    auto installed = install_local_state(
        host, args->self, [] () -> const net::GlConstants& { return thread_stream().server_constants(); },
        [] { return thread_stream().stats().round_trips; });
    if (!installed) {
      std::snprintf(error, error_size, "%s", installed.error().message.c_str());
      return 1;
    }
  }

  if (settings.statistics) {
    struct sigaction old {};
    sigaction(SIGUSR1, nullptr, &old);
    if (old.sa_handler == SIG_DFL) {  // never take the signal from an app that uses it
      struct sigaction sa {};
      sa.sa_handler = on_sigusr1;
      sa.sa_flags = SA_RESTART;
      sigaction(SIGUSR1, &sa, nullptr);
    }
  }
  return 0;
}

void destroy() {
  std::vector<Stream*> open;
  {
    std::lock_guard lock(streams_mutex);
    for (auto& s : streams) open.push_back(s.get());
  }
  for (Stream* s : open) s->close();
  if (settings.statistics && !open.empty()) print_statistics();
}

const GlsSpuDescriptor descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .api_hash = GLS_API_HASH,
    .name = "send",
    .super_name = nullptr,  // the end of an app chain: every slot is ours
    .summary = "packs the stream and sends it to a glstream server over ZeroMQ (one connection per app thread)",
    .options = kOptions,
    .option_count = kOptionCount,
    .create = create,
    .destroy = destroy,
    .flags = 0,
};

}  // namespace

void transport_lost(const std::string& message) {
  std::fprintf(stderr, "glstream send: error: %s\n", message.c_str());
  if (settings.statistics) print_statistics();
  std::fflush(nullptr);
  // Not exit(): atexit handlers would tear the chain down and flush into the dead server.
  _exit(1);
}

}  // namespace gls::send

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &gls::send::descriptor; }
