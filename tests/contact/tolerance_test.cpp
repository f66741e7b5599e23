#include "interlock/contact/tolerance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "interlock/contact/polyhedral_contacts.h"
#include "support/meshes.h"

namespace interlock {
namespace {

using Point = std::array<double, 3>;

// A mesh over double coordinates (taken exactly, as a float file would be).
PartMesh float_mesh(const std::string& name, const std::vector<Point>& points,
                    const std::vector<std::vector<std::size_t>>& faces) {
  PartMesh m;
  m.name = name;
  m.source = "test float mesh " + name;
  for (const Point& p : points)
    m.vertices.push_back({Rational::from_double(p[0]), Rational::from_double(p[1]), Rational::from_double(p[2])});
  m.faces = faces;
  return m;
}

// The corners of the box [lo, hi], in test::box_mesh's order.
std::vector<Point> box_corners(const Point& lo, const Point& hi) {
  std::vector<Point> corners;
  for (int i = 0; i < 8; ++i) corners.push_back({i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]});
  return corners;
}
const std::vector<std::vector<std::size_t>> kBoxFaces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                         {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

PartMesh float_box(const std::string& name, const Point& lo, const Point& hi) {
  return float_mesh(name, box_corners(lo, hi), kBoxFaces);
}

ToleranceOptions tolerance(double distance) {
  ToleranceOptions options;
  options.distance = Rational::from_double(distance);
  return options;
}

ContactAnalysis analyse(const std::vector<PartMesh>& parts) { return polyhedral_contacts(parts, {}); }

void expect_four_contacts_along(const ContactAnalysis& c, const Vector& normal) {
  ASSERT_EQ(c.assembly.contacts.size(), 4u);
  EXPECT_TRUE(c.assembly.union_contacts.empty());
  for (const Contact& k : c.assembly.contacts) EXPECT_EQ(k.normal, normal);
}

const Vector kUp{Rational(0), Rational(0), Rational(1)};

TEST(TolerancePlanes, GapWithinTheToleranceSnapsToOnePlane) {
  const std::vector<PartMesh> parts = {float_box("top", {0, 0, 1.000000001}, {1, 1, 2}),
                                       float_box("bottom", {0, 0, 0}, {1, 1, 1})};
  EXPECT_TRUE(analyse(parts).assembly.contacts.empty());  // exactly, a gap

  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance(parts, tolerance(1e-6), report);
  ASSERT_EQ(snapped.size(), 2u);
  EXPECT_EQ(snapped[0].name, "top");
  expect_four_contacts_along(analyse(snapped), kUp);
  EXPECT_EQ(report.contact_planes, 1u);
  EXPECT_EQ(report.snapped_face_pairs, 1u);
  EXPECT_EQ(report.triangulated_faces, 0u);  // the sides stay planar: the moves are vertical
  EXPECT_GT(report.largest_gap, 0.5e-9);
  EXPECT_LT(report.largest_gap, 2e-9);
  EXPECT_EQ(report.largest_overlap, 0);
  EXPECT_LT(report.largest_move, 2e-9);
  EXPECT_EQ(report.distance, Rational::from_double(1e-6));
  std::size_t touching = 0;  // z = 1, as a primitive normal and its offset
  for (const TolerancePlane& plane : report.planes)
    if (plane.touching) {
      ++touching;
      EXPECT_EQ(plane.offset * plane.normal[2], Rational(1));
      EXPECT_EQ(plane.normal[2].abs(), Rational(1));
      EXPECT_EQ(plane.parts, (std::vector<std::size_t>{0, 1}));
    }
  EXPECT_EQ(touching, 1u);
  // The common plane is z = 1 exactly: the simplest offset.
  for (const PartMesh& part : snapped)
    for (const Vec3& p : part.vertices) EXPECT_TRUE(p[2] == Rational(0) || p[2] == Rational(1) || p[2] == Rational(2));
}

TEST(TolerancePlanes, PenetrationWithinTheToleranceSnapsToOnePlane) {
  const std::vector<PartMesh> parts = {float_box("top", {0, 0, 0.999999999}, {1, 1, 2}),
                                       float_box("bottom", {0, 0, 0}, {1, 1, 1})};
  EXPECT_THROW(analyse(parts), ContactError);  // exactly, the parts overlap

  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance(parts, tolerance(1e-6), report);
  expect_four_contacts_along(analyse(snapped), kUp);
  EXPECT_EQ(report.largest_gap, 0);
  EXPECT_GT(report.largest_overlap, 0.5e-9);
  EXPECT_LT(report.largest_overlap, 2e-9);
  EXPECT_EQ(report.moved_vertices, 4u);  // the top's corners: the common plane is z = 1
  // One entry: the top's bottom face (face 1) and the bottom's top face (face 2).
  std::size_t removed = 0;
  for (const ToleranceRelation& r : report.changes)
    if (r.change == ToleranceChange::overlap_removed) {
      ++removed;
      EXPECT_EQ(std::make_tuple(r.part_a, r.face_a, r.part_b, r.face_b), std::make_tuple(0u, 0u, 1u, 1u));
      EXPECT_NEAR(r.before, 1e-9, 1e-10);
    }
  EXPECT_EQ(removed, 1u);
}

TEST(TolerancePlanes, DeepPenetrationStaysAnError) {
  const std::vector<PartMesh> parts = {float_box("top", {0, 0, 0.999}, {1, 1, 2}),
                                       float_box("bottom", {0, 0, 0}, {1, 1, 1})};
  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance(parts, tolerance(1e-6), report);
  EXPECT_EQ(report.contact_planes, 0u);
  EXPECT_EQ(report.moved_vertices, 0u);
  try {
    analyse(snapped);
    FAIL() << "no error";
  } catch (const ContactError& e) {
    EXPECT_NE(std::string(e.what()).find("\"top\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"bottom\""), std::string::npos) << e.what();
  }
}

// Rotation about x by a, then about z by b.
Point rotate(const Point& p, double a, double b) {
  const Point q{p[0], std::cos(a) * p[1] - std::sin(a) * p[2], std::sin(a) * p[1] + std::cos(a) * p[2]};
  return {std::cos(b) * q[0] - std::sin(b) * q[1], std::sin(b) * q[0] + std::cos(b) * q[1], q[2]};
}

PartMesh rotated_box(const std::string& name, const Point& lo, const Point& hi, double a, double b) {
  std::vector<Point> corners = box_corners(lo, hi);
  for (Point& p : corners) p = rotate(p, a, b);
  return float_mesh(name, corners, kBoxFaces);
}

TEST(TolerancePlanes, TiltedContactPlaneSnaps) {
  const double a = 0.3, b = 0.5;
  // The top box is smaller, so that the contact is exactly its bottom face.
  const std::vector<PartMesh> parts = {rotated_box("top", {0.25, 0.25, 1.000000001}, {0.75, 0.75, 1.5}, a, b),
                                       rotated_box("bottom", {0, 0, 0}, {1, 1, 1}, a, b)};
  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance(parts, tolerance(1e-6), report);
  const ContactAnalysis c = analyse(snapped);
  ASSERT_EQ(c.assembly.contacts.size(), 4u);
  EXPECT_TRUE(c.assembly.union_contacts.empty());
  const Vector& normal = c.assembly.contacts[0].normal;
  for (const Contact& k : c.assembly.contacts) EXPECT_EQ(k.normal, normal);  // one plane
  const Point up = rotate({0, 0, 1}, a, b);
  const Point n{normal[0].to_double(), normal[1].to_double(), normal[2].to_double()};
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  EXPECT_GT((n[0] * up[0] + n[1] * up[1] + n[2] * up[2]) / length, std::cos(1e-6));
  EXPECT_EQ(report.contact_planes, 1u);
  EXPECT_GT(report.largest_gap, 0.5e-9);
  EXPECT_LT(report.largest_gap, 2e-9);
  EXPECT_LT(report.largest_overlap, 1e-12);
}

TEST(TolerancePlanes, RotatedDesignKeepsOneExactlyOrthogonalFrame) {
  const double a = 0.3, b = 0.5;
  const std::vector<PartMesh> parts = {rotated_box("top", {0.25, 0.25, 1.000000001}, {0.75, 0.75, 1.5}, a, b),
                                       rotated_box("bottom", {0, 0, 0}, {1, 1, 1}, a, b)};
  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance(parts, tolerance(1e-6), report);
  EXPECT_TRUE(report.rotated_frame);
  ASSERT_EQ(report.normal_clusters.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j)
      EXPECT_EQ(dot(report.normal_clusters[i].normal, report.normal_clusters[j].normal), Rational(0));
  // Every face of both boxes lies on a plane with one of the three normals.
  for (const PartMesh& part : snapped)
    for (const std::vector<std::size_t>& face : part.faces) {
      bool on_one = false;
      for (const NormalCluster& cluster : report.normal_clusters) {
        const Vec3 normal{cluster.normal[0], cluster.normal[1], cluster.normal[2]};
        const Rational offset = dot(normal, part.vertices[face[0]]);
        bool all = true;
        for (const std::size_t v : face) all = all && dot(normal, part.vertices[v]) == offset;
        on_one = on_one || all;
      }
      EXPECT_TRUE(on_one);
    }
  EXPECT_LT(report.largest_move, 1e-6);
}

TEST(TolerancePlanes, OppositeWallsNotQuiteParallelBecomeParallel) {
  std::vector<Point> corners = box_corners({0, 0, 0}, {1, 1, 1});
  corners[1][0] = corners[5][0] = 1 + 2e-7;  // the edge y = 0 of the face x = 1 moves out: the face tilts
  const std::vector<PartMesh> parts = {float_mesh("a", corners, kBoxFaces), float_box("b", {1, 0, 0}, {2, 1, 1})};
  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance(parts, tolerance(1e-6), report);
  for (const Vec3& p : snapped[0].vertices) EXPECT_TRUE(p[0] == Rational(0) || p[0] == Rational(1));
  bool parallel = false;  // face 5 (x = 0) and face 6 (x = 1) of "a"
  for (const ToleranceRelation& r : report.changes)
    if (r.change == ToleranceChange::made_parallel) {
      parallel = true;
      EXPECT_NEAR(r.before, 2e-7, 1e-8);
    }
  EXPECT_TRUE(parallel);
  EXPECT_NEAR(report.largest_angle_change, 2e-7, 1e-8);
  expect_four_contacts_along(analyse(snapped), Vector{Rational(-1), Rational(0), Rational(0)});
}

TEST(TolerancePlanes, FaceBentByMoreThanTheToleranceBecomesOnePlane) {
  // The front of "a" is two quads, y = 0 for x in [0, 1] and then turning
  // by 2e-6 rad (2 eps over its length, too much to join them as one
  // surface). "left" touches the first exactly, "right" faces the second
  // 5e-7 away. The two contact planes are almost parallel, so they meet far
  // from the vertices they share: they are merged into one.
  const double bend = 2e-6, gap = 5e-7;
  std::vector<Point> a_points;  // the bottom outline, then the top one
  for (const double z : {0.0, 1.0})
    for (const Point& p : std::vector<Point>{{0, 0, z}, {1, 0, z}, {2, -bend, z}, {2, 1, z}, {0, 1, z}})
      a_points.push_back(p);
  const PartMesh a = float_mesh(
      "a", a_points,
      {{0, 4, 3, 2, 1}, {5, 6, 7, 8, 9}, {0, 1, 6, 5}, {1, 2, 7, 6}, {2, 3, 8, 7}, {3, 4, 9, 8}, {4, 0, 5, 9}});
  const PartMesh left = float_box("left", {0.25, -1, 0}, {0.75, 0, 1});
  // The back of "right" lies on the second quad's plane moved out by `gap`.
  const double length = std::sqrt(1 + bend * bend);
  const Point out{-bend / length, -1 / length, 0};
  std::vector<Point> corners;
  for (const double z : {0.0, 1.0})
    for (const double x : {1.25, 1.75}) {
      corners.push_back({x + gap * out[0], -bend * (x - 1) + gap * out[1], z});
      corners.push_back({x, -1, z});
    }
  // corners: 0 back 1.25, 1 front 1.25, 2 back 1.75, 3 front 1.75, then the same at z = 1 (+4).
  const PartMesh right = float_mesh(
      "right", corners, {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}});
  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance({a, left, right}, tolerance(1e-6), report);
  EXPECT_EQ(report.contact_planes, 1u);
  bool one_plane = false;  // the two quads of "a" and both blocks
  for (const TolerancePlane& plane : report.planes)
    one_plane = one_plane || plane.parts == std::vector<std::size_t>{0, 1, 2};
  EXPECT_TRUE(one_plane);
  EXPECT_LT(report.largest_move, 10e-6);
  const ContactAnalysis c = analyse(snapped);
  ASSERT_EQ(c.assembly.contacts.size(), 8u);
  for (const Contact& k : c.assembly.contacts) EXPECT_EQ(k.normal, c.assembly.contacts[0].normal);
}

// A triangular prism along y balanced on its lower edge on a unit box, the
// edge `depth` below the box's top (negative: above). Its sloped faces have
// no small integer normals, so only snapping the edge onto the top makes
// the contact exact.
PartMesh prism_on_edge(double depth) {
  const std::vector<Point> points = {{0.5, 0, 1 - depth}, {0.13, 0, 1.41}, {0.79, 0, 1.43},
                                     {0.5, 1, 1 - depth}, {0.13, 1, 1.41}, {0.79, 1, 1.43}};
  return float_mesh("prism", points, {{0, 1, 2}, {3, 5, 4}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}});
}

