// Exact contacts of planar parts (simple polygons in the plane).
//
// Each polygon is extruded to the prism polygon x [0, 1] and analysed by
// polyhedral_contacts. A planar motion (v_x, v_y, w) is the spatial twist
// (v_x, v_y, 0, 0, 0, w), whose point velocities do not depend on z, so the
// spatial constraints (all with horizontal normals: the prisms' tops and
// bottoms are coplanar with equal orientation and never separate the parts)
// are exactly the planar ones at the projected points; duplicates from the
// two ends of each vertical contact are merged. Planar degenerate contacts
// are points (vertex against vertex), so no union needs rigid-motion bounds.
#pragma once

#include <vector>

#include "interlock/contact/polyhedral_contacts.h"
#include "interlock/model/contact_analysis.h"
#include "interlock/model/mesh.h"

namespace interlock {

ContactAnalysis planar_contacts(const std::vector<PolygonPart>& parts, const PolyhedralContactOptions& options);

}  // namespace interlock
