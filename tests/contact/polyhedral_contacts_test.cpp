#include "interlock/contact/polyhedral_contacts.h"

#include <gtest/gtest.h>

#include "support/meshes.h"

namespace interlock {
namespace {

using test::box_mesh;

std::array<Rational, 3> at(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

ContactAnalysis analyse(const std::vector<PartMesh>& parts, ContactBound bound = ContactBound::outer) {
  PolyhedralContactOptions options;
  options.bound = bound;
  return polyhedral_contacts(parts, options);
}

TEST(PolyhedralContacts, StackedCubesTouchOnTheirWholeFace) {
  const ContactAnalysis c = analyse({box_mesh("top", at(0, 0, 1), at(1, 1, 2)), box_mesh("bottom", at(0, 0, 0), at(1, 1, 1))});
  ASSERT_EQ(c.assembly.contacts.size(), 4u);
  EXPECT_TRUE(c.assembly.union_contacts.empty());
  for (const Contact& k : c.assembly.contacts) {
    EXPECT_EQ(k.moving, 0u);
    EXPECT_EQ(k.fixed, 1u);
    EXPECT_EQ(k.normal, (Vector{Rational(0), Rational(0), Rational(1)}));  // from bottom into top
    EXPECT_EQ(k.point[2], Rational(1));
  }
}

TEST(PolyhedralContacts, OffsetFacesGiveTheOverlapSquare) {
  // The top cube is shifted by (1/2, 1/2): the contact is [1/2,1]^2.
  const ContactAnalysis c = analyse({box_mesh("top", {Rational(1, 2), Rational(1, 2), Rational(1)},
                                              {Rational(3, 2), Rational(3, 2), Rational(2)}),
                                     box_mesh("bottom", at(0, 0, 0), at(1, 1, 1))});
  ASSERT_EQ(c.assembly.contacts.size(), 4u);
  for (const Contact& k : c.assembly.contacts)
    for (int i = 0; i < 2; ++i) EXPECT_TRUE(k.point[i] == Rational(1, 2) || k.point[i] == Rational(1));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(PolyhedralContacts, CubesSharingOnlyAnEdgeGiveAUnion) {
  const ContactAnalysis c = analyse({box_mesh("a", at(0, 0, 0), at(1, 1, 1)), box_mesh("b", at(1, 0, 1), at(2, 1, 2))});
  EXPECT_TRUE(c.assembly.contacts.empty());
  // Outer bound: the union of {u_x <= 0, u_z <= 0} at both ends of the edge.
  ASSERT_EQ(c.assembly.union_contacts.size(), 2u);
  for (const UnionContact& u : c.assembly.union_contacts) {
    ASSERT_EQ(u.alternatives.size(), 2u);
    EXPECT_EQ(u.alternatives[0].size(), 1u);
  }
  EXPECT_TRUE(c.union_notes[0].from_segment);
  const ContactAnalysis inner = analyse({box_mesh("a", at(0, 0, 0), at(1, 1, 1)), box_mesh("b", at(1, 0, 1), at(2, 1, 2))},
                                        ContactBound::inner);
  ASSERT_EQ(inner.assembly.union_contacts.size(), 1u);
  EXPECT_EQ(inner.assembly.union_contacts[0].alternatives[0].size(), 2u);
}

TEST(PolyhedralContacts, CubesSharingOnlyAVertexGiveAThreeWayUnion) {
  const ContactAnalysis c = analyse({box_mesh("a", at(0, 0, 0), at(1, 1, 1)), box_mesh("b", at(1, 1, 1), at(2, 2, 2))});
  EXPECT_TRUE(c.assembly.contacts.empty());
  ASSERT_EQ(c.assembly.union_contacts.size(), 1u);
  EXPECT_EQ(c.assembly.union_contacts[0].alternatives.size(), 3u);
  EXPECT_FALSE(c.union_notes[0].from_segment);
}

TEST(PolyhedralContacts, OverlappingCubesAreAnError) {
  try {
    analyse({box_mesh("a", at(0, 0, 0), at(2, 2, 2)), box_mesh("b", at(1, 1, 1), at(3, 3, 3))});
    FAIL() << "no error";
  } catch (const ContactError& e) {
    EXPECT_NE(std::string(e.what()).find("inside both"), std::string::npos) << e.what();
  }
}

TEST(PolyhedralContacts, NestedPartsAreAnError) {
  EXPECT_THROW(analyse({box_mesh("a", at(0, 0, 0), at(3, 3, 3)), box_mesh("b", at(1, 1, 1), at(2, 2, 2))}), ContactError);
}

TEST(PolyhedralContacts, InwardMeshIsFlippedAndSaidSo) {
  PartMesh inward = box_mesh("a", at(0, 0, 0), at(1, 1, 1));
  for (auto& f : inward.faces) std::reverse(f.begin(), f.end());
  const ContactAnalysis c = analyse({inward, box_mesh("b", at(0, 0, 1), at(1, 1, 2))});
  ASSERT_EQ(c.assembly.contacts.size(), 4u);
  EXPECT_EQ(c.assembly.contacts[0].normal, (Vector{Rational(0), Rational(0), Rational(-1)}));
  ASSERT_EQ(c.notes.size(), 1u);
  EXPECT_NE(c.notes[0].find("flipped"), std::string::npos);
}

TEST(PolyhedralContacts, OpenMeshIsAnError) {
  PartMesh open = box_mesh("a", at(0, 0, 0), at(1, 1, 1));
  open.faces.pop_back();
  EXPECT_THROW(analyse({open}), ContactError);
}

TEST(PolyhedralContacts, TJunctionsAreAccepted) {
  // The bottom's top face is split into two rectangles; the top cube's face
  // spans both, so the bottom's split edge ends at a T-junction on the
  // side faces.
  PartMesh bottom;
  bottom.name = "bottom";
  bottom.source = "test";
  const long xs[] = {0, 1, 2};
  for (long x : xs)
    for (long y : {0L, 1L})
      for (long z : {0L, 1L}) bottom.vertices.push_back({Rational(x), Rational(y), Rational(z)});
  const auto v = [](long x, long y, long z) { return static_cast<std::size_t>(x * 4 + y * 2 + z); };
  bottom.faces = {
      {v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)},              // top, left half
      {v(1, 0, 1), v(2, 0, 1), v(2, 1, 1), v(1, 1, 1)},              // top, right half
      {v(0, 0, 0), v(0, 1, 0), v(2, 1, 0), v(2, 0, 0)},              // bottom
      {v(0, 0, 0), v(2, 0, 0), v(2, 0, 1), v(1, 0, 1), v(0, 0, 1)},  // front, with the T vertex
      {v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(2, 1, 1), v(2, 1, 0)},  // back
      {v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0)},              // left
      {v(2, 0, 0), v(2, 1, 0), v(2, 1, 1), v(2, 0, 1)},              // right
  };
  const ContactAnalysis c = analyse({box_mesh("top", at(0, 0, 1), at(2, 1, 2)), bottom});
  EXPECT_EQ(c.assembly.contacts.size(), 4u);
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

}  // namespace
}  // namespace interlock
