// The result of a contact analysis, whatever the input (voxels, meshes,
// polygons): the engine's assembly plus what is needed to explain it.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "interlock/blocking/assembly.h"

namespace interlock {

// Which polyhedral bound to use for union contacts along a segment under
// rigid motion (exact for translations); see solve.h.
enum class ContactBound { outer, inner };

const char* to_string(ContactBound bound);  // "outer", "inner"

struct UnionContactNote {
  // The union comes from a contact segment: under rigid motion it is part of
  // a bound (outer or inner), not of the exact allowed set.
  bool from_segment = false;
  std::string description;  // one line naming the parts and the geometry
};

// Per pair of parts in contact (moving < fixed, as in the assembly).
struct PairSummary {
  std::size_t moving = 0;
  std::size_t fixed = 0;
  std::size_t contacts = 0;        // regular point-plane rows
  std::size_t union_contacts = 0;
  std::size_t planes = 0;          // distinct contact planes (normal and offset) of the regular rows
  std::size_t regular_points = 0;  // analysed points of the contact set with one separating plane
  std::size_t regular_segments = 0;
  std::size_t degenerate_points = 0;    // several separating planes: a union
  std::size_t degenerate_segments = 0;
};

struct ContactAnalysis {
  Assembly assembly;
  std::vector<UnionContactNote> union_notes;  // parallel to assembly.union_contacts
  std::vector<PairSummary> pairs;
  std::vector<std::pair<std::string, std::size_t>> counts;  // named statistics, in report order
  std::vector<std::string> notes;                           // repairs and assumptions, one line each
  // Tolerance mode only: what snapping did (a summary line first, then one
  // line per snapped face pair and per contact plane, then repairs).
  std::vector<std::string> tolerance;
};

// contacts, union_contacts and planes of every pair with constraints (the
// kind counts are left zero), in the order of first appearance.
std::vector<PairSummary> pair_summaries(const Assembly& assembly);

}  // namespace interlock
