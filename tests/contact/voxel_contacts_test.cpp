// Voxel puzzles -> contact constraints: hand-computed cases, and
// independent brute-force checks of the translation analysis (exact) and of
// the rigid-motion bounds (inner implies exact implies outer).
#include "interlock/contact/voxel_contacts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdlib>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "interlock/kernel/motion.h"

namespace interlock {
namespace {

using P3 = std::array<long long, 3>;

struct Cell {
  long long x, y, z;
  std::size_t part;  // 1-based
};

VoxelGrid make_grid(std::size_t nx, std::size_t ny, std::size_t nz, std::size_t parts, const std::vector<Cell>& cells) {
  VoxelGrid g;
  g.nx = nx;
  g.ny = ny;
  g.nz = nz;
  for (std::size_t k = 1; k <= parts; ++k) g.ids.push_back("P" + std::to_string(k));
  g.cells.assign(nx * ny * nz, 0);
  for (const Cell& c : cells)
    g.cells[g.index(static_cast<std::size_t>(c.x), static_cast<std::size_t>(c.y), static_cast<std::size_t>(c.z))] =
        c.part;
  return g;
}

long long as_int(const Rational& r) {
  EXPECT_TRUE(r.is_integer()) << r;
  return std::stoll(r.to_string());
}

P3 as_p3(const Vector& v) {
  EXPECT_EQ(v.size(), 3u);
  return {as_int(v[0]), as_int(v[1]), as_int(v[2])};
}

// (moving, fixed, point, normal) of a regular contact.
Vec3 vec3(const P3& p) { return {Rational(p[0]), Rational(p[1]), Rational(p[2])}; }

using C = std::tuple<std::size_t, std::size_t, P3, P3>;
std::vector<C> contacts_of(const ContactSet& a) {
  std::vector<C> out;
  for (const Contact& c : a.contacts) out.emplace_back(c.moving, c.fixed, as_p3(c.point), as_p3(c.normal));
  return out;
}

// One alternative as a list of (point, normal).
using Alt = std::vector<std::pair<P3, P3>>;
struct U {
  std::size_t moving, fixed;
  std::vector<Alt> alternatives;
  bool operator==(const U& o) const { return moving == o.moving && fixed == o.fixed && alternatives == o.alternatives; }
};
std::ostream& operator<<(std::ostream& out, const U& u) {
  out << u.moving << "->" << u.fixed << " {";
  for (const Alt& alt : u.alternatives) {
    out << " [";
    for (const auto& [p, n] : alt)
      out << " (" << p[0] << "," << p[1] << "," << p[2] << ")n(" << n[0] << "," << n[1] << "," << n[2] << ")";
    out << " ]";
  }
  return out << " }";
}
std::vector<U> unions_of(const ContactSet& a) {
  std::vector<U> out;
  for (const UnionContact& u : a.union_contacts) {
    U x{u.moving, u.fixed, {}};
    for (const auto& alt : u.alternatives) {
      Alt y;
      for (const PointPlane& pp : alt) y.emplace_back(as_p3(pp.point), as_p3(pp.normal));
      x.alternatives.push_back(y);
    }
    out.push_back(x);
  }
  return out;
}

const P3 kMinusX{-1, 0, 0}, kPlusX{1, 0, 0}, kMinusY{0, -1, 0}, kPlusY{0, 1, 0}, kMinusZ{0, 0, -1}, kPlusZ{0, 0, 1};

TEST(VoxelContacts, FaceNeighboursGiveTheSquaresCorners) {
  // P1 in [0,1]^3, P2 in [1,2]x[0,1]^2: D = +x, P1 may move towards -x: n = (-1,0,0).
  const ContactSet a = voxel_assembly(make_grid(2, 1, 1, 2, {{0, 0, 0, 1}, {1, 0, 0, 2}}), ContactBound::outer);
  EXPECT_EQ(a.ambient, 3);
  EXPECT_EQ(a.parts, (std::vector<std::string>{"P1", "P2"}));
  EXPECT_EQ(contacts_of(a), (std::vector<C>{{0, 1, {1, 0, 0}, kMinusX},
                                            {0, 1, {1, 1, 0}, kMinusX},
                                            {0, 1, {1, 1, 1}, kMinusX},
                                            {0, 1, {1, 0, 1}, kMinusX}}));
  EXPECT_TRUE(a.union_contacts.empty());

  // Swapped: P1 (moving) is on the +x side, so n = (1,0,0).
  const ContactSet b = voxel_assembly(make_grid(2, 1, 1, 2, {{0, 0, 0, 2}, {1, 0, 0, 1}}), ContactBound::inner);
  EXPECT_EQ(
      contacts_of(b),
      (std::vector<C>{
          {0, 1, {1, 0, 0}, kPlusX}, {0, 1, {1, 1, 0}, kPlusX}, {0, 1, {1, 1, 1}, kPlusX}, {0, 1, {1, 0, 1}, kPlusX}}));
  EXPECT_TRUE(b.union_contacts.empty());

  // Along z: P1 on top of P2, P1 may lift: n = (0,0,1); the plane z = 1, corners in (x, y).
  const ContactSet c = voxel_assembly(make_grid(1, 1, 2, 2, {{0, 0, 0, 2}, {0, 0, 1, 1}}), ContactBound::outer);
  EXPECT_EQ(
      contacts_of(c),
      (std::vector<C>{
          {0, 1, {0, 0, 1}, kPlusZ}, {0, 1, {1, 0, 1}, kPlusZ}, {0, 1, {1, 1, 1}, kPlusZ}, {0, 1, {0, 1, 1}, kPlusZ}}));
}

TEST(VoxelContacts, SlabNextToSlabKeepsOnlyHullVertices) {
  // 2x1 slabs side by side along x: common face x = 1, y in [0,2], z in [0,1].
  // The midpoints (1,1,0), (1,1,1) are not hull vertices; the two diagonal
  // edge pairs lie on the face and are implied.
  const VoxelContacts r = voxel_contacts(
      make_grid(2, 2, 1, 2, {{0, 0, 0, 1}, {0, 1, 0, 1}, {1, 0, 0, 2}, {1, 1, 0, 2}}), ContactBound::outer);
  EXPECT_EQ(contacts_of(r.assembly), (std::vector<C>{{0, 1, {1, 0, 0}, kMinusX},
                                                     {0, 1, {1, 2, 0}, kMinusX},
                                                     {0, 1, {1, 2, 1}, kMinusX},
                                                     {0, 1, {1, 0, 1}, kMinusX}}));
  EXPECT_TRUE(r.assembly.union_contacts.empty());
  EXPECT_EQ(r.stats.face_pairs, 2u);
  EXPECT_EQ(r.stats.edge_pairs, 2u);
  EXPECT_EQ(r.stats.implied_unions, 4u);  // two edges, two endpoints each
}

TEST(VoxelContacts, SlabNextToCube) {
  // P1 = 2x1 slab at x = 0, P2 = one cube at (1,0,0): the face is the unit
  // square; the edge pair (0,1,0)-(1,0,0) lies on the face's boundary.
  for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
    const VoxelContacts r = voxel_contacts(make_grid(2, 2, 1, 2, {{0, 0, 0, 1}, {0, 1, 0, 1}, {1, 0, 0, 2}}), bound);
    EXPECT_EQ(contacts_of(r.assembly), (std::vector<C>{{0, 1, {1, 0, 0}, kMinusX},
                                                       {0, 1, {1, 1, 0}, kMinusX},
                                                       {0, 1, {1, 1, 1}, kMinusX},
                                                       {0, 1, {1, 0, 1}, kMinusX}}));
    EXPECT_TRUE(r.assembly.union_contacts.empty());
    EXPECT_EQ(r.stats.implied_unions, bound == ContactBound::outer ? 2u : 1u);
  }
}

TEST(VoxelContacts, EdgeOnly) {
  // P1 at (0,0,0), P2 at (1,1,0): D = (1,1,0), common edge (1,1,0)-(1,1,1).
  const VoxelGrid g = make_grid(2, 2, 1, 2, {{0, 0, 0, 1}, {1, 1, 0, 2}});
  const P3 p{1, 1, 0}, q{1, 1, 1};
  const ContactSet outer = voxel_assembly(g, ContactBound::outer);
  EXPECT_TRUE(outer.contacts.empty());
  EXPECT_EQ(unions_of(outer),
            (std::vector<U>{{0, 1, {{{p, kMinusX}}, {{p, kMinusY}}}}, {0, 1, {{{q, kMinusX}}, {{q, kMinusY}}}}}));
  // The analysis' notes: one per union contact, the edge with its end and cells.
  const ContactAnalysis analysis = voxel_analysis(g, ContactBound::outer);
  ASSERT_EQ(analysis.union_notes.size(), 2u);
  for (std::size_t u = 0; u < 2; ++u) {
    const UnionContactNote& note = analysis.union_notes[u];
    EXPECT_EQ(note.source, UnionContactNote::Source::voxels);
    EXPECT_EQ(note.moving, 0u);
    EXPECT_EQ(note.fixed, 1u);
    EXPECT_TRUE(note.from_segment);
    ASSERT_EQ(note.places.size(), 1u);
    const UnionContactPlace& place = note.places[0];
    EXPECT_EQ(place.kind, UnionContactPlace::Kind::segment);
    EXPECT_EQ(place.from, vec3(p));
    EXPECT_EQ(place.to, vec3(q));
    EXPECT_EQ(place.bound, ContactBound::outer);
    EXPECT_EQ(place.outer_at, vec3(u == 0 ? p : q));
    EXPECT_EQ(place.moving_cell, vec3({0, 0, 0}));
    EXPECT_EQ(place.fixed_cell, vec3({1, 1, 0}));
  }

  const VoxelContacts inner = voxel_contacts(g, ContactBound::inner);
  EXPECT_TRUE(inner.assembly.contacts.empty());
  EXPECT_EQ(unions_of(inner.assembly),
            (std::vector<U>{{0, 1, {{{p, kMinusX}, {q, kMinusX}}, {{p, kMinusY}, {q, kMinusY}}}}}));
  ASSERT_EQ(inner.union_info.size(), 1u);
  EXPECT_TRUE(inner.union_info[0].from_segment);
  ASSERT_EQ(inner.union_info[0].sources.size(), 1u);
  const DegenerateSource& s = inner.union_info[0].sources[0];
  EXPECT_EQ(s.kind, DegenerateKind::edge);
  EXPECT_EQ(s.p, p);
  EXPECT_EQ(s.q, q);
  EXPECT_EQ(s.moving_cell, (P3{0, 0, 0}));
  EXPECT_EQ(s.fixed_cell, (P3{1, 1, 0}));
  EXPECT_EQ(s.union_points, (std::vector<P3>{p, q}));
  const ContactAnalysis analysis_inner = voxel_analysis(g, ContactBound::inner);
  ASSERT_EQ(analysis_inner.union_notes.size(), 1u);
  ASSERT_EQ(analysis_inner.union_notes[0].places.size(), 1u);
  EXPECT_EQ(analysis_inner.union_notes[0].places[0].bound, ContactBound::inner);
}

TEST(VoxelContacts, VertexOnly) {
  // P2 at the origin cell, P1 at (1,1,1): D = (-1,-1,-1), normals +e_k.
  for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
    const VoxelContacts r = voxel_contacts(make_grid(2, 2, 2, 2, {{0, 0, 0, 2}, {1, 1, 1, 1}}), bound);
    const P3 p{1, 1, 1};
    EXPECT_TRUE(r.assembly.contacts.empty());
    EXPECT_EQ(unions_of(r.assembly), (std::vector<U>{{0, 1, {{{p, kPlusX}}, {{p, kPlusY}}, {{p, kPlusZ}}}}}));
    ASSERT_EQ(r.union_info.size(), 1u);
    EXPECT_FALSE(r.union_info[0].from_segment);
    const ContactAnalysis analysis = voxel_analysis(make_grid(2, 2, 2, 2, {{0, 0, 0, 2}, {1, 1, 1, 1}}), bound);
    ASSERT_EQ(analysis.union_notes.size(), 1u);
    const UnionContactNote& note = analysis.union_notes[0];
    EXPECT_FALSE(note.from_segment);
    ASSERT_EQ(note.places.size(), 1u);
    EXPECT_EQ(note.places[0].kind, UnionContactPlace::Kind::point);
    EXPECT_EQ(note.places[0].from, vec3(p));
    EXPECT_EQ(note.places[0].moving_cell, vec3({1, 1, 1}));
    EXPECT_EQ(note.places[0].fixed_cell, vec3({0, 0, 0}));
  }
}

