#include "block_cone.h"

#include <algorithm>
#include <stdexcept>

namespace interlock {

BlockCone::BlockCone(const Matrix& rows, std::size_t dimension, std::size_t block)
    : rows_(rows),
      dimension_(dimension),
      block_(block),
      blocks_of_row_(rows.size()),
      rows_of_block_(dimension / block),
      peeled_(dimension / block, false) {
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t b = 0; b < rows_of_block_.size(); ++b)
      for (std::size_t l = b * block; l < (b + 1) * block; ++l)
        if (rows[r][l].sign() != 0) {
          blocks_of_row_[r].push_back(b);
          rows_of_block_[b].push_back(r);
          break;
        }
}

std::vector<std::size_t> BlockCone::coordinates(const std::vector<std::size_t>& blocks) const {
  std::vector<std::size_t> out;
  for (std::size_t b : blocks)
    for (std::size_t l = b * block_; l < (b + 1) * block_; ++l) out.push_back(l);
  return out;
}

Matrix BlockCone::projected(const std::vector<std::size_t>& rows, const std::vector<std::size_t>& blocks) const {
  const std::vector<std::size_t> coords = coordinates(blocks);
  Matrix out;
  for (std::size_t r : rows) {
    Vector row;
    for (std::size_t l : coords) row.push_back(rows_[r][l]);
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<std::size_t> BlockCone::rows_within(const std::vector<std::size_t>& blocks) const {
  const auto inside = [&](std::size_t b) { return peeled_[b] || std::binary_search(blocks.begin(), blocks.end(), b); };
  std::vector<std::size_t> out;
  for (std::size_t b : blocks)
    for (std::size_t r : rows_of_block_[b]) {
      const std::vector<std::size_t>& touched = blocks_of_row_[r];
      if (std::all_of(touched.begin(), touched.end(), inside)) out.push_back(r);
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void BlockCone::add_group(std::vector<std::size_t> blocks, std::vector<std::size_t> rows, ZeroProof proof) {
  for (std::size_t b : blocks) peeled_[b] = true;
  groups_.push_back(Group{std::move(blocks), std::move(rows), std::move(proof)});
}

bool BlockCone::peel(std::size_t& lps) {
  // A block is retried only once a block it shares a row with is peeled.
  std::vector<bool> retry(peeled_.size(), true);
  for (bool more = true; more;) {
    more = false;
    for (std::size_t b = 0; b < peeled_.size(); ++b) {
      if (peeled_[b] || !retry[b]) continue;
      retry[b] = false;
      std::vector<std::size_t> rows = rows_within({b});
      if (rows.size() <= block_) continue;  // a zero combination needs more than `block` rows
      std::optional<ZeroProof> proof = zero_cone_proof(projected(rows, {b}), block_, lps);
      if (!proof) continue;
      for (std::size_t r : rows_of_block_[b])
        for (std::size_t other : blocks_of_row_[r]) retry[other] = true;
      add_group({b}, std::move(rows), std::move(*proof));
      more = true;
    }
  }
  peel_done_ = true;
  return std::all_of(peeled_.begin(), peeled_.end(), [](bool p) { return p; });
}

bool BlockCone::locks_quickly(std::size_t& lps) {
  if (peel(lps)) return true;
  bool all = true;
  for (std::vector<std::size_t>& component : components()) {
    std::vector<std::size_t> rows = rows_within(component);
    ++lps;
    ConeFromDoubles answer = cone_from_doubles(projected(rows, component), component.size() * block_);
    if (!answer.proof) {
      all = false;
      continue;
    }
    add_group(std::move(component), std::move(rows), std::move(*answer.proof));
  }
  return all;
}

std::vector<std::vector<std::size_t>> BlockCone::components() const {
  std::vector<std::vector<std::size_t>> out;
  std::vector<bool> seen = peeled_;
  for (std::size_t start = 0; start < peeled_.size(); ++start) {
    if (seen[start]) continue;
    std::vector<std::size_t> component = {start};
    seen[start] = true;
    for (std::size_t i = 0; i < component.size(); ++i)
      for (std::size_t r : rows_of_block_[component[i]])
        for (std::size_t b : blocks_of_row_[r])
          if (!seen[b]) seen[b] = true, component.push_back(b);
    std::sort(component.begin(), component.end());
    out.push_back(std::move(component));
  }
  return out;
}

BlockConeAnswer BlockCone::decide(std::size_t& lps) {
  if (!peel_done_) peel(lps);
  for (std::vector<std::size_t>& component : components()) {
    std::vector<std::size_t> rows = rows_within(component);
    const Matrix m = projected(rows, component);
    const std::size_t dimension = component.size() * block_;
    ++lps;
    ConeFromDoubles quick = cone_from_doubles(m, dimension);
    if (!quick.proof && !quick.element) quick.proof = zero_cone_proof(m, dimension, lps);
    if (quick.proof) {
      add_group(std::move(component), std::move(rows), std::move(*quick.proof));
      continue;
    }
    const std::optional<Vector> x = quick.element ? quick.element : nonzero_cone_element(m, dimension, lps);
    if (!x) throw std::logic_error("block cone: the cone tests disagree");
    Vector element(dimension_);
    const std::vector<std::size_t> coords = coordinates(component);
    for (std::size_t l = 0; l < coords.size(); ++l) element[coords[l]] = (*x)[l];
    return {std::nullopt, std::move(element)};
  }
  return {combine(), std::nullopt};
}

ZeroProof BlockCone::combine() const {
  ZeroProof out;
  out.weights.assign(rows_.size(), Rational(0));
  Vector residue(dimension_);  // the sum so far of weight . row
  for (auto group = groups_.rbegin(); group != groups_.rend(); ++group) {
    const std::vector<std::size_t> coords = coordinates(group->blocks);
    const std::vector<std::size_t>& basis = group->proof.basis;
    // c on the basis rows cancels the residue on the group's coordinates.
    Vector target(coords.size());
    for (std::size_t l = 0; l < coords.size(); ++l) target[l] = -residue[coords[l]];
    Vector c(basis.size());
    if (!is_zero(target)) {
      Matrix a(coords.size(), Vector(basis.size()));
      for (std::size_t j = 0; j < basis.size(); ++j)
        for (std::size_t l = 0; l < coords.size(); ++l) a[l][j] = rows_[group->rows[basis[j]]][coords[l]];
      std::optional<Vector> solution = solve(std::move(a), std::move(target));
      if (!solution) throw std::logic_error("block cone: a group's basis is singular");
      c = std::move(*solution);
    }
    // Plus alpha times the group's zero combination, alpha large enough
    // that every basis row keeps a positive weight.
    Rational alpha(1);
    for (std::size_t j = 0; j < basis.size(); ++j)
      if (c[j].sign() < 0) alpha = std::max(alpha, Rational(1) - c[j] / group->proof.weights[basis[j]]);
    Vector mu(group->rows.size());
    for (std::size_t i = 0; i < mu.size(); ++i) mu[i] = alpha * group->proof.weights[i];
    for (std::size_t j = 0; j < basis.size(); ++j) mu[basis[j]] += c[j];
    for (std::size_t i = 0; i < mu.size(); ++i) {
      if (mu[i].sign() == 0) continue;
      const std::size_t r = group->rows[i];
      out.weights[r] += mu[i];
      for (std::size_t b : blocks_of_row_[r])
        for (std::size_t l = b * block_; l < (b + 1) * block_; ++l) residue[l].add_product(mu[i], rows_[r][l]);
    }
  }
  if (!is_zero(residue)) throw std::logic_error("block cone: the combined weights do not cancel");
  for (const Group& group : groups_)
    for (std::size_t j : group.proof.basis) out.basis.push_back(group.rows[j]);
  return out;
}

}  // namespace interlock
