#include "record_decoder.h"

#include <fmt/format.h>

#include "glstream/wire_unpack.h"
#if __has_include("glstream/wire_decoder.h")
#include "glstream/wire_decoder.h"
#define GLS_SERVER_HAS_WIRE_DECODER 1
#endif

namespace gls::server {

#ifdef GLS_SERVER_HAS_WIRE_DECODER

struct ProcessNames {
  std::shared_ptr<wire::NameSpaces> names = std::make_shared<wire::NameSpaces>();
};

struct RecordDecoder::Impl {
  wire::Decoder decoder;
};

RecordDecoder::RecordDecoder(const GlsDispatch& target, std::shared_ptr<ProcessNames> names)
    : impl_(new Impl{wire::Decoder(target, names->names)}) {}

void RecordDecoder::pause() { impl_->decoder.pause(); }

Result<size_t> RecordDecoder::decode(std::span<const std::span<const uint8_t>> parts, size_t offset, Reply reply, void* user) {
  return impl_->decoder.decode(wire::InMessage{parts}, offset, reply, user);
}

#else

struct ProcessNames {};

struct RecordDecoder::Impl {
  const GlsDispatch& target;
  bool paused = false;
};

RecordDecoder::RecordDecoder(const GlsDispatch& target, std::shared_ptr<ProcessNames>) : impl_(new Impl{target}) {}

void RecordDecoder::pause() { impl_->paused = true; }

Result<size_t> RecordDecoder::decode(std::span<const std::span<const uint8_t>> parts, size_t offset, Reply, void*) {
  std::span<const uint8_t> records = parts[0];
  impl_->paused = false;
  while (offset < records.size()) {
    if (records.size() - offset < wire::kHeaderBytes)
      return Error{fmt::format("wire: protocol error at offset {}: {} bytes left, less than a record header", offset,
                               records.size() - offset)};
    uint32_t length = wire::get_u32(records.data() + offset + 4);
    if (length < wire::kHeaderBytes || length % 8 != 0 || length > records.size() - offset)
      return Error{fmt::format("wire: protocol error at offset {}: record length {} ({} bytes left)", offset, length,
                               records.size() - offset)};
    auto r = wire::decode_buffer(records.data() + offset, length, impl_->target);
    if (!r) return Error{fmt::format("{} (record at offset {})", r.error().message, offset)};
    offset += length;
    if (impl_->paused) break;
  }
  return offset;
}

#endif

std::shared_ptr<ProcessNames> make_process_names() { return std::make_shared<ProcessNames>(); }
RecordDecoder::~RecordDecoder() = default;

}  // namespace gls::server