TEST(VoxelContacts, EdgeImpliedByFaceOfLShape) {
  // L-shaped P1 = (0,0,0), (0,1,0), (1,1,0) around P2 = (1,0,0): faces on
  // x = 1 (normal -x) and y = 1 (normal +y); the diagonal pair (0,1,0)-(1,0,0)
  // shares the edge (1,1,0)-(1,1,1), which lies on both faces: dropped.
  for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
    const VoxelContacts r =
        voxel_contacts(make_grid(2, 2, 1, 2, {{0, 0, 0, 1}, {0, 1, 0, 1}, {1, 1, 0, 1}, {1, 0, 0, 2}}), bound);
    EXPECT_EQ(contacts_of(r.assembly), (std::vector<C>{{0, 1, {1, 0, 0}, kMinusX},
                                                       {0, 1, {1, 1, 0}, kMinusX},
                                                       {0, 1, {1, 1, 1}, kMinusX},
                                                       {0, 1, {1, 0, 1}, kMinusX},
                                                       {0, 1, {1, 1, 0}, kPlusY},
                                                       {0, 1, {2, 1, 0}, kPlusY},
                                                       {0, 1, {2, 1, 1}, kPlusY},
                                                       {0, 1, {1, 1, 1}, kPlusY}}));
    EXPECT_TRUE(r.assembly.union_contacts.empty());
    EXPECT_EQ(r.stats.edge_pairs, 1u);
    EXPECT_GE(r.stats.implied_unions, 1u);
  }
}

