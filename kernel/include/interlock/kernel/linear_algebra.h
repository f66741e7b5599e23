// Small exact linear algebra over the rationals (dimensions up to ~10).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "interlock/kernel/rational.h"

namespace interlock {

using Vector = std::vector<Rational>;
using Matrix = std::vector<Vector>;  // row-major

Rational dot(const Vector& a, const Vector& b);
bool is_zero(const Vector& v);
Vector operator-(const Vector& v);

// Scales v by a positive rational into a primitive integer vector (gcd 1);
// a zero vector stays zero. The direction, hence any constraint a.x >= 0, is kept.
void make_primitive(Vector& v);
// Scales (a, b) jointly by a positive rational so that all entries are
// integers with gcd 1; keeps the meaning of a.x <= b.
void make_primitive(Vector& a, Rational& b);

// Rank of the matrix formed by rows.
std::size_t rank(Matrix rows);
// A nonzero x with rows * x = 0, if the kernel is nontrivial (columns = dimension).
std::optional<Vector> kernel_vector(Matrix rows, std::size_t dimension);
// x with A x = b for square nonsingular A; nullopt if A is singular.
std::optional<Vector> solve(Matrix a, Vector b);
// Inverse of a square matrix; nullopt if singular.
std::optional<Matrix> inverse(const Matrix& a);
Matrix transpose(const Matrix& a);

}  // namespace interlock
