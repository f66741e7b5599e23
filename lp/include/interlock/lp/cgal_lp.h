// General exact LPs through CGAL's solve_linear_program (Quadratic_program
// solver with an exact number type). Used where the problem is not a
// warm-started lexicographic minimum: domain bounds, the subset baseline's
// cone tests, and as an independent reference in tests.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "interlock/lp/halfspace.h"
#include "interlock/lp/lexmin.h"

namespace interlock {

struct LinearProgramResult {
  enum class Status { optimal, infeasible, unbounded };
  Status status = Status::infeasible;
  Vector point;           // optimal: an optimal point
  Rational value;         // optimal: objective value at point
  RowCombination farkas;  // infeasible: certificate, checkable by check_farkas
};

// min objective . x subject to rows (a . x <= b), x free, dimension = x's size.
// Returned points and certificates are verified before returning (throws
// std::logic_error if CGAL's answer fails its own exact check).
LinearProgramResult cgal_minimize(const std::vector<Halfspace>& rows, std::size_t dimension, const Vector& objective);

// Lexicographic minimum by d successive CGAL LPs (each fixes one coordinate).
// Slow, simple, independent of LexSimplex: the tests' reference. The
// result's basis is left empty (CGAL reports no lexicographic basis).
LexminResult cgal_lexmin(const std::vector<Halfspace>& rows, std::size_t dimension);

// The smallest axis-aligned box containing { x : rows }, by 2 d CGAL LPs;
// nullopt if the set is empty; throws std::invalid_argument if unbounded.
std::optional<Box> bounding_box(const std::vector<Halfspace>& rows, std::size_t dimension);

// Number of LPs solved by CGAL in this process (all threads).
std::size_t cgal_lp_count();

}  // namespace interlock
