// Directional blocking graphs and their movable subsets.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace interlock {

// Arc i -> j: body i, moved with the twist, collides with body j.
using Arc = std::pair<std::size_t, std::size_t>;

// Strongly connected components (Boost.Graph); returns the component id of
// each node and the number of components.
std::pair<std::vector<std::size_t>, std::size_t> strong_components_of(std::size_t nodes, const std::vector<Arc>& arcs);

// Whether every node reaches every other (true for 0 or 1 nodes): the same
// as sink_components(nodes, arcs).empty(), by bit-parallel reachability from
// node 0 forwards and backwards, without building a graph (the searches ask
// it for every subtree they may prune).
bool is_strongly_connected(std::size_t nodes, const std::vector<Arc>& arcs);

// The sink components of the condensation: node sets with no arc leaving
// them. Each can move with the twist while the rest stays (the rest moves
// with the opposite twist). Empty iff the graph is strongly connected.
// Each set is sorted; sets are ordered by their smallest node.
std::vector<std::vector<std::size_t>> sink_components(std::size_t nodes, const std::vector<Arc>& arcs);

}  // namespace interlock
