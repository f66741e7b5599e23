#include "interlock/blocking/chart_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "interlock/blocking/blocking_graph.h"
#include "interlock/blocking/pair_cones.h"
#include "support/assemblies.h"

namespace interlock {
namespace {

using testing::add_contact;
using testing::ints;

Vector rationals(std::initializer_list<Rational> values) { return Vector(values); }

ChartView view_of(const ContactSet& assembly, MotionKind motion, std::size_t chart,
                  std::vector<std::vector<std::size_t>> groups = {}) {
  PartitionOptions options;
  options.motion = motion;
  options.groups = std::move(groups);
  return chart_view(assembly, options, chart);
}

// Block on a ramp: one contact at the origin with normal (2, 3, 1), so the
// block may translate with 2 vx + 3 vy + vz >= 0 relative to the ramp.
ContactSet block_on_ramp() {
  ContactSet a;
  a.parts = {"block", "ramp"};
  add_contact(a, 0, 1, ints({0, 0, 0}), ints({2, 3, 1}));
  return a;
}

// A key in a slot along y, open on top: vx = 0 and vz >= 0.
ContactSet key_in_slot() {
  ContactSet a;
  a.parts = {"key", "slot"};
  add_contact(a, 0, 1, ints({0, 0, 0}), ints({1, 0, 0}));
  add_contact(a, 0, 1, ints({1, 0, 0}), ints({-1, 0, 0}));
  add_contact(a, 0, 1, ints({0, 0, 0}), ints({0, 0, 1}));
  return a;
}

struct ExpectedPoint {
  Vector point;
  std::vector<std::size_t> cover;
  std::vector<std::vector<std::size_t>> sinks;
};

// `expected` in the order of their covers.
void expect_points(ChartView view, const std::vector<ExpectedPoint>& expected) {
  std::sort(view.points.begin(), view.points.end(),
            [](const ChartPoint& a, const ChartPoint& b) { return a.cover < b.cover; });
  ASSERT_EQ(view.points.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(view.points[i].point, expected[i].point) << i;
    EXPECT_EQ(view.points[i].cover, expected[i].cover) << i;
    EXPECT_EQ(view.points[i].sinks, expected[i].sinks) << i;
    Vector twist = expected[i].point;
    twist.insert(twist.begin() + static_cast<std::ptrdiff_t>(view.chart), Rational(1));
    EXPECT_EQ(view.points[i].twist, twist) << i;
  }
}

TEST(ChartView, RampPolygonsAreCutExactlyByTheContactPlane) {
  // Chart vz = 1: 2 vx + 3 vy + 1 >= 0 meets the square's edges at (1, -1)
  // and (-1, 1/3).
  const ChartView view = view_of(block_on_ramp(), MotionKind::translation, 2);
  EXPECT_EQ(view.axes, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(view.bodies, (std::vector<std::vector<std::size_t>>{{0}, {1}}));
  EXPECT_EQ(view.domain, (std::vector<Vector>{ints({-1, -1}), ints({1, -1}), ints({1, 1}), ints({-1, 1})}));
  ASSERT_EQ(view.polygons.size(), 2u);
  const ChartPolygon& block_moves = view.polygons[0];
  EXPECT_EQ(block_moves.moving, 0u);
  EXPECT_EQ(block_moves.fixed, 1u);
  EXPECT_EQ(block_moves.pair, 0u);
  EXPECT_EQ(block_moves.piece, 0u);
  EXPECT_EQ(block_moves.vertices,
            (std::vector<Vector>{ints({1, -1}), ints({1, 1}), ints({-1, 1}), rationals({-1, Rational(1, 3)})}));
  const ChartPolygon& ramp_moves = view.polygons[1];
  EXPECT_EQ(ramp_moves.moving, 1u);
  EXPECT_EQ(ramp_moves.fixed, 0u);
  EXPECT_EQ(ramp_moves.vertices, (std::vector<Vector>{ints({-1, -1}), ints({1, -1}), rationals({-1, Rational(1, 3)})}));
  // The square's lowest corner lies only where the ramp may move (the block
  // moves down into it otherwise); the corner (1, -1) is on the plane, where
  // both may move.
  expect_points(view, {{ints({1, -1}), {0, 1}, {{0}, {1}}}, {ints({-1, -1}), {1}, {{1}}}});
}

TEST(ChartView, DegeneratePolygonsAreSegmentsPointsOrEmpty) {
  // Chart vy = 1 (coordinates vx, vz): the key slides with vx = 0, vz >= 0.
  const ChartView slot = view_of(key_in_slot(), MotionKind::translation, 1);
  EXPECT_EQ(slot.axes, (std::vector<std::size_t>{0, 2}));
  ASSERT_EQ(slot.polygons.size(), 2u);
  EXPECT_EQ(slot.polygons[0].vertices, (std::vector<Vector>{ints({0, 0}), ints({0, 1})}));
  EXPECT_EQ(slot.polygons[1].vertices, (std::vector<Vector>{ints({0, -1}), ints({0, 0})}));
  expect_points(slot, {{ints({-1, -1}), {}, {}}, {ints({0, 0}), {0, 1}, {{0}, {1}}}, {ints({0, -1}), {1}, {{1}}}});

  // Chart vx = 1 allows neither: both empty, the one point strongly connected.
  const ChartView across = view_of(key_in_slot(), MotionKind::translation, 0);
  ASSERT_EQ(across.polygons.size(), 2u);
  EXPECT_TRUE(across.polygons[0].vertices.empty());
  EXPECT_TRUE(across.polygons[1].vertices.empty());
  expect_points(across, {{ints({-1, -1}), {}, {}}});

  // The drawer slides along +y only: a single point of chart vy = 1.
  const ChartView drawer = view_of(testing::drawer(), MotionKind::translation, 1);
  ASSERT_EQ(drawer.polygons.size(), 2u);
  EXPECT_EQ(drawer.polygons[0].vertices, (std::vector<Vector>{ints({0, 0})}));
  EXPECT_TRUE(drawer.polygons[1].vertices.empty());
}

TEST(ChartView, GroupsGlueParts) {
  ContactSet a = testing::block_on_table();
  a.parts.push_back("lid");
  add_contact(a, 2, 0, ints({0, 0, 1}), ints({0, 0, 1}));
  const ChartView view = view_of(a, MotionKind::translation, 2, {{0, 2}});
  EXPECT_EQ(view.bodies, (std::vector<std::vector<std::size_t>>{{0, 2}, {1}}));
  ASSERT_EQ(view.polygons.size(), 2u);  // the lid's contact is inside a body
  EXPECT_EQ(view.polygons[0].vertices, view.domain);
  EXPECT_TRUE(view.polygons[1].vertices.empty());
}

TEST(ChartView, PlanarRigidUnionsGiveOnePolygonPerPiece) {
  // Corner touch: B moves relative to A with vx >= 0 or vy >= 0 (about the
  // corner (1, 1) the rotation enters both rows).
  ContactSet a;
  a.ambient = 2;
  a.parts = {"A", "B"};
  a.union_contacts.push_back(
      UnionContact{1, 0, {{PointPlane{ints({1, 1}), ints({1, 0})}}, {PointPlane{ints({1, 1}), ints({0, 1})}}}});
  const ChartView view = view_of(a, MotionKind::rigid, 2);
  ASSERT_EQ(view.polygons.size(), 4u);
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(view.polygons[r].piece, r / 2);
    EXPECT_EQ(view.polygons[r].moving, r % 2 == 0 ? 0u : 1u);
  }
  // In chart w = 1, A moves against B with -vx + 1 >= 0 (the whole square)
  // or -vy - 1 >= 0 (its bottom edge); B against A with vx - 1 >= 0 (the
  // right edge) or vy + 1 >= 0 (the whole square).
  std::vector<std::vector<Vector>> a_moves, b_moves;
  for (const ChartPolygon& polygon : view.polygons)
    (polygon.moving == 0 ? a_moves : b_moves).push_back(polygon.vertices);
  std::sort(a_moves.begin(), a_moves.end());
  std::sort(b_moves.begin(), b_moves.end());
  const std::vector<Vector> bottom = {ints({-1, -1}), ints({1, -1})}, right = {ints({1, -1}), ints({1, 1})};
  EXPECT_EQ(a_moves, (std::vector<std::vector<Vector>>{bottom, view.domain}));
  EXPECT_EQ(b_moves, (std::vector<std::vector<Vector>>{view.domain, right}));
}

// x in the convex hull of a polygon as ChartPolygon lists it, exactly.
bool polygon_contains(const std::vector<Vector>& vertices, const Vector& x) {
  const auto cross = [](const Vector& o, const Vector& p, const Vector& q) {
    return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0]);
  };
  switch (vertices.size()) {
    case 0:
      return false;
    case 1:
      return vertices[0] == x;
    case 2:
      return cross(vertices[0], vertices[1], x).is_zero() && std::min(vertices[0][0], vertices[1][0]) <= x[0] &&
             x[0] <= std::max(vertices[0][0], vertices[1][0]) && std::min(vertices[0][1], vertices[1][1]) <= x[1] &&
             x[1] <= std::max(vertices[0][1], vertices[1][1]);
    default:
      for (std::size_t i = 0; i < vertices.size(); ++i)
        if (cross(vertices[i], vertices[(i + 1) % vertices.size()], x).sign() < 0) return false;
      return true;
  }
}

