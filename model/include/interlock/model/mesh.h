// Polyhedral parts as the contact analysis reads them: exact polygon meshes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "interlock/kernel/linear_algebra.h"
#include "interlock/kernel/vec3.h"

namespace interlock {

// One part's boundary: polygon faces over exact 3-D points.
// Faces list vertex indices counter-clockwise seen from outside the part
// (outward normals by the right-hand rule). Faces may be non-convex, may
// repeat or have collinear vertices, and neighbouring faces may meet in
// T-junctions; the contact analysis copes with all of these.
struct PartMesh {
  std::string name;
  std::vector<Vec3> vertices;
  std::vector<std::vector<std::size_t>> faces;
  std::string source;  // where it came from, for messages: "dir/a.obj", "x.obj (object lid)"
};

// A planar part: a simple polygon, its exact 2-D vertices counter-clockwise.
struct PolygonPart {
  std::string name;
  std::vector<Vector> boundary;
  std::string source;
};

}  // namespace interlock
