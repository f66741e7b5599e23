#include "interlock/apps/solve.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "interlock/apps/report.h"
#include "interlock/blocking/pair_cones.h"

namespace interlock {
namespace {

// Segment union contacts between different bodies: where the bounds differ.
std::vector<std::string> segment_contacts(const VoxelContacts& contacts, const PartitionOptions& options) {
  const Bodies bodies = glue(contacts.assembly.parts.size(), options.groups);
  std::vector<std::string> out;
  for (std::size_t u = 0; u < contacts.union_info.size(); ++u) {
    const UnionContact& c = contacts.assembly.union_contacts[u];
    if (contacts.union_info[u].from_segment && bodies.body_of_part[c.moving] != bodies.body_of_part[c.fixed])
      out.push_back(contacts.union_info[u].description);
  }
  return out;
}

}  // namespace

const char* to_string(Answer answer) {
  switch (answer) {
    case Answer::separable:
      return "separable";
    case Answer::interlocked:
      return "interlocked";
    default:
      return "undecided";
  }
}

SolveResult solve_voxels(const VoxelGrid& grid, const PartitionOptions& options) {
  SolveResult result;
  VoxelContacts outer = voxel_contacts(grid, ContactBound::outer);
  result.contact_stats = outer.stats;
  const std::vector<std::string> segments = segment_contacts(outer, options);
  if (options.motion == MotionKind::translation || segments.empty()) {
    result.bound = "exact";
    result.partition = partition(outer.assembly, options);
    result.answer = result.partition.separable ? Answer::separable : Answer::interlocked;
    result.assembly = std::move(outer.assembly);
    return result;
  }
  VoxelContacts inner = voxel_contacts(grid, ContactBound::inner);
  PartitionResult inner_result = partition(inner.assembly, options);
  if (inner_result.separable) {
    result.answer = Answer::separable;
    result.bound = "inner";
    result.partition = std::move(inner_result);
    result.assembly = std::move(inner.assembly);
    return result;
  }
  result.partition = partition(outer.assembly, options);
  result.bound = "outer";
  result.assembly = std::move(outer.assembly);
  if (result.partition.separable) {
    result.answer = Answer::undecided;
    result.reasons = segments;
  } else {
    result.answer = Answer::interlocked;
  }
  return result;
}

std::string solve_text(const SolveResult& result, MotionKind motion) {
  const MotionSpace space{3, motion};
  std::ostringstream out;
  out << "contacts: " << result.assembly.parts.size() << " parts, " << result.assembly.contacts.size() << " point contacts, "
      << result.assembly.union_contacts.size() << " union contacts (" << result.bound << " bound)\n";
  if (result.answer == Answer::undecided) {
    out << "UNDECIDED under infinitesimal rigid motion: interlocked with the inner bound of the edge contacts, "
           "separable with the outer bound; the first-order answer depends on these "
        << result.reasons.size() << " edge contacts:\n";
    for (std::size_t i = 0; i < result.reasons.size() && i < 10; ++i) out << "  " << result.reasons[i] << "\n";
    if (result.reasons.size() > 10) out << "  ... and " << result.reasons.size() - 10 << " more (see --json)\n";
    return out.str();
  }
  out << partition_text(result.assembly, space, result.partition);
  return out.str();
}

std::string solve_json(const SolveResult& result, MotionKind motion) {
  const MotionSpace space{3, motion};
  nlohmann::json out = nlohmann::json::parse(partition_json(result.assembly, space, result.partition));
  out["result"] = to_string(result.answer);
  out["bound"] = result.bound;
  if (result.answer == Answer::undecided) {
    for (const char* key : {"subset", "twist", "description", "separations"}) out.erase(key);
    out["reasons"] = result.reasons;
  }
  const VoxelContactStats& s = result.contact_stats;
  out["contacts"] = {{"parts", result.assembly.parts.size()},
                     {"point_contacts", result.assembly.contacts.size()},
                     {"union_contacts", result.assembly.union_contacts.size()},
                     {"face_cube_pairs", s.face_pairs},
                     {"edge_cube_pairs", s.edge_pairs},
                     {"vertex_cube_pairs", s.vertex_pairs},
                     {"implied_unions_dropped", s.implied_unions}};
  return out.dump(2) + "\n";
}

}  // namespace interlock
