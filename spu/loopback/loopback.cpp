// loopback: every call the packer handles is packed into a wire record and unpacked into
// the child, in the same process and thread: the whole wire protocol exercised without a
// network (configs/loopback.toml = [loopback, render]). Records are batched into messages
// as send batches them and decoded, in order, when the message reaches `batch_bytes`, at
// the calls whose effects others wait for (swaps, glFlush, fences, context and window
// changes, the parallel API), before any call that goes to the child directly, and at
// every query: a query's round trip decodes the pending message (blobs included) with a
// reply sink that captures the payload, as a server would answer it.
//
// Object names are allocated by the packer and translated by the decoder, as over a
// network. Calls the packer does not handle yet (client state, maps, queries and
// commands whose sizes are not annotated) go straight to the child, and each such command is
// reported once, by name and reason, the first time it is called: never dropped.
#include <array>
#include <cstdio>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glstream/spu.h"
#include "glstream/wire_model.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_file.h"
#include "glstream/client_memory.h"
#include "glstream/client_memory_layer.h"

namespace {

const GlsHost* host;
const GlsDispatch* child;
// Decode once the pending message has this many bytes (the `batch_bytes` option).
uint64_t batch_bytes = 0;
GlsDispatch packed;  // the packing entries, before the boundary wrappers below
// Records decode into the client-memory layer, which forwards to the child (lives as
// long as the process: app threads may still run while it exits).
gls::client_memory::ClientMemoryLayer* memory_layer;
GlsDispatch forward_to;  // the child's slots for the intercepted (unpacked) commands
std::array<std::atomic<bool>, GLS_FUNCTION_COUNT> reported{};

void report_once(GlsFunctionId fn, const std::string& why) {
  if (reported[fn].exchange(true)) return;
  std::string m = std::string(gls_function_table[fn].name) + " is not packed (" + why + "); passed straight through";
  host->log(GLS_LOG_WARNING, "loopback", m.c_str());
}

void decode_pending_now();

// An unpacked command reached us through the interception closure. The records packed
// before it are executed first: the child sees every call in the application's order.
void pass_through(void*, const GlsCall* call) {
  report_once(call->function, gls_wire_function_info[call->function].reason);
  decode_pending_now();
  host->forward(&forward_to, call);
}

// With the `record` option: every message is also written to this file (glstream replay
// plays it), one stream per application thread.
// Never deleted: app threads may still run while the process exits; destroy() closes it.
gls::wire::WireFileWriter* recording = nullptr;
std::atomic<uint32_t> next_stream{1};

// The process's object names as the decoding side sees them (a server keeps one per
// client process): client names map to the child's where its GL chose others.
std::shared_ptr<gls::wire::NameSpaces> names;

// One per application thread: its packer context and the decoder of its stream.
struct ThreadLoop {
  gls::wire::PackContext pack;
  gls::wire::Decoder decoder{memory_layer->dispatch(), names};
  std::vector<uint8_t> reply;  // the last query's payload, valid until the next query
  bool replied = false;
  uint32_t stream = next_stream++;
};

ThreadLoop& thread_loop();

void log_decode_error(const std::string& message) {
  // Our own packer produced a record our own unpacker refuses: a bug, said loudly.
  static std::atomic<int> errors{0};
  if (errors++ < 10) host->log(GLS_LOG_ERROR, "loopback", message.c_str());
}

void capture_reply(void* user, std::span<const uint8_t> payload) {
  auto* loop = static_cast<ThreadLoop*>(user);
  loop->reply.assign(payload.begin(), payload.end());
  loop->replied = true;
}

gls::Result<size_t> decode_pending(ThreadLoop& loop) {
  // Most messages are one record buffer: view it without allocating (this runs per call).
  std::span<const uint8_t> records[1] = {{loop.pack.writer.data(), loop.pack.writer.size()}};
  std::vector<std::span<const uint8_t>> with_blobs;
  std::span<const std::span<const uint8_t>> parts(records);
  if (loop.pack.writer.blob_count()) parts = with_blobs = loop.pack.writer.pending_parts();
  if (recording) {
    auto w = recording->write(loop.stream, parts);
    if (!w) log_decode_error(w.error().message);
  }
  auto r = loop.decoder.decode(gls::wire::InMessage{parts}, 0, capture_reply, &loop);
  loop.pack.writer.clear();
  if (std::string e = memory_layer->take_error(); !e.empty()) log_decode_error(e);
  return r;
}

void decode_pending_now() {
  ThreadLoop& loop = thread_loop();
  if (!loop.pack.writer.size() && !loop.pack.writer.blob_count()) return;
  auto r = decode_pending(loop);
  if (!r) log_decode_error(r.error().message);
}

// record_done: the packer calls it once the pending message has batch_bytes.
void batch_full(gls::wire::PackContext& c) {
  if (c.writer.pending_bytes() >= batch_bytes) decode_pending_now();
}

gls::Result<std::span<const uint8_t>> round_trip(gls::wire::PackContext&) {
  ThreadLoop& loop = thread_loop();
  loop.replied = false;
  auto r = decode_pending(loop);
  if (!r) return r.error();
  if (!loop.replied) return gls::Error{"wire: loopback: the query record produced no reply"};
  return std::span<const uint8_t>(loop.reply);
}

void transport_failed(gls::wire::PackContext&, const gls::Error& e) { log_decode_error(e.message); }

// Before the packer hands a call to the fallback (the child): the records before it first.
void cannot_pack(gls::wire::PackContext&, GlsFunctionId fn) {
  report_once(fn, "this call's arguments: an enum the size tables lack, or a record over the size limit");
  decode_pending_now();
}

// Calls whose effects the application (or another of its threads) may wait for: packed,
// then everything pending is executed at once.
void GLAPIENTRY swap_buffers(GLuint window) {
  packed.glsSwapBuffers(window);
  decode_pending_now();
}
void GLAPIENTRY flush() {
  packed.glFlush();
  decode_pending_now();
}
GLsync GLAPIENTRY fence_sync(GLenum condition, GLbitfield flags) {
  GLsync s = packed.glFenceSync(condition, flags);  // another thread may wait on it
  decode_pending_now();
  return s;
}
void GLAPIENTRY make_current(GLuint draw, GLuint read, GLuint context) {
  packed.glsMakeCurrent(draw, read, context);
  decode_pending_now();
}
void GLAPIENTRY context_destroy(GLuint context) {
  packed.glsContextDestroy(context);
  decode_pending_now();
}
void GLAPIENTRY window_destroy(GLuint window) {
  packed.glsWindowDestroy(window);
  decode_pending_now();
}
void GLAPIENTRY barrier_exec(GLuint name) {
  packed.glBarrierExecCR(name);
  decode_pending_now();
}
void GLAPIENTRY semaphore_p(GLuint name) {
  packed.glSemaphorePCR(name);
  decode_pending_now();
}
void GLAPIENTRY semaphore_v(GLuint name) {
  packed.glSemaphoreVCR(name);
  decode_pending_now();
}

ThreadLoop& thread_loop() {
  thread_local ThreadLoop loop = [] {
    ThreadLoop l;
    l.pack.fallback = child;
    l.pack.record_done = batch_full;
    l.pack.record_done_bytes = batch_bytes;
    l.pack.unpackable = cannot_pack;
    l.pack.round_trip = round_trip;
    l.pack.transport_failed = transport_failed;
    return l;
  }();
  return loop;
}

gls::wire::PackContext& thread_context() { return thread_loop().pack; }

int create(const GlsSpuCreateArgs* args, char* error, size_t error_size) {
  if (!args->child) {
    std::snprintf(error, error_size, "it unpacks into the next SPU, but nothing follows it; end the chain with render");
    return 1;
  }
  host = args->host;
  child = args->child;
  batch_bytes = static_cast<uint64_t>(host->option_int(args->options, "batch_bytes"));
  names = std::make_shared<gls::wire::NameSpaces>();
  if (const char* file = host->option_string(args->options, "record"); file && *file) {
    auto w = gls::wire::WireFileWriter::create(file, std::string("loopback record, node ") + args->node_name);
    if (!w) return std::snprintf(error, error_size, "record: %s", w.error().message.c_str()), 1;
    recording = w.value().release();
  }
  gls::wire::set_pack_context_provider(thread_context);
  gls::wire::fill_pack_dispatch(args->self);
  auto layer = gls::client_memory::make_client_memory_layer(*child);
  if (!layer) return std::snprintf(error, error_size, "%s", layer.error().message.c_str()), 1;
  memory_layer = layer->release();
  gls::client_memory::fill_client_memory_dispatch(args->self);

  std::vector<const char*> unpacked;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn)
    if (!gls_wire_function_info[fn].packable && !gls::client_memory::handles_function(GlsFunctionId(fn)))
      unpacked.push_back(gls_function_table[fn].name);
  unpacked.push_back(nullptr);
  if (unpacked.size() > 1 && host->intercept(args->self, unpacked.data(), pass_through, nullptr, &forward_to) < 0) {
    std::snprintf(error, error_size, "cannot intercept the commands the packer does not handle");
    return 1;
  }
  packed = *args->self;
  args->self->glsSwapBuffers = swap_buffers;
  args->self->glFlush = flush;
  args->self->glFenceSync = fence_sync;
  args->self->glsMakeCurrent = make_current;
  args->self->glsContextDestroy = context_destroy;
  args->self->glsWindowDestroy = window_destroy;
  args->self->glBarrierExecCR = barrier_exec;
  args->self->glSemaphorePCR = semaphore_p;
  args->self->glSemaphoreVCR = semaphore_v;
  return 0;
}

void destroy() {
  if (!recording) return;
  if (auto r = recording->close(); !r) host->log(GLS_LOG_ERROR, "loopback", r.error().message.c_str());
}

const GlsOptionDecl options[] = {
    {.name = "record",
     .type = GLS_OPTION_STRING,
     .default_value = "\"\"",
     .help = "also write every wire message to this .glst file (glstream replay FILE plays it)"},
    {.name = "batch_bytes",
     .type = GLS_OPTION_INT,
     .default_value = "65536",
     .help = "decode the pending message once it has this many bytes (also at swaps, glFlush, fences, "
             "context/window changes, queries and calls not packed); 0: every record at once",
     .min_value = 0,
     .max_value = 1 << 30},
};

const GlsSpuDescriptor descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .api_hash = GLS_API_HASH,
    .name = "loopback",
    .super_name = "passthrough",
    .summary = "packs every call into the wire protocol and unpacks it again into the next SPU",
    .options = options,
    .option_count = sizeof options / sizeof options[0],
    .create = create,
    .destroy = destroy,
    .flags = 0,
};

}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &descriptor; }