TEST(ToleranceLines, EdgeWithinTheToleranceOfAFaceTouchesIt) {
  const PartMesh box = float_box("box", {0, 0, 0}, {1, 1, 1});
  for (const double depth : {3e-8, -3e-8}) {
    const std::vector<PartMesh> parts = {prism_on_edge(depth), box};
    if (depth > 0) {
      EXPECT_THROW(analyse(parts), ContactError);  // exactly, the edge cuts into the box
    }
    ToleranceReport report;
    const std::vector<PartMesh> snapped = snap_to_tolerance(parts, tolerance(1e-6), report);
    EXPECT_EQ(snapped[0].vertices[0][2], Rational(1)) << depth;
    EXPECT_EQ(snapped[0].vertices[3][2], Rational(1)) << depth;
    std::size_t onto = 0;
    for (const ToleranceRelation& r : report.changes)
      if (r.change == ToleranceChange::moved_onto_face) {
        ++onto;
        EXPECT_EQ(std::make_pair(r.part_a, r.part_b), std::make_pair(std::size_t{1}, std::size_t{0}));
        EXPECT_NEAR(r.before, 3e-8, 1e-9);
      }
    EXPECT_EQ(onto, 2u) << depth;
    const ContactAnalysis c = analyse(snapped);
    ASSERT_FALSE(c.assembly.contacts.empty()) << depth;
    for (const Contact& k : c.assembly.contacts) EXPECT_EQ(k.normal, kUp);
  }
}

