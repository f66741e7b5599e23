// The second exact method: branch and bound over the side of each body
// (internal to blocking/; partition.h selects it as PartitionMethod::sides).
//
// A separation puts every body on one of two sides, the moving side
// nonempty and the root body (a ground body, if any) staying; it exists iff
// for some such assignment the twists allowed by every pair cut by it form
// more than {0}. The search assigns bodies one at a time (the next one is
// the undecided body with the most contacts to moving bodies, then to
// decided ones), each assignment adding the cut pairs' cones. Deciding more
// bodies only adds constraints, so a partial assignment whose cut pairs
// allow only the zero twist prunes its whole subtree; that test uses the
// rows each pair's pieces share (a superset of its admissible set: sound).
// A complete assignment is then decided exactly by choosing a piece for
// every cut union pair, with the same pruning.
//
// "More than {0}" is tested in the charts of the direction sphere (charts.h),
// each with both signs of its fixed coordinate: the cone is nonzero iff one
// of these 2D bounded sets is nonempty. Each keeps an exact lexicographic
// simplex state, warm-started from the parent's (added rows leave it dual
// feasible), and a point already satisfying the new rows needs no LP.
// Every new witness twist is also tried on the whole assembly: if its
// blocking graph is not strongly connected, its sink components separate
// (this ends separable searches early; interlocked ones need the full tree).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "interlock/blocking/pair_cones.h"
#include "interlock/blocking/partition.h"

namespace interlock {

// Receives a set of bodies that moves with `twist` while the others stay;
// returns false to stop the search.
using SeparationSink = std::function<bool(const std::vector<std::size_t>& moving, const Vector& twist)>;

// Observes the search tree in depth-first order (certificate.h builds its
// proof from it): split(body) opens a node whose two subtrees follow, the
// body moving, then staying; leaf() is a node not split: pruned (then
// `lock_pairs` are the pairs, indices into the cones, whose cut rows the
// pruning LPs' certificates used), or with every body decided (whose pieces
// the search then tries; `lock_pairs` empty).
class SearchRecorder {
 public:
  virtual ~SearchRecorder() = default;
  virtual void split(std::size_t body) = 0;
  virtual void leaf(const std::vector<std::size_t>& lock_pairs) = 0;
};

// Records the events into a SidesTree, lock pairs as pairs of bodies.
class SidesTreeRecorder : public SearchRecorder {
 public:
  SidesTreeRecorder(SidesTree& tree, const std::vector<PairCone>& cones) : tree_(tree), cones_(cones) {}
  void split(std::size_t body) override { tree_.events.push_back({true, body, {}}); }
  void leaf(const std::vector<std::size_t>& lock_pairs) override {
    SidesTreeEvent event;
    for (std::size_t p : lock_pairs) event.lock_pairs.emplace_back(cones_[p].first, cones_[p].second);
    tree_.events.push_back(std::move(event));
  }

 private:
  SidesTree& tree_;
  const std::vector<PairCone>& cones_;
};

// Called when the work budget is spent: a larger budget lets the search go
// on where it stands, nullopt stops it.
using BudgetExtension = std::function<std::optional<std::size_t>()>;

// Adds its counts to `stats` (candidates = search nodes, pruned = subtrees
// whose cut pairs allow no twist, covering_sets = blocking graphs tested).
// Throws LpBudgetExhausted (covered_cells.h) rather than let work(stats)
// pass lp_budget (which counts what `stats` held on entry) and whatever
// extend_budget grants, or once another thread sets *cancelled.
void side_search(const std::vector<PairCone>& cones, std::size_t body_count, const MotionSpace& space, std::size_t root,
                 const SeparationSink& on_separation, PartitionStats& stats, std::optional<std::size_t> lp_budget,
                 const std::atomic<bool>* cancelled, const std::function<void(const PartitionStats&)>& progress,
                 SearchRecorder* recorder = nullptr, const BudgetExtension& extend_budget = {});

}  // namespace interlock