TEST(VoxelContacts, EdgeNotImpliedByAFaceElsewhere) {
  // P1 = (0,0,0), (0,0,2); P2 = (1,0,2), (1,1,0). The face x = 1 covers
  // y in [0,1], z in [2,3]; the edge (1,1,0)-(1,1,1) is outside: kept.
  const VoxelGrid g = make_grid(2, 2, 3, 2, {{0, 0, 0, 1}, {0, 0, 2, 1}, {1, 0, 2, 2}, {1, 1, 0, 2}});
  const P3 p{1, 1, 0}, q{1, 1, 1};
  const ContactSet outer = voxel_assembly(g, ContactBound::outer);
  EXPECT_EQ(outer.contacts.size(), 4u);
  EXPECT_EQ(unions_of(outer),
            (std::vector<U>{{0, 1, {{{p, kMinusX}}, {{p, kMinusY}}}}, {0, 1, {{{q, kMinusX}}, {{q, kMinusY}}}}}));
  const ContactSet inner = voxel_assembly(g, ContactBound::inner);
  EXPECT_EQ(inner.contacts.size(), 4u);
  EXPECT_EQ(unions_of(inner), (std::vector<U>{{0, 1, {{{p, kMinusX}, {q, kMinusX}}, {{p, kMinusY}, {q, kMinusY}}}}}));
}

