#include "record_decoder.h"

#include <fmt/format.h>

#include "glstream/wire_decoder.h"

namespace gls::server {

struct ProcessNames {
  std::shared_ptr<wire::NameSpaces> names = std::make_shared<wire::NameSpaces>();
};

struct RecordDecoder::Impl {
  wire::Decoder decoder;
};

RecordDecoder::RecordDecoder(const GlsDispatch& target, std::shared_ptr<ProcessNames> names)
    : impl_(new Impl{wire::Decoder(target, names->names)}) {}

void RecordDecoder::pause() { impl_->decoder.pause(); }

Result<size_t> RecordDecoder::decode(std::span<const std::span<const uint8_t>> parts, std::span<const uint8_t> shared,
                                     size_t offset, Reply reply, void* user) {
  return impl_->decoder.decode(wire::InMessage{parts, shared}, offset, reply, user);
}


std::shared_ptr<ProcessNames> make_process_names() { return std::make_shared<ProcessNames>(); }
RecordDecoder::~RecordDecoder() = default;

}  // namespace gls::server
