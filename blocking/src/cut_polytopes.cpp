#include "cut_polytopes.h"

#include <cstdint>

#include "interlock/blocking/blocking_graph.h"

namespace interlock {

CutPolytopes::CutPolytopes(const std::vector<PairCone>& cones, const std::vector<ChartPolytopeOwner>& owners,
                           std::size_t body_count)
    : cones_(cones),
      owners_(owners),
      body_count_(body_count),
      forward_(cones.size(), kNone),
      backward_(cones.size(), kNone) {
  for (std::size_t r = 0; r < owners.size(); ++r)
    if (cones[owners[r].pair].pieces.size() == 1) (owners[r].forward ? forward_ : backward_)[owners[r].pair] = r;
}

std::optional<std::vector<std::vector<std::size_t>>> CutPolytopes::of(const std::vector<std::size_t>& possible,
                                                                      std::size_t max_sets) const {
  const std::vector<Arc> arcs = arcs_outside(cones_, owners_, possible);
  const auto [component, count] = strong_components_of(body_count_, arcs);
  if (count > kMaxComponents) return std::nullopt;
  std::vector<std::uint32_t> successors(count, 0);  // of each component, in G0's condensation
  for (const Arc& arc : arcs)
    if (component[arc.first] != component[arc.second])
      successors[component[arc.first]] |= std::uint32_t{1} << component[arc.second];
  std::vector<std::vector<std::size_t>> sets;
  const std::uint32_t all = (std::uint32_t{1} << count) - 1;
  for (std::uint32_t moving = 1; moving < all; ++moving) {
    bool closed = true;
    for (std::size_t c = 0; c < count && closed; ++c) closed = !((moving >> c) & 1) || (successors[c] & ~moving) == 0;
    if (!closed) continue;
    if (sets.size() == max_sets) return std::nullopt;
    std::vector<std::size_t> polytopes;
    for (std::size_t p = 0; p < cones_.size(); ++p) {
      // Bit 0: the first body moves; bit 1: the second. (Two bools compared
      // here were miscompiled by GCC 12.2 at -O2: the pair was skipped
      // whenever the second body stayed.)
      const std::uint32_t sides =
          ((moving >> component[cones_[p].first]) & 1u) | (((moving >> component[cones_[p].second]) & 1u) << 1);
      if (sides == 0 || sides == 3) continue;
      const std::size_t r = sides == 1 ? forward_[p] : backward_[p];
      if (r != kNone) polytopes.push_back(r);
    }
    if (polytopes.empty()) return std::nullopt;
    sets.push_back(std::move(polytopes));
  }
  return sets;
}

}  // namespace interlock