TEST(ToleranceFaces, NonPlanarQuadIsSnappedFlat) {
  std::vector<Point> corners = box_corners({0, 0, 0}, {1, 1, 1});
  corners[3][2] = 1e-10;  // a bottom corner moves up: the bottom face bends (the sides stay planar)
  const std::vector<PartMesh> parts = {float_box("top", {0, 0, 1}, {1, 1, 2}),
                                       float_mesh("bottom", corners, kBoxFaces)};
  EXPECT_THROW(analyse(parts), ContactError);  // not planar

  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance(parts, tolerance(1e-6), report);
  // The bottom face's cluster is the z axis and its plane z = 0: the corner moves back.
  EXPECT_EQ(report.triangulated_faces, 0u);
  EXPECT_EQ(report.moved_vertices, 1u);
  EXPECT_EQ(snapped[1].faces, kBoxFaces);
  EXPECT_EQ(snapped[1].vertices[3][2], Rational(0));
  expect_four_contacts_along(analyse(snapped), kUp);
}

TEST(ToleranceFaces, TJunctionOffItsEdgeIsClosed) {
  // The top face is split at x = 1 by a vertex 1e-12 off the front edge;
  // the front face does not have that vertex: exactly, the surface has a slit.
  const std::vector<Point> points = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0},     {0, 0, 1},
                                     {2, 0, 1}, {2, 1, 1}, {0, 1, 1}, {1, 1e-12, 1}, {1, 1, 1}};
  const PartMesh bottom =
      float_mesh("bottom", points,
                 {{0, 3, 2, 1}, {4, 8, 9, 7}, {8, 5, 6, 9}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}});
  const PartMesh top = float_box("top", {0, 0, 1}, {2, 1, 2});
  EXPECT_THROW(analyse({top, bottom}), ContactError);

  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance({top, bottom}, tolerance(1e-6), report);
  EXPECT_EQ(report.t_junction_vertices, 2u);  // also the exact one on the back edge
  const ContactAnalysis c = analyse(snapped);
  EXPECT_EQ(c.assembly.contacts.size(), 4u);
}

