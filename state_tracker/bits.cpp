#include "glstream/state/bits.h"

#include <bit>

namespace gls::state {

void BitVector::set_all() {
  for (auto& w : words_) w = ~uint64_t{0};
  if (size_ % 64) words_.back() = (uint64_t{1} << (size_ % 64)) - 1;
}

void BitVector::reset_all() {
  for (auto& w : words_) w = 0;
}

bool BitVector::any() const {
  for (auto w : words_)
    if (w) return true;
  return false;
}

unsigned BitVector::count() const {
  unsigned n = 0;
  for (auto w : words_) n += std::popcount(w);
  return n;
}

DirtyBits::DirtyBits(unsigned destinations, uint32_t items, uint32_t groups, uint32_t kinds)
    : destinations_(destinations),
      words_((destinations + 63) / 64),
      last_mask_(destinations % 64 ? (uint64_t{1} << (destinations % 64)) - 1 : ~uint64_t{0}),
      items_(std::size_t(items) * words_, 0),
      groups_(std::size_t(groups) * words_, 0),
      kinds_(std::size_t(kinds) * words_, 0),
      context_(words_, 0) {}

void DirtyBits::fill_row(std::vector<uint64_t>& rows, uint32_t row) {
  uint64_t* w = &rows[std::size_t(row) * words_];
  for (unsigned i = 0; i + 1 < words_; ++i) w[i] = ~uint64_t{0};
  if (words_) w[words_ - 1] = last_mask_;
}

void DirtyBits::mark(uint32_t item, uint32_t group, uint32_t kind) {
  fill_row(items_, item);
  fill_row(groups_, group);
  fill_row(kinds_, kind);
  fill_row(context_, 0);
}

void DirtyBits::mark_for(uint32_t item, uint32_t group, uint32_t kind, unsigned dest) {
  const uint64_t bit = uint64_t{1} << (dest & 63);
  items_[std::size_t(item) * words_ + (dest >> 6)] |= bit;
  groups_[std::size_t(group) * words_ + (dest >> 6)] |= bit;
  kinds_[std::size_t(kind) * words_ + (dest >> 6)] |= bit;
  context_[dest >> 6] |= bit;
}

unsigned DirtyBits::count_items(unsigned dest) const {
  unsigned n = 0;
  for (std::size_t row = 0; row < items_.size() / (words_ ? words_ : 1); ++row) n += test(items_, uint32_t(row), dest);
  return n;
}

}  // namespace gls::state
