// What an assembly file describes, before contact analysis: polyhedral parts
// (meshes), planar polygons or a voxel puzzle, and the bodies the file asks
// for.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "interlock/model/mesh.h"
#include "interlock/model/note.h"
#include "interlock/model/tolerance_report.h"
#include "interlock/model/voxel_grid.h"

namespace interlock {

// Exactly one kind of part is given: `voxels`, or `polygons` (ambient 2), or
// `parts` (meshes, ambient 3).
struct Assembly {
  int ambient = 3;
  std::vector<PartMesh> parts;
  std::vector<PolygonPart> polygons;
  std::optional<VoxelGrid> voxels;
  std::vector<std::vector<std::string>> groups;  // part names glued into one body each
  std::vector<std::string> fixed;                // part names glued together as the ground
  std::vector<Note> notes;                       // what loading changed or assumed
  std::string source;                            // what it was read from, for messages
  // Meshes snapped to a tolerance: what snapping did (its distance included).
  std::optional<ToleranceReport> tolerance;
};

// The parts' names in the contact analysis' order.
std::vector<std::string> part_names(const Assembly& assembly);

}  // namespace interlock
