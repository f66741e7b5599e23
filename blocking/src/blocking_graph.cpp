#include "interlock/blocking/blocking_graph.h"

#include <algorithm>
#include <cstdint>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

namespace interlock {

std::pair<std::vector<std::size_t>, std::size_t> strong_components_of(std::size_t nodes, const std::vector<Arc>& arcs) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph graph(nodes);
  for (const Arc& arc : arcs) boost::add_edge(arc.first, arc.second, graph);
  std::vector<std::size_t> component(nodes);
  const std::size_t count = nodes == 0 ? 0 : boost::strong_components(graph, component.data());
  return {component, count};
}

namespace {

// Whether node 0 reaches every node; row v of `adjacency` (words bits each)
// is the set of v's successors.
bool reaches_all(const std::vector<std::uint64_t>& adjacency, std::size_t nodes, std::size_t words) {
  std::vector<std::uint64_t> seen(words, 0);
  std::vector<std::size_t> stack = {0};
  seen[0] = 1;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    for (std::size_t w = 0; w < words; ++w) {
      std::uint64_t fresh = adjacency[v * words + w] & ~seen[w];
      seen[w] |= fresh;
      for (; fresh != 0; fresh &= fresh - 1) {
        stack.push_back(w * 64 + static_cast<std::size_t>(__builtin_ctzll(fresh)));
        ++reached;
      }
    }
  }
  return reached == nodes;
}

}  // namespace

bool is_strongly_connected(std::size_t nodes, const std::vector<Arc>& arcs) {
  if (nodes <= 1) return true;
  const std::size_t words = (nodes + 63) / 64;
  std::vector<std::uint64_t> successors(nodes * words, 0), predecessors(nodes * words, 0);
  for (const Arc& arc : arcs) {
    successors[arc.first * words + arc.second / 64] |= 1ull << (arc.second % 64);
    predecessors[arc.second * words + arc.first / 64] |= 1ull << (arc.first % 64);
  }
  return reaches_all(successors, nodes, words) && reaches_all(predecessors, nodes, words);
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
