// A set of indices 0..size-1 as 64-bit words (internal to arrangement/): the
// searches intersect such sets once per visited node, a word at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace interlock {

class IndexSet {
 public:
  IndexSet() = default;
  IndexSet(std::size_t size, bool full) : words_((size + 63) / 64, full ? ~std::uint64_t{0} : 0) {
    if (full && size % 64 != 0) words_.back() = (std::uint64_t{1} << (size % 64)) - 1;
  }

  bool contains(std::size_t i) const { return (words_[i / 64] >> (i % 64)) & 1; }
  void insert(std::size_t i) { words_[i / 64] |= std::uint64_t{1} << (i % 64); }
  void erase(std::size_t i) { words_[i / 64] &= ~(std::uint64_t{1} << (i % 64)); }

  // How many members are greater than i.
  std::size_t count_above(std::size_t i) const {
    std::size_t count = 0;
    for (std::size_t w = (i + 1) / 64; w < words_.size(); ++w) {
      std::uint64_t bits = words_[w];
      if (w == (i + 1) / 64) bits &= ~std::uint64_t{0} << ((i + 1) % 64);
      count += static_cast<std::size_t>(__builtin_popcountll(bits));
    }
    return count;
  }

  bool intersects(const IndexSet& other) const {
    for (std::size_t w = 0; w < words_.size(); ++w)
      if ((words_[w] & other.words_[w]) != 0) return true;
    return false;
  }
  // The members of both (sets of the same size).
  IndexSet operator&(const IndexSet& other) const {
    IndexSet result = *this;
    for (std::size_t w = 0; w < words_.size(); ++w) result.words_[w] &= other.words_[w];
    return result;
  }

  // Calls visit(i) for each member i in increasing order.
  template <class Visit>
  void for_each(Visit visit) const {
    for (std::size_t w = 0; w < words_.size(); ++w)
      for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1)
        visit(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
  }

 private:
  std::vector<std::uint64_t> words_;
};

}  // namespace interlock