TEST(VoxelContacts, EdgeHalfCoveredByAFace) {
  // P1 = (0,0,0), (0,0,1); P2 = (1,0,1), (1,1,0). The face x = 1 covers
  // y in [0,1], z in [1,2]; the edge (1,1,0)-(1,1,1) touches it at (1,1,1)
  // only. Outer: the union at (1,1,1) is implied, the one at (1,1,0) stays.
  // Inner: one plane along the whole edge is not implied, so it stays. The
  // vertex pair (0,0,1)-(1,1,0) at (1,1,1) and the edge pair (0,0,0)-(1,0,1)
  // on the face's boundary are implied.
  const VoxelGrid g = make_grid(2, 2, 2, 2, {{0, 0, 0, 1}, {0, 0, 1, 1}, {1, 0, 1, 2}, {1, 1, 0, 2}});
  const P3 p{1, 1, 0}, q{1, 1, 1};
  const VoxelContacts outer = voxel_contacts(g, ContactBound::outer);
  EXPECT_EQ(outer.assembly.contacts.size(), 4u);
  EXPECT_EQ(unions_of(outer.assembly), (std::vector<U>{{0, 1, {{{p, kMinusX}}, {{p, kMinusY}}}}}));
  EXPECT_EQ(outer.stats.edge_pairs, 2u);
  EXPECT_EQ(outer.stats.vertex_pairs, 1u);
  EXPECT_EQ(outer.stats.implied_unions, 4u);  // 2 endpoints of the covered edge, 1 endpoint, 1 vertex
  const VoxelContacts inner = voxel_contacts(g, ContactBound::inner);
  EXPECT_EQ(unions_of(inner.assembly),
            (std::vector<U>{{0, 1, {{{p, kMinusX}, {q, kMinusX}}, {{p, kMinusY}, {q, kMinusY}}}}}));
  EXPECT_EQ(inner.stats.implied_unions, 2u);  // the covered edge, the vertex
}