TEST(ToleranceFaces, ExactInputIsLeftAsItIs) {
  const std::vector<PartMesh> parts = {
      test::box_mesh("top", {Rational(0), Rational(0), Rational(1)}, {Rational(1), Rational(1), Rational(2)}),
      test::box_mesh("bottom", {Rational(0), Rational(0), Rational(0)}, {Rational(1), Rational(1), Rational(1)})};
  ToleranceReport report;
  const std::vector<PartMesh> snapped = snap_to_tolerance(parts, tolerance(1e-6), report);
  EXPECT_EQ(report.contact_planes, 1u);
  EXPECT_EQ(report.moved_vertices, 0u);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    EXPECT_EQ(snapped[p].vertices, parts[p].vertices);
    EXPECT_EQ(snapped[p].faces, parts[p].faces);
  }
}

TEST(ToleranceFaces, DuplicatedVerticesAreMergedAndSaidSo) {
  // The top box's bottom face has its own copies of its corners. Snapping
  // merges them (the exact analysis then sees none), so the report says so.
  std::vector<Point> points = box_corners({0, 0, 1}, {1, 1, 2});
  std::vector<std::vector<std::size_t>> faces = kBoxFaces;
  for (std::size_t& v : faces[0]) {
    points.push_back(points[v]);
    v = points.size() - 1;
  }
  const PartMesh top = float_mesh("top", points, faces);
  ToleranceReport report;
  const std::vector<PartMesh> snapped =
      snap_to_tolerance({top, float_box("bottom", {0, 0, 0}, {1, 1, 1})}, tolerance(1e-6), report);
  ASSERT_EQ(report.repairs.size(), 1u);
  EXPECT_EQ(report.repairs[0].part, 0u);
  EXPECT_EQ(report.repairs[0].merged_vertices, 4u);
  const ContactAnalysis c = analyse(snapped);
  EXPECT_TRUE(c.notes.empty());
  expect_four_contacts_along(c, kUp);
}

