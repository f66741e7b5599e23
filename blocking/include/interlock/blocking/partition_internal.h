// The engine's work budgets and test hooks: for the engine's own searches
// (auto), benchmarks and tests, not for applications.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>

#include "interlock/blocking/partition.h"

namespace interlock {

struct PartitionTuning {
  // mcc and sides: throw LpBudgetExhausted (covered_cells.h) rather than
  // let work(stats) pass this; none: no limit. (auto sets it for its runs.)
  std::optional<std::size_t> lp_budget;
  std::size_t first_auto_budget = 2000;  // auto's first budget per method (then 4x, 16x, ...)
  // auto runs sides alone under rigid motion in space from this many pairs
  // (PartitionStats::pairs) on: mcc decided no such case before sides.
  std::size_t auto_sides_alone_pairs = 256;
  // mcc and sides: another thread sets it to stop the search (which then
  // throws LpBudgetExhausted).
  const std::atomic<bool>* cancelled = nullptr;
  // sides: asked for more once lp_budget is spent; a larger budget lets the
  // search go on where it stands, nullopt (or none) stops it. (auto's rounds.)
  std::function<std::optional<std::size_t>()> extend_budget;
  bool corrupt_answers_for_testing = false;  // see CoveredCellsOptions
};

struct PartitionSettings : PartitionOptions, PartitionTuning {};

PartitionResult partition(const ContactSet& assembly, const PartitionSettings& settings);

}  // namespace interlock
