// The cone { X : g . X >= 0 for every row g } of the multi-handed test,
// where X is one twist (a block of coordinates) per body and every row
// touches at most two blocks (internal to blocking/).
//
// One exact LP in all D coordinates is slow for hundreds of them, and most
// bodies are held by the bodies around them alone. So bodies are peeled:
// a block whose rows to the ground and to blocks already peeled allow it
// only the zero twist (a small LP in its own coordinates) is peeled, since
// every allowed X is zero on it; this repeats while it peels more. What is
// left splits into components joined by rows; each is decided by one LP in
// its own coordinates, with the peeled blocks at zero (any nonzero answer
// there, extended by zeros, is in the whole cone).
//
// The proofs of the groups (the peeled blocks, then the components) combine
// into one zero combination of all the rows, from the last group back to
// the first: each group's rows cancel what the later groups' rows left on
// its coordinates (its rows positively span them), plus a positive multiple
// of its own zero combination. Its basis, the groups' bases, is block
// triangular in group order, hence independent.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "interlock/kernel/linear_algebra.h"
#include "nonzero_cone.h"

namespace interlock {

struct BlockConeAnswer {
  std::optional<ZeroProof> proof;  // the cone is {0}; the basis in group order
  std::optional<Vector> element;   // else some nonzero X of the cone
};

class BlockCone {
 public:
  // rows: vectors of `dimension` = a multiple of `block` coordinates.
  BlockCone(const Matrix& rows, std::size_t dimension, std::size_t block);

  // Peels what it can (LPs counted in `lps`); whether every block was peeled.
  bool peel(std::size_t& lps);
  // Peels, then tries each component left by cone_from_doubles
  // alone: whether that proves the cone {0} (decide then only combines).
  bool locks_quickly(std::size_t& lps);
  // Peels if not done yet, then decides the components left.
  BlockConeAnswer decide(std::size_t& lps);

 private:
  struct Group {
    std::vector<std::size_t> blocks;  // ascending
    std::vector<std::size_t> rows;    // the rows touching them and otherwise only earlier groups
    ZeroProof proof;                  // on those rows, in the groups' coordinates
  };

  std::vector<std::size_t> coordinates(const std::vector<std::size_t>& blocks) const;
  Matrix projected(const std::vector<std::size_t>& rows, const std::vector<std::size_t>& blocks) const;
  // The rows touching `blocks`, all of whose other blocks are peeled.
  std::vector<std::size_t> rows_within(const std::vector<std::size_t>& blocks) const;
  void add_group(std::vector<std::size_t> blocks, std::vector<std::size_t> rows, ZeroProof proof);
  std::vector<std::vector<std::size_t>> components() const;
  ZeroProof combine() const;

  const Matrix& rows_;
  std::size_t dimension_;
  std::size_t block_;
  std::vector<std::vector<std::size_t>> blocks_of_row_;
  std::vector<std::vector<std::size_t>> rows_of_block_;
  std::vector<bool> peeled_;
  std::vector<Group> groups_;
  bool peel_done_ = false;
};

}  // namespace interlock
