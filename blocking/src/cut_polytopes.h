// What a separating point must lie in, read off a bound on its cover
// (internal to blocking/; mcc's LP pruning).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "charts.h"
#include "interlock/blocking/pair_cones.h"

namespace interlock {

// Where the polytopes of the single-piece pair cones are in a chart problem.
class CutPolytopes {
 public:
  CutPolytopes(const std::vector<PairCone>& cones, const std::vector<ChartPolytopeOwner>& owners,
               std::size_t body_count);

  // Let `possible` contain the cover of every point of some region. The
  // blocking graph at such a point has at least the arcs of
  // G0 = arcs_outside(possible), so if the point separates, some proper
  // nonempty set S of bodies that no arc of G0 leaves has no arc leaving it
  // there either: the point lies in the polytope of every pair that S
  // leaves. Returns, for each such S, those polytopes (a pair whose cone has
  // several pieces is left out: any one piece would do), or nullopt when
  // there are more than `max_sets` sets S, G0 has more than
  // kMaxComponents strong components, or some S needs no polytope.
  std::optional<std::vector<std::vector<std::size_t>>> of(const std::vector<std::size_t>& possible,
                                                          std::size_t max_sets) const;

  static constexpr std::size_t kMaxComponents = 12;

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const std::vector<PairCone>& cones_;
  const std::vector<ChartPolytopeOwner>& owners_;
  std::size_t body_count_;
  std::vector<std::size_t> forward_, backward_;  // per pair: its polytope as C_ij / C_ji, or kNone
};

}  // namespace interlock
