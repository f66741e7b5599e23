// Property test: random voxel puzzles, meshed as unit squares (many coplanar
// faces, non-manifold edges where a part's cubes meet diagonally), analysed
// by the general polyhedral contact analysis, against the voxel analysis
// (cube-pair adjacency, an independent and much simpler method). The
// regular rows must be the same sets and the decisions must agree, for
// translations and for rigid motions under both bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "interlock/blocking/partition.h"
#include "interlock/contact/polyhedral_contacts.h"
#include "interlock/contact/voxel_contacts.h"
#include "support/meshes.h"
#include "support/voxel_crosscheck.h"
#include "support/voxel_puzzles.h"

namespace interlock {
namespace {

VoxelGrid random_grid(std::mt19937& rng, std::size_t parts) {
  VoxelGrid grid;
  grid.nx = 2 + rng() % 3;
  grid.ny = 2 + rng() % 2;
  grid.nz = 1 + rng() % 3;
  for (std::size_t k = 1; k <= parts; ++k) grid.ids.push_back("P" + std::to_string(k));
  grid.cells.resize(grid.nx * grid.ny * grid.nz);
  for (std::size_t& cell : grid.cells) cell = rng() % 4 == 0 ? 0 : 1 + rng() % parts;
  return grid;
}

std::vector<PartMesh> meshes_of(const VoxelGrid& grid) {
  std::vector<PartMesh> parts;
  for (std::size_t id = 1; id <= grid.ids.size(); ++id) parts.push_back(test::voxel_part_mesh(grid, id));
  return parts;
}

TEST(MeshVsVoxel, RandomPuzzlesAgree) {
  std::mt19937 rng(20261213);
  testing::CrosscheckTally tally;
  for (int trial = 0; trial < 60; ++trial) {
    const VoxelGrid grid = random_grid(rng, 2 + trial % 3);
    // Every part must exist for both analyses to name the same parts.
    std::vector<bool> present(grid.ids.size() + 1, false);
    for (std::size_t c : grid.cells) present[c] = true;
    if (std::count(present.begin() + 1, present.end(), true) != static_cast<long>(grid.ids.size())) continue;
    const std::vector<PartMesh> parts = meshes_of(grid);
    testing::expect_mesh_matches_voxel(
        parts, grid, [] { return std::vector<std::vector<std::size_t>>{}; }, "trial " + std::to_string(trial), tally);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(tally.decisions, 75u);
  EXPECT_GT(tally.interlocked, 5u);  // both answers occur
  EXPECT_GT(tally.unions, 20u);      // the degenerate contacts were exercised
  std::printf("compared %zu decisions, %zu interlocked, %zu union contacts\n", tally.decisions, tally.interlocked,
              tally.unions);
}

// Puzzles filled by region growing (the bench's family, small): every cell
// owned, pieces meeting along many edges and vertices of three or more parts.
TEST(MeshVsVoxel, RegionGrownPuzzlesAgree) {
  testing::CrosscheckTally tally;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    testing::RandomPuzzleOptions options;
    options.nx = 4;
    options.ny = 3;
    options.nz = 3;
    options.pieces = 4 + seed % 3;
    options.seed = seed;
    const VoxelGrid grid = testing::random_voxel_puzzle(options);
    testing::expect_mesh_matches_voxel(
        meshes_of(grid), grid, [] { return std::vector<std::vector<std::size_t>>{}; }, "seed " + std::to_string(seed),
        tally);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_EQ(tally.decisions, 8u * 3u);
  EXPECT_GT(tally.unions, 20u);
}

}  // namespace
}  // namespace interlock
