// Small exact meshes for the tests: boxes and voxel parts.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "interlock/model/mesh.h"
#include "interlock/model/voxel_grid.h"

namespace interlock::test {

inline Vec3 point3(const Rational& x, const Rational& y, const Rational& z) { return {x, y, z}; }

// The box [lo, hi] as six outward quads.
inline PartMesh box_mesh(const std::string& name, const std::array<Rational, 3>& lo,
                         const std::array<Rational, 3>& hi) {
  PartMesh m;
  m.name = name;
  m.source = "test box " + name;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(point3(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]));
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

// Part `id` (1-based cell value) of a voxel grid as the unit squares of its
// cubes' faces that do not face another cube of the same part.
inline PartMesh voxel_part_mesh(const VoxelGrid& grid, std::size_t id) {
  PartMesh m;
  m.name = grid.ids[id - 1];
  m.source = "voxel part " + m.name;
  const auto owner = [&](long x, long y, long z) -> std::size_t {
    if (x < 0 || y < 0 || z < 0 || x >= static_cast<long>(grid.nx) || y >= static_cast<long>(grid.ny) ||
        z >= static_cast<long>(grid.nz))
      return 0;
    return grid.at(x, y, z);
  };
  for (long z = 0; z < static_cast<long>(grid.nz); ++z)
    for (long y = 0; y < static_cast<long>(grid.ny); ++y)
      for (long x = 0; x < static_cast<long>(grid.nx); ++x) {
        if (owner(x, y, z) != id) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side) {
            long n[3] = {x, y, z};
            n[axis] += side ? 1 : -1;
            if (owner(n[0], n[1], n[2]) == id) continue;
            // The square at coordinate c[axis] = cell + side, counter-clockwise seen from outside.
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            std::array<std::array<long, 3>, 4> corners;
            const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
            for (int k = 0; k < 4; ++k) {
              std::array<long, 3> c = {x, y, z};
              c[axis] += side;
              c[u] += du[k];
              c[v] += dv[k];
              corners[k] = c;
            }
            if (!side) std::swap(corners[1], corners[3]);
            std::vector<std::size_t> face;
            for (const auto& c : corners) {
              face.push_back(m.vertices.size());
              m.vertices.push_back(point3(Rational(c[0]), Rational(c[1]), Rational(c[2])));
            }
            m.faces.push_back(face);
          }
      }
  return m;
}

}  // namespace interlock::test

namespace interlock::test {

// A mesh from integer coordinates and faces (counter-clockwise from outside).
inline PartMesh mesh_of(const std::string& name, const std::vector<std::array<long, 3>>& points,
                        const std::vector<std::vector<std::size_t>>& faces) {
  PartMesh m;
  m.name = name;
  m.source = "test mesh " + name;
  for (const auto& p : points) m.vertices.push_back(point3(Rational(p[0]), Rational(p[1]), Rational(p[2])));
  m.faces = faces;
  return m;
}

// The prism over the triangle (a, b, c) (counter-clockwise in the (u, v)
// plane) along axis `along` from lo to hi; u, v are the other two axes in
// cyclic order.
inline PartMesh triangular_prism(const std::string& name, int along, long lo, long hi,
                                 const std::array<std::array<long, 2>, 3>& triangle) {
  std::vector<std::array<long, 3>> points;
  for (const long t : {lo, hi})
    for (const auto& uv : triangle) {
      std::array<long, 3> p{};
      p[along] = t;
      p[(along + 1) % 3] = uv[0];
      p[(along + 2) % 3] = uv[1];
      points.push_back(p);
    }
  return mesh_of(name, points, {{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}});
}

// The prism over a simple polygon (counter-clockwise in the (u, v) plane, it
// may be non-convex), as triangular_prism: the polygon's faces at lo and hi
// (one face each) and one quad per polygon edge.
inline PartMesh polygon_prism(const std::string& name, int along, long lo, long hi,
                              const std::vector<std::array<long, 2>>& polygon) {
  std::vector<std::array<long, 3>> points;
  for (const long t : {lo, hi})
    for (const auto& uv : polygon) {
      std::array<long, 3> p{};
      p[along] = t;
      p[(along + 1) % 3] = uv[0];
      p[(along + 2) % 3] = uv[1];
      points.push_back(p);
    }
  const std::size_t n = polygon.size();
  std::vector<std::vector<std::size_t>> faces(2);
  for (std::size_t i = 0; i < n; ++i) {
    faces[0].push_back((n - i) % n);  // seen from below lo: clockwise in (u, v)
    faces[1].push_back(n + i);
    faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  }
  return mesh_of(name, points, faces);
}

}  // namespace interlock::test
