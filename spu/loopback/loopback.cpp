// loopback: every call the packer handles is packed into a wire record and immediately
// unpacked into the child, in the same process and thread: the whole wire protocol
// exercised without a network (configs/loopback.toml = [loopback, render]). Sinks are
// decoded record by record; a query's round trip decodes the pending message (blobs
// included) with a reply sink that captures the payload, as a server would answer it.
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

// An unpacked command reached us through the interception closure.
void pass_through(void*, const GlsCall* call) {
  report_once(call->function, gls_wire_function_info[call->function].reason);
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

void decode_now(gls::wire::PackContext&) {
  auto r = decode_pending(thread_loop());
  if (!r) log_decode_error(r.error().message);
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

void cannot_pack(gls::wire::PackContext&, GlsFunctionId fn) {
  report_once(fn, "this call's arguments: an enum the size tables lack, or a record over the size limit");
}

ThreadLoop& thread_loop() {
  thread_local ThreadLoop loop = [] {
    ThreadLoop l;
    l.pack.fallback = child;
    l.pack.record_done = decode_now;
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