TEST(VoxelContacts, DisconnectedRegionsOnOnePlaneGiveOneHull) {
  const VoxelContacts r = voxel_contacts(
      make_grid(2, 3, 1, 2, {{0, 0, 0, 1}, {0, 2, 0, 1}, {1, 0, 0, 2}, {1, 2, 0, 2}}), ContactBound::outer);
  EXPECT_EQ(contacts_of(r.assembly), (std::vector<C>{{0, 1, {1, 0, 0}, kMinusX},
                                                     {0, 1, {1, 3, 0}, kMinusX},
                                                     {0, 1, {1, 3, 1}, kMinusX},
                                                     {0, 1, {1, 0, 1}, kMinusX}}));
  EXPECT_TRUE(r.assembly.union_contacts.empty());
  EXPECT_EQ(r.stats.face_pairs, 2u);
}

TEST(VoxelContacts, IdenticalUnionsMergedAndImpliedOnesDropped) {
  // P1 = (0,0,0), (0,0,1); P2 = (1,1,0), (1,1,1): two collinear edges with
  // the common endpoint (1,1,1), and two vertex pairs at (1,1,1).
  const VoxelGrid g = make_grid(2, 2, 2, 2, {{0, 0, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 2}, {1, 1, 1, 2}});
  const P3 a{1, 1, 0}, b{1, 1, 1}, c{1, 1, 2};
  const VoxelContacts outer = voxel_contacts(g, ContactBound::outer);
  EXPECT_TRUE(outer.assembly.contacts.empty());
  EXPECT_EQ(unions_of(outer.assembly), (std::vector<U>{{0, 1, {{{a, kMinusX}}, {{a, kMinusY}}}},
                                                       {0, 1, {{{b, kMinusX}}, {{b, kMinusY}}}},
                                                       {0, 1, {{{c, kMinusX}}, {{c, kMinusY}}}}}));
  EXPECT_EQ(outer.stats.merged_unions, 1u);     // the two endpoint unions at (1,1,1)
  EXPECT_EQ(outer.stats.dominated_unions, 2u);  // the vertex unions, implied by the one at (1,1,1)
  ASSERT_EQ(outer.union_info.size(), 3u);
  EXPECT_EQ(outer.union_info[1].sources.size(), 2u);

  const VoxelContacts inner = voxel_contacts(g, ContactBound::inner);
  EXPECT_EQ(unions_of(inner.assembly),
            (std::vector<U>{{0, 1, {{{a, kMinusX}, {b, kMinusX}}, {{a, kMinusY}, {b, kMinusY}}}},
                            {0, 1, {{{b, kMinusX}, {c, kMinusX}}, {{b, kMinusY}, {c, kMinusY}}}}}));
  EXPECT_EQ(inner.stats.dominated_unions, 2u);
}

TEST(VoxelContacts, NoContactsWithoutTouchingOrWithinAPart) {
  // One part only.
  EXPECT_TRUE(voxel_assembly(make_grid(2, 2, 2, 1, {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 1, 1}, {0, 1, 1, 1}}),
                             ContactBound::outer)
                  .contacts.empty());
  // Two parts two cells apart, and a part id without cells.
  const ContactSet a = voxel_assembly(make_grid(3, 3, 3, 3, {{0, 0, 0, 1}, {2, 2, 2, 2}, {2, 0, 0, 2}, {0, 2, 1, 1}}),
                                      ContactBound::inner);
  EXPECT_EQ(a.parts.size(), 3u);
  EXPECT_TRUE(a.contacts.empty());
  EXPECT_TRUE(a.union_contacts.empty());
}

TEST(VoxelContacts, RejectsInconsistentGrids) {
  VoxelGrid g = make_grid(2, 1, 1, 2, {{0, 0, 0, 1}, {1, 0, 0, 2}});
  g.cells.push_back(0);
  EXPECT_THROW(voxel_assembly(g, ContactBound::outer), std::invalid_argument);
  g.cells.pop_back();
  g.cells[0] = 3;
  EXPECT_THROW(voxel_assembly(g, ContactBound::outer), std::invalid_argument);
}

// ---- Brute force ----

VoxelGrid random_grid(std::mt19937& rng, std::size_t n, std::size_t parts) {
  VoxelGrid g;
  g.nx = g.ny = g.nz = n;
  for (std::size_t k = 1; k <= parts; ++k) g.ids.push_back(std::to_string(k));
  std::uniform_int_distribution<std::size_t> value(0, parts);
  std::bernoulli_distribution empty(0.3);
  g.cells.resize(n * n * n);
  for (std::size_t& c : g.cells) c = empty(rng) ? 0 : value(rng);
  return g;
}

