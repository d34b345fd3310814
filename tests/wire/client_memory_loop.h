// Tests of client-side memory: an in-process loop like the loopback SPU. `app()` is the
// table an application would call: the client-memory entries over the generated packing
// entries over `fallback`. Every packed record is decoded at once into `decode_into`;
// queries go through round_trip (decode, capture the reply) like a server's answer.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "glstream/client_memory.h"
#include "glstream/gl_api_info.h"
#include "glstream/wire_decoder.h"
#include "glstream/wire_pack.h"

namespace gls::client_memory::test {

class ClientLoop {
 public:
  // `fallback`: where unpackable calls (and, without round trips, readbacks) go;
  // `decode_into`: the table the records are decoded into. Both outlive the loop.
  ClientLoop(const GlsDispatch& fallback, const GlsDispatch& decode_into, bool round_trips) {
    self() = this;
    fallback_ = &fallback;
    decoder_ = std::make_unique<wire::Decoder>(decode_into);
    ctx_.fallback = &fallback;
    ctx_.writer.blob_threshold = ~0ull;  // no blobs: part 0 holds everything
    ctx_.record_done = [](wire::PackContext&) { self()->decode(); };
    ctx_.unpackable = [](wire::PackContext&, GlsFunctionId fn) {
      self()->unpackable.push_back(gls_function_table[fn].name);
    };
    if (round_trips) {
      ctx_.round_trip = [](wire::PackContext&) -> Result<std::span<const uint8_t>> {
        ClientLoop* l = self();
        l->replied_ = false;
        l->decode();
        if (!l->replied_) return Error{"no reply"};
        return std::span<const uint8_t>(l->reply_);
      };
    }
    ctx_.transport_failed = [](wire::PackContext&, const Error& e) { self()->errors.push_back(e.message); };
    wire::set_pack_context_provider([]() -> wire::PackContext& { return self()->ctx_; });
    app_ = fallback;
    wire::fill_pack_dispatch(&app_);
    fill_client_memory_dispatch(&app_);
  }
  const GlsDispatch& app() const { return app_; }

  std::vector<std::string> unpackable;  // functions reported as not packable
  std::vector<std::string> errors;      // decode errors

 private:
  static ClientLoop*& self() {
    static ClientLoop* loop = nullptr;
    return loop;
  }
  void decode() {
    auto parts = ctx_.writer.pending_parts();
    auto r = decoder_->decode(wire::InMessage{parts}, 0,
                              [](void* user, std::span<const uint8_t> payload) {
                                auto* l = static_cast<ClientLoop*>(user);
                                l->reply_.assign(payload.begin(), payload.end());
                                l->replied_ = true;
                              },
                              this);
    ctx_.writer.clear();
    if (!r) errors.push_back(r.error().message);
  }

  const GlsDispatch* fallback_;
  std::unique_ptr<wire::Decoder> decoder_;
  wire::PackContext ctx_;
  GlsDispatch app_{};
  std::vector<uint8_t> reply_;
  bool replied_ = false;
};

}  // namespace gls::client_memory::test
