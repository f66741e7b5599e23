// From an Assembly (io/assembly_input.h) to its contacts.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "interlock/blocking/partition.h"
#include "interlock/contact/tolerance.h"
#include "interlock/model/assembly.h"
#include "interlock/model/contact_analysis.h"

namespace interlock {

// Snaps the meshes' faces within the tolerance to common planes
// (contact/tolerance.h); Assembly::tolerance receives what snapping did.
// Planar polygons and voxel puzzles are exact by construction and refuse it
// (InputError, as do options that cannot be applied).
void apply_tolerance(Assembly& assembly, const ToleranceOptions& options);

// The contact analysis with `bound` for segment union contacts; the
// assembly's notes come first in the analysis' notes. Contact problems
// (overlapping parts, broken meshes) raise InputError naming the source.
// `progress(done, total)` is called during the analysis of meshes.
ContactAnalysis analyse_contacts(const Assembly& assembly, ContactBound bound,
                                 const std::function<void(std::size_t, std::size_t)>& progress = {});

// Part indices of `names` among `parts`, sorted, without repeats; an
// unknown name raises InputError(source, place, "unknown part ...").
std::vector<std::size_t> part_indices(const std::vector<std::string>& parts, const std::vector<std::string>& names,
                                      const std::string& source, const std::string& place);

// The assembly's own groups and ground added to `options` (groups, and
// `stationary` unless it is already set).
void add_assembly_bodies(const Assembly& assembly, const std::vector<std::string>& parts, PartitionOptions& options);

}  // namespace interlock