struct CubePair {
  std::size_t a, b;  // part indices, a < b
  P3 ca, d;          // cell of a, d = c_b - c_a in {-1,0,1}^3 \ 0
};

// Every touching cube pair of different parts, straight from the definition.
std::vector<CubePair> cube_pairs(const VoxelGrid& g) {
  std::vector<CubePair> out;
  const long long n[3] = {static_cast<long long>(g.nx), static_cast<long long>(g.ny), static_cast<long long>(g.nz)};
  const auto value = [&](const P3& c) {
    return g.at(static_cast<std::size_t>(c[0]), static_cast<std::size_t>(c[1]), static_cast<std::size_t>(c[2]));
  };
  for (long long x = 0; x < n[0]; ++x)
    for (long long y = 0; y < n[1]; ++y)
      for (long long z = 0; z < n[2]; ++z)
        for (long long X = 0; X < n[0]; ++X)
          for (long long Y = 0; Y < n[1]; ++Y)
            for (long long Z = 0; Z < n[2]; ++Z) {
              const P3 c{x, y, z}, e{X, Y, Z};
              const std::size_t v = value(c), w = value(e);
              if (v == 0 || w == 0 || v >= w) continue;
              const P3 d{X - x, Y - y, Z - z};
              if (std::abs(d[0]) > 1 || std::abs(d[1]) > 1 || std::abs(d[2]) > 1) continue;
              out.push_back({v - 1, w - 1, c, d});
            }
  return out;
}

bool translation_allowed_by_cubes(const std::vector<CubePair>& pairs, std::size_t a, std::size_t b, const P3& u) {
  for (const CubePair& p : pairs) {
    if (p.a != a || p.b != b) continue;
    bool some = false;
    for (int k = 0; k < 3; ++k) some = some || (p.d[k] != 0 && u[k] * p.d[k] <= 0);
    if (!some) return false;
  }
  return true;
}

// The emitted constraints of pair (a, b) evaluated at twist X (3 or 6 components).
bool allowed_by_assembly(const ContactSet& asm_, const MotionSpace& space, std::size_t a, std::size_t b,
                         const Vector& twist) {
  for (const Contact& c : asm_.contacts)
    if (c.moving == a && c.fixed == b && dot(contact_row(space, c.point, c.normal), twist).sign() < 0) return false;
  for (const UnionContact& u : asm_.union_contacts) {
    if (u.moving != a || u.fixed != b) continue;
    bool some = false;
    for (const auto& alt : u.alternatives) {
      bool all = true;
      for (const PointPlane& pp : alt) all = all && dot(contact_row(space, pp.point, pp.normal), twist).sign() >= 0;
      some = some || all;
    }
    if (!some) return false;
  }
  return true;
}

TEST(VoxelContactsBruteForce, TranslationsMatchTheCubePairRuleExactly) {
  std::mt19937 rng(20240611);
  const MotionSpace space{3, MotionKind::translation};
  std::size_t unions_seen = 0, forbidden_seen = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const std::size_t parts = 2 + static_cast<std::size_t>(trial % 3);
    const VoxelGrid g = random_grid(rng, 3, parts);
    const std::vector<CubePair> pairs = cube_pairs(g);
    for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
      const ContactSet asm_ = voxel_assembly(g, bound);
      unions_seen += asm_.union_contacts.size();
      for (const Contact& c : asm_.contacts) ASSERT_LT(c.moving, c.fixed);
      for (const UnionContact& u : asm_.union_contacts) ASSERT_LT(u.moving, u.fixed);
      for (std::size_t a = 0; a < parts; ++a)
        for (std::size_t b = a + 1; b < parts; ++b)
          for (long long ux = -2; ux <= 2; ++ux)
            for (long long uy = -2; uy <= 2; ++uy)
              for (long long uz = -2; uz <= 2; ++uz) {
                const P3 u{ux, uy, uz};
                const bool expected = translation_allowed_by_cubes(pairs, a, b, u);
                forbidden_seen += expected ? 0 : 1;
                ASSERT_EQ(allowed_by_assembly(asm_, space, a, b, {Rational(ux), Rational(uy), Rational(uz)}), expected)
                    << "trial " << trial << " bound " << to_string(bound) << " pair " << a << "," << b << " u = (" << ux
                    << "," << uy << "," << uz << ")";
              }
    }
  }
  EXPECT_GT(unions_seen, 0u);
  EXPECT_GT(forbidden_seen, 0u);
}

