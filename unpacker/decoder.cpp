// The record loop: header checks, wire.Blob references, then the generated per-opcode
// decoder (wire_unpack.cpp); pause/resume between records.
#include "glstream/wire_decoder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "glstream/wire_model.h"
#include "glstream/wire_run.h"
#include "glstream/gl_api_info.h"
#include "record_decoders.h"
#include "unpack_helpers.h"

namespace gls::wire {

namespace {
// Slack after every reply buffer (see RecordContext::reply_space).
constexpr uint64_t kReplySlackBytes = 4096;

Error protocol_error(size_t at, const std::string& what) {
  return Error{fmt::format("wire: protocol error at offset {}: {}", at, what)};
}
}  // namespace

uint8_t* RecordContext::reply_space(uint64_t bytes) {
  if (bytes > max_reply_bytes) return nullptr;
  const size_t words = static_cast<size_t>((bytes + kReplySlackBytes + 7) / 8);
  if (reply_.size() < words) reply_.resize(words);
  std::memset(reply_.data(), 0, words * 8);
  return reinterpret_cast<uint8_t*>(reply_.data());
}

void RecordContext::send_reply(uint64_t bytes) {
  if (reply) reply(reply_user, {reinterpret_cast<const uint8_t*>(reply_.data()), static_cast<size_t>(bytes)});
}

namespace {
// The written map's size, and the reply's: the map follows the outputs 8-aligned, and a
// query with no non-NULL output has none (docs §3a).
uint64_t written_map_size(std::span<const ProbedOutput> outputs) {
  uint64_t bytes = 0;
  for (const ProbedOutput& o : outputs)
    if (o.bytes != kNullMark) bytes += written_map_bytes(o.bytes, o.unit);
  return bytes;
}
uint64_t probed_reply_size(uint64_t payload, uint64_t map_bytes) {
  return map_bytes ? align8(payload) + map_bytes : payload;
}
}  // namespace

uint8_t* RecordContext::probe_space(uint64_t payload, std::span<const ProbedOutput> outputs) {
  // payload <= max_reply_bytes is checked first, so the sum cannot overflow.
  if (payload > max_reply_bytes) return nullptr;
  uint8_t* out = reply_space(probed_reply_size(payload, written_map_size(outputs)));
  if (!out) return nullptr;
  for (const ProbedOutput& o : outputs)
    if (o.bytes != kNullMark) std::memset(out + o.offset, kProbeFirstPattern, size_t(o.bytes));
  second_used_ = false;
  return out;
}

uint8_t* RecordContext::probe_again(std::span<const ProbedOutput> outputs) {
  const auto* first = reinterpret_cast<const uint8_t*>(reply_.data());
  bool needed = false;
  uint64_t payload = 0;
  for (const ProbedOutput& o : outputs) {
    if (o.bytes == kNullMark) continue;
    needed = needed || needs_second_run(first + o.offset, o.bytes, o.unit);
    payload = std::max(payload, o.offset + o.bytes);
  }
  if (!needed) return nullptr;
  // The same slack as the reply's: GL may write past what our tables say here too.
  const size_t words = static_cast<size_t>((payload + kReplySlackBytes + 7) / 8);
  if (second_.size() < words) second_.resize(words);
  std::memset(second_.data(), kProbeSecondPattern, words * 8);
  second_used_ = true;
  ++second_runs;
  return reinterpret_cast<uint8_t*>(second_.data());
}

void RecordContext::send_probed_reply(uint64_t payload, std::span<const ProbedOutput> outputs) {
  send_reply(finish_probe(payload, outputs));
}

uint64_t RecordContext::finish_probe(uint64_t payload, std::span<const ProbedOutput> outputs) {
  auto* out = reinterpret_cast<uint8_t*>(reply_.data());
  const auto* second = second_used_ ? reinterpret_cast<const uint8_t*>(second_.data()) : nullptr;
  const uint64_t map_bytes = written_map_size(outputs);
  uint8_t* map = out + align8(payload);
  for (const ProbedOutput& o : outputs) {
    if (o.bytes == kNullMark) continue;
    mark_written(out + o.offset, second ? second + o.offset : nullptr, o.bytes, o.unit, map);
    map += written_map_bytes(o.bytes, o.unit);
  }
  // GL may have written past an output into the slack where the map now lies: the map is
  // written after both runs, and the bytes between the payload and the map are zeroed.
  if (map_bytes) std::memset(out + payload, 0, size_t(align8(payload) - payload));
  second_used_ = false;
  return probed_reply_size(payload, map_bytes);
}

Decoder::Decoder(const GlsDispatch& target, std::shared_ptr<NameSpaces> names, DecodeLimits limits)
    : target_(&target), names_(std::move(names)), limits_(limits) {
  record_.max_reply_bytes = limits_.max_reply_bytes;
  record_.names = names_.get();
}

Result<size_t> Decoder::decode(const InMessage& message, size_t offset, ReplyFn reply, void* user) {
  if (message.parts.empty()) return Error{"wire: a message needs at least its record buffer (part 0)"};
  const uint8_t* data = message.parts[0].data();
  const size_t size = message.parts[0].size();
  if (size && reinterpret_cast<uintptr_t>(data) % 8 != 0) return Error{"wire: record buffer is not 8-byte aligned"};
  // Resuming inside a run that a pause left (see decode()): continue at its next call.
  const bool in_run = resume_.data && resume_.data == data && resume_.offset == offset;
  const RunResume resume = in_run ? resume_ : RunResume{};
  resume_ = RunResume{};
  if (!in_run && (offset > size || offset % 8 != 0))
    return Error{fmt::format("wire: resume offset {} is not a record boundary of a {}-byte buffer", offset, size)};
  record_.reply = reply;
  record_.reply_user = user;
  record_.blob_mask = 0;
  pause_requested_ = false;
  size_t at = in_run ? resume.run_at : offset;
  size_t first_blob_at = 0;
  while (at < size) {
    const size_t left = size - at;
    if (left < kHeaderBytes)
      return protocol_error(at, fmt::format("{} trailing bytes, a record header needs 8", left));
    const uint8_t* r = data + at;
    const uint32_t opcode = get_u32(r);
    const uint32_t len = get_u32(r + 4);
    if (len < kHeaderBytes || len % 8 != 0)
      return protocol_error(at, fmt::format("opcode {} has length {} (must be >= 8 and a multiple of 8)", opcode, len));
    if (len > left)
      return protocol_error(at, fmt::format("opcode {} has length {} but only {} bytes remain", opcode, len, left));
    if (len > limits_.max_record_bytes)
      return protocol_error(at, fmt::format("opcode {} has length {}, over the limit of {}", opcode, len,
                                            limits_.max_record_bytes));
    if (opcode == OP_wire_Blob) {
      if (len != kBlobRecordBytes)
        return protocol_error(at, fmt::format("wire.Blob has length {}, it must be {}", len, kBlobRecordBytes));
      const uint32_t part = get_u32(r + 8);
      const uint32_t param = get_u32(r + 12);
      const uint64_t blob_offset = get_u64(r + 16);
      const uint64_t blob_size = get_u64(r + 24);
      if (part == 0 || part >= message.parts.size())
        return protocol_error(at, fmt::format("wire.Blob names part {}, but the message's blobs are parts 1..{}", part,
                                              message.parts.size() - 1));
      if (param >= kMaxBlobParams)
        return protocol_error(at, fmt::format("wire.Blob for parameter {} (at most {} parameters)", param,
                                              kMaxBlobParams));
      if (record_.blob_mask & (1u << param))
        return protocol_error(at, fmt::format("a second wire.Blob for parameter {} of the same record", param));
      const auto& blob = message.parts[part];
      if (blob_offset > blob.size() || blob_size > blob.size() - blob_offset)
        return protocol_error(at, fmt::format("wire.Blob bytes [{}, +{}) lie outside part {} of {} bytes", blob_offset,
                                              blob_size, part, blob.size()));
      if (!record_.blob_mask) {
        first_blob_at = at;
        shared_blob_mask_ = 0;
      }
      record_.blobs[param] = blob.subspan(static_cast<size_t>(blob_offset), static_cast<size_t>(blob_size));
      record_.blob_mask |= 1u << param;
      if (message.is_shared(part)) shared_blob_mask_ |= 1u << param;
    } else if (opcode == kOpRun) {
      if (record_.blob_mask) {
        record_.blob_mask = 0;
        return protocol_error(first_blob_at, "wire.Blob is followed by a wire.Run (a run's calls have no arrays)");
      }
      const uint32_t first = at == resume.run_at && in_run ? resume.next : 0;
      uint32_t next = 0;
      if (std::string e = decode_run(r, len, first, &next); !e.empty()) return protocol_error(at, e);
      const uint32_t count = get_u32(r + 12);
      if (next < count) {  // paused inside the run
        const uint32_t block = run_block_bytes(get_u32(r + 8));
        resume_ = {data, at + kRunHeaderBytes + size_t{next} * block, at, next};
        return resume_.offset;
      }
      if (pause_requested_) {
        pause_requested_ = false;
        return at + len;
      }
    } else if (opcode != OP_wire_Nop) {
      // The generated decoder straight from its table (record_decoders.h).
      const RecordDecoder decode = opcode < GLS_WIRE_OPCODE_COUNT ? record_decoders[opcode] : nullptr;
      if (record_.blob_mask & shared_blob_mask_) copy_shared_blobs(opcode, r, len);
      DecodeStatus s = decode ? decode(r, len, *target_, record_) : not_decodable(opcode);
      if (!s.ok()) {
        record_.blob_mask = 0;
        return protocol_error(at, s.error);
      }
      ++records_;
      if (pause_requested_) {
        pause_requested_ = false;
        return at + len;
      }
    }
    at += len;
  }
  if (record_.blob_mask) {
    record_.blob_mask = 0;
    return protocol_error(first_blob_at, "wire.Blob is not followed by the record it belongs to");
  }
  return at;
}

// The record's blobs that lie in shared memory, and that its decoder or GL interprets,
// are read from a private copy from here on: the client could change them between the
// decoder's checks and GL's reads. Opaque ones (wire.toml [opaque]) GL reads in place.
void Decoder::copy_shared_blobs(uint32_t opcode, const uint8_t* r, uint32_t len) {
  const uint32_t shared = record_.blob_mask & shared_blob_mask_;
  const uint32_t copy = shared & ~opaque_blob_params(opcode, r, len);
  blobs_in_place_ += static_cast<uint64_t>(__builtin_popcount(shared & ~copy));
  for (uint32_t bits = copy; bits; bits &= bits - 1) {
    const int k = __builtin_ctz(bits);
    std::vector<uint8_t>& mine = private_blobs_[k];
    mine.assign(record_.blobs[k].begin(), record_.blobs[k].end());
    record_.blobs[k] = mine;
    ++blobs_copied_;
  }
}

std::string Decoder::decode_run(const uint8_t* r, uint32_t len, uint32_t first, uint32_t* next) {
  if (len < kRunHeaderBytes)
    return fmt::format("wire.Run has length {}, its header needs {}", len, kRunHeaderBytes);
  const uint32_t inner = get_u32(r + 8);
  const uint32_t count = get_u32(r + 12);
  const uint32_t block = run_block_bytes(inner);
  if (!block) {
    const int32_t fn = inner < GLS_WIRE_OPCODE_COUNT ? gls_wire_opcode_function[inner] : -1;
    return fmt::format("wire.Run of opcode {} ({}), which cannot form runs (only sinks whose arguments are all scalars)",
                       inner, fn >= 0 ? gls_function_table[fn].name : "no command");
  }
  const char* name = gls_function_table[gls_wire_opcode_function[inner]].name;
  if (count < 2) return fmt::format("wire.Run of {} with count {} (a run holds at least 2 calls)", name, count);
  // count < 2^32 and block <= kMaxRunBlockBytes: the product fits in 64 bits.
  const uint64_t need = align8(kRunHeaderBytes + uint64_t{count} * block);
  if (need != len)
    return fmt::format("wire.Run of {} x {} ({} bytes each) needs length {}, its length is {}", count, name, block, need,
                       len);
  // The length is exact, so every block lies inside the record; blocks of scalars need no
  // other check. The generated loop calls the table straight from the blocks (names
  // translated as in a plain record) and stops after a call that paused.
  const uint32_t done = decode_run_calls(inner, r + kRunHeaderBytes, first, count, *target_, record_, pause_requested_);
  records_ += done - first;
  if (done < count) pause_requested_ = false;  // resumes inside the run; a pause at its last call ends it
  *next = done;
  return {};
}

}  // namespace gls::wire
