#include "glstream/wire_pack.h"

#include <algorithm>

namespace gls::wire {

uint8_t* Writer::reserve(uint64_t bytes) {
  size_t words_needed = (size_ + bytes + 7) / 8;
  if (words_needed > words_.size()) words_.resize(std::max<size_t>(words_needed, words_.size() * 2 + 64));
  uint8_t* p = reinterpret_cast<uint8_t*>(words_.data()) + size_;
  std::memset(p, 0, bytes);
  size_ += bytes;
  return p;
}

namespace {
PackContextProvider provider = nullptr;
}

void set_pack_context_provider(PackContextProvider p) { provider = p; }
PackContext& current_pack_context() { return provider(); }

}  // namespace gls::wire
