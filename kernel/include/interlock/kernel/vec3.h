// Exact 3-D points and vectors: the one type of the 3-D geometry (meshes,
// contact analysis, explanations of union contacts).
#pragma once

#include <array>

#include "interlock/kernel/rational.h"

namespace interlock {

using Vec3 = std::array<Rational, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator-(const Vec3& a) { return {-a[0], -a[1], -a[2]}; }
inline Vec3 operator*(const Rational& s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline Rational dot(const Vec3& a, const Vec3& b) {
  Rational out = a[0] * b[0];
  out.add_product(a[1], b[1]);
  out.add_product(a[2], b[2]);
  return out;
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline bool is_zero(const Vec3& a) { return a[0].is_zero() && a[1].is_zero() && a[2].is_zero(); }

}  // namespace interlock
