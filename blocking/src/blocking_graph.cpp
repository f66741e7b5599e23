#include "interlock/blocking/blocking_graph.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

namespace interlock {

std::pair<std::vector<std::size_t>, std::size_t> strong_components_of(std::size_t nodes,
                                                                      const std::vector<Arc>& arcs) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph graph(nodes);
  for (const Arc& arc : arcs) boost::add_edge(arc.first, arc.second, graph);
  std::vector<std::size_t> component(nodes);
  const std::size_t count = nodes == 0 ? 0 : boost::strong_components(graph, component.data());
  return {component, count};
}

std::vector<std::vector<std::size_t>> sink_components(std::size_t nodes, const std::vector<Arc>& arcs) {
  const auto [component, count] = strong_components_of(nodes, arcs);
  if (count <= 1) return {};
  std::vector<bool> has_exit(count, false);
  for (const Arc& arc : arcs)
    if (component[arc.first] != component[arc.second]) has_exit[component[arc.first]] = true;
  std::vector<std::vector<std::size_t>> members(count);
  for (std::size_t v = 0; v < nodes; ++v) members[component[v]].push_back(v);
  std::vector<std::vector<std::size_t>> sinks;
  for (std::size_t c = 0; c < count; ++c)
    if (!has_exit[c]) sinks.push_back(members[c]);
  std::sort(sinks.begin(), sinks.end());
  return sinks;
}

}  // namespace interlock
