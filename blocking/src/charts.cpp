#include "charts.h"

namespace interlock {

Vector embed_chart_point(const Vector& x, std::size_t k) {
  Vector twist(x.begin(), x.end());
  twist.insert(twist.begin() + static_cast<std::ptrdiff_t>(k), Rational(1));
  return twist;
}

Halfspace chart_halfspace(const Vector& g, std::size_t k) {
  Halfspace h;
  h.a.reserve(g.size() - 1);  // search tables hold many: no spare capacity
  for (std::size_t l = 0; l < g.size(); ++l)
    if (l != k) h.a.push_back(-g[l]);
  h.b = g[k];
  return h;
}

std::vector<Halfspace> unit_box(std::size_t d) {
  std::vector<Halfspace> box;
  for (std::size_t l = 0; l < d; ++l) {
    for (int sign : {1, -1}) {
      Vector a(d);
      a[l] = sign;
      box.push_back(Halfspace{std::move(a), Rational(1)});
    }
  }
  return box;
}

ChartProblem chart_problem(const std::vector<PairCone>& cones, std::size_t dimension, std::size_t k) {
  ChartProblem chart;
  chart.cells.dimension = dimension - 1;
  chart.cells.domain = unit_box(dimension - 1);
  for (std::size_t p = 0; p < cones.size(); ++p) {
    for (std::size_t piece = 0; piece < cones[p].pieces.size(); ++piece) {
      std::vector<Halfspace> forward, backward;
      for (const Vector& g : cones[p].pieces[piece]) {
        forward.push_back(chart_halfspace(g, k));
        backward.push_back(chart_halfspace(-g, k));
      }
      chart.cells.polytopes.push_back(std::move(forward));
      chart.owners.push_back({p, piece, true});
      chart.cells.polytopes.push_back(std::move(backward));
      chart.owners.push_back({p, piece, false});
    }
  }
  return chart;
}

std::vector<Arc> arcs_outside(const std::vector<PairCone>& cones, const std::vector<ChartPolytopeOwner>& owners,
                              const std::vector<std::size_t>& cover) {
  std::vector<bool> forward_free(cones.size(), false), backward_free(cones.size(), false);
  for (const std::size_t r : cover) (owners[r].forward ? forward_free : backward_free)[owners[r].pair] = true;
  std::vector<Arc> arcs;
  for (std::size_t p = 0; p < cones.size(); ++p) {
    if (!forward_free[p]) arcs.emplace_back(cones[p].first, cones[p].second);
    if (!backward_free[p]) arcs.emplace_back(cones[p].second, cones[p].first);
  }
  return arcs;
}

}  // namespace interlock
