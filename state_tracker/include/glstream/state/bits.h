// Bit vectors for the state tracker's dirty bits: one bit per destination (a server, a
// context), sized at run time.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gls::state {

// A dynamic bitset of fixed size.
class BitVector {
 public:
  explicit BitVector(unsigned size = 0) : size_(size), words_((size + 63) / 64, 0) {}
  unsigned size() const { return size_; }
  bool test(unsigned i) const { return (words_[i >> 6] >> (i & 63)) & 1u; }
  void set(unsigned i) { words_[i >> 6] |= uint64_t{1} << (i & 63); }
  void reset(unsigned i) { words_[i >> 6] &= ~(uint64_t{1} << (i & 63)); }
  void set_all();
  void reset_all();
  bool any() const;
  unsigned count() const;

 private:
  unsigned size_;
  std::vector<uint64_t> words_;
};

// The hierarchical dirty bits of one context: for each item instance, each group
// instance and the context as a whole, one bit per destination. A set bit means "this
// destination may not have the current value". Stored flat (rows of words) so that a
// context copies cheaply.
class DirtyBits {
 public:
  // `kinds`: groups counted once over all their units (the level above per-unit groups,
  // so that Diff skips every unit of an unchanged per-unit group at once).
  DirtyBits(unsigned destinations, uint32_t items, uint32_t groups, uint32_t kinds);
  unsigned destinations() const { return destinations_; }

  // A value changed: every destination needs the item, its group (instance and kind)
  // and the context.
  void mark(uint32_t item, uint32_t group, uint32_t kind);
  // Only `dest` needs them (a destination that joined late, see Context::add_destination).
  void mark_for(uint32_t item, uint32_t group, uint32_t kind, unsigned dest);

  bool context(unsigned dest) const { return test(context_, 0, dest); }
  bool group(uint32_t g, unsigned dest) const { return test(groups_, g, dest); }
  bool kind(uint32_t k, unsigned dest) const { return test(kinds_, k, dest); }
  bool item(uint32_t i, unsigned dest) const { return test(items_, i, dest); }
  void clear_context(unsigned dest) { reset(context_, 0, dest); }
  void clear_group(uint32_t g, unsigned dest) { reset(groups_, g, dest); }
  void clear_kind(uint32_t k, unsigned dest) { reset(kinds_, k, dest); }
  void clear_item(uint32_t i, unsigned dest) { reset(items_, i, dest); }
  // How many item bits are set for dest (for tests and statistics).
  unsigned count_items(unsigned dest) const;

 private:
  bool test(const std::vector<uint64_t>& rows, uint32_t row, unsigned dest) const {
    return (rows[std::size_t(row) * words_ + (dest >> 6)] >> (dest & 63)) & 1u;
  }
  void reset(std::vector<uint64_t>& rows, uint32_t row, unsigned dest) {
    rows[std::size_t(row) * words_ + (dest >> 6)] &= ~(uint64_t{1} << (dest & 63));
  }
  void fill_row(std::vector<uint64_t>& rows, uint32_t row);

  unsigned destinations_;
  unsigned words_;
  uint64_t last_mask_;  // the valid bits of a row's last word
  std::vector<uint64_t> items_, groups_, kinds_, context_;
};

}  // namespace gls::state
