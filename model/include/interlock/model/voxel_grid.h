// A voxel puzzle: a box of unit cells, each empty or owned by one part.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace interlock {

// Cell (x, y, z), 0 <= x < nx, 0 <= y < ny, 0 <= z < nz, is the closed unit
// cube [x, x+1] x [y, y+1] x [z, z+1]; its value is
//   cells[x + nx * (y + ny * z)]      (x fastest, then y, then z)
// with 0 = empty and k > 0 = the part named ids[k - 1].
//
// `ids` are the names of the parts. The .puz reader (io/puz_reader.h) fills
// them with the distinct nonzero part numbers of the file as written ("007"
// stays "007"; one number written two ways is an error), sorted numerically,
// so part index k - 1 is the k-th smallest number and the order does not
// depend on the file's layout.
// Other producers may use any distinct names; consumers rely only on
//   cells.size() == nx * ny * nz  and  every value <= ids.size().
struct VoxelGrid {
  std::size_t nx = 0;
  std::size_t ny = 0;
  std::size_t nz = 0;
  std::vector<std::string> ids;
  std::vector<std::size_t> cells;

  std::size_t index(std::size_t x, std::size_t y, std::size_t z) const { return x + nx * (y + ny * z); }
  std::size_t at(std::size_t x, std::size_t y, std::size_t z) const { return cells[index(x, y, z)]; }
};

}  // namespace interlock
