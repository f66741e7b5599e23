#include "interlock/contact/polyhedral_contacts.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/contact_sets.h"
#include "support/meshes.h"

namespace interlock {
namespace {

using test::box_mesh;
using test::PointPlanes;
using test::rows_of;
using test::UnionPieces;
using test::unions_of;

std::array<Rational, 3> at(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }
Vector v3(long x, long y, long z) { return {Rational(x), Rational(y), Rational(z)}; }

ContactAnalysis analyse(const std::vector<PartMesh>& parts, ContactBound bound = ContactBound::outer) {
  PolyhedralContactOptions options;
  options.bound = bound;
  return polyhedral_contacts(parts, options);
}

TEST(PolyhedralContacts, StackedCubesTouchOnTheirWholeFace) {
  const ContactAnalysis c =
      analyse({box_mesh("top", at(0, 0, 1), at(1, 1, 2)), box_mesh("bottom", at(0, 0, 0), at(1, 1, 1))});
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
  const ContactAnalysis c = analyse(
      {box_mesh("top", {Rational(1, 2), Rational(1, 2), Rational(1)}, {Rational(3, 2), Rational(3, 2), Rational(2)}),
       box_mesh("bottom", at(0, 0, 0), at(1, 1, 1))});
  ASSERT_EQ(c.assembly.contacts.size(), 4u);
  for (const Contact& k : c.assembly.contacts)
    for (int i = 0; i < 2; ++i) EXPECT_TRUE(k.point[i] == Rational(1, 2) || k.point[i] == Rational(1));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(PolyhedralContacts, CubesSharingOnlyAnEdgeGiveAUnion) {
  // Along the edge x = 1, z = 1: K_a = {x <= 0, z <= 0}, K_b = {x >= 0,
  // z >= 0}, so int(K_b - K_a) = {x > 0, z > 0} and "a" may move by u iff
  // u_x <= 0 or u_z <= 0: normals (-1, 0, 0) and (0, 0, -1) (from b into a,
  // primitive as the code writes them). At the edge's ends the cones have
  // the y faces too, which change nothing (y stays free in K_b - K_a).
  const PartMesh a = box_mesh("a", at(0, 0, 0), at(1, 1, 1)), b = box_mesh("b", at(1, 0, 1), at(2, 1, 2));
  const Vector p = v3(1, 0, 1), q = v3(1, 1, 1), x_back = v3(-1, 0, 0), z_back = v3(0, 0, -1);
  const ContactAnalysis c = analyse({a, b});
  EXPECT_TRUE(c.assembly.contacts.empty());
  // Outer bound: the union at both ends of the edge.
  EXPECT_EQ(unions_of(c), (std::set<UnionPieces>{{{{p, x_back}}, {{p, z_back}}}, {{{q, x_back}}, {{q, z_back}}}}));
  for (const UnionContactNote& note : c.union_notes) EXPECT_TRUE(note.from_segment);
  // Inner bound: one plane for the whole edge (which also implies the
  // unions at the two end points, so they go).
  const ContactAnalysis inner = analyse({a, b}, ContactBound::inner);
  EXPECT_TRUE(inner.assembly.contacts.empty());
  EXPECT_EQ(unions_of(inner), (std::set<UnionPieces>{{{{p, x_back}, {q, x_back}}, {{p, z_back}, {q, z_back}}}}));
}

TEST(PolyhedralContacts, CubesSharingOnlyAVertexGiveAThreeWayUnion) {
  // At (1,1,1): int(K_b - K_a) is the open positive octant; beyond each of
  // its three facets lies one allowed halfspace, u_x <= 0, u_y <= 0, u_z <= 0.
  const ContactAnalysis c = analyse({box_mesh("a", at(0, 0, 0), at(1, 1, 1)), box_mesh("b", at(1, 1, 1), at(2, 2, 2))});
  EXPECT_TRUE(c.assembly.contacts.empty());
  const Vector p = v3(1, 1, 1);
  EXPECT_EQ(unions_of(c), (std::set<UnionPieces>{{{{p, v3(-1, 0, 0)}}, {{p, v3(0, -1, 0)}}, {{p, v3(0, 0, -1)}}}}));
  ASSERT_EQ(c.union_notes.size(), 1u);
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
  EXPECT_THROW(analyse({box_mesh("a", at(0, 0, 0), at(3, 3, 3)), box_mesh("b", at(1, 1, 1), at(2, 2, 2))}),
               ContactError);
}

TEST(PolyhedralContacts, InwardMeshIsFlippedAndSaidSo) {
  PartMesh inward = box_mesh("a", at(0, 0, 0), at(1, 1, 1));
  for (auto& f : inward.faces) std::reverse(f.begin(), f.end());
  const ContactAnalysis c = analyse({inward, box_mesh("b", at(0, 0, 1), at(1, 1, 2))});
  ASSERT_EQ(c.assembly.contacts.size(), 4u);
  EXPECT_EQ(c.assembly.contacts[0].normal, (Vector{Rational(0), Rational(0), Rational(-1)}));
  EXPECT_EQ(c.notes, std::vector<Note>{Note::on_part(Note::Kind::flipped_faces, "a")});
}

TEST(PolyhedralContacts, DuplicatedVerticesAreMergedAndSaidSo) {
  // The top cube's bottom face has its own copies of its four corners (as
  // in a polygon soup): merged, the contact is the same, and a note says so.
  PartMesh top = box_mesh("top", at(0, 0, 1), at(1, 1, 2));
  std::vector<std::size_t> copies;
  for (const std::size_t v : top.faces[0]) {
    copies.push_back(top.vertices.size());
    top.vertices.push_back(top.vertices[v]);
  }
  top.faces[0] = copies;
  const ContactAnalysis c = analyse({top, box_mesh("bottom", at(0, 0, 0), at(1, 1, 1))});
  EXPECT_EQ(rows_of(c), (PointPlanes{{v3(0, 0, 1), v3(0, 0, 1)},
                                     {v3(1, 0, 1), v3(0, 0, 1)},
                                     {v3(1, 1, 1), v3(0, 0, 1)},
                                     {v3(0, 1, 1), v3(0, 0, 1)}}));
  EXPECT_EQ(c.notes, std::vector<Note>{Note::on_part(Note::Kind::merged_vertices, "top", 4)});
}

// A bowtie face used to be reported as a surface that is not closed.
TEST(PolyhedralContacts, BowtieFaceIsReportedAsIntersectingItself) {
  PartMesh zero_area = box_mesh("a", at(0, 0, 0), at(1, 1, 1));
  zero_area.faces[1] = {4, 7, 5, 6};  // the top face's corners in bowtie order: two opposite triangles
  PartMesh skewed = box_mesh("b", at(0, 0, 0), at(1, 1, 1));
  skewed.vertices.push_back(test::point3(3, 2, 1));
  skewed.faces[1] = {4, 8, 5, 6};  // crossing itself with positive area
  for (const PartMesh& mesh : {zero_area, skewed}) {
    try {
      analyse({mesh});
      FAIL() << "no error";
    } catch (const ContactError& e) {
      EXPECT_NE(std::string(e.what()).find("face 2 intersects itself (its edges 1 and 3 cross at ("), std::string::npos)
          << e.what();
      ASSERT_EQ(e.point().size(), 3u) << e.what();
      EXPECT_EQ(e.point()[2], Rational(1));
    }
  }
}

TEST(PolyhedralContacts, OverlapErrorCarriesThePointAndNamesTheDepth) {
  try {
    analyse({box_mesh("a", at(0, 0, 0), at(2, 2, 2)), box_mesh("b", at(1, 1, 1), at(3, 3, 3))});
    FAIL() << "no error";
  } catch (const ContactError& e) {
    EXPECT_NE(std::string(e.what()).find("; they overlap ~1 deep there"), std::string::npos) << e.what();
    ASSERT_EQ(e.point().size(), 3u);
    for (const Rational& x : e.point()) {
      EXPECT_GT(x, Rational(1)) << e.what();
      EXPECT_LT(x, Rational(2)) << e.what();
    }
  }
}

// The faces of b appended to a's mesh, reversed if `cavity` (b's box a hole in a).
PartMesh with_shell(PartMesh a, const PartMesh& b, bool cavity) {
  const std::size_t base = a.vertices.size();
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (std::vector<std::size_t> f : b.faces) {
    for (std::size_t& v : f) v += base;
    if (cavity) std::reverse(f.begin(), f.end());
    a.faces.push_back(f);
  }
  return a;
}

// Two overlapping shells in one part used to give only a note (from the reader).
TEST(PolyhedralContacts, OverlappingShellsOfOnePartAreAnError) {
  const PartMesh a = box_mesh("a", at(0, 0, 0), at(2, 2, 2));
  try {
    analyse({with_shell(a, box_mesh("a", at(1, 1, 1), at(3, 3, 3)), false)});
    FAIL() << "no error";
  } catch (const ContactError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "part \"a\" (test box a): its shells overlap: parts \"a shell 1\" / \"a shell 2\" overlap"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.point().size(), 3u);
  }
  // Nested bodies overlap too; a cavity's wall and bodies apart do not.
  const PartMesh big = box_mesh("a", at(0, 0, 0), at(4, 4, 4)), small = box_mesh("a", at(1, 1, 1), at(2, 2, 2));
  EXPECT_THROW(analyse({with_shell(big, small, false)}), ContactError);
  EXPECT_NO_THROW(analyse({with_shell(big, small, true)}));
  EXPECT_NO_THROW(analyse({with_shell(a, box_mesh("a", at(3, 0, 0), at(4, 1, 1)), false)}));
  // A body in the cavity (a rattle) lies in a hole, not in the body.
  EXPECT_THROW(analyse({with_shell(
                   with_shell(box_mesh("a", at(0, 0, 0), at(4, 4, 4)), box_mesh("a", at(1, 1, 1), at(3, 3, 3)), true),
                   box_mesh("a", at(2, 2, 2), at(5, 5, 5)), false)}),
               ContactError);
}

TEST(PolyhedralContacts, OpenMeshIsAnError) {
  PartMesh open = box_mesh("a", at(0, 0, 0), at(1, 1, 1));
  open.faces.pop_back();
  EXPECT_THROW(analyse({open}), ContactError);
}

std::size_t block_vertex(long x, long y, long z) { return static_cast<std::size_t>(x * 4 + y * 2 + z); }

// The block [0,2]x[0,1]x[0,1] with its top split at x = 1 into two squares
// whose common corners (1,0,1) and (1,1,1) are T-junctions: they lie in the
// middle of the top edges of the front and back faces, which do not list
// them. Closed only in the sense that along every line the directed edges
// cancel: (0,0,1)->(1,0,1)->(2,0,1) of the top squares against the front's
// single edge (2,0,1)->(0,0,1).
PartMesh t_junction_block() {
  PartMesh block;
  block.name = "block";
  block.source = "test";
  for (long x : {0L, 1L, 2L})
    for (long y : {0L, 1L})
      for (long z : {0L, 1L}) block.vertices.push_back(test::point3(x, y, z));
  const auto v = block_vertex;
  block.faces = {
      {v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)},  // top, left square
      {v(1, 0, 1), v(2, 0, 1), v(2, 1, 1), v(1, 1, 1)},  // top, right square
      {v(0, 0, 0), v(0, 1, 0), v(2, 1, 0), v(2, 0, 0)},  // bottom
      {v(0, 0, 0), v(2, 0, 0), v(2, 0, 1), v(0, 0, 1)},  // front: no (1,0,1)
      {v(0, 1, 0), v(0, 1, 1), v(2, 1, 1), v(2, 1, 0)},  // back: no (1,1,1)
      {v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0)},  // left
      {v(2, 0, 0), v(2, 1, 0), v(2, 1, 1), v(2, 0, 1)},  // right
  };
  return block;
}

