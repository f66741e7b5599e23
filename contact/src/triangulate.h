// Exact ear clipping of one mesh face (internal, used by the tolerance mode).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "exact3.h"

namespace interlock {

// Triangles over the vertices of `loop` (indices into `points`), oriented like
// the loop, covering the polygon seen along the axis its Newell normal is
// largest on (the exact projection: that coordinate is dropped). The face need
// not be planar. Collinear vertices are kept as triangle corners, so every
// edge of the loop is an edge of one triangle, except edges of parts of zero
// area (antennas), whose directed edges cancel among themselves. nullopt when
// the projection is not a simple polygon (no ear can be cut) or the loop has
// zero Newell normal.
std::optional<std::vector<std::array<std::size_t, 3>>> triangulate_face(const std::vector<Vec3>& points,
                                                                        const std::vector<std::size_t>& loop);

}  // namespace interlock
