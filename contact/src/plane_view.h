// Exact 2-D views of coplanar points with a certified double filter for
// orientation signs (internal).
#pragma once

#include <array>
#include <cmath>

#include "exact3.h"

namespace interlock {

// A point of a face's 2-D view: references into an exact 3-D point, which
// must outlive it (no copies in the hot loops), and its nearest doubles for
// the filter below.
struct Point2 {
  const Rational& u;
  const Rational& v;
  double du, dv;
};

inline Point2 project(const Vec3& p, int drop_axis) {
  const Rational& u = p[(drop_axis + 1) % 3];
  const Rational& v = p[(drop_axis + 2) % 3];
  return {u, v, u.to_double(), v.to_double()};
}

// The same for a point whose nearest doubles are known (a solid's vertex).
inline Point2 project(const Vec3& p, const std::array<double, 3>& approx, int drop_axis) {
  const int iu = (drop_axis + 1) % 3, iv = (drop_axis + 2) % 3;
  return {p[iu], p[iv], approx[iu], approx[iv]};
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
                    representable(b.du) && representable(b.dv) &&
                    (o.du != 0 || o.u.is_zero()) && (o.dv != 0 || o.v.is_zero()) && (a.du != 0 || a.u.is_zero()) &&
                    (a.dv != 0 || a.v.is_zero()) && (b.du != 0 || b.u.is_zero()) && (b.dv != 0 || b.v.is_zero());
  if (safe) {
    const double left = (a.du - o.du) * (b.dv - o.dv), right = (a.dv - o.dv) * (b.du - o.du);
    const double magnitude = (std::fabs(a.du) + std::fabs(o.du)) * (std::fabs(b.dv) + std::fabs(o.dv)) +
                             (std::fabs(a.dv) + std::fabs(o.dv)) * (std::fabs(b.du) + std::fabs(o.du));
    const double bound = 0x1p-45 * magnitude;
    if (left - right > bound) return 1;
    if (right - left > bound) return -1;
  }
  return ((a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u)).sign();
}

}  // namespace interlock
