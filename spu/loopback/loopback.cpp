// loopback: every call the packer handles is packed into a wire record and immediately
// unpacked into the child, in the same process and thread: the whole wire protocol
// exercised without a network (configs/loopback.toml = [loopback, render]).
//
// Calls the packer does not handle yet (gets, creates, client state, commands whose
// sizes are not annotated) go straight to the child, and each such command is reported
// once, by name and reason, the first time it is called: never dropped silently.
#include <array>
#include <cstdio>
#include <atomic>
#include <string>
#include <vector>

#include "glstream/gl_api_info.h"
#include "glstream/spu.h"
#include "glstream/wire_model.h"
#include "glstream/wire_pack.h"
#include "glstream/wire_unpack.h"

namespace {

const GlsHost* host;
const GlsDispatch* child;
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

void decode_now(gls::wire::PackContext& ctx) {
  auto r = gls::wire::decode_buffer(ctx.writer.data(), ctx.writer.size(), *child);
  ctx.writer.clear();
  if (!r) {
    // Our own packer produced a record our own unpacker refuses: a bug, said loudly.
    static std::atomic<int> errors{0};
    if (errors++ < 10) host->log(GLS_LOG_ERROR, "loopback", r.error().message.c_str());
  }
}

void cannot_pack(gls::wire::PackContext&, GlsFunctionId fn) {
  report_once(fn, "this call's arguments: an enum the size tables lack, or a record over the size limit");
}

gls::wire::PackContext& thread_context() {
  thread_local gls::wire::PackContext ctx = [] {
    gls::wire::PackContext c;
    c.fallback = child;
    c.record_done = decode_now;
    c.unpackable = cannot_pack;
    return c;
  }();
  return ctx;
}

int create(const GlsSpuCreateArgs* args, char* error, size_t error_size) {
  if (!args->child) {
    std::snprintf(error, error_size, "it unpacks into the next SPU, but nothing follows it; end the chain with render");
    return 1;
  }
  host = args->host;
  child = args->child;
  gls::wire::set_pack_context_provider(thread_context);
  gls::wire::fill_pack_dispatch(args->self);

  std::vector<const char*> unpacked;
  for (int fn = 0; fn < GLS_FUNCTION_COUNT; ++fn)
    if (!gls_wire_function_info[fn].packable) unpacked.push_back(gls_function_table[fn].name);
  unpacked.push_back(nullptr);
  if (unpacked.size() > 1 && host->intercept(args->self, unpacked.data(), pass_through, nullptr, &forward_to) < 0) {
    std::snprintf(error, error_size, "cannot intercept the commands the packer does not handle");
    return 1;
  }
  return 0;
}

const GlsSpuDescriptor descriptor = {
    .abi_version = GLS_SPU_ABI_VERSION,
    .api_hash = GLS_API_HASH,
    .name = "loopback",
    .super_name = "passthrough",
    .summary = "packs every call into the wire protocol and unpacks it again into the next SPU",
    .options = nullptr,
    .option_count = 0,
    .create = create,
    .destroy = nullptr,
    .flags = 0,
};

}  // namespace

GLS_SPU_EXPORT const GlsSpuDescriptor* glstream_spu_entry(void) { return &descriptor; }
