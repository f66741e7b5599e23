// The per-pair counts of contact kinds (ContactKinds), on shapes whose
// contacts are known by looking at them.
#include <gtest/gtest.h>

#include "interlock/contact/polyhedral_contacts.h"
#include "support/meshes.h"

namespace interlock {
namespace {

using test::box_mesh;
using test::mesh_of;
using test::triangular_prism;

std::array<Rational, 3> at(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

// The kinds of the one pair in contact.
ContactKinds kinds_of(const std::vector<PartMesh>& parts) {
  const ContactAnalysis c = polyhedral_contacts(parts, {});
  EXPECT_EQ(c.pairs.size(), 1u);
  if (c.pairs.empty()) return {};
  EXPECT_TRUE(c.pairs[0].kinds_recorded);
  return c.pairs[0].kinds;
}

// Every count, in declaration order, so that one comparison checks them all.
std::vector<std::size_t> counts(const ContactKinds& k) {
  return {k.regions,
          k.face_face_polygons,
          k.face_face_vertices,
          k.edge_face,
          k.vertex_face,
          k.crossing_edge_edge,
          k.collinear_edge_edge,
          k.vertex_edge,
          k.vertex_vertex,
          k.other};
}

ContactKinds only_region_with(std::size_t ContactKinds::*kind) {
  ContactKinds k;
  k.regions = 1;
  k.*kind = 1;
  return k;
}

const PartMesh kTable = box_mesh("table", at(0, 0, -1), at(4, 4, 0));
// Apex at the origin, opening upwards.
const PartMesh kUpperPyramid = mesh_of("upper", {{0, 0, 0}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
                                       {{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 1, 4}, {1, 2, 3, 4}});

TEST(ContactKindCounts, CubeOnCubeIsOneFaceFacePolygonWithFourVertices) {
  ContactKinds expected;
  expected.regions = 1;
  expected.face_face_polygons = 1;
  expected.face_face_vertices = 4;
  EXPECT_EQ(counts(kinds_of({box_mesh("top", at(0, 0, 1), at(1, 1, 2)), box_mesh("bottom", at(0, 0, 0), at(1, 1, 1))})),
            counts(expected));
  // Inside a bigger face: the same.
  EXPECT_EQ(counts(kinds_of({box_mesh("top", at(1, 1, 0), at(3, 3, 1)), kTable})), counts(expected));
}

TEST(ContactKindCounts, OverlappingSquaresGiveTheirOverlapsCorners) {
  // The top cube shifted by (1/2, 1/2): the contact [1/2, 1]^2 has two
  // corners from each cube's edges crossing and one vertex of each.
  const ContactKinds k = kinds_of(
      {box_mesh("top", {Rational(1, 2), Rational(1, 2), Rational(1)}, {Rational(3, 2), Rational(3, 2), Rational(2)}),
       box_mesh("bottom", at(0, 0, 0), at(1, 1, 1))});
  EXPECT_EQ(k.face_face_polygons, 1u);
  EXPECT_EQ(k.face_face_vertices, 4u);
  EXPECT_EQ(k.regions, 1u);
}

TEST(ContactKindCounts, CubesSharingOnlyAnEdgeAreOneCollinearEdgeEdge) {
  EXPECT_EQ(counts(kinds_of({box_mesh("a", at(0, 0, 0), at(1, 1, 1)), box_mesh("b", at(1, 0, 1), at(2, 1, 2))})),
            counts(only_region_with(&ContactKinds::collinear_edge_edge)));
  // Edges of different lengths: the ends are a vertex on an edge, not counted apart.
  const PartMesh upper = triangular_prism("upper", 0, -2, 2, {{{0, 0}, {1, 1}, {-1, 1}}});
  const PartMesh lower = triangular_prism("lower", 0, -1, 1, {{{0, 0}, {-1, -1}, {1, -1}}});
  EXPECT_EQ(counts(kinds_of({upper, lower})), counts(only_region_with(&ContactKinds::collinear_edge_edge)));
}

TEST(ContactKindCounts, CubesSharingOnlyAVertexAreOneVertexVertex) {
  EXPECT_EQ(counts(kinds_of({box_mesh("a", at(0, 0, 0), at(1, 1, 1)), box_mesh("b", at(1, 1, 1), at(2, 2, 2))})),
            counts(only_region_with(&ContactKinds::vertex_vertex)));
}

TEST(ContactKindCounts, EdgeOnFaceVertexOnFaceAndCrossingEdges) {
  const PartMesh prism = triangular_prism("prism", 1, 1, 3, {{{1, 3}, {0, 2}, {1, 1}}});  // lying on its edge
  EXPECT_EQ(counts(kinds_of({prism, kTable})), counts(only_region_with(&ContactKinds::edge_face)));
  const PartMesh spike =
      mesh_of("spike", {{2, 2, 0}, {1, 1, 1}, {3, 1, 1}, {2, 3, 1}}, {{0, 2, 1}, {0, 3, 2}, {0, 1, 3}, {1, 2, 3}});
  EXPECT_EQ(counts(kinds_of({spike, kTable})), counts(only_region_with(&ContactKinds::vertex_face)));
  const PartMesh along_x = triangular_prism("upper", 0, -2, 2, {{{0, 0}, {1, 1}, {-1, 1}}});
  const PartMesh along_y = triangular_prism("lower", 1, -2, 2, {{{0, 0}, {-1, -1}, {-1, 1}}});
  EXPECT_EQ(counts(kinds_of({along_x, along_y})), counts(only_region_with(&ContactKinds::crossing_edge_edge)));
}

TEST(ContactKindCounts, ApexOnAnEdgeIsOneVertexEdgeAndApexToApexOneVertexVertex) {
  const PartMesh wedge = triangular_prism("wedge", 1, -2, 2, {{{0, 0}, {-1, -1}, {-1, 1}}});  // edge up, along y
  EXPECT_EQ(counts(kinds_of({kUpperPyramid, wedge})), counts(only_region_with(&ContactKinds::vertex_edge)));
  const PartMesh lower = mesh_of("lower", {{0, 0, 0}, {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}},
                                 {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {1, 4, 3, 2}});
  EXPECT_EQ(counts(kinds_of({kUpperPyramid, lower})), counts(only_region_with(&ContactKinds::vertex_vertex)));
}

// The prism over a polygon (counter-clockwise in the (y, z) plane) along x.
PartMesh prism_along_x(const std::string& name, const std::vector<std::array<long, 2>>& section, long lo, long hi) {
  std::vector<std::array<long, 3>> points;
  for (const long x : {lo, hi})
    for (const auto& yz : section) points.push_back({x, yz[0], yz[1]});
  const std::size_t n = section.size();
  std::vector<std::vector<std::size_t>> faces(2);
  for (std::size_t i = 0; i < n; ++i) {
    faces[0].push_back(n + i);      // the end x = hi, seen from +x
    faces[1].push_back(n - 1 - i);  // the end x = lo, seen from -x
    faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  }
  return mesh_of(name, points, faces);
}

TEST(ContactKindCounts, SeparateContactsAreSeparateRegions) {
  // An arch (a U upside down) standing on the table on its two feet.
  const PartMesh arch = prism_along_x("arch", {{0, 0}, {1, 0}, {1, 1}, {3, 1}, {3, 0}, {4, 0}, {4, 2}, {0, 2}}, 1, 3);
  ContactKinds expected;
  expected.regions = 2;
  expected.face_face_polygons = 2;
  expected.face_face_vertices = 8;
  EXPECT_EQ(counts(kinds_of({arch, kTable})), counts(expected));
}

TEST(ContactKindCounts, OnePairWithAFaceContactAndAnEdgeContactApart) {
  // The cube [0,2]^3 sits on the part below, which also reaches round to
  // touch the cube's edge y = 2, z = 2 from outside (edge on edge).
  const PartMesh cube = prism_along_x("cube", {{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 0, 2);
  const PartMesh hook = prism_along_x("hook", {{0, -2}, {4, -2}, {4, 4}, {2, 4}, {2, 2}, {3, 1}, {3, 0}, {0, 0}}, 0, 2);
  ContactKinds expected;
  expected.regions = 2;
  expected.face_face_polygons = 1;
  expected.face_face_vertices = 4;
  expected.collinear_edge_edge = 1;
  EXPECT_EQ(counts(kinds_of({cube, hook})), counts(expected));
}

// A square ring, [0,6]^2 minus (2,4)^2, from z = 0 to 1. Its flat faces are
// trapezoids (a face cannot have a hole); the bottom is split once more
// along the square [1,5]^2, so that no bottom face touches both the outer
// and the inner boundary.
PartMesh square_ring(const std::string& name) {
  std::vector<std::array<long, 3>> points;
  for (const auto& [k, z] : std::vector<std::pair<long, long>>{{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}})
    for (const auto& [x, y] : std::vector<std::pair<long, long>>{{k, k}, {6 - k, k}, {6 - k, 6 - k}, {k, 6 - k}})
      points.push_back({x, y, z});
  const std::size_t outer = 0, middle = 4, hole = 8, outer_top = 12, hole_top = 16;
  std::vector<std::vector<std::size_t>> faces;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t j = (i + 1) % 4;
    faces.push_back({outer_top + i, outer_top + j, hole_top + j, hole_top + i});
    faces.push_back({middle + i, middle + j, outer + j, outer + i});
    faces.push_back({hole + i, hole + j, middle + j, middle + i});
    faces.push_back({outer + i, outer + j, outer_top + j, outer_top + i});
    faces.push_back({hole + j, hole + i, hole_top + i, hole_top + j});
  }
  return mesh_of(name, points, faces);
}

TEST(ContactKindCounts, AnAreaWithAHoleIsOneRegion) {
  // The ring's bottom on a larger table: one annulus, its outer and inner
  // boundary 4 corners each.
  ContactKinds expected;
  expected.regions = 1;
  expected.face_face_polygons = 1;
  expected.face_face_vertices = 8;
  EXPECT_EQ(counts(kinds_of({square_ring("ring"), box_mesh("table", at(-1, -1, -1), at(7, 7, 0))})), counts(expected));
  // Flush with the table's rim: the same.
  EXPECT_EQ(counts(kinds_of({square_ring("ring"), box_mesh("table", at(0, 0, -1), at(6, 6, 0))})), counts(expected));
  // A plate just under the hole: it meets the ring only along the hole's
  // four bottom edges, with no area.
  ContactKinds rim;
  rim.regions = 1;
  rim.collinear_edge_edge = 4;
  EXPECT_EQ(counts(kinds_of({square_ring("ring"), box_mesh("plate", at(2, 2, -1), at(4, 4, 0))})), counts(rim));
}

TEST(ContactKindCounts, ANonConvexFaceOnAWallIsOnePolygon) {
  // An L-shaped prism standing on its L end against a wall: the face is
  // triangulated into convex parts, which join into one region.
  const PartMesh l_prism = prism_along_x("l", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0, 2);
  ContactKinds expected;
  expected.regions = 1;
  expected.face_face_polygons = 1;
  expected.face_face_vertices = 6;
  EXPECT_EQ(counts(kinds_of({l_prism, box_mesh("wall", at(-1, -1, -1), at(0, 5, 5))})), counts(expected));
}

}  // namespace
}  // namespace interlock
