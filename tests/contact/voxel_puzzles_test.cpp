// The region-growing generator of random voxel puzzles (tests/support), and
// the voxel contacts of its puzzles: counts that hold by construction.
#include <gtest/gtest.h>

#include <cstddef>
#include <numeric>
#include <vector>

#include "interlock/contact/voxel_contacts.h"
#include "support/voxel_puzzles.h"

namespace interlock {
namespace {

testing::RandomPuzzleOptions puzzle(std::size_t n, std::size_t pieces, std::uint64_t seed) {
  testing::RandomPuzzleOptions options;
  options.nx = n;
  options.ny = n + 1;
  options.nz = n + 2;
  options.pieces = pieces;
  options.seed = seed;
  return options;
}

// The cells of `piece` reachable across faces from its first cell.
std::size_t connected_cells(const VoxelGrid& grid, std::size_t piece) {
  std::vector<bool> seen(grid.cells.size(), false);
  std::vector<std::size_t> stack;
  for (std::size_t c = 0; c < grid.cells.size() && stack.empty(); ++c)
    if (grid.cells[c] == piece) stack.push_back(c), seen[c] = true;
  std::size_t count = 0;
  const std::size_t steps[3] = {1, grid.nx, grid.nx * grid.ny};
  const std::size_t sizes[3] = {grid.nx, grid.ny, grid.nz};
  while (!stack.empty()) {
    const std::size_t c = stack.back();
    stack.pop_back();
    ++count;
    for (int axis = 0; axis < 3; ++axis) {
      const std::size_t coordinate = c / steps[axis] % sizes[axis];
      for (const bool up : {false, true}) {
        if (up ? coordinate + 1 == sizes[axis] : coordinate == 0) continue;
        const std::size_t e = up ? c + steps[axis] : c - steps[axis];
        if (!seen[e] && grid.cells[e] == piece) stack.push_back(e), seen[e] = true;
      }
    }
  }
  return count;
}

TEST(VoxelPuzzles, PiecesFillTheBoxAndAreFaceConnected) {
  const VoxelGrid grid = testing::random_voxel_puzzle(puzzle(5, 20, 3));
  ASSERT_EQ(grid.cells.size(), 5u * 6u * 7u);
  ASSERT_EQ(grid.ids.size(), 20u);
  std::vector<std::size_t> size(21, 0);
  for (const std::size_t v : grid.cells) ++size[v];
  EXPECT_EQ(size[0], 0u);
  for (std::size_t piece = 1; piece <= 20; ++piece) {
    EXPECT_GT(size[piece], 0u) << piece;
    EXPECT_EQ(connected_cells(grid, piece), size[piece]) << piece;
  }
}

TEST(VoxelPuzzles, ASeedGivesOnePuzzle) {
  EXPECT_EQ(testing::random_voxel_puzzle(puzzle(4, 9, 7)).cells, testing::random_voxel_puzzle(puzzle(4, 9, 7)).cells);
  EXPECT_NE(testing::random_voxel_puzzle(puzzle(4, 9, 7)).cells, testing::random_voxel_puzzle(puzzle(4, 9, 8)).cells);
}

TEST(VoxelPuzzles, BoundaryPiecesAreThoseWithACellOnTheBox) {
  VoxelGrid grid;
  grid.nx = grid.ny = grid.nz = 3;
  grid.ids = {"1", "2"};
  grid.cells.assign(27, 1);
  grid.cells[grid.index(1, 1, 1)] = 2;  // the centre
  EXPECT_EQ(testing::boundary_pieces(grid), (std::vector<std::size_t>{0}));
  grid.cells[grid.index(1, 1, 0)] = 2;
  EXPECT_EQ(testing::boundary_pieces(grid), (std::vector<std::size_t>{0, 1}));
}

// Counts by construction: every cube pair of different parts is counted
// once; under the inner bound every union key has exactly one source (its
// point and offset determine the cube pair), under the outer one an edge's
// two ends are keys of their own, shared only by two collinear edge pairs.
TEST(VoxelPuzzles, UnionCountsAddUp) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const VoxelGrid grid = testing::random_voxel_puzzle(puzzle(6, 30, seed));
    for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
      const VoxelContacts r = voxel_contacts(grid, bound);
      const VoxelContactStats& s = r.stats;
      const std::size_t instances = s.vertex_pairs + s.edge_pairs * (bound == ContactBound::outer ? 2 : 1);
      const std::size_t kept = r.assembly.union_contacts.size();
      EXPECT_EQ(instances, s.merged_unions + s.implied_unions + s.dominated_unions + kept) << seed;
      std::size_t sources = 0;
      for (const UnionContactInfo& info : r.union_info) {
        sources += info.sources.size();
        EXPECT_LE(info.sources.size(), bound == ContactBound::outer ? 2u : 1u);
      }
      EXPECT_LE(sources, instances);
      if (bound == ContactBound::inner) {
        EXPECT_EQ(s.merged_unions, 0u);
      }
      EXPECT_GT(kept, 0u);
    }
  }
}

}  // namespace
}  // namespace interlock
