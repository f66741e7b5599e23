#include "central_twist.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "interlock/lp/cgal_lp.h"

namespace interlock {
namespace {

Rational l1_norm(const Vector& v) {
  Rational sum;
  for (const Rational& x : v) sum += x.abs();
  return sum;
}

LinearProgramResult solve_optimal(const std::vector<Halfspace>& lp, std::size_t dimension, const Vector& objective) {
  LinearProgramResult r = cgal_minimize(lp, dimension, objective);
  if (r.status != LinearProgramResult::Status::optimal)
    throw std::logic_error("central twist: a bounded, feasible LP has no optimum");
  return r;
}

// Which rows are positive somewhere on the cone. Those positive at `twist`
// are; of the others, one LP: maximise the sum of y_u in [0, 1] with
// g_u . X >= y_u and every row >= 0. The cone is closed under sums and
// scaling, so at the optimum y_u = 1 for exactly the rows that can be positive.
std::vector<bool> rows_that_can_be_positive(const Matrix& rows, const Vector& twist) {
  const std::size_t d = twist.size();
  std::vector<bool> positive(rows.size(), false);
  std::vector<std::size_t> unknown;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    positive[i] = dot(rows[i], twist).sign() > 0;
    if (!positive[i] && !is_zero(rows[i])) unknown.push_back(i);
  }
  if (unknown.empty()) return positive;
  const std::size_t n = d + unknown.size();  // X, then one y per unknown row
  std::vector<Halfspace> lp;
  std::vector<std::size_t> slot(rows.size(), n);  // the y of an unknown row
  for (std::size_t k = 0; k < unknown.size(); ++k) slot[unknown[k]] = d + k;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Halfspace h{Vector(n), Rational(0)};  // -g . X + y <= 0
    for (std::size_t l = 0; l < d; ++l) h.a[l] = -rows[i][l];
    if (slot[i] < n) h.a[slot[i]] = 1;
    lp.push_back(std::move(h));
  }
  Vector objective(n);
  for (std::size_t k = 0; k < unknown.size(); ++k) {
    Halfspace at_most_one{Vector(n), Rational(1)};  // y <= 1
    at_most_one.a[d + k] = 1;
    lp.push_back(std::move(at_most_one));
    Halfspace nonnegative{Vector(n), Rational(0)};  // -y <= 0: the row holds
    nonnegative.a[d + k] = -1;
    lp.push_back(std::move(nonnegative));
    objective[d + k] = -1;
  }
  const LinearProgramResult r = solve_optimal(lp, n, objective);
  for (std::size_t k = 0; k < unknown.size(); ++k) positive[unknown[k]] = r.point[d + k].sign() > 0;
  return positive;
}

// The X in [-1, 1]^D maximising the smallest g . X / |g|_1 over the positive
// rows (every other row stays >= 0), and of those the one of least |X|_1.
// Variables: X (d), the clearance s, and a >= |X| (d).
Vector central_point(const Matrix& rows, const std::vector<bool>& positive, std::size_t d) {
  const std::size_t n = 2 * d + 1;
  const std::size_t s = d;
  std::vector<Halfspace> lp;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Halfspace h{Vector(n), Rational(0)};  // -g . X + |g|_1 s <= 0
    for (std::size_t l = 0; l < d; ++l) h.a[l] = -rows[i][l];
    if (positive[i]) h.a[s] = l1_norm(rows[i]);
    lp.push_back(std::move(h));
  }
  for (std::size_t l = 0; l < d; ++l)
    for (const int sign : {1, -1}) {
      Halfspace box{Vector(n), Rational(1)};  // +-X_l <= 1
      box.a[l] = sign;
      lp.push_back(std::move(box));
      Halfspace magnitude{Vector(n), Rational(0)};  // +-X_l - a_l <= 0
      magnitude.a[l] = sign;
      magnitude.a[s + 1 + l] = -1;
      lp.push_back(std::move(magnitude));
    }
  Vector widest(n);
  widest[s] = -1;
  const Rational clearance = solve_optimal(lp, n, widest).value;  // -s*
  Halfspace keep{Vector(n), clearance};                           // -s <= -s*
  keep.a[s] = -1;
  lp.push_back(std::move(keep));
  Vector smallest(n);
  for (std::size_t l = 0; l < d; ++l) smallest[s + 1 + l] = 1;
  const Vector point = solve_optimal(lp, n, smallest).point;
  return Vector(point.begin(), point.begin() + static_cast<std::ptrdiff_t>(d));
}

std::vector<int> signs(const Matrix& rows, const Vector& x) {
  std::vector<int> out;
  out.reserve(rows.size());
  for (const Vector& g : rows) out.push_back(dot(g, x).sign());
  return out;
}

// A small integer vector with the signs of `x` on every row (see the header).
Vector simplest_with_signs(const Matrix& rows, const Vector& x) {
  const std::vector<int> wanted = signs(rows, x);
  Rational largest;
  for (const Rational& c : x) largest = std::max(largest, c.abs());
  for (long k = 1; k <= kMaxScale; ++k) {
    Vector rounded;
    for (const Rational& c : x) rounded.push_back(Rational(std::lround((c * Rational(k) / largest).to_double())));
    if (!is_zero(rounded) && signs(rows, rounded) == wanted) {
      make_primitive(rounded);
      return rounded;
    }
  }
  Vector primitive = x;
  make_primitive(primitive);
  return primitive;
}

}  // namespace

Vector central_twist(Matrix rows, const Vector& twist) {
  if (is_zero(twist)) throw std::invalid_argument("central twist: the twist is zero");
  std::sort(rows.begin(), rows.end());  // pairs across the cut often share rows
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  const std::vector<bool> positive = rows_that_can_be_positive(rows, twist);
  const bool opens = std::find(positive.begin(), positive.end(), true) != positive.end();
  return simplest_with_signs(rows, opens ? central_point(rows, positive, twist.size()) : twist);
}

}  // namespace interlock
