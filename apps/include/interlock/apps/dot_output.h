// The directional blocking graph at a twist as Graphviz DOT: one node per
// body (its parts' names), arc i -> j when body i moved with the twist
// collides with body j (blocking/pair_cones.h), the moving subset filled.
#pragma once

#include <string>
#include <vector>

#include "interlock/kernel/motion.h"
#include "interlock/model/contact_set.h"

namespace interlock {

// `groups` glue parts into bodies as in PartitionOptions; `moving` lists the
// parts to highlight (may be empty).
std::string blocking_graph_dot(const ContactSet& assembly, const MotionSpace& space,
                               const std::vector<std::vector<std::size_t>>& groups, const Vector& twist,
                               const std::vector<std::size_t>& moving);

}  // namespace interlock