// Strictly convex and counter-clockwise from the lowest vertex.
void expect_well_formed(const std::vector<Vector>& vertices) {
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    EXPECT_TRUE(vertices[0][1] < vertices[i][1] ||
                (vertices[0][1] == vertices[i][1] && vertices[0][0] < vertices[i][0]));
  }
  if (vertices.size() < 3) return;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vector& o = vertices[i];
    const Vector& p = vertices[(i + 1) % vertices.size()];
    const Vector& q = vertices[(i + 2) % vertices.size()];
    EXPECT_GT(((p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])).sign(), 0);
  }
}

TEST(ChartView, AgreesWithPartitionAndTheBlockingGraphsOnRandomAssemblies) {
  std::mt19937 rng(20240611);
  std::size_t separable = 0, degenerate_polygons = 0;
  for (int trial = 0; trial < 60; ++trial) {
    testing::RandomAssemblyOptions random;
    random.ambient = trial % 2 == 0 ? 3 : 2;
    random.degenerate = trial % 3 != 0;
    random.min_contacts_per_pair = 2;  // enough to interlock some of them
    random.max_contacts_per_pair = 5;
    const ContactSet a = testing::random_assembly(rng, random);
    const MotionKind motion = random.ambient == 3 ? MotionKind::translation : MotionKind::rigid;
    SCOPED_TRACE("trial " + std::to_string(trial));
    PartitionOptions options;
    options.motion = motion;
    const std::vector<PairCone> cones = pair_cones(a, MotionSpace{a.ambient, motion}, glue(a.parts.size(), {}));
    bool separating_point = false;
    for (std::size_t chart = 0; chart < 3; ++chart) {
      const ChartView view = chart_view(a, options, chart);
      for (const ChartPolygon& polygon : view.polygons) {
        expect_well_formed(polygon.vertices);
        degenerate_polygons += polygon.vertices.size() == 1 || polygon.vertices.size() == 2 ? 1 : 0;
      }
      for (const ChartPoint& point : view.points) {
        for (std::size_t r = 0; r < view.polygons.size(); ++r) {
          const bool covered = std::binary_search(point.cover.begin(), point.cover.end(), r);
          EXPECT_EQ(covered, polygon_contains(view.polygons[r].vertices, point.point));
        }
        EXPECT_EQ(point.sinks, sink_components(view.bodies.size(), blocking_arcs(cones, point.twist)));
        separating_point = separating_point || !point.sinks.empty();
      }
    }
    EXPECT_EQ(separating_point, partition(a, options).separable);
    separable += separating_point ? 1 : 0;
  }
  // The trials cover both answers and lower-dimensional polygons.
  EXPECT_GT(separable, 5u);
  EXPECT_LT(separable, 55u);
  EXPECT_GT(degenerate_polygons, 5u);
}

TEST(ChartView, RejectsOtherDimensionsAndCharts) {
  EXPECT_THROW(view_of(block_on_ramp(), MotionKind::rigid, 0), std::invalid_argument);  // D = 6
  EXPECT_THROW(view_of(block_on_ramp(), MotionKind::translation, 3), std::invalid_argument);
  EXPECT_THROW(view_of(block_on_ramp(), MotionKind::translation, 0, {{0, 1}}), std::invalid_argument);
}

TEST(ChartView, ChartOfTwistTakesTheFirstLargestComponent) {
  EXPECT_EQ(chart_of_twist(ints({0, -2, 1})), 1u);
  EXPECT_EQ(chart_of_twist(ints({1, -1, 0})), 0u);
  EXPECT_EQ(chart_of_twist(ints({0, 0, 3})), 2u);
  EXPECT_THROW(chart_of_twist(ints({0, 0, 0})), std::invalid_argument);
}

}  // namespace
}  // namespace interlock
