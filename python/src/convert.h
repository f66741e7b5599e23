// Exact numbers across the boundary: interlock's Rational is Python's
// fractions.Fraction (or int) on the other side, never a float.
#pragma once

#include <pybind11/pybind11.h>

#include <vector>

#include "interlock/kernel/rational.h"

namespace interlock::python {

// A fractions.Fraction with exactly this value.
pybind11::object to_fraction(const Rational& value);
pybind11::tuple to_fractions(const std::vector<Rational>& values);

// The value of a Python int (not a bool) or of an object with int
// `numerator` and `denominator` (fractions.Fraction, numbers.Rational);
// false for anything else (floats and strings are converted exactly by the
// pure-Python layer first).
bool from_number(pybind11::handle object, Rational& out);

}  // namespace interlock::python

namespace pybind11::detail {

template <>
struct type_caster<interlock::Rational> {
  PYBIND11_TYPE_CASTER(interlock::Rational, const_name("fractions.Fraction"));

  bool load(handle source, bool) { return interlock::python::from_number(source, value); }
  static handle cast(const interlock::Rational& value, return_value_policy, handle) {
    return interlock::python::to_fraction(value).release();
  }
};

}  // namespace pybind11::detail
