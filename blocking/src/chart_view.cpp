#include "interlock/blocking/chart_view.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "charts.h"
#include "interlock/arrangement/covered_cells.h"
#include "interlock/blocking/blocking_graph.h"
#include "interlock/blocking/pair_cones.h"

namespace interlock {
namespace {

// The part of a convex polygon (counter-clockwise, possibly degenerate) with
// a . x <= b, exactly. A clipped convex polygon keeps its orientation and
// gains vertices only where the line crosses an edge strictly, so no
// collinear vertices appear; the coincident ones that degenerate cases
// produce are merged.
std::vector<Vector> clip(const std::vector<Vector>& polygon, const Halfspace& h) {
  std::vector<Vector> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vector& p = polygon[i];
    const Vector& q = polygon[(i + 1) % polygon.size()];
    const Rational ep = excess(h, p), eq = excess(h, q);
    if (ep.sign() <= 0) out.push_back(p);
    if (ep.sign() * eq.sign() < 0) {
      const Rational t = ep / (ep - eq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  out.erase(std::unique(out.begin(), out.end()), out.end());
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// Starts the cycle at the lowest vertex (least y, then least x).
void start_at_lowest(std::vector<Vector>& polygon) {
  const auto lowest = std::min_element(polygon.begin(), polygon.end(), [](const Vector& a, const Vector& b) {
    return a[1] != b[1] ? a[1] < b[1] : a[0] < b[0];
  });
  std::rotate(polygon.begin(), lowest, polygon.end());
}

}  // namespace

ChartView chart_view(const ContactSet& assembly, const PartitionOptions& options, std::size_t chart) {
  ChartView view;
  view.space = MotionSpace{assembly.ambient, options.motion};
  const std::size_t dimension = static_cast<std::size_t>(view.space.dimension());
  if (dimension != 3)
    throw std::invalid_argument(
        "a chart can be drawn only for a 3-dimensional motion space (spatial translation or "
        "planar rigid motion), not for D = " +
        std::to_string(dimension));
  if (chart >= dimension)
    throw std::invalid_argument("chart " + std::to_string(chart) + " does not exist: charts are 0, 1 and 2");
  const Bodies bodies = glue(assembly.parts.size(), options.groups);
  if (bodies.members.size() < 2) throw std::invalid_argument("fewer than two bodies: there is nothing to separate");
  const std::vector<PairCone> cones = pair_cones(assembly, view.space, bodies);
  view.chart = chart;
  for (std::size_t l = 0; l < dimension; ++l)
    if (l != chart) view.axes.push_back(l);
  view.bodies = bodies.members;
  view.domain = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // unit_box(2), counter-clockwise

  const ChartProblem problem = chart_problem(cones, dimension, chart);
  for (std::size_t r = 0; r < problem.owners.size(); ++r) {
    const ChartPolytopeOwner& owner = problem.owners[r];
    const PairCone& cone = cones[owner.pair];
    ChartPolygon polygon;
    polygon.moving = owner.forward ? cone.first : cone.second;
    polygon.fixed = owner.forward ? cone.second : cone.first;
    polygon.pair = owner.pair;
    polygon.piece = owner.piece;
    polygon.vertices = view.domain;
    for (const Halfspace& h : problem.cells.polytopes[r]) polygon.vertices = clip(polygon.vertices, h);
    if (!polygon.vertices.empty()) start_at_lowest(polygon.vertices);
    view.polygons.push_back(std::move(polygon));
  }

  const std::size_t body_count = bodies.members.size();
  stream_covering_sets(problem.cells, [&](const CoveringSet& set) {
    ChartPoint point;
    point.point = set.point;
    point.twist = embed_chart_point(set.point, chart);
    point.cover = set.cover;
    point.sinks = sink_components(body_count, arcs_outside(cones, problem.owners, set.cover));
    view.points.push_back(std::move(point));
    return Visit::proceed;
  });
  return view;
}

std::size_t chart_of_twist(const Vector& twist) {
  if (is_zero(twist)) throw std::invalid_argument("the zero twist has no direction");
  std::size_t best = 0;
  for (std::size_t k = 1; k < twist.size(); ++k)
    if (twist[k].abs() > twist[best].abs()) best = k;
  return best;
}

}  // namespace interlock
