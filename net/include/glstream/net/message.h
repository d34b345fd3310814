// An outgoing wire message (docs/wire-protocol.md §3): part 0 = records, parts 1..n =
// blobs. Each part is handed to ZeroMQ without a copy (zmq_msg_init_data): `release`
// is called with (data, owner) once ZeroMQ is done with it, possibly on its I/O thread.
// A `borrowed` part is memory the caller must get back when send() returns (an
// application's array, which GL lets it reuse once the call returns): send() then waits
// until ZeroMQ has written it to the socket.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gls::net {

struct OutgoingPart {
  const void* data = nullptr;
  size_t size = 0;
  void (*release)(void* data, void* owner) = nullptr;  // NULL: static data, nothing to free
  void* owner = nullptr;
  bool borrowed = false;
};

struct OutgoingMessage {
  std::vector<OutgoingPart> parts;
  OutgoingMessage() = default;
  OutgoingMessage(OutgoingMessage&& other) noexcept : parts(std::move(other.parts)) { other.parts.clear(); }
  OutgoingMessage& operator=(OutgoingMessage&& other) noexcept;
  OutgoingMessage(const OutgoingMessage&) = delete;
  OutgoingMessage& operator=(const OutgoingMessage&) = delete;
  ~OutgoingMessage();  // releases parts that were never handed over
  size_t bytes() const;
  // Adds a part owning `bytes` (moved to the heap; freed when ZeroMQ is done).
  void add_owned(std::vector<uint8_t>&& bytes);
  void add_copy(const void* data, size_t size);
  // Releases part `i` and puts `bytes` in its place (owned, not borrowed).
  void replace_part(size_t i, std::vector<uint8_t>&& bytes);

 private:
  void release_all();
};

}  // namespace gls::net
