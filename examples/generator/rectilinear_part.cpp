#include "rectilinear_part.h"

#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>

namespace interlock::examples {
namespace {

using Index = std::array<std::size_t, 3>;

bool contains(const Box& box, const Vector& point) {
  for (std::size_t axis = 0; axis < 3; ++axis)
    if (point[axis] < box.lo[axis] || point[axis] > box.hi[axis]) return false;
  return true;
}

// The solid/empty pattern of the grid cells, looked up by cell index; cells
// outside the grid are empty.
class CellGrid {
 public:
  CellGrid(const std::vector<Box>& solids, const std::vector<Box>& holes) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      for (const auto* boxes : {&solids, &holes})
        for (const Box& b : *boxes) {
          lines_[axis].push_back(b.lo[axis]);
          lines_[axis].push_back(b.hi[axis]);
        }
      std::sort(lines_[axis].begin(), lines_[axis].end());
      lines_[axis].erase(std::unique(lines_[axis].begin(), lines_[axis].end()), lines_[axis].end());
    }
    solid_.resize(cells(0) * cells(1) * cells(2));
    for (std::size_t i = 0; i < cells(0); ++i)
      for (std::size_t j = 0; j < cells(1); ++j)
        for (std::size_t k = 0; k < cells(2); ++k) {
          // A cell lies wholly inside or outside each box: test its centre.
          const Vector centre = {(line(0, i) + line(0, i + 1)) / 2, (line(1, j) + line(1, j + 1)) / 2,
                                 (line(2, k) + line(2, k + 1)) / 2};
          const auto inside = [&](const Box& b) { return contains(b, centre); };
          solid_[flat({i, j, k})] =
              std::any_of(solids.begin(), solids.end(), inside) && std::none_of(holes.begin(), holes.end(), inside);
        }
  }

  std::size_t cells(std::size_t axis) const { return lines_[axis].empty() ? 0 : lines_[axis].size() - 1; }
  const Rational& line(std::size_t axis, std::size_t i) const { return lines_[axis][i]; }

  // Cell index `cell` moved by `step` (-1, 0, +1) per axis; solid or not.
  bool solid(const Index& cell, const std::array<int, 3>& step = {0, 0, 0}) const {
    Index moved;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const long m = static_cast<long>(cell[axis]) + step[axis];
      if (m < 0 || m >= static_cast<long>(cells(axis))) return false;
      moved[axis] = static_cast<std::size_t>(m);
    }
    return solid_[flat(moved)];
  }

 private:
  std::size_t flat(const Index& c) const { return (c[0] * cells(1) + c[1]) * cells(2) + c[2]; }

  std::array<std::vector<Rational>, 3> lines_;
  std::vector<bool> solid_;
};

// Throws if some grid edge has solid cells only on one diagonal around it.
void check_manifold_edges(const CellGrid& grid, const std::string& name) {
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const std::size_t b = (axis + 1) % 3, c = (axis + 2) % 3;
    for (std::size_t i = 0; i < grid.cells(0); ++i)
      for (std::size_t j = 0; j < grid.cells(1); ++j)
        for (std::size_t k = 0; k < grid.cells(2); ++k) {
          // The edge along `axis` at the upper b and c corner of cell (i, j, k).
          std::array<int, 3> db{0, 0, 0}, dc{0, 0, 0}, dbc{0, 0, 0};
          db[b] = 1;
          dc[c] = 1;
          dbc[b] = dbc[c] = 1;
          const Index cell{i, j, k};
          const bool here = grid.solid(cell), across = grid.solid(cell, dbc);
          const bool side_b = grid.solid(cell, db), side_c = grid.solid(cell, dc);
          if (here == across && side_b == side_c && here != side_b)
            throw std::invalid_argument(name + ": two cells of the part meet only along an edge");
        }
  }
}

}  // namespace

PartMesh rectilinear_part(const std::string& name, const std::vector<Box>& solids, const std::vector<Box>& holes) {
  const CellGrid grid(solids, holes);
  check_manifold_edges(grid, name);
  PartMesh mesh;
  mesh.name = name;
  mesh.source = "example part " + name;
  std::map<Index, std::size_t> vertex_of;  // grid point -> vertex, in order of first use
  const auto vertex = [&](const Index& point) {
    const auto [it, added] = vertex_of.emplace(point, mesh.vertices.size());
    if (added) mesh.vertices.push_back({grid.line(0, point[0]), grid.line(1, point[1]), grid.line(2, point[2])});
    return it->second;
  };
  for (std::size_t i = 0; i < grid.cells(0); ++i)
    for (std::size_t j = 0; j < grid.cells(1); ++j)
      for (std::size_t k = 0; k < grid.cells(2); ++k) {
        const Index cell{i, j, k};
        if (!grid.solid(cell)) continue;
        for (std::size_t axis = 0; axis < 3; ++axis)
          for (const int side : {-1, 1}) {
            std::array<int, 3> step{0, 0, 0};
            step[axis] = side;
            if (grid.solid(cell, step)) continue;
            // Corners of the exposed face counter-clockwise about the outward
            // normal: e_b x e_c = e_axis for the cyclically next axes b, c.
            const std::size_t b = (axis + 1) % 3, c = (axis + 2) % 3;
            Index corner = cell;
            corner[axis] += side > 0 ? 1 : 0;
            std::vector<std::size_t> face;
            for (const auto& [db, dc] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
              Index p = corner;
              p[b] += db;
              p[c] += dc;
              face.push_back(vertex(p));
            }
            if (side < 0) std::reverse(face.begin(), face.end());
            mesh.faces.push_back(face);
          }
      }
  if (mesh.faces.empty()) throw std::invalid_argument(name + ": the boxes leave no solid");
  return mesh;
}

}  // namespace interlock::examples
