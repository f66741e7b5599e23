// One test per kind of contact, with hand-computed expected constraints.
#include <gtest/gtest.h>

#include "interlock/contact/planar_contacts.h"
#include "interlock/contact/polyhedral_contacts.h"
#include "support/meshes.h"

namespace interlock {
namespace {

using test::box_mesh;
using test::mesh_of;
using test::triangular_prism;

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
  const PartMesh spike = mesh_of("spike", {{2, 2, 0}, {1, 1, 1}, {3, 1, 1}, {2, 3, 1}}, {{0, 2, 1}, {0, 3, 2}, {0, 1, 3}, {1, 2, 3}});
  const ContactAnalysis c = analyse({spike, kTable});
  EXPECT_EQ(rows(c), (std::set<std::pair<Vector, Vector>>{{v3(2, 2, 0), v3(0, 0, 1)}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(ContactKinds, CrossingEdges) {
  // A wedge along x with its edge down, on a wedge along y with its edge up:
  // they touch at the origin, and the plane of both edges separates them.
  const PartMesh upper = triangular_prism("upper", 0, -2, 2, {{{0, 0}, {1, 1}, {-1, 1}}});   // (y, z)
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
  ASSERT_EQ(c.assembly.union_contacts.size(), 2u);  // outer bound at both ends of the segment
  for (const UnionContact& u : c.assembly.union_contacts) EXPECT_EQ(u.alternatives.size(), 2u);
}

TEST(ContactKinds, PyramidsApexToApexAreAFourWayUnion) {
  // Square pyramids touching only at their apexes (4 face planes at each):
  // the upper one may move anywhere but strictly into the lower one's cone
  // reflected, i.e. the allowed set is the union of 4 halfspaces.
  const PartMesh upper = mesh_of("upper", {{0, 0, 0}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
                                 {{0, 2, 1}, {0, 3, 2}, {0, 4, 3}, {0, 1, 4}, {1, 2, 3, 4}});
  const PartMesh lower = mesh_of("lower", {{0, 0, 0}, {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}},
                                 {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {1, 4, 3, 2}});
  const ContactAnalysis c = analyse({upper, lower});
  EXPECT_TRUE(c.assembly.contacts.empty());
  ASSERT_EQ(c.assembly.union_contacts.size(), 1u);
  const UnionContact& u = c.assembly.union_contacts[0];
  ASSERT_EQ(u.alternatives.size(), 4u);
  for (const std::vector<PointPlane>& alternative : u.alternatives) {
    ASSERT_EQ(alternative.size(), 1u);
    EXPECT_EQ(alternative[0].point, v3(0, 0, 0));
    // Each allowed halfspace n . u >= 0 contains straight up and excludes straight down.
    EXPECT_GT(dot(alternative[0].normal, v3(0, 0, 1)).sign(), 0);
  }
}

TEST(ContactKinds, CollinearAndRepeatedFaceVerticesChangeNothing) {
  PartMesh top = box_mesh("top", at(1, 1, 0), at(3, 3, 1));
  // The bottom face (z = 0, vertices 0 2 3 1) gets a collinear midpoint and a repeated vertex.
  top.vertices.push_back(v3(2, 1, 0));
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

TEST(ContactKinds, TwoSeparateRegionsOnOnePlaneShareOneHull) {
  const ContactAnalysis c = analyse({box_mesh("left", at(0, 0, 0), at(1, 1, 1)), box_mesh("right", at(3, 0, 0), at(4, 1, 1)),
                                     kTable});
  // Each block has its own pair; each pair's hull is its square.
  EXPECT_EQ(c.assembly.contacts.size(), 8u);
  EXPECT_EQ(c.pairs.size(), 2u);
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
  const ContactAnalysis shifted = analyse({triangulated(box_mesh("top", at(3, 3, 0), at(5, 5, 1))), triangulated(kTable)});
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
  const ContactAnalysis c = planar_contacts({polygon("a", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}),
                                             polygon("b", {{1, 0}, {2, 0}, {2, 2}, {1, 2}})},
                                            {});
  EXPECT_EQ(c.assembly.ambient, 2);
  std::set<std::pair<Vector, Vector>> expected{{{Rational(1), Rational(0)}, {Rational(-1), Rational(0)}},
                                               {{Rational(1), Rational(1)}, {Rational(-1), Rational(0)}}};
  EXPECT_EQ(rows(c), expected);
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(ContactKinds, PlanarCornerContactIsAnExactUnion) {
  const ContactAnalysis c = planar_contacts({polygon("a", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}),
                                             polygon("b", {{1, 1}, {2, 1}, {2, 2}, {1, 2}})},
                                            {});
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