TEST(PolyhedralContacts, TJunctionMeshIsClosedAndItsTVerticesAreContactCorners) {
  const PartMesh block = t_junction_block();
  // The fixture really has T-junctions: the split vertex is in the top
  // squares but not in the front face.
  const std::size_t t_vertex = block_vertex(1, 0, 1);
  EXPECT_EQ(std::count(block.faces[1].begin(), block.faces[1].end(), t_vertex), 1);
  EXPECT_EQ(std::count(block.faces[3].begin(), block.faces[3].end(), t_vertex), 0);
  // A box on the right half, overhanging beyond x = 2: the contact is the
  // square [1,2]x[0,1] at z = 1, two of its corners the T-vertices.
  const ContactAnalysis c = analyse({box_mesh("top", at(1, 0, 1), at(3, 1, 2)), block});
  EXPECT_TRUE(c.notes.empty());
  EXPECT_EQ(rows_of(c), (PointPlanes{{v3(1, 0, 1), v3(0, 0, 1)},
                                     {v3(2, 0, 1), v3(0, 0, 1)},
                                     {v3(2, 1, 1), v3(0, 0, 1)},
                                     {v3(1, 1, 1), v3(0, 0, 1)}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(PolyhedralContacts, TJunctionOnTheFaceThatDoesNotListIt) {
  // A box in front of the right half touches the front face (which has no
  // vertex at (1,0,1)) in the square x in [1,2], z in [0,1]; its edge x = 1
  // ends at the T-vertex, where the block's cone is {y >= 0, z <= 0}. The
  // rows: the square's corners, normal -y (from the block into the box).
  const ContactAnalysis c = analyse({box_mesh("front", at(1, -1, 0), at(3, 0, 1)), t_junction_block()});
  EXPECT_TRUE(c.notes.empty());
  EXPECT_EQ(rows_of(c), (PointPlanes{{v3(1, 0, 0), v3(0, -1, 0)},
                                     {v3(2, 0, 0), v3(0, -1, 0)},
                                     {v3(2, 0, 1), v3(0, -1, 0)},
                                     {v3(1, 0, 1), v3(0, -1, 0)}}));
  EXPECT_TRUE(c.assembly.union_contacts.empty());
}

TEST(PolyhedralContacts, TJunctionWithoutItsLongEdgeIsNotClosed) {
  // The same block with only the left half of its front face: the right
  // top square's edge (1,0,1)->(2,0,1) is then unmatched (the check does
  // not just accept whatever has T-junctions).
  PartMesh open = t_junction_block();
  const auto v = block_vertex;
  open.faces[3] = {v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1)};  // front, left half only
  EXPECT_THROW(analyse({open}), ContactError);
}

}  // namespace
}  // namespace interlock
