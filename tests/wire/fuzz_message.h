// The fuzz input format, shared by fuzz_unpacker and glstream_wire_make_seeds: a whole
// message in one byte string, so the fuzzer reaches blobs too:
//   u32 blob_bytes, u32 pause, part 0 (the record buffer), then one blob of blob_bytes.
// pause's low byte k, when not 0, has the fuzzer pause the decoder after every k-th call
// and resume it (wire_decoder.h), which must make the same calls as decoding straight.
#pragma once
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace gls::wire::test {

constexpr size_t kFuzzHeaderBytes = 8;

// Splits `data` into an 8-aligned copy of part 0 (in `records`) and the blob; returns
// the pause period k (0: no pauses).
inline uint32_t split_fuzz_message(const uint8_t* data, size_t size, std::vector<uint64_t>* records,
                                   std::span<const uint8_t>* part0, std::span<const uint8_t>* blob) {
  uint32_t blob_bytes = 0, pause = 0;
  if (size >= kFuzzHeaderBytes) {
    std::memcpy(&blob_bytes, data, 4);
    std::memcpy(&pause, data + 4, 4);
  }
  const size_t body = size >= kFuzzHeaderBytes ? size - kFuzzHeaderBytes : 0;
  const size_t b = blob_bytes <= body ? blob_bytes : body;
  const size_t r = body - b;
  records->assign((r + 7) / 8, 0);
  if (r) std::memcpy(records->data(), data + kFuzzHeaderBytes, r);
  *part0 = {reinterpret_cast<const uint8_t*>(records->data()), r};
  *blob = {data + kFuzzHeaderBytes + r, b};
  return pause & 0xFF;
}

}  // namespace gls::wire::test
