// The local cone's shortcuts against the general method, on hand-made
// meshes: convex and reflex corners and edges, T-junctions, slanted planes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "../../contact/src/local_cone.h"
#include "../../contact/src/plane_view.h"
#include "support/meshes.h"

namespace interlock {
namespace {

using test::box_mesh;
using test::mesh_of;
using test::polygon_prism;

std::array<Rational, 3> at(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

std::vector<std::size_t> faces_through(const Solid& solid, const Vec3& p) {
  std::vector<std::size_t> out;
  for (std::size_t f = 0; f < solid.faces.size(); ++f)
    if (dot(solid.faces[f].normal, p) == solid.faces[f].offset && face_contains(solid, solid.faces[f], p))
      out.push_back(f);
  return out;
}

// Every vertex, every real edge's midpoint and every face's vertex centroid.
std::set<Vec3, Vec3Less> sample_points(const Solid& solid) {
  std::set<Vec3, Vec3Less> out(solid.vertices.begin(), solid.vertices.end());
  for (const auto& [i, j] : solid.edges) out.insert(Rational(1, 2) * (solid.vertices[i] + solid.vertices[j]));
  for (const SolidFace& f : solid.faces) {
    Vec3 sum{Rational(0), Rational(0), Rational(0)};
    for (const std::size_t v : f.loop) sum = sum + solid.vertices[v];
    out.insert(Rational(1, static_cast<long>(f.loop.size())) * sum);
  }
  return out;
}

std::set<Vec3, Vec3Less> as_set(const std::vector<Vec3>& vectors) { return {vectors.begin(), vectors.end()}; }

// The shortcut gives the general method's cells (same order, same inward
// normals) with the same generators, at every sample point; returns how
// many points had three planes (corners), to check the fixture covers them.
std::size_t expect_same_cones(const PartMesh& mesh) {
  const Solid solid = make_solid(mesh);
  std::size_t corners = 0;
  for (const Vec3& p : sample_points(solid)) {
    SCOPED_TRACE(mesh.name + " at " + to_text(p));
    const std::vector<std::size_t> faces = faces_through(solid, p);
    if (faces.empty()) continue;
    const LocalCone fast = local_cone(solid, p, faces, CellSearch::shortcut);
    const LocalCone general = local_cone(solid, p, faces, CellSearch::split);
    EXPECT_EQ(fast.cells.size(), general.cells.size());
    for (std::size_t c = 0; c < std::min(fast.cells.size(), general.cells.size()); ++c) {
      EXPECT_EQ(fast.cells[c].inward, general.cells[c].inward);
      EXPECT_EQ(as_set(fast.cells[c].generators), as_set(general.cells[c].generators));
    }
    EXPECT_EQ(fast.halfspace_normal, general.halfspace_normal);
    if (!fast.cells.empty() && fast.cells[0].inward.size() == 3) ++corners;
  }
  return corners;
}

TEST(LocalCone, CubeCornersAndEdgesMatchTheGeneralMethod) {
  EXPECT_EQ(expect_same_cones(box_mesh("cube", at(0, 0, 0), at(1, 1, 1))), 8u);
}

TEST(LocalCone, ReflexEdgeOfAnLShapeMatchesTheGeneralMethod) {
  // The L's inner corner (1, 1) makes the reflex edge along z.
  const PartMesh l = polygon_prism("L", 2, 0, 1, {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_EQ(expect_same_cones(l), 12u);
}

TEST(LocalCone, ReflexCornerMatchesTheGeneralMethod) {
  // The cube [0,2]^3 without the corner cube [1,2]^3: at (1,1,1) three
  // reflex edges meet and seven of the eight cells are inside.
  std::vector<std::array<long, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
  const auto square = [&](std::array<long, 3> o, std::array<long, 3> u, std::array<long, 3> v) {
    const std::size_t base = points.size();
    for (const auto& [s, t] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{1, 1}, std::pair{0, 1}})
      points.push_back({o[0] + s * u[0] + t * v[0], o[1] + s * u[1] + t * v[1], o[2] + s * u[2] + t * v[2]});
    faces.push_back({base, base + 1, base + 2, base + 3});
  };
  // Unit squares of the outer surface, counter-clockwise from outside.
  for (long a = 0; a < 2; ++a)
    for (long b = 0; b < 2; ++b) {
      square({a, b, 0}, {0, 1, 0}, {1, 0, 0});  // bottom z = 0
      square({0, a, b}, {0, 0, 1}, {0, 1, 0});  // x = 0
      square({a, 0, b}, {1, 0, 0}, {0, 0, 1});  // y = 0
      if (a == 0 || b == 0) {
        square({a, b, 2}, {1, 0, 0}, {0, 1, 0});  // top z = 2
        square({2, a, b}, {0, 1, 0}, {0, 0, 1});  // x = 2
        square({b, 2, a}, {0, 0, 1}, {1, 0, 0});  // y = 2
      }
    }
  // The notch's three inner squares, facing the removed corner cube.
  square({1, 1, 1}, {1, 0, 0}, {0, 1, 0});  // z = 1, up
  square({1, 1, 1}, {0, 1, 0}, {0, 0, 1});  // x = 1, toward +x
  square({1, 1, 1}, {0, 0, 1}, {1, 0, 0});  // y = 1, toward +y
  const PartMesh notched = mesh_of("notched", points, faces);
  const Solid solid = make_solid(notched);
  const Vec3 reflex = at(1, 1, 1);
  const LocalCone cone = local_cone(solid, reflex, faces_through(solid, reflex));
  EXPECT_EQ(cone.cells.size(), 7u);
  EXPECT_GE(expect_same_cones(notched), 8u);
}

TEST(LocalCone, TJunctionPointsMatchTheGeneralMethod) {
  // The block [0,2]x[0,1]x[0,1] with its top split at x = 1; the front and
  // back faces do not list the split points (1,0,1) and (1,1,1).
  PartMesh block;
  block.name = "block";
  block.source = "test";
  for (long x : {0L, 1L, 2L})
    for (long y : {0L, 1L})
      for (long z : {0L, 1L}) block.vertices.push_back({Rational(x), Rational(y), Rational(z)});
  const auto v = [](long x, long y, long z) { return static_cast<std::size_t>(x * 4 + y * 2 + z); };
  block.faces = {{v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)}, {v(1, 0, 1), v(2, 0, 1), v(2, 1, 1), v(1, 1, 1)},
                 {v(0, 0, 0), v(0, 1, 0), v(2, 1, 0), v(2, 0, 0)}, {v(0, 0, 0), v(2, 0, 0), v(2, 0, 1), v(0, 0, 1)},
                 {v(0, 1, 0), v(0, 1, 1), v(2, 1, 1), v(2, 1, 0)}, {v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0)},
                 {v(2, 0, 0), v(2, 1, 0), v(2, 1, 1), v(2, 0, 1)}};
  const Solid solid = make_solid(block);
  const Vec3 t = at(1, 0, 1);
  EXPECT_EQ(faces_through(solid, t).size(), 3u);  // two top squares and the front
  EXPECT_EQ(local_cone(solid, t, faces_through(solid, t)).cells.size(), 1u);
  EXPECT_EQ(expect_same_cones(block), 8u);
}

TEST(LocalCone, SlantedPlanesMatchTheGeneralMethod) {
  // A tetrahedron (corners of three planes that are not axis-aligned) and a
  // square pyramid (four planes at the apex: the general method alone).
  EXPECT_EQ(expect_same_cones(mesh_of("tetrahedron", {{0, 0, 0}, {3, 0, 0}, {0, 2, 0}, {1, 1, 5}},
                                      {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}})),
            4u);
  expect_same_cones(mesh_of("pyramid", {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 1, 3}},
                            {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}));
}

