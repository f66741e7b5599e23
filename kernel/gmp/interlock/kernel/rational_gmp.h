// GMP interop for Rational, for the .cpp files that hand numbers to GMP or
// CGAL (never included by a public header: it includes gmp.h).
#pragma once

#include <gmp.h>

#include "interlock/kernel/rational.h"

namespace interlock {

// A read-only mpq_t with the value of a Rational: the Rational's own mpq_t
// when it is large, else a view of its two machine words (no allocation).
// The Rational must outlive the view and stay unchanged.
class MpqView {
 public:
  explicit MpqView(const Rational& value);
  MpqView(const MpqView&) = delete;
  MpqView& operator=(const MpqView&) = delete;
  mpq_srcptr get() const { return value_; }

 private:
  mp_limb_t limbs_[2];
  __mpq_struct local_;
  mpq_srcptr value_;
};

// target = *mpq, which must be canonical (lowest terms, positive denominator).
void assign_mpq(Rational& target, const void* mpq);
inline void assign_mpq(Rational& target, mpq_srcptr mpq) { assign_mpq(target, static_cast<const void*>(mpq)); }

inline Rational rational_from_mpq(mpq_srcptr mpq) {
  Rational out;
  assign_mpq(out, mpq);
  return out;
}

}  // namespace interlock
