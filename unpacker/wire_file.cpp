#include "glstream/wire_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "glstream/net/handshake.h"
#include "glstream/wire_format.h"

namespace gls::wire {

namespace {
constexpr uint8_t kZeros[8] = {};

std::string os_error() { return std::strerror(errno); }
}  // namespace

Result<std::unique_ptr<WireFileWriter>> WireFileWriter::create(const std::filesystem::path& path,
                                                               const std::string& peer_name) {
  std::unique_ptr<WireFileWriter> w(new WireFileWriter);
  w->path_ = path;
  w->file_ = std::fopen(path.c_str(), "wb");
  if (!w->file_) return Error{fmt::format("cannot create {}: {}", path.string(), os_error())};
  std::vector<uint8_t> hello = net::encode_hello(net::local_hello(peer_name, 0), false);
  if (std::fwrite(hello.data(), 1, hello.size(), w->file_) != hello.size())
    return Error{fmt::format("cannot write {}: {}", path.string(), os_error())};
  return w;
}

WireFileWriter::~WireFileWriter() {
  if (file_) std::fclose(file_);
}

Result<void> WireFileWriter::close() {
  std::lock_guard lock(mutex_);
  if (!file_) return {};
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) return Error{fmt::format("cannot finish {}: {}", path_.string(), os_error())};
  return {};
}

Result<void> WireFileWriter::write(uint32_t stream, std::span<const std::span<const uint8_t>> parts) {
  std::lock_guard lock(mutex_);
  if (!file_) return Error{fmt::format("{} is already closed (the chain was torn down)", path_.string())};
  const uint32_t head[4] = {kFileFrameMagic, static_cast<uint32_t>(parts.size()), stream, 0};
  bool ok = std::fwrite(head, 1, sizeof head, file_) == sizeof head;
  for (const auto& p : parts) {
    const uint64_t n = p.size();
    ok = ok && std::fwrite(&n, 1, 8, file_) == 8;
  }
  for (const auto& p : parts) {
    ok = ok && (p.empty() || std::fwrite(p.data(), 1, p.size(), file_) == p.size());
    const size_t pad = static_cast<size_t>(align8(p.size()) - p.size());
    ok = ok && (pad == 0 || std::fwrite(kZeros, 1, pad, file_) == pad);
  }
  if (!ok) return Error{fmt::format("cannot write {}: {}", path_.string(), os_error())};
  return {};
}

std::vector<std::span<const uint8_t>> FileFrame::spans() const {
  std::vector<std::span<const uint8_t>> s;
  for (size_t i = 0; i < parts.size(); ++i) s.emplace_back(reinterpret_cast<const uint8_t*>(parts[i].data()), sizes[i]);
  return s;
}

Result<std::unique_ptr<WireFileReader>> WireFileReader::open(const std::filesystem::path& path) {
  std::unique_ptr<WireFileReader> r(new WireFileReader);
  r->path_ = path;
  r->file_ = std::fopen(path.c_str(), "rb");
  if (!r->file_) return Error{fmt::format("cannot open {}: {}", path.string(), os_error())};
  uint8_t head[8];
  if (std::fread(head, 1, 8, r->file_) != 8)
    return Error{fmt::format("{}: too short for a glstream recording (no header)", path.string())};
  const uint32_t opcode = get_u32(head), length = get_u32(head + 4);
  if (opcode != OP_wire_Hello || length < 8 || length > 64 * 1024 || length % 8 != 0)
    return Error{fmt::format("{}: not a glstream recording (it does not start with a wire.Hello record)", path.string())};
  std::vector<uint8_t> record(length);
  std::memcpy(record.data(), head, 8);
  if (std::fread(record.data() + 8, 1, length - 8, r->file_) != length - 8)
    return Error{fmt::format("{}: the header is cut short", path.string())};
  auto peer = net::decode_hello(record, false);
  if (!peer) return Error{fmt::format("{}: bad header: {}", path.string(), peer.error().message)};
  auto ok = net::check_compatible(net::local_hello("glstream replay", 0), *peer, "build",
                                  fmt::format("recording {}", path.string()).c_str());
  if (!ok) return Error{fmt::format("{}: cannot be replayed: {}", path.string(), ok.error().message)};
  r->recorded_by_ = peer->peer_name;
  r->offset_ = length;
  return r;
}

WireFileReader::~WireFileReader() {
  if (file_) std::fclose(file_);
}

Result<bool> WireFileReader::next(FileFrame* frame) {
  uint32_t head[4];
  const size_t got = std::fread(head, 1, sizeof head, file_);
  if (got == 0 && std::feof(file_)) return false;
  auto bad = [&](const std::string& what) {
    return Error{fmt::format("{}: frame at offset {}: {}", path_.string(), offset_, what)};
  };
  if (got != sizeof head) return bad("cut short");
  if (head[0] != kFileFrameMagic) return bad(fmt::format("bad magic 0x{:08X} (a frame starts with \"GLSF\")", head[0]));
  if (head[1] == 0 || head[1] > kMaxFileParts) return bad(fmt::format("{} parts (1..{})", head[1], kMaxFileParts));
  frame->stream = head[2];
  frame->sizes.assign(head[1], 0);
  if (std::fread(frame->sizes.data(), 8, head[1], file_) != head[1]) return bad("cut short in its part sizes");
  frame->parts.resize(head[1]);
  uint64_t bytes = sizeof head + 8ull * head[1];
  for (uint32_t i = 0; i < head[1]; ++i) {
    const uint64_t n = frame->sizes[i];
    if (n > kMaxFilePartBytes) return bad(fmt::format("part {} claims {} bytes (limit {})", i, n, kMaxFilePartBytes));
    frame->parts[i].assign(static_cast<size_t>(align8(n) / 8), 0);
    if (n && std::fread(frame->parts[i].data(), 1, static_cast<size_t>(align8(n)), file_) != align8(n))
      return bad(fmt::format("cut short in part {}", i));
    bytes += align8(n);
  }
  offset_ += bytes;
  return true;
}

}  // namespace gls::wire
