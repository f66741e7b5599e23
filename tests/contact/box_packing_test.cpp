// Property test: random box packings (guillotine cuts of a box, some pieces
// removed), each box one part meshed as six quads whose faces carry other
// boxes' corners in their interiors, against the voxel analysis of the same
// packing on the unit grid. Regular rows must be identical sets, and the
// decisions must agree for translations and for rigid motions (both bounds),
// with and without some boxes glued into one body.
#include <gtest/gtest.h>

#include <array>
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

namespace interlock {
namespace {

using Box = std::array<long, 6>;  // x0 y0 z0 x1 y1 z1

void cut(std::mt19937& rng, const Box& box, int depth, std::vector<Box>& out) {
  std::vector<int> axes;
  for (int k = 0; k < 3; ++k)
    if (box[3 + k] - box[k] >= 2) axes.push_back(k);
  if (axes.empty() || depth == 0 || rng() % 5 == 0) {
    out.push_back(box);
    return;
  }
  const int k = axes[rng() % axes.size()];
  const long at = box[k] + 1 + static_cast<long>(rng() % static_cast<unsigned long>(box[3 + k] - box[k] - 1));
  Box low = box, high = box;
  low[3 + k] = at;
  high[k] = at;
  cut(rng, low, depth - 1, out);
  cut(rng, high, depth - 1, out);
}

TEST(BoxPackings, AgreeWithTheVoxelAnalysis) {
  std::mt19937 rng(7);
  testing::CrosscheckTally tally;
  for (int trial = 0; trial < 50; ++trial) {
    const Box whole{
        0, 0, 0, 2 + static_cast<long>(rng() % 4), 2 + static_cast<long>(rng() % 3), 1 + static_cast<long>(rng() % 3)};
    std::vector<Box> pieces;
    cut(rng, whole, 5, pieces);
    std::vector<Box> boxes;
    for (const Box& b : pieces)
      if (rng() % 6 != 0) boxes.push_back(b);
    if (boxes.size() < 2) continue;
    VoxelGrid grid;
    grid.nx = static_cast<std::size_t>(whole[3]);
    grid.ny = static_cast<std::size_t>(whole[4]);
    grid.nz = static_cast<std::size_t>(whole[5]);
    grid.cells.assign(grid.nx * grid.ny * grid.nz, 0);
    std::vector<PartMesh> meshes;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Box& b = boxes[i];
      grid.ids.push_back("B" + std::to_string(i));
      for (long z = b[2]; z < b[5]; ++z)
        for (long y = b[1]; y < b[4]; ++y)
          for (long x = b[0]; x < b[3]; ++x) grid.cells[grid.index(x, y, z)] = i + 1;
      meshes.push_back(test::box_mesh(grid.ids.back(), {Rational(b[0]), Rational(b[1]), Rational(b[2])},
                                      {Rational(b[3]), Rational(b[4]), Rational(b[5])}));
    }
    // Guillotine packings always come apart; on odd trials two bodies, each
    // a random union of boxes (non-convex), make interlocked cases too.
    const auto groups = [&]() -> std::vector<std::vector<std::size_t>> {
      if (trial % 2 == 0) return {};
      std::vector<std::size_t> first, second;
      for (std::size_t b = 0; b < boxes.size(); ++b) ((rng() & 1) ? first : second).push_back(b);
      if (first.empty() || second.empty()) return {};
      return {first, second};
    };
    testing::expect_mesh_matches_voxel(meshes, grid, groups, "trial " + std::to_string(trial), tally);
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(tally.decisions, 100u);
  EXPECT_GT(tally.unions, 10u);      // degenerate contacts occurred
  EXPECT_GT(tally.interlocked, 0u);  // both answers occur
  std::printf("%zu decisions, %zu interlocked, %zu union contacts\n", tally.decisions, tally.interlocked, tally.unions);
}

}  // namespace
}  // namespace interlock
