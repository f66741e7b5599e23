// Exact 2-D views of coplanar points with a certified double filter for
// orientation signs (internal).
#pragma once

#include <array>
#include <cmath>
#include <optional>

#include "exact3.h"

namespace interlock {

// A point of a face's 2-D view: references into an exact 3-D point, which
// must outlive it (no copies in the hot loops), and its nearest doubles for
// the filter below.
struct Point2 {
  const Rational& u;
  const Rational& v;
  double du, dv;
  bool exact = false;  // du and dv are u and v exactly (known for a solid's vertices)
};

inline Point2 project(const Vec3& p, int drop_axis) {
  const Rational& u = p[(drop_axis + 1) % 3];
  const Rational& v = p[(drop_axis + 2) % 3];
  return {u, v, u.to_double(), v.to_double()};
}

// The same for a point whose nearest doubles are known (a solid's vertex).
inline Point2 project(const Vec3& p, const std::array<double, 3>& approx, bool exact, int drop_axis) {
  const int iu = (drop_axis + 1) % 3, iv = (drop_axis + 2) % 3;
  return {p[iu], p[iv], approx[iu], approx[iv], exact};
}

// The nearest doubles of a 3-D point, and whether they are it exactly.
struct Doubles3 {
  std::array<double, 3> approx;
  bool exact;
};

inline Doubles3 doubles_of(const Vec3& p) {
  Doubles3 out{{p[0].to_double(), p[1].to_double(), p[2].to_double()}, true};
  for (int k = 0; k < 3; ++k)
    out.exact = out.exact && std::isfinite(out.approx[k]) && Rational::from_double(out.approx[k]) == p[k];
  return out;
}

// p's view when its doubles are known.
inline Point2 project(const Vec3& p, const Doubles3& doubles, int drop_axis) {
  return project(p, doubles.approx, doubles.exact, drop_axis);
}

// x - y rounded, and whether the rounding was exact: Knuth's two-sum error
// is zero (valid without overflow).
inline bool exact_difference(double x, double y, double& out) {
  out = x - y;
  const double y_rounded = out - x, x_rounded = out - y_rounded;
  return (x - x_rounded) + (-y - y_rounded) == 0;
}

// x * y rounded, and whether the rounding was exact: the fused error is zero
// (valid while the error cannot underflow).
inline bool exact_product(double x, double y, double& out) {
  out = x * y;
  return std::fma(x, y, -out) == 0;
}

// The sign of (a - o) x (b - o) for exact doubles when every double
// operation of the formula is exact, which certifies zero too (the common
// case of collinear points with short binary coordinates). Inputs are zero
// or within [2^-200, 2^200], so no step over- or underflows: differences have
// their lowest bit at 2^-252 or above, products at 2^-504.
inline std::optional<int> error_free_turn_sign(const Point2& o, const Point2& a, const Point2& b) {
  for (const double x : {o.du, o.dv, a.du, a.dv, b.du, b.dv})
    if (x != 0 && !(std::fabs(x) >= 0x1p-200 && std::fabs(x) <= 0x1p200)) return std::nullopt;
  double au, av, bu, bv, left, right, turn;
  if (exact_difference(a.du, o.du, au) && exact_difference(a.dv, o.dv, av) && exact_difference(b.du, o.du, bu) &&
      exact_difference(b.dv, o.dv, bv) && exact_product(au, bv, left) && exact_product(av, bu, right) &&
      exact_difference(left, right, turn))
    return (turn > 0) - (turn < 0);
  return std::nullopt;
}

// Sign of (a - o) x (b - o). A double evaluation decides when its error
// bound allows: each input is within 2^-52 relative of the exact value
// (to_double is faithful), and the formula's rounding adds a few more units;
// 2^-45 times the magnitude sum covers all of it. Inputs that may have
// underflowed or overflowed (outside [2^-500, 2^500] and nonzero) go to the
// exact evaluation.
inline int turn_sign(const Point2& o, const Point2& a, const Point2& b) {
  const auto representable = [](double x) { return x == 0 || (std::fabs(x) > 0x1p-500 && std::fabs(x) < 0x1p500); };
  const bool safe = representable(o.du) && representable(o.dv) && representable(a.du) && representable(a.dv) &&
                    representable(b.du) && representable(b.dv) && (o.du != 0 || o.u.is_zero()) &&
                    (o.dv != 0 || o.v.is_zero()) && (a.du != 0 || a.u.is_zero()) && (a.dv != 0 || a.v.is_zero()) &&
                    (b.du != 0 || b.u.is_zero()) && (b.dv != 0 || b.v.is_zero());
  if (safe) {
    const double left = (a.du - o.du) * (b.dv - o.dv), right = (a.dv - o.dv) * (b.du - o.du);
    const double magnitude = (std::fabs(a.du) + std::fabs(o.du)) * (std::fabs(b.dv) + std::fabs(o.dv)) +
                             (std::fabs(a.dv) + std::fabs(o.dv)) * (std::fabs(b.du) + std::fabs(o.du));
    const double bound = 0x1p-45 * magnitude;
    if (left - right > bound) return 1;
    if (right - left > bound) return -1;
  }
  if (o.exact && a.exact && b.exact)
    if (const std::optional<int> sign = error_free_turn_sign(o, a, b)) return *sign;
  return ((a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u)).sign();
}

}  // namespace interlock
