#include "convert.h"

#include <cstdint>
#include <string>

namespace py = pybind11;

namespace interlock::python {
namespace {

// Decimal strings cross in chunks of 18 digits: Python's int(str) refuses
// more than 4300 digits (sys.get_int_max_str_digits), exact values may not.
constexpr std::size_t kChunkDigits = 18;
constexpr std::int64_t kChunkBase = 1000000000000000000;

py::int_ to_int(const Rational& integer) {
  std::int64_t small = 0;
  if (integer.to_int64(small)) return py::int_(small);
  std::string digits = integer.to_string();
  const bool negative = digits.front() == '-';
  if (negative) digits.erase(0, 1);
  py::object value = py::int_(0);
  const py::int_ base(kChunkBase);
  std::size_t start = digits.size() % kChunkDigits;
  if (start > 0) value = py::int_(std::stoll(digits.substr(0, start)));
  for (; start < digits.size(); start += kChunkDigits)
    value = value * base + py::int_(std::stoll(digits.substr(start, kChunkDigits)));
  return py::int_(negative ? -value : value);
}

bool from_int(py::handle object, Rational& out) {
  if (!PyLong_Check(object.ptr()) || PyBool_Check(object.ptr())) return false;
  int overflow = 0;
  const long small = PyLong_AsLongAndOverflow(object.ptr(), &overflow);
  if (overflow == 0 && !(small == -1 && PyErr_Occurred())) {
    out = Rational(small);
    return true;
  }
  PyErr_Clear();
  py::object rest = py::reinterpret_borrow<py::object>(object);
  const bool negative = rest < py::int_(0);
  if (negative) rest = -rest;
  const py::int_ base(kChunkBase);
  Rational value = 0;
  Rational scale = 1;
  while (rest > py::int_(0)) {
    const py::tuple parts = py::reinterpret_steal<py::tuple>(PyNumber_Divmod(rest.ptr(), base.ptr()));
    if (!parts) throw py::error_already_set();
    value += Rational(parts[1].cast<long>()) * scale;
    scale *= Rational(kChunkBase);
    rest = parts[0];
  }
  out = negative ? -value : value;
  return true;
}

py::object fraction_type() {
  static const py::object* type = new py::object(py::module_::import("fractions").attr("Fraction"));
  return *type;
}

}  // namespace

py::object to_fraction(const Rational& value) {
  if (value.is_integer()) return fraction_type()(to_int(value));
  return fraction_type()(to_int(value.numerator()), to_int(value.denominator()));
}

py::tuple to_fractions(const std::vector<Rational>& values) {
  py::tuple out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = to_fraction(values[i]);
  return out;
}

bool from_number(py::handle object, Rational& out) {
  if (from_int(object, out)) return true;
  if (!py::hasattr(object, "numerator") || !py::hasattr(object, "denominator")) return false;
  Rational numerator;
  Rational denominator;
  if (!from_int(object.attr("numerator"), numerator) || !from_int(object.attr("denominator"), denominator) ||
      denominator.sign() <= 0)
    return false;
  out = numerator / denominator;
  return true;
}

}  // namespace interlock::python
