// Decodes one connection's wire messages from an offset, so that the serializer can stop
// right after a record that blocked the stream (a barrier or semaphore) and resume there
// later, and sends each query's reply back through `reply`.
//
// A thin wrapper over the unpacker's gls::wire::Decoder (blobs, replies, name translation
// per client process), so that server code does not include the unpacker's headers.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "glstream/gl_api.h"
#include "glstream/result.h"

namespace gls::server {

// The object names of one client process, shared by its connections' decoders.
struct ProcessNames;
std::shared_ptr<ProcessNames> make_process_names();

class RecordDecoder {
 public:
  using Reply = void (*)(void* user, std::span<const uint8_t> payload);
  RecordDecoder(const GlsDispatch& target, std::shared_ptr<ProcessNames> names);
  ~RecordDecoder();
  // Called by the layer while a record executes: stop after it.
  void pause();
  // Decodes parts[0] (8-aligned) from `offset`; returns the offset reached (the end, or
  // just after the record that paused). Protocol errors name the offset. shared[i] != 0:
  // parts[i] lies in the client's shared-memory segment (wire::InMessage::shared).
  Result<size_t> decode(std::span<const std::span<const uint8_t>> parts, std::span<const uint8_t> shared, size_t offset,
                        Reply reply, void* user);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gls::server
