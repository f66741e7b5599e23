// Random voxel puzzles by region growing: `pieces` seeds drawn among the
// cells of an nx x ny x nz box, then the pieces grow breadth first, all at
// once (a queue of (cell, piece) candidates, each a neighbour across a face
// of a cell the piece owns; the first to reach a cell claims it). Every cell
// ends up in some piece (the box is face-connected) and every piece is
// face-connected: roughly the cells nearest to each seed. Deterministic: the
// generator and the draws are our own, so a seed gives the same puzzle on
// every platform and standard library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "interlock/model/voxel_grid.h"

namespace interlock::testing {

// splitmix64: tiny, fast and the same everywhere.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform enough in [0, n) for n far below 2^64.
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

struct RandomPuzzleOptions {
  std::size_t nx = 4, ny = 4, nz = 4;
  std::size_t pieces = 8;  // at most nx * ny * nz
  std::uint64_t seed = 1;
};

// Parts are named "1".."pieces" by seed order (ids sorted numerically).
inline VoxelGrid random_voxel_puzzle(const RandomPuzzleOptions& options) {
  VoxelGrid grid;
  grid.nx = options.nx;
  grid.ny = options.ny;
  grid.nz = options.nz;
  const std::size_t total = grid.nx * grid.ny * grid.nz;
  grid.cells.assign(total, 0);
  SplitMix64 rng(options.seed);
  // The seeds: a partial Fisher-Yates shuffle of the cell indices.
  std::vector<std::size_t> order(total);
  for (std::size_t i = 0; i < total; ++i) order[i] = i;
  std::vector<std::pair<std::size_t, std::size_t>> pending;  // (cell, piece)
  const std::size_t steps[3] = {1, grid.nx, grid.nx * grid.ny};
  const std::size_t sizes[3] = {grid.nx, grid.ny, grid.nz};
  const auto claim = [&](std::size_t cell, std::size_t piece) {
    grid.cells[cell] = piece;
    for (int axis = 0; axis < 3; ++axis) {
      const std::size_t coordinate = cell / steps[axis] % sizes[axis];
      if (coordinate > 0 && grid.cells[cell - steps[axis]] == 0) pending.emplace_back(cell - steps[axis], piece);
      if (coordinate + 1 < sizes[axis] && grid.cells[cell + steps[axis]] == 0)
        pending.emplace_back(cell + steps[axis], piece);
    }
  };
  for (std::size_t k = 0; k < options.pieces && k < total; ++k) {
    std::swap(order[k], order[k + rng.below(total - k)]);
    grid.ids.push_back(std::to_string(k + 1));
    claim(order[k], k + 1);
  }
  for (std::size_t next = 0; next < pending.size(); ++next) {
    const auto [cell, piece] = pending[next];
    if (grid.cells[cell] == 0) claim(cell, piece);
  }
  return grid;
}

// The pieces (0-based part indices) with a cell on the box's boundary.
inline std::vector<std::size_t> boundary_pieces(const VoxelGrid& grid) {
  std::vector<bool> on_boundary(grid.ids.size(), false);
  for (std::size_t z = 0; z < grid.nz; ++z)
    for (std::size_t y = 0; y < grid.ny; ++y)
      for (std::size_t x = 0; x < grid.nx; ++x) {
        const bool boundary = x == 0 || y == 0 || z == 0 || x + 1 == grid.nx || y + 1 == grid.ny || z + 1 == grid.nz;
        const std::size_t v = grid.at(x, y, z);
        if (boundary && v != 0) on_boundary[v - 1] = true;
      }
  std::vector<std::size_t> pieces;
  for (std::size_t p = 0; p < on_boundary.size(); ++p)
    if (on_boundary[p]) pieces.push_back(p);
  return pieces;
}

// The grid as a .puz file (header, then z layers of y rows of x ids).
inline std::string puz_text(const VoxelGrid& grid) {
  std::string text = std::to_string(grid.nx) + " " + std::to_string(grid.ny) + " " + std::to_string(grid.nz) + "\n";
  for (std::size_t z = 0; z < grid.nz; ++z) {
    for (std::size_t y = 0; y < grid.ny; ++y)
      for (std::size_t x = 0; x < grid.nx; ++x) {
        const std::size_t v = grid.at(x, y, z);
        text += v == 0 ? "0" : grid.ids[v - 1];
        text += x + 1 == grid.nx ? "\n" : " ";
      }
    text += "\n";
  }
  return text;
}

}  // namespace interlock::testing
