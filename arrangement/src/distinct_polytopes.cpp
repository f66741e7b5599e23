#include "distinct_polytopes.h"

#include <algorithm>
#include <map>
#include <optional>

namespace interlock {
namespace {

bool row_less(const Halfspace& x, const Halfspace& y) {
  for (std::size_t j = 0; j < x.a.size(); ++j) {
    const int c = compare(x.a[j], y.a[j]);
    if (c != 0) return c < 0;
  }
  return x.b < y.b;
}

bool row_equal(const Halfspace& x, const Halfspace& y) { return x.a == y.a && x.b == y.b; }

bool rows_less(const std::vector<Halfspace>& x, const std::vector<Halfspace>& y) {
  return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(), row_less);
}

// max of a . x over the box.
Rational box_maximum(const Vector& a, const Box& box) {
  Rational m;
  for (std::size_t j = 0; j < a.size(); ++j) m.add_product(a[j], a[j].sign() > 0 ? box.upper[j] : box.lower[j]);
  return m;
}

// Canonical rows of a polytope, or nullopt if it is trivially empty.
std::optional<std::vector<Halfspace>> canonical_rows(const std::vector<Halfspace>& polytope, const Box& box) {
  std::vector<Halfspace> rows;
  for (Halfspace h : polytope) {
    if (is_zero(h.a)) {
      if (h.b.sign() < 0) return std::nullopt;
      continue;
    }
    if (box_maximum(h.a, box) <= h.b) continue;
    make_primitive(h.a, h.b);
    rows.push_back(std::move(h));
  }
  std::sort(rows.begin(), rows.end(), row_less);
  rows.erase(std::unique(rows.begin(), rows.end(), row_equal), rows.end());
  return rows;
}

}  // namespace

DistinctPolytopes distinct_polytopes(const CoveredCellsProblem& problem, const Box& domain_box) {
  DistinctPolytopes out;
  std::map<std::vector<Halfspace>, std::size_t, decltype(&rows_less)> index_of(rows_less);
  for (std::size_t r = 0; r < problem.polytopes.size(); ++r) {
    std::optional<std::vector<Halfspace>> rows = canonical_rows(problem.polytopes[r], domain_box);
    if (!rows) continue;
    if (rows->empty()) {
      out.universal.push_back(r);
      continue;
    }
    const auto [it, fresh] = index_of.emplace(*rows, out.rows.size());
    if (fresh) {
      out.rows.push_back(std::move(*rows));
      out.members.emplace_back();
    }
    out.members[it->second].push_back(r);
  }
  return out;
}

}  // namespace interlock