// turn_sign's error-free certificate of zero against exact evaluation, on
// points with short binary coordinates (flagged exact) and thirds (not).
TEST(PlaneView, TurnSignAgreesWithExactEvaluation) {
  std::vector<Vec3> points;
  for (long x = -2; x <= 2; ++x)
    for (long y = -2; y <= 2; ++y) points.push_back({Rational(x, 4), Rational(y * 3, 2), Rational(0)});
  points.push_back({Rational(1, 3), Rational(2, 3), Rational(0)});
  points.push_back({Rational(1, 1024), Rational(3, 1024), Rational(0)});
  const auto view = [](const Vec3& p) {
    const bool exact = p[0].denominator() != Rational(3) && p[1].denominator() != Rational(3);
    return project(p, {p[0].to_double(), p[1].to_double(), p[2].to_double()}, exact, 2);
  };
  for (const Vec3& o : points)
    for (const Vec3& a : points)
      for (const Vec3& b : points) {
        const int exact = ((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])).sign();
        ASSERT_EQ(turn_sign(view(o), view(a), view(b)), exact) << to_text(o) << to_text(a) << to_text(b);
      }
}

// plane_side certifies vertices on a face's plane without exact arithmetic
// and still agrees with it.
TEST(PlaneView, PlaneSideAgreesWithExactEvaluation) {
  const Solid a =
      make_solid(box_mesh("a", {Rational(0), Rational(0), Rational(0)}, {Rational(1, 2), Rational(3, 4), Rational(1)}));
  const Solid b = make_solid(
      box_mesh("b", {Rational(1, 2), Rational(-1, 4), Rational(1, 3)}, {Rational(1), Rational(3, 4), Rational(5, 3)}));
  for (const Solid* s : {&a, &b})
    for (const Solid* t : {&a, &b})
      for (const SolidFace& f : t->faces)
        for (std::size_t v = 0; v < s->vertices.size(); ++v)
          EXPECT_EQ(plane_side(f, *s, v), (dot(f.normal, s->vertices[v]) - f.offset).sign());
}

}  // namespace
}  // namespace interlock
