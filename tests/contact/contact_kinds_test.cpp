// One test per kind of contact, with hand-computed expected constraints.
#include <gtest/gtest.h>

#include "interlock/contact/planar_contacts.h"
#include "interlock/contact/polyhedral_contacts.h"
#include "support/contact_sets.h"
#include "support/meshes.h"

namespace interlock {
namespace {

using test::box_mesh;
using test::mesh_of;
using test::polygon_prism;
using test::triangular_prism;
using test::unions_of;
using UnionPieces = test::UnionPieces;

std::array<Rational, 3> at(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }
Vector v3(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

ContactAnalysis analyse(const std::vector<PartMesh>& parts) { return polyhedral_contacts(parts, {}); }

std::set<std::pair<Vector, Vector>> rows(const ContactAnalysis& c) {
  std::set<std::pair<Vector, Vector>> out;
  for (const Contact& k : c.assembly.contacts) out.insert({k.point, k.normal});
  return out;
}

const PartMesh kTable = box_mesh("table", at(0, 0, -1), at(4, 4, 0));

TEST(ContactKinds, EdgeOnFace) {
  // A prism along y lying on its lowest edge x = 2, z = 0.
  const PartMesh prism = triangular_prism("prism", 1, 1, 3, {{{1, 3}, {0, 2}, {1, 1}}});  // (z, x) pairs
  const ContactAnalysis c = analyse({prism, kTable});
  EXPECT_EQ(rows(c), (std::set<std::pair<Vector, Vector>>{{v3(2, 1, 0), v3(0, 0, 1)}, {v3(2, 3, 0), v3(0, 0, 1)}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
  ASSERT_EQ(c.pairs.size(), 1u);
  EXPECT_EQ(c.pairs[0].regular_segments, 1u);
}

TEST(ContactKinds, VertexOnFace) {
  const PartMesh spike =
      mesh_of("spike", {{2, 2, 0}, {1, 1, 1}, {3, 1, 1}, {2, 3, 1}}, {{0, 2, 1}, {0, 3, 2}, {0, 1, 3}, {1, 2, 3}});
  const ContactAnalysis c = analyse({spike, kTable});
  EXPECT_EQ(rows(c), (std::set<std::pair<Vector, Vector>>{{v3(2, 2, 0), v3(0, 0, 1)}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(ContactKinds, CrossingEdges) {
  // A wedge along x with its edge down, on a wedge along y with its edge up:
  // they touch at the origin, and the plane of both edges separates them.
  const PartMesh upper = triangular_prism("upper", 0, -2, 2, {{{0, 0}, {1, 1}, {-1, 1}}});    // (y, z)
  const PartMesh lower = triangular_prism("lower", 1, -2, 2, {{{0, 0}, {-1, -1}, {-1, 1}}});  // (z, x)
  const ContactAnalysis c = analyse({upper, lower});
  EXPECT_EQ(rows(c), (std::set<std::pair<Vector, Vector>>{{v3(0, 0, 0), v3(0, 0, 1)}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(ContactKinds, ParallelEdgesTouchingAlongALineAreAUnion) {
  // Two wedges along x, edge to edge: every plane through the common line
  // between the wedges separates them.
  const PartMesh upper = triangular_prism("upper", 0, -2, 2, {{{0, 0}, {1, 1}, {-1, 1}}});
  const PartMesh lower = triangular_prism("lower", 0, -1, 1, {{{0, 0}, {-1, -1}, {1, -1}}});
  const ContactAnalysis c = analyse({upper, lower});
  EXPECT_TRUE(c.assembly.contacts.empty());
  // Along the line K_upper = {z >= |y|}, K_lower = {z <= -|y|}, so
  // int(K_lower - K_upper) = int(K_lower), whose facets z = -y and z = y give
  // "u_y + u_z >= 0 or u_z - u_y >= 0"; outer bound: at both ends.
  const auto pieces_at = [](const Vector& p) { return UnionPieces{{{p, v3(0, 1, 1)}}, {{p, v3(0, -1, 1)}}}; };
  EXPECT_EQ(unions_of(c), (std::set<UnionPieces>{pieces_at(v3(-1, 0, 0)), pieces_at(v3(1, 0, 0))}));
  for (const UnionContactNote& note : c.union_notes) EXPECT_TRUE(note.from_segment);
}

// The square pyramid with its apex at the origin and its base the square
// [-1, 1]^2 at z = 1: its cone at the apex is {z >= |x|, z >= |y|}.
PartMesh apex_down_pyramid(const std::string& name) {
  return mesh_of(name, {{0, 0, 0}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
                 {{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 1, 4}, {1, 2, 3, 4}});
}

TEST(ContactKinds, PyramidsApexToApexAreAFourWayUnion) {
  // Square pyramids touching only at their apexes (4 face planes at each):
  // the upper one may move anywhere but strictly into the lower one's cone
  // reflected, i.e. the allowed set is the union of 4 halfspaces.
  const PartMesh upper = apex_down_pyramid("upper");
  const PartMesh lower = mesh_of("lower", {{0, 0, 0}, {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}},
                                 {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {1, 4, 3, 2}});
  const ContactAnalysis c = analyse({upper, lower});
  EXPECT_TRUE(c.assembly.contacts.empty());
  // int(K_lower - K_upper) = int(K_lower) = {z < -|x|, z < -|y|}: beyond each
  // of its four facets one allowed halfspace, e.g. z = -x gives
  // u_x + u_z >= 0. Each contains straight up and excludes straight down.
  const Vector o = v3(0, 0, 0);
  EXPECT_EQ(
      unions_of(c),
      (std::set<UnionPieces>{{{{o, v3(1, 0, 1)}}, {{o, v3(-1, 0, 1)}}, {{o, v3(0, 1, 1)}}, {{o, v3(0, -1, 1)}}}}));
}

// Vertex on edge: the apex of a pyramid on the interior of an edge of the
// other part. The two cones meet only at the point, so several planes
// separate them: a union at one point, exact for translations and rigid
// motions alike. Expected normals are primitive integer vectors (the code
// writes every normal so), pointing from the fixed part into the moving one.
TEST(ContactKinds, ApexOnTheEdgeOfACubeIsATwoWayUnion) {
  // The cube's edge x = 0, z = 0 runs along y through the apex: K_cube =
  // {x >= 0, z <= 0}, a line along y. int(K_cube - K_pyramid), seen along
  // y, is the open cone in (x, z) from (1, 0) (the cube's top) clockwise
  // through (0, -1) (its side) to (-1, -1) (minus the pyramid's edges
  // (1, +-1, 1)): its facets are z = 0 and z = x. The pyramid may move by u
  // iff u_z >= 0 or u_z >= u_x.
  const ContactAnalysis c = analyse({apex_down_pyramid("pyramid"), box_mesh("cube", at(0, -1, -2), at(2, 1, 0))});
  EXPECT_TRUE(c.assembly.contacts.empty());
  const Vector o = v3(0, 0, 0);
  EXPECT_EQ(unions_of(c), (std::set<UnionPieces>{{{{o, v3(0, 0, 1)}}, {{o, v3(-1, 0, 1)}}}}));
  ASSERT_EQ(c.pairs.size(), 1u);
  EXPECT_EQ(c.pairs[0].degenerate_points, 1u);
  EXPECT_EQ(c.pairs[0].regular_points + c.pairs[0].regular_segments + c.pairs[0].degenerate_segments, 0u);
  ASSERT_EQ(c.union_notes.size(), 1u);
  EXPECT_FALSE(c.union_notes[0].from_segment);
}

TEST(ContactKinds, ApexOnTheRidgeOfAWedgeIsATwoWayUnion) {
  // The wedge {z <= -|x|} along y (ridge on the y axis) contains minus the
  // pyramid's cone, so int(K_wedge - K_pyramid) = int(K_wedge): the pyramid
  // must not move into the wedge, u_x + u_z >= 0 or u_z - u_x >= 0 (the
  // slanted faces' planes, normals (1, 0, 1) and (-1, 0, 1)).
  const PartMesh wedge = triangular_prism("wedge", 1, -2, 2, {{{0, 0}, {-1, 1}, {-1, -1}}});  // (z, x) pairs
  const ContactAnalysis c = analyse({apex_down_pyramid("pyramid"), wedge});
  EXPECT_TRUE(c.notes.empty());  // the wedge is built outward
  EXPECT_TRUE(c.assembly.contacts.empty());
  const Vector o = v3(0, 0, 0);
  EXPECT_EQ(unions_of(c), (std::set<UnionPieces>{{{{o, v3(1, 0, 1)}}, {{o, v3(-1, 0, 1)}}}}));
}

TEST(ContactKinds, CollinearAndRepeatedFaceVerticesChangeNothing) {
  PartMesh top = box_mesh("top", at(1, 1, 0), at(3, 3, 1));
  // The bottom face (z = 0, vertices 0 2 3 1) gets a collinear midpoint and a repeated vertex.
  top.vertices.push_back(test::point3(2, 1, 0));
  top.faces[0] = {0, 2, 3, 1, 1, 8};
  top.faces[2] = {0, 8, 1, 5, 4};  // the front face shares the midpoint
  const ContactAnalysis c = analyse({top, kTable});
  EXPECT_EQ(rows(c).size(), 4u);
  for (const auto& [point, normal] : rows(c)) EXPECT_EQ(normal, v3(0, 0, 1));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(ContactKinds, RingOnTableTouchesAlongAnAreaWithAHole) {
  // The square ring [0,3]^2 \ (1,2)^2 of height 1, its bottom and top made
  // of four rectangles each (T-junctions at the hole's corners).
  std::vector<std::array<long, 3>> p;
  for (long z : {0L, 1L})
    for (long y : {0L, 1L, 2L, 3L})
      for (long x : {0L, 1L, 2L, 3L}) p.push_back({x, y, z});
  const auto v = [](long x, long y, long z) { return static_cast<std::size_t>(z * 16 + y * 4 + x); };
  std::vector<std::vector<std::size_t>> faces;
  // Bottom (seen from below: clockwise in x, y) and top, as four rectangles.
  const long rects[4][4] = {{0, 0, 3, 1}, {0, 2, 3, 3}, {0, 1, 1, 2}, {2, 1, 3, 2}};
  for (const auto& r : rects) {
    faces.push_back({v(r[0], r[1], 0), v(r[0], r[3], 0), v(r[2], r[3], 0), v(r[2], r[1], 0)});
    faces.push_back({v(r[0], r[1], 1), v(r[2], r[1], 1), v(r[2], r[3], 1), v(r[0], r[3], 1)});
  }
  // Outer walls (outward) and inner walls (facing the hole).
  faces.push_back({v(0, 0, 0), v(3, 0, 0), v(3, 0, 1), v(0, 0, 1)});
  faces.push_back({v(3, 0, 0), v(3, 3, 0), v(3, 3, 1), v(3, 0, 1)});
  faces.push_back({v(3, 3, 0), v(0, 3, 0), v(0, 3, 1), v(3, 3, 1)});
  faces.push_back({v(0, 3, 0), v(0, 0, 0), v(0, 0, 1), v(0, 3, 1)});
  faces.push_back({v(1, 1, 0), v(1, 1, 1), v(2, 1, 1), v(2, 1, 0)});
  faces.push_back({v(2, 1, 0), v(2, 1, 1), v(2, 2, 1), v(2, 2, 0)});
  faces.push_back({v(2, 2, 0), v(2, 2, 1), v(1, 2, 1), v(1, 2, 0)});
  faces.push_back({v(1, 2, 0), v(1, 2, 1), v(1, 1, 1), v(1, 1, 0)});
  const ContactAnalysis c = analyse({mesh_of("ring", p, faces), kTable});
  EXPECT_EQ(rows(c), (std::set<std::pair<Vector, Vector>>{{v3(0, 0, 0), v3(0, 0, 1)},
                                                          {v3(3, 0, 0), v3(0, 0, 1)},
                                                          {v3(3, 3, 0), v3(0, 0, 1)},
                                                          {v3(0, 3, 0), v3(0, 0, 1)}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(ContactKinds, SeparatePartsOnOnePlaneHaveOneHullEach) {
  const ContactAnalysis c =
      analyse({box_mesh("left", at(0, 0, 0), at(1, 1, 1)), box_mesh("right", at(3, 0, 0), at(4, 1, 1)), kTable});
  // Each block has its own pair; each pair's hull is its square.
  EXPECT_EQ(c.assembly.contacts.size(), 8u);
  EXPECT_EQ(c.pairs.size(), 2u);
}

// An upside-down U along y: legs [0,1] and [2,3] in x, bridge z in [1, 2];
// one non-convex 8-gon at each end (y = 0, 1).
PartMesh u_shape() {
  // (z, x) pairs, counter-clockwise in that plane.
  return polygon_prism("U", 1, 0, 1, {{2, 0}, {2, 3}, {0, 3}, {0, 2}, {1, 2}, {1, 1}, {0, 1}, {0, 0}});
}

TEST(ContactKinds, TwoSeparateRegionsOnOnePlaneShareOneHull) {
  // The U stands on a table on its two feet [0,1]x[0,1] and [2,3]x[0,1]:
  // two disjoint squares of one pair on one plane. The code keeps one hull
  // per pair and contact plane, so the rows are the corners of [0,3]x[0,1],
  // not of each square. That is exact, not an approximation: the constraint
  // n . velocity(p) >= 0 is affine in p, so it holds on the hull of the
  // contact points iff it holds on the contact points themselves; the gap
  // between the feet adds no constraint that the feet do not imply.
  const ContactAnalysis c = analyse({u_shape(), box_mesh("table", at(-1, -1, -1), at(4, 2, 0))});
  EXPECT_TRUE(c.notes.empty());  // the U is built outward
  EXPECT_EQ(rows(c), (std::set<std::pair<Vector, Vector>>{{v3(0, 0, 0), v3(0, 0, 1)},
                                                          {v3(3, 0, 0), v3(0, 0, 1)},
                                                          {v3(3, 1, 0), v3(0, 0, 1)},
                                                          {v3(0, 1, 0), v3(0, 0, 1)}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
  ASSERT_EQ(c.pairs.size(), 1u);
  EXPECT_EQ(c.pairs[0].planes, 1u);
}

TEST(ContactKinds, RegionsOnDifferentPlanesGiveOneHullEach) {
  // The U straddles the block [1,2]x[0,1]x[0,1] exactly: the bridge rests
  // on its top, the legs hug its sides. One pair, three contact planes, one
  // hull (the common square) per plane. At the U's concave edges above the
  // block's top edges both faces' planes separate the parts and the cell
  // pairs give both regular normals (the union of the two is implied by
  // them and dropped): no union contacts. Translating, the U may lift or
  // slide along y, nothing else.
  const ContactAnalysis c = analyse({u_shape(), box_mesh("block", at(1, 0, 0), at(2, 1, 1))});
  const Vector up = v3(0, 0, 1), left = v3(-1, 0, 0), right = v3(1, 0, 0);
  EXPECT_EQ(rows(c), (std::set<std::pair<Vector, Vector>>{{v3(1, 0, 1), up},
                                                          {v3(2, 0, 1), up},
                                                          {v3(2, 1, 1), up},
                                                          {v3(1, 1, 1), up},
                                                          {v3(1, 0, 0), left},
                                                          {v3(1, 1, 0), left},
                                                          {v3(1, 1, 1), left},
                                                          {v3(1, 0, 1), left},
                                                          {v3(2, 0, 0), right},
                                                          {v3(2, 1, 0), right},
                                                          {v3(2, 1, 1), right},
                                                          {v3(2, 0, 1), right}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
  ASSERT_EQ(c.pairs.size(), 1u);
  EXPECT_EQ(c.pairs[0].planes, 3u);
}

// Each quad of the box split into two triangles (as in STL exports): the
// diagonals are not edges of the solid and add no contacts.
PartMesh triangulated(PartMesh m) {
  std::vector<std::vector<std::size_t>> triangles;
  for (const auto& f : m.faces) {
    triangles.push_back({f[0], f[1], f[2]});
    triangles.push_back({f[0], f[2], f[3]});
  }
  m.faces = triangles;
  return m;
}

TEST(ContactKinds, TriangulatedFacesGiveTheSameContacts) {
  const ContactAnalysis c = analyse({triangulated(box_mesh("top", at(1, 1, 0), at(3, 3, 1))), triangulated(kTable)});
  EXPECT_EQ(rows(c), (std::set<std::pair<Vector, Vector>>{{v3(1, 1, 0), v3(0, 0, 1)},
                                                          {v3(3, 1, 0), v3(0, 0, 1)},
                                                          {v3(3, 3, 0), v3(0, 0, 1)},
                                                          {v3(1, 3, 0), v3(0, 0, 1)}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
  // Shifted so that the diagonals of the two parts cross: still the corners of the overlap.
  const ContactAnalysis shifted =
      analyse({triangulated(box_mesh("top", at(3, 3, 0), at(5, 5, 1))), triangulated(kTable)});
  EXPECT_EQ(rows(shifted), (std::set<std::pair<Vector, Vector>>{{v3(3, 3, 0), v3(0, 0, 1)},
                                                                {v3(4, 3, 0), v3(0, 0, 1)},
                                                                {v3(4, 4, 0), v3(0, 0, 1)},
                                                                {v3(3, 4, 0), v3(0, 0, 1)}}));
}

PolygonPart polygon(const std::string& name, const std::vector<std::array<long, 2>>& points) {
  PolygonPart p;
  p.name = name;
  p.source = "test polygon " + name;
  for (const auto& q : points) p.boundary.push_back({Rational(q[0]), Rational(q[1])});
  return p;
}

TEST(ContactKinds, PlanarEdgeContact) {
  const ContactAnalysis c = planar_contacts(
      {polygon("a", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}), polygon("b", {{1, 0}, {2, 0}, {2, 2}, {1, 2}})}, {});
  EXPECT_EQ(c.assembly.ambient, 2);
  std::set<std::pair<Vector, Vector>> expected{{{Rational(1), Rational(0)}, {Rational(-1), Rational(0)}},
                                               {{Rational(1), Rational(1)}, {Rational(-1), Rational(0)}}};
  EXPECT_EQ(rows(c), expected);
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(ContactKinds, PlanarCornerContactIsAnExactUnion) {
  const ContactAnalysis c = planar_contacts(
      {polygon("a", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}), polygon("b", {{1, 1}, {2, 1}, {2, 2}, {1, 2}})}, {});
  EXPECT_TRUE(c.assembly.contacts.empty());
  ASSERT_EQ(c.assembly.union_contacts.size(), 1u);
  const UnionContact& u = c.assembly.union_contacts[0];
  ASSERT_EQ(u.alternatives.size(), 2u);
  EXPECT_EQ(u.alternatives[0].size(), 1u);
  EXPECT_EQ(u.alternatives[0][0].point, (Vector{Rational(1), Rational(1)}));
  EXPECT_FALSE(c.union_notes[0].from_segment);
}

}  // namespace
}  // namespace interlock