// velocity of p under twist (v, w): v + w x p, exactly.
std::array<Rational, 3> velocity(const Vector& t, const std::array<Rational, 3>& p) {
  return {t[0] + t[4] * p[2] - t[5] * p[1], t[1] + t[5] * p[0] - t[3] * p[2], t[2] + t[3] * p[1] - t[4] * p[0]};
}

// The exact first-order rigid-motion rule for one cube pair: at every point
// of the common face / edge / vertex, some n_k . velocity >= 0.
bool rigid_allowed_by_cube_pair(const CubePair& c, const Vector& twist) {
  std::vector<int> axes;
  int zero = -1;
  for (int k = 0; k < 3; ++k) {
    if (c.d[k] != 0)
      axes.push_back(k);
    else
      zero = k;
  }
  std::array<Rational, 3> p;
  for (int k = 0; k < 3; ++k) p[k] = Rational(c.ca[k] + (c.d[k] > 0 ? 1 : 0));
  // n_k . velocity at p + s * dir, for n_k = -d_k e_k: f_k(s) = alpha_k + beta_k s.
  const auto f = [&](int k, const Rational& s, const std::array<Rational, 3>& dir) {
    std::array<Rational, 3> x = p;
    for (int i = 0; i < 3; ++i) x[i] += s * dir[i];
    return velocity(twist, x)[k] * Rational(-c.d[k]);
  };
  if (axes.size() == 1) {  // face: the 4 corners suffice (affine), checked all the same
    std::array<int, 2> other{};
    int m = 0;
    for (int i = 0; i < 3; ++i)
      if (i != axes[0]) other[m++] = i;
    for (int di = 0; di <= 1; ++di)
      for (int dj = 0; dj <= 1; ++dj) {
        std::array<Rational, 3> dir{Rational(0), Rational(0), Rational(0)};
        dir[other[0]] = Rational(di);
        dir[other[1]] = Rational(dj);
        if (f(axes[0], Rational(1), dir).sign() < 0) return false;
      }
    return true;
  }
  if (axes.size() == 3) {
    const std::array<Rational, 3> none{Rational(0), Rational(0), Rational(0)};
    for (const int k : axes)
      if (f(k, Rational(0), none).sign() >= 0) return true;
    return false;
  }
  // Edge: min over s in [0,1] of max(f_1, f_2) (convex piecewise linear) is
  // attained at s = 0, s = 1 or where f_1 = f_2.
  std::array<Rational, 3> dir{Rational(0), Rational(0), Rational(0)};
  dir[zero] = Rational(1);
  const int k1 = axes[0], k2 = axes[1];
  std::vector<Rational> candidates{Rational(0), Rational(1)};
  const Rational a1 = f(k1, Rational(0), dir), b1 = f(k1, Rational(1), dir) - a1;
  const Rational a2 = f(k2, Rational(0), dir), b2 = f(k2, Rational(1), dir) - a2;
  if (b1 != b2) {
    const Rational s = (a2 - a1) / (b1 - b2);
    if (s.sign() > 0 && s < Rational(1)) candidates.push_back(s);
  }
  for (const Rational& s : candidates)
    if (f(k1, s, dir).sign() < 0 && f(k2, s, dir).sign() < 0) return false;
  return true;
}

// The two bounds straight from their definitions, per cube pair: faces and
// vertices exact; an edge pq either at its endpoints separately (outer) or
// with one plane for both endpoints (inner).
bool rigid_bound_by_cube_pair(const CubePair& c, const Vector& twist, ContactBound bound) {
  std::vector<int> axes;
  int zero = -1;
  for (int k = 0; k < 3; ++k) {
    if (c.d[k] != 0)
      axes.push_back(k);
    else
      zero = k;
  }
  if (axes.size() != 2) return rigid_allowed_by_cube_pair(c, twist);
  std::array<Rational, 3> p, q;
  for (int k = 0; k < 3; ++k) p[k] = q[k] = Rational(c.ca[k] + (c.d[k] > 0 ? 1 : 0));
  q[zero] += Rational(1);
  const auto ok = [&](int k, const std::array<Rational, 3>& x) {
    return (velocity(twist, x)[k] * Rational(-c.d[k])).sign() >= 0;
  };
  if (bound == ContactBound::outer) return (ok(axes[0], p) || ok(axes[1], p)) && (ok(axes[0], q) || ok(axes[1], q));
  return (ok(axes[0], p) && ok(axes[0], q)) || (ok(axes[1], p) && ok(axes[1], q));
}

