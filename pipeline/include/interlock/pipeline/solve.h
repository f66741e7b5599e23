// From an assembly to the answer: contact analysis, then partitioning.
//
// Under rigid motion, union contacts along a degenerate segment (e.g. parts
// sharing only an edge) have no exact polyhedral form; the engine is run on
// the outer bound (the union at each endpoint: more motions allowed) and, if
// that separates only with a turn, on the inner bound (one separating plane
// for the whole segment: fewer allowed). Outer interlocked means
// interlocked; an outer separation by translation is exact (with no turn the
// bounds agree); inner separable means separable; otherwise the answer is
// undecided, with the responsible contacts given: those of the inner bound
// that the outer bound's separation violates. Translations need no bounds:
// the velocity is the same at every point of a segment.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "interlock/blocking/multi_hand.h"
#include "interlock/blocking/partition.h"
#include "interlock/blocking/partition_internal.h"
#include "interlock/model/contact_analysis.h"

namespace interlock {

enum class Result { separable, interlocked, undecided };

const char* to_string(Result result);  // "separable", "interlocked", "undecided"

// Which contacts decided: the exact ones (translation, or no segment
// contacts between different bodies), or a bound of the segment contacts.
enum class SolveBound { exact, outer, inner };

const char* to_string(SolveBound bound);  // "exact", "outer", "inner"

struct SolveResult {
  Result result = Result::interlocked;
  SolveBound bound = SolveBound::exact;
  ContactAnalysis contacts;   // the contacts the deciding run used
  PartitionResult partition;  // the deciding run (the outer bound's when undecided)
  // Undecided only: the inner bound's contacts, and those of them that the
  // outer bound's separation (partition.separations.front(), the tried
  // separation) violates, checked exactly: indices into
  // inner.assembly.contacts and inner.assembly.union_contacts.
  ContactAnalysis inner;
  std::vector<std::size_t> violated_contacts;
  std::vector<std::size_t> violated_unions;
  // Undecided only: every segment union contact between different bodies
  // (indices into contacts.assembly.union_contacts).
  std::vector<std::size_t> segment_contacts;
  double contact_seconds = 0;    // time in contact analysis (all runs)
  double partition_seconds = 0;  // time in the engine (all runs)
};

// `analyse(bound)` computes the contacts with the given bound for segment
// union contacts (called once with outer, and once with inner if needed).
SolveResult solve(const std::function<ContactAnalysis(ContactBound)>& analyse, const PartitionOptions& options,
                  const PartitionTuning& tuning = {});

// The multi-handed test (multi_hand.h) from an assembly: locked, mobile, or
// undecided (rigid motion: mobile with the outer bound of the segment
// contacts, locked with the inner bound).
enum class MultiHandAnswer { locked, mobile, undecided };

const char* to_string(MultiHandAnswer answer);  // "locked", "mobile", "undecided"

struct MultiHandSolve {
  MultiHandAnswer answer = MultiHandAnswer::locked;
  SolveBound bound = SolveBound::exact;
  MultiHandResult result;  // of the deciding contacts (the inner bound's when undecided)
  ContactSet contacts;     // those contacts
  double seconds = 0;      // in multi_hand (all runs)
};

// multi_hand on `contacts` (the bound exact); std::invalid_argument as multi_hand.
MultiHandSolve solve_multi_hand(const ContactSet& contacts, const PartitionOptions& options);

// Under rigid motion with segment contacts between bodies, the outer bound
// first (locked there is locked), then the inner bound (mobile there is
// mobile).
MultiHandSolve solve_multi_hand(const std::function<ContactAnalysis(ContactBound)>& analyse,
                                const PartitionOptions& options);

}  // namespace interlock
