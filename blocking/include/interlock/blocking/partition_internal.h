// The engine's work budgets and test hooks: for the engine's own searches
// (auto), benchmarks and tests, not for applications.
#pragma once

#include <atomic>
#include <cstddef>
#include <optional>

#include "interlock/blocking/partition.h"

namespace interlock {

struct PartitionTuning {
  // mcc and sides: throw LpBudgetExhausted (covered_cells.h) rather than
  // let work(stats) pass this; none: no limit. (auto sets it for its runs.)
  std::optional<std::size_t> lp_budget;
  std::size_t first_auto_budget = 2000;  // auto's first budget per method (then 4x, 16x, ...)
  // mcc and sides: another thread sets it to stop the search (which then
  // throws LpBudgetExhausted).
  const std::atomic<bool>* cancelled = nullptr;
  bool corrupt_answers_for_testing = false;  // see CoveredCellsOptions
};

struct PartitionSettings : PartitionOptions, PartitionTuning {};

PartitionResult partition(const ContactSet& assembly, const PartitionSettings& settings);

}  // namespace interlock