TEST(VoxelContactsBruteForce, RigidBoundsMatchTheirDefinitionsExactly) {
  std::mt19937 rng(11);
  const MotionSpace space{3, MotionKind::rigid};
  std::uniform_int_distribution<long> component(-2, 2);
  for (int trial = 0; trial < 80; ++trial) {
    const std::size_t parts = 2 + static_cast<std::size_t>(trial % 3);
    const VoxelGrid g = random_grid(rng, 3, parts);
    const std::vector<CubePair> pairs = cube_pairs(g);
    for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
      const ContactSet asm_ = voxel_assembly(g, bound);
      for (int sample = 0; sample < 100; ++sample) {
        Vector twist(6);
        for (Rational& t : twist) t = Rational(component(rng));
        for (std::size_t a = 0; a < parts; ++a)
          for (std::size_t b = a + 1; b < parts; ++b) {
            bool expected = true;
            for (const CubePair& c : pairs)
              if (c.a == a && c.b == b) expected = expected && rigid_bound_by_cube_pair(c, twist, bound);
            ASSERT_EQ(allowed_by_assembly(asm_, space, a, b, twist), expected)
                << "trial " << trial << " bound " << to_string(bound) << " pair " << a << "," << b;
          }
      }
    }
  }
}

TEST(VoxelContactsBruteForce, RigidInnerImpliesExactImpliesOuter) {
  std::mt19937 rng(7);
  const MotionSpace space{3, MotionKind::rigid};
  std::uniform_int_distribution<long> component(-2, 2);
  std::size_t strict_outer = 0, strict_inner = 0, agreements = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const std::size_t parts = 2 + static_cast<std::size_t>(trial % 3);
    const VoxelGrid g = random_grid(rng, 3, parts);
    const std::vector<CubePair> pairs = cube_pairs(g);
    const ContactSet outer = voxel_assembly(g, ContactBound::outer);
    const ContactSet inner = voxel_assembly(g, ContactBound::inner);
    for (int sample = 0; sample < 150; ++sample) {
      Vector twist(6);
      for (Rational& t : twist) t = Rational(component(rng));
      for (std::size_t a = 0; a < parts; ++a)
        for (std::size_t b = a + 1; b < parts; ++b) {
          bool exact = true;
          for (const CubePair& c : pairs)
            if (c.a == a && c.b == b) exact = exact && rigid_allowed_by_cube_pair(c, twist);
          const bool in = allowed_by_assembly(inner, space, a, b, twist);
          const bool out = allowed_by_assembly(outer, space, a, b, twist);
          ASSERT_TRUE(!in || exact) << "inner bound not inside the exact set, trial " << trial;
          ASSERT_TRUE(!exact || out) << "exact set not inside the outer bound, trial " << trial;
          strict_inner += (exact && !in) ? 1 : 0;
          strict_outer += (out && !exact) ? 1 : 0;
          agreements += (in == out) ? 1 : 0;
        }
    }
  }
  // The bounds really differ sometimes, and mostly agree.
  EXPECT_GT(strict_inner + strict_outer, 0u);
  EXPECT_GT(agreements, 0u);
}

TEST(VoxelContactsBruteForce, DeterministicOutput) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 20; ++trial) {
    const VoxelGrid g = random_grid(rng, 4, 4);
    for (const ContactBound bound : {ContactBound::outer, ContactBound::inner}) {
      const ContactSet x = voxel_assembly(g, bound);
      const ContactSet y = voxel_assembly(g, bound);
      EXPECT_EQ(contacts_of(x), contacts_of(y));
      EXPECT_EQ(unions_of(x), unions_of(y));
      // Unions sorted by (moving, fixed) and never identical.
      const std::vector<U> u = unions_of(x);
      for (std::size_t i = 1; i < u.size(); ++i) {
        EXPECT_LE(std::tie(u[i - 1].moving, u[i - 1].fixed), std::tie(u[i].moving, u[i].fixed));
        EXPECT_FALSE(u[i - 1] == u[i]);
      }
    }
  }
}

}  // namespace
}  // namespace interlock
