// The packer: encodes GL calls as wire records into a growable buffer.
//
// The generated entries (fill_pack_dispatch) pack into the calling thread's
// PackContext, which the user (a SPU) provides with set_pack_context_provider(). A call
// the packer cannot encode (an enum its size tables lack, a record over the limit) goes to
// ctx.fallback after ctx.unpackable() was told, so nothing is ever dropped silently.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "glstream/gl_api.h"
#include "glstream/wire_format.h"

namespace gls::wire {

// A growable, 8-aligned record buffer.
class Writer {
 public:
  uint64_t max_record_bytes = kDefaultMaxRecordBytes;

  // `bytes` (a multiple of 8) zeroed bytes at the end of the buffer; the pointer is
  // valid until the next reserve(). Zeroing means padding never leaks memory contents.
  uint8_t* reserve(uint64_t bytes);
  const uint8_t* data() const { return reinterpret_cast<const uint8_t*>(words_.data()); }
  size_t size() const { return size_; }
  void clear() { size_ = 0; }

 private:
  std::vector<uint64_t> words_;  // uint64_t storage keeps the buffer 8-aligned
  size_t size_ = 0;
};

struct PackContext {
  Writer writer;
  const GlsDispatch* fallback = nullptr;          // receives calls that cannot be packed
  void (*record_done)(PackContext&) = nullptr;    // after each packed record
  void (*unpackable)(PackContext&, GlsFunctionId) = nullptr;  // before a fallback call
  void* user = nullptr;
};

using PackContextProvider = PackContext& (*)();
void set_pack_context_provider(PackContextProvider provider);
PackContext& current_pack_context();

// Sets every slot the packer handles to its packing entry; returns how many.
size_t fill_pack_dispatch(GlsDispatch* table);

}  // namespace gls::wire
