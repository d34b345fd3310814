// .glst files: a recorded wire stream (docs/wire-protocol.md §3c), written by the
// loopback SPU's `record` option and played by `glstream replay`.
//
//   file   := hello frame*
//   hello  := the recording build's wire.Hello record (net/handshake.h): magic, protocol
//             version, opcode-table hash, ...; a reader built from another opcode table
//             refuses the file with both hashes named, never misreads it
//   frame  := u32 magic "GLSF", u32 part count (1..kMaxFileParts), u32 stream (one per
//             application thread), u32 zero, u64 bytes per part, then each part padded
//             to 8 bytes: one message (part 0 records, parts 1..n blobs)
//
// The writer is thread-safe (frames of several streams interleave in execution order);
// the reader checks every size before it allocates (untrusted input).
#pragma once
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "glstream/result.h"

namespace gls::wire {

constexpr uint32_t kFileFrameMagic = 0x46534C47;  // "GLSF" in file byte order
constexpr uint32_t kMaxFileParts = 1024;
constexpr uint64_t kMaxFilePartBytes = 1ull << 30;

class WireFileWriter {
 public:
  // Creates (truncates) `path` and writes the header; `peer_name` says who recorded.
  static Result<std::unique_ptr<WireFileWriter>> create(const std::filesystem::path& path,
                                                         const std::string& peer_name);
  ~WireFileWriter();
  Result<void> write(uint32_t stream, std::span<const std::span<const uint8_t>> parts);
  // Flushes and closes the file; later writes fail. Safe while other threads write.
  Result<void> close();

 private:
  WireFileWriter() = default;
  std::mutex mutex_;
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
};

struct FileFrame {
  uint32_t stream = 0;
  std::vector<std::vector<uint64_t>> parts;  // 8-aligned storage
  std::vector<size_t> sizes;
  std::vector<std::span<const uint8_t>> spans() const;
};

class WireFileReader {
 public:
  // Opens `path` and checks its header against this build (errors name both sides).
  static Result<std::unique_ptr<WireFileReader>> open(const std::filesystem::path& path);
  ~WireFileReader();
  // The next frame; false at the end of the file. A truncated or malformed frame is an
  // error naming the file and the offset.
  Result<bool> next(FileFrame* frame);
  const std::string& recorded_by() const { return recorded_by_; }

 private:
  WireFileReader() = default;
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
  std::string recorded_by_;
  uint64_t offset_ = 0;
};

}  // namespace gls::wire