TEST(ToleranceErrors, VertexThatWouldMoveTooFarIsAnError) {
  // A wedge (apex angle about 0.1 rad) between a slab below and a block
  // above its slope, both 0.7 eps away and nine times as wide as the wedge:
  // the two contact planes lie nearer the slab and the block than the wedge
  // and meet about 20 eps from the apex.
  const double eps = 1e-6, gap = 0.7 * eps;
  const PartMesh wedge = float_mesh("wedge", {{0, 0, 0}, {10, 0, 0}, {10, 0, 1}, {0, 1, 0}, {10, 1, 0}, {10, 1, 1}},
                                    {{0, 3, 4, 1}, {0, 2, 5, 3}, {1, 4, 5, 2}, {0, 1, 2}, {3, 5, 4}});
  const PartMesh slab = float_box("slab", {0, -4, -1}, {10, 5, -gap});
  // Above the slope z = x / 10: a prism with its lower face parallel to it.
  const double lift = gap * std::sqrt(1.01);  // vertical offset of a plane gap away along the slope normal
  const PartMesh block =
      float_mesh("block", {{0, -4, lift}, {10, -4, 1 + lift}, {0, -4, 2}, {0, 5, lift}, {10, 5, 1 + lift}, {0, 5, 2}},
                 {{0, 3, 4, 1}, {0, 2, 5, 3}, {1, 4, 5, 2}, {0, 1, 2}, {3, 5, 4}});
  ToleranceOptions options = tolerance(eps);
  options.max_move_factor = 2;
  ToleranceReport report;
  try {
    snap_to_tolerance({wedge, slab, block}, options, report);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"wedge\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("would move"), std::string::npos) << e.what();
  }
  options.max_move_factor = 40;
  EXPECT_NO_THROW(snap_to_tolerance({wedge, slab, block}, options, report));
  EXPECT_GT(report.largest_move, 2 * eps);
}

TEST(ToleranceErrors, InvalidOptionsAreRejected) {
  const std::vector<PartMesh> parts = {float_box("a", {0, 0, 0}, {1, 1, 1})};
  ToleranceReport report;
  EXPECT_THROW(snap_to_tolerance(parts, tolerance(0), report), std::invalid_argument);
  ToleranceOptions options = tolerance(1e-6);
  options.max_angle = 2;
  EXPECT_THROW(snap_to_tolerance(parts, options, report), std::invalid_argument);
}

}  // namespace
}  // namespace interlock
