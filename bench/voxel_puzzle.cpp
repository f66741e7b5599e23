// Writes a random voxel puzzle (tests/support/voxel_puzzles.h: region
// growing from random seeds) as a .puz file, for the limits benchmark:
//
//   bench_voxel_puzzle X Y Z PIECES SEED FILE
//
// and prints on stdout the names of the pieces that touch the box's
// boundary, comma-separated (the argument of `--fixed` for a puzzle held by
// its frame).
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "support/voxel_puzzles.h"

int main(int argc, char** argv) {
  if (argc != 7) {
    std::cerr << "usage: bench_voxel_puzzle X Y Z PIECES SEED FILE\n";
    return 2;
  }
  try {
    interlock::testing::RandomPuzzleOptions options;
    options.nx = std::stoul(argv[1]);
    options.ny = std::stoul(argv[2]);
    options.nz = std::stoul(argv[3]);
    options.pieces = std::stoul(argv[4]);
    options.seed = std::stoull(argv[5]);
    const interlock::VoxelGrid grid = interlock::testing::random_voxel_puzzle(options);
    std::ofstream file(argv[6], std::ios::binary);
    file << interlock::testing::puz_text(grid);
    if (!file.flush()) {
      std::cerr << "bench_voxel_puzzle: cannot write " << argv[6] << "\n";
      return 1;
    }
    std::string fixed;
    for (const std::size_t p : interlock::testing::boundary_pieces(grid))
      fixed += (fixed.empty() ? "" : ",") + grid.ids[p];
    std::cout << fixed << "\n";
  } catch (const std::exception& e) {
    std::cerr << "bench_voxel_puzzle: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
