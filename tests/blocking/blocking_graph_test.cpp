#include "interlock/blocking/blocking_graph.h"

#include <gtest/gtest.h>

#include <random>

namespace interlock {
namespace {

TEST(BlockingGraph, SinkComponents) {
  // 0 <-> 1 -> 2 <-> 3: the sink is {2, 3}.
  EXPECT_EQ(sink_components(4, {{0, 1}, {1, 0}, {1, 2}, {2, 3}, {3, 2}}),
            (std::vector<std::vector<std::size_t>>{{2, 3}}));
  EXPECT_TRUE(sink_components(3, {{0, 1}, {1, 2}, {2, 0}}).empty());
  EXPECT_EQ(sink_components(3, {}).size(), 3u);
}

TEST(BlockingGraph, StrongConnectivityOfSmallGraphs) {
  EXPECT_TRUE(is_strongly_connected(0, {}));
  EXPECT_TRUE(is_strongly_connected(1, {}));
  EXPECT_TRUE(is_strongly_connected(1, {{0, 0}}));
  EXPECT_FALSE(is_strongly_connected(2, {{0, 1}}));
  EXPECT_TRUE(is_strongly_connected(2, {{0, 1}, {1, 0}}));
  EXPECT_TRUE(is_strongly_connected(3, {{0, 1}, {1, 2}, {2, 0}}));
  EXPECT_FALSE(is_strongly_connected(3, {{0, 1}, {1, 0}, {2, 0}}));  // 2 is not reached
  EXPECT_FALSE(is_strongly_connected(3, {{0, 1}, {1, 0}, {0, 2}}));  // 2 reaches nothing
}

// The bit-parallel test against the Tarjan components of Boost.Graph, on
// random graphs of up to 150 nodes (several 64-bit words per row), with
// repeated arcs and loops, sparse and dense.
TEST(BlockingGraph, StrongConnectivityAgreesWithSinkComponents) {
  std::mt19937 rng(5);
  std::size_t connected = 0, trials = 0;
  for (const std::size_t nodes : {2, 3, 5, 16, 63, 64, 65, 130, 150}) {
    for (int trial = 0; trial < 60; ++trial, ++trials) {
      // About (1 + trial % 4) arcs per node in a random cycle-rich pattern.
      std::vector<Arc> arcs;
      const std::size_t count = nodes * (1 + static_cast<std::size_t>(trial % 4));
      for (std::size_t i = 0; i < count; ++i) arcs.emplace_back(rng() % nodes, rng() % nodes);
      if (trial % 3 == 0)  // a Hamiltonian cycle, sometimes with one arc missing
        for (std::size_t v = 0; v + (trial % 2) < nodes; ++v) arcs.emplace_back(v, (v + 1) % nodes);
      const bool expected = sink_components(nodes, arcs).empty();
      ASSERT_EQ(is_strongly_connected(nodes, arcs), expected) << nodes << " nodes, trial " << trial;
      connected += expected;
    }
  }
  EXPECT_GT(connected, trials / 10);  // both answers occur often
  EXPECT_LT(connected, trials - trials / 10);
}

}  // namespace
}  // namespace interlock
