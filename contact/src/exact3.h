// Exact 3-D vector arithmetic for the contact analysis (internal).
#pragma once

#include <cstdio>
#include <string>

#include "interlock/kernel/linear_algebra.h"
#include "interlock/kernel/rational.h"
#include "interlock/kernel/vec3.h"

namespace interlock {

inline bool lex_less(const Vec3& a, const Vec3& b) {
  for (int k = 0; k < 3; ++k)
    if (a[k] != b[k]) return a[k] < b[k];
  return false;
}
struct Vec3Less {
  bool operator()(const Vec3& a, const Vec3& b) const { return lex_less(a, b); }
};
// Same direction (positive multiples), both nonzero.
inline bool same_direction(const Vec3& a, const Vec3& b) { return is_zero(cross(a, b)) && dot(a, b).sign() > 0; }
// A positive multiple with coprime integer entries: one canonical form per direction.
inline Vec3 primitive(const Vec3& a) {
  Vector v{a[0], a[1], a[2]};
  make_primitive(v);
  return {v[0], v[1], v[2]};
}
inline Vector to_vector(const Vec3& a) { return {a[0], a[1], a[2]}; }
inline std::string to_text(const Vec3& a) {
  return "(" + a[0].to_string() + ", " + a[1].to_string() + ", " + a[2].to_string() + ")";
}
// For messages people read: each coordinate exactly when that is short,
// else "~" and 7 significant decimal digits.
inline std::string to_decimal_text(const Vec3& a) {
  std::string out;
  for (const Rational& x : a) {
    std::string exact = x.to_string();
    if (exact.size() > 12) {
      char digits[32];
      std::snprintf(digits, sizeof digits, "~%.7g", x.to_double());
      exact = digits;
    }
    out += (out.empty() ? "" : ", ") + exact;
  }
  return "(" + out + ")";
}

}  // namespace interlock
