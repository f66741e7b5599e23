// A 2-D chart of the direction sphere as the search sees it, for pictures.
//
// For a motion space of dimension D = 3 (spatial translation, planar rigid)
// chart k is the square [-1, 1]^2 of twists with X_k = 1 (blocking/src/charts.h).
// Each piece of each pair cone gives two convex polygons there (as C_ij and
// as C_ji = -C_ij), and the maximally-covered-cells search meets a point per
// distinct covering set; at each the blocking graph is strongly connected or
// names the bodies that can move. Everything is exact.
#pragma once

#include <cstddef>
#include <vector>

#include "interlock/blocking/partition.h"
#include "interlock/kernel/motion.h"
#include "interlock/model/contact_set.h"

namespace interlock {

struct ChartPolygon {
  std::size_t moving = 0;  // the body whose twist relative to `fixed` the polygon allows
  std::size_t fixed = 0;
  std::size_t pair = 0;   // index of the unordered pair {moving, fixed} among the pair cones
  std::size_t piece = 0;  // which convex piece of the pair's cone
  // The exact polygon (the piece's chart halfplanes within the domain),
  // counter-clockwise from its lowest vertex (least y, then least x), no
  // repeated or collinear vertices: 0 vertices when empty, 1 for a point,
  // 2 for a segment.
  std::vector<Vector> vertices;
};

struct ChartPoint {
  Vector point;                    // chart coordinates
  Vector twist;                    // the twist with X_chart = 1
  std::vector<std::size_t> cover;  // indices into ChartView::polygons containing the point, sorted
  // Sink components of the blocking graph at the twist (bodies, each can
  // move with the twist while the rest stays); empty = strongly connected.
  std::vector<std::vector<std::size_t>> sinks;
};

struct ChartView {
  MotionSpace space;
  std::size_t chart = 0;                         // the component fixed to 1
  std::vector<std::size_t> axes;                 // the twist components of the chart coordinates x, y
  std::vector<std::vector<std::size_t>> bodies;  // parts of each body (options.groups glued)
  std::vector<Vector> domain;                    // the square's vertices, as polygon vertices are ordered
  std::vector<ChartPolygon> polygons;
  std::vector<ChartPoint> points;  // one per distinct covering set met, in search order
};

// Chart `chart` of the motion space of options.motion: the polygons and every
// covering set the search meets (without the decision's pruning, so also the
// strongly connected ones). Throws std::invalid_argument unless D = 3 and
// chart < 3, for fewer than two bodies, and as pair_cones does.
ChartView chart_view(const ContactSet& assembly, const PartitionOptions& options, std::size_t chart);

// The first chart holding the direction of `twist` or of its opposite
// (which has the same blocking graph reversed): the first k of largest
// |X_k|. `twist` must not be zero.
std::size_t chart_of_twist(const Vector& twist);

}  // namespace interlock
