#include "nonzero_cone.h"

#include <stdexcept>

#include "interlock/lp/certificate.h"
#include "interlock/lp/cgal_lp.h"

namespace interlock {

namespace {

bool in_cone(const Matrix& rows, const Vector& x) {
  for (const Vector& g : rows)
    if (dot(g, x).sign() < 0) return false;
  return true;
}

// A nonzero element found without an LP: `sum` (of the rows), or one row,
// if it lies in the cone (the cones of most pairs that can move apart
// contain one).
std::optional<Vector> easy_cone_element(const Matrix& rows, const Vector& sum) {
  if (!is_zero(sum) && in_cone(rows, sum)) return sum;
  for (const Vector& g : rows)
    if (!is_zero(g) && in_cone(rows, g)) return g;
  return std::nullopt;
}

}  // namespace

std::optional<Vector> nonzero_cone_element(const Matrix& rows, std::size_t dimension, std::size_t& lps) {
  if (rank(rows) < dimension) return kernel_vector(rows, dimension);
  Vector sum(dimension);
  for (const Vector& g : rows)
    for (std::size_t l = 0; l < dimension; ++l) sum[l] += g[l];
  if (std::optional<Vector> easy = easy_cone_element(rows, sum)) return easy;
  std::vector<Halfspace> lp;
  for (const Vector& g : rows) lp.push_back(Halfspace{-g, Rational(0)});
  lp.push_back(Halfspace{sum, Rational(1)});
  lp.push_back(Halfspace{-sum, Rational(-1)});
  ++lps;
  const LinearProgramResult r = cgal_minimize(lp, dimension, Vector(dimension));
  if (r.status == LinearProgramResult::Status::optimal) return r.point;
  if (!check_farkas(lp, r.farkas)) throw std::logic_error("cone test: infeasibility certificate failed");
  return std::nullopt;
}

}  // namespace interlock
