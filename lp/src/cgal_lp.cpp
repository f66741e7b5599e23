// Exact LPs through CGAL's linear-programming solver.
//
// Formulation. cgal_minimize solves
//
//     (P)  min c.x  s.t.  a_i.x <= b_i (i < m),  x in R^d free,
//
// through its dual, handed to CGAL as a nonnegative program in standard form:
//
//     (D)  min b.y  s.t.  A^T y = -c,  y >= 0      (m variables, d equalities).
//
// The dual was measured 20-40x faster than the primal for m >= 500
// (docs/method.md §5): CGAL's simplex cost grows with the number of
// constraints, and the dual has only d of them. Every answer is read back
// from CGAL's certificates of (D) and verified exactly against the original
// rows before it is returned:
//
//   * (D) optimal: CGAL's optimality certificate lambda (one number per
//     equality row) satisfies b_i + a_i.lambda >= 0, so x = -lambda is primal
//     feasible; y itself is the dual solution. We check A x <= b, and that
//     mu_i >= 0 (mu = y rescaled to the original rows) satisfies
//     sum mu_i a_i = -c and sum mu_i b_i = -c.x, which proves optimality.
//   * (D) unbounded: the unbounded direction w >= 0 has A^T w = 0, b.w < 0: a
//     Farkas certificate for (P) (rescaled to the original rows).
//   * (D) infeasible: CGAL's infeasibility certificate lambda has A lambda >= 0
//     and c.lambda > 0, so r = -lambda is a ray of (P) with c.r < 0. (P) is then
//     unbounded if feasible, infeasible otherwise; a second CGAL solve of (D)
//     with c = 0 (always feasible: y = 0) decides, giving either a feasible
//     point (checked, together with the ray) or a Farkas certificate.
//
// Numbers. Each row (a_i, b_i) and the objective are scaled by positive
// rationals to primitive integer vectors (the scale factors are kept so that
// certificates can be mapped back to the original rows). If every scaled
// integer is below 2^53 in magnitude the program is given to CGAL with
// `double` input (exact for such integers; the only input type for which CGAL
// switches on its filtered pricing), otherwise with CGAL::Gmpz input. The exact
// type of the solver is CGAL::Gmpzf (double input) or CGAL::Gmpz (integer
// input). Nothing else passes through floating point.
//
// Pricing and termination. CGAL's default pricing (partial Dantzig) can
// cycle on degenerate programs: lp.md records a likely cycle (> 120 s where
// Bland's rule takes 2 ms) on successive lexicographic LPs through the dual,
// and CGAL offers no pivot limit. Bland's rule (QP_BLAND) cannot cycle; it
// measured 3-7x slower only on large programs (d6 m2000: 20 ms vs 2.8 ms),
// which these uses (domain bounds, the subset baseline, test references) do
// not have. The hot path of the library is LexSimplex, not this file.

#include "interlock/lp/cgal_lp.h"

#include "interlock/kernel/rational_gmp.h"

#include <gmp.h>
#include <gmpxx.h>

#include <CGAL/Gmpz.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace interlock {
namespace {

std::atomic<std::size_t> g_lp_count{0};

[[noreturn]] void fail(const std::string& what) { throw std::logic_error("cgal_minimize: " + what); }

Rational to_rational(const mpq_class& q) { return rational_from_mpq(q.get_mpq_t()); }

// num / den in lowest terms; den > 0.
Rational to_rational(const mpz_class& num, const mpz_class& den) {
  mpq_class q(num, den);
  q.canonicalize();
  return rational_from_mpq(q.get_mpq_t());
}

// ---------------------------------------------------------------------------
// Scaling to integers.

// v scaled by a positive rational `scale` into primitive integers (a zero
// vector stays zero, with scale 1).
struct ScaledVector {
  std::vector<mpz_class> entries;
  mpq_class scale;  // entries = scale * original
};

ScaledVector scale_to_integers(const Rational* values, std::size_t count) {
  mpz_class den_lcm(1);
  for (std::size_t j = 0; j < count; ++j) {
    const MpqView view(values[j]);
    mpq_srcptr q = view.get();
    if (mpz_cmp_ui(mpq_denref(q), 1) != 0) mpz_lcm(den_lcm.get_mpz_t(), den_lcm.get_mpz_t(), mpq_denref(q));
  }
  ScaledVector out;
  out.entries.resize(count);
  mpz_class num_gcd(0), factor;
  for (std::size_t j = 0; j < count; ++j) {
    const MpqView view(values[j]);
    mpq_srcptr q = view.get();
    mpz_divexact(factor.get_mpz_t(), den_lcm.get_mpz_t(), mpq_denref(q));
    mpz_mul(out.entries[j].get_mpz_t(), mpq_numref(q), factor.get_mpz_t());
    mpz_gcd(num_gcd.get_mpz_t(), num_gcd.get_mpz_t(), out.entries[j].get_mpz_t());
  }
  if (num_gcd == 0) num_gcd = 1;
  if (num_gcd != 1)
    for (mpz_class& e : out.entries) mpz_divexact(e.get_mpz_t(), e.get_mpz_t(), num_gcd.get_mpz_t());
  out.scale = mpq_class(den_lcm, num_gcd);
  out.scale.canonicalize();
  return out;
}

// |value| < 2^53: exactly representable as a double, with room to spare.
bool fits_double(const mpz_class& value) { return mpz_sizeinbase(value.get_mpz_t(), 2) <= 53; }

template <typename IT>
IT to_input(const mpz_class& integer);
template <>
double to_input<double>(const mpz_class& integer) {
  return mpz_get_d(integer.get_mpz_t());  // exact: checked by fits_double
}
template <>
CGAL::Gmpz to_input<CGAL::Gmpz>(const mpz_class& integer) {
  return CGAL::Gmpz(integer.get_mpz_t());
}

// ---------------------------------------------------------------------------
// CGAL's exact types to GMP.

// An exact CGAL number as m * 2^e with m an integer (e = 0 for Gmpz).
struct Dyadic {
  mpz_class mantissa;
  long exponent = 0;
};

Dyadic to_dyadic(const CGAL::Gmpz& value) { return Dyadic{mpz_class(value.mpz()), 0}; }
Dyadic to_dyadic(const CGAL::Gmpzf& value) { return Dyadic{mpz_class(value.man()), value.exp()}; }

mpq_class to_mpq(const Dyadic& v) {
  mpq_class q(v.mantissa);
  if (v.exponent > 0) mpq_mul_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(v.exponent));
  if (v.exponent < 0) mpq_div_2exp(q.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-v.exponent));
  return q;
}

// The same numbers as integers over a common power of two: values[j] = out[j] * 2^e.
std::vector<mpz_class> common_scale(const std::vector<Dyadic>& values) {
  long e = std::numeric_limits<long>::max();
  for (const Dyadic& v : values)
    if (v.mantissa != 0) e = std::min(e, v.exponent);
  std::vector<mpz_class> out(values.size());
  for (std::size_t j = 0; j < values.size(); ++j)
    if (values[j].mantissa != 0)
      mpz_mul_2exp(out[j].get_mpz_t(), values[j].mantissa.get_mpz_t(),
                   static_cast<mp_bitcnt_t>(values[j].exponent - e));
  return out;
}

// ---------------------------------------------------------------------------
// Exact verification against the caller's rows (independent of the scaling).

// A point num / den with integer num and den > 0 (den = 1 for directions).
struct IntegerPoint {
  std::vector<mpz_class> num;
  mpz_class den;
};

// Sign of a . num - b * den (or of a . num for a direction).
int row_sign(const Halfspace& h, const IntegerPoint& p, bool direction) {
  const std::size_t d = p.num.size();
  bool integer_row = h.b.is_integer();
  for (std::size_t j = 0; j < d && integer_row; ++j) integer_row = h.a[j].is_integer();
  if (integer_row) {
    mpz_class acc(0);
    for (std::size_t j = 0; j < d; ++j)
      mpz_addmul(acc.get_mpz_t(), mpq_numref(MpqView(h.a[j]).get()), p.num[j].get_mpz_t());
    if (!direction) mpz_submul(acc.get_mpz_t(), mpq_numref(MpqView(h.b).get()), p.den.get_mpz_t());
    return sgn(acc);
  }
  mpq_class acc(0), term;
  for (std::size_t j = 0; j < d; ++j) {
    mpq_set_z(term.get_mpq_t(), p.num[j].get_mpz_t());
    mpq_mul(term.get_mpq_t(), term.get_mpq_t(), MpqView(h.a[j]).get());
    acc += term;
  }
  if (!direction) {
    mpq_set_z(term.get_mpq_t(), p.den.get_mpz_t());
    mpq_mul(term.get_mpq_t(), term.get_mpq_t(), MpqView(h.b).get());
    acc -= term;
  }
  return sgn(acc);
}

void verify_feasible(const std::vector<Halfspace>& rows, const IntegerPoint& p) {
  if (sgn(p.den) <= 0) fail("CGAL's common denominator is not positive");
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (row_sign(rows[i], p, false) > 0) fail("CGAL's point violates row " + std::to_string(i));
}

void verify_ray(const std::vector<Halfspace>& rows, const Vector& objective, const IntegerPoint& ray) {
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (row_sign(rows[i], ray, true) > 0) fail("CGAL's unbounded ray leaves row " + std::to_string(i));
  Rational cr;
  for (std::size_t j = 0; j < objective.size(); ++j)
    cr.add_product(objective[j], to_rational(ray.num[j], mpz_class(1)));
  if (cr.sign() >= 0) fail("CGAL's unbounded ray does not decrease the objective");
}

void verify_farkas(const std::vector<Halfspace>& rows, std::size_t dimension, const RowCombination& farkas) {
  if (farkas.empty()) fail("empty Farkas certificate");
  Vector sum_a(dimension);
  Rational sum_b;
  for (const auto& [index, lambda] : farkas) {
    if (index >= rows.size()) fail("Farkas certificate row out of range");
    if (lambda.sign() <= 0) fail("Farkas multiplier not positive");
    for (std::size_t j = 0; j < dimension; ++j) sum_a[j].add_product(lambda, rows[index].a[j]);
    sum_b.add_product(lambda, rows[index].b);
  }
  for (const Rational& s : sum_a)
    if (!s.is_zero()) fail("Farkas combination does not cancel");
  if (sum_b.sign() >= 0) fail("Farkas right-hand side not negative");
}

// mu >= 0 (sparse) with sum mu_i a_i = -c and sum mu_i b_i = -value proves
// by weak duality that no feasible point has a smaller objective.
void verify_dual(const std::vector<Halfspace>& rows, const Vector& objective, const Rational& value,
                 const RowCombination& mu) {
  Vector sum_a = objective;
  Rational sum_b = value;
  for (const auto& [i, m] : mu) {
    if (m.sign() < 0) fail("negative dual multiplier");
    for (std::size_t j = 0; j < objective.size(); ++j) sum_a[j].add_product(m, rows[i].a[j]);
    sum_b.add_product(m, rows[i].b);
  }
  for (const Rational& s : sum_a)
    if (!s.is_zero()) fail("dual solution does not match the objective");
  if (!sum_b.is_zero()) fail("duality gap in CGAL's solution");
}

// ---------------------------------------------------------------------------
// The scaled program and its CGAL solve.

struct ScaledProgram {
  std::size_t m = 0, d = 0;
  std::vector<ScaledVector> rows;  // entries a_0..a_{d-1}, b, scaled jointly
  ScaledVector objective;
  bool doubles_exact = true;  // every scaled integer below 2^53
};

ScaledProgram scale_program(const std::vector<Halfspace>& rows, std::size_t dimension, const Vector& objective) {
  ScaledProgram p;
  p.m = rows.size();
  p.d = dimension;
  p.rows.reserve(rows.size());
  Vector ab(dimension + 1);
  for (const Halfspace& h : rows) {
    std::copy(h.a.begin(), h.a.end(), ab.begin());
    ab[dimension] = h.b;
    p.rows.push_back(scale_to_integers(ab.data(), ab.size()));
  }
  p.objective = scale_to_integers(objective.data(), objective.size());
  for (const ScaledVector& r : p.rows)
    for (const mpz_class& x : r.entries) p.doubles_exact = p.doubles_exact && fits_double(x);
  for (const mpz_class& x : p.objective.entries) p.doubles_exact = p.doubles_exact && fits_double(x);
  return p;
}

enum class DualStatus { optimal, infeasible, unbounded };

struct DualAnswer {
  DualStatus status = DualStatus::optimal;
  // optimal: x = -lambda / D (lambda the optimality certificate); infeasible:
  // the ray -lambda (den 1).
  IntegerPoint x;
  // optimal: the nonzero dual variables y_i; unbounded: the nonzero entries
  // of the unbounded direction w (each as an exact rational).
  std::vector<std::pair<std::size_t, mpq_class>> y;
};

// Solves min b.y s.t. A^T y = -c (= 0 with zero_objective), y >= 0 in the
// scaled integers of p, with CGAL input type IT and exact type ET.
template <typename IT, typename ET>
DualAnswer solve_dual_typed(const ScaledProgram& p, bool zero_objective) {
  const std::size_t m = p.m, d = p.d;
  // Column i of the dual's constraint matrix is the scaled a_i, stored contiguously.
  std::vector<IT> matrix(m * d);
  std::vector<IT> costs(m);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < d; ++j) matrix[i * d + j] = to_input<IT>(p.rows[i].entries[j]);
    costs[i] = to_input<IT>(p.rows[i].entries[d]);
  }
  std::vector<const IT*> columns(m);
  for (std::size_t i = 0; i < m; ++i) columns[i] = matrix.data() + i * d;
  std::vector<IT> rhs(d, IT(0));
  if (!zero_objective)
    for (std::size_t j = 0; j < d; ++j) rhs[j] = to_input<IT>(mpz_class(-p.objective.entries[j]));

  using Relation = CGAL::Const_oneset_iterator<CGAL::Comparison_result>;
  using Program = CGAL::Nonnegative_linear_program_from_iterators<const IT* const*, const IT*, Relation, const IT*>;
  const Program program(static_cast<int>(m), static_cast<int>(d), columns.data(), rhs.data(), Relation(CGAL::EQUAL),
                        costs.data(), IT(0));
  CGAL::Quadratic_program_options options;
  options.set_pricing_strategy(CGAL::QP_BLAND);
  ++g_lp_count;
  const CGAL::Quadratic_program_solution<ET> solution = CGAL::solve_nonnegative_linear_program(program, ET(), options);

  DualAnswer answer;
  if (solution.is_optimal()) {
    answer.status = DualStatus::optimal;
    // lambda_j = L_j / D and y_i = Y_i / D share CGAL's common denominator D.
    std::vector<Dyadic> values;
    values.reserve(d + 1);
    for (auto it = solution.optimality_certificate_numerators_begin();
         it != solution.optimality_certificate_numerators_end(); ++it)
      values.push_back(to_dyadic(*it));
    if (values.size() != d) fail("optimality certificate has the wrong length");
    const Dyadic den = to_dyadic(solution.variables_common_denominator());
    values.push_back(den);
    std::vector<mpz_class> integers = common_scale(values);
    answer.x.den = integers[d];
    integers.pop_back();
    for (mpz_class& v : integers) v = -v;
    answer.x.num = std::move(integers);
    const mpq_class den_q = to_mpq(den);
    std::size_t i = 0;
    for (auto it = solution.variable_numerators_begin(); it != solution.variable_numerators_end(); ++it, ++i)
      if (CGAL::sign(*it) != CGAL::ZERO) answer.y.emplace_back(i, to_mpq(to_dyadic(*it)) / den_q);
    if (i != m) fail("primal solution has the wrong length");
  } else if (solution.is_infeasible()) {
    answer.status = DualStatus::infeasible;
    std::vector<Dyadic> values;
    for (auto it = solution.infeasibility_certificate_begin(); it != solution.infeasibility_certificate_end(); ++it)
      values.push_back(to_dyadic(*it));
    if (values.size() != d) fail("infeasibility certificate has the wrong length");
    answer.x.num = common_scale(values);
    for (mpz_class& v : answer.x.num) v = -v;
    answer.x.den = 1;
  } else if (solution.is_unbounded()) {
    answer.status = DualStatus::unbounded;
    std::size_t i = 0;
    for (auto it = solution.unboundedness_certificate_begin(); it != solution.unboundedness_certificate_end();
         ++it, ++i)
      if (CGAL::sign(*it) != CGAL::ZERO) answer.y.emplace_back(i, to_mpq(to_dyadic(*it)));
    if (i != m) fail("unbounded direction has the wrong length");
  } else {
    fail("CGAL returned no status");
  }
  return answer;
}

DualAnswer solve_dual(const ScaledProgram& p, bool zero_objective) {
  if (p.doubles_exact) return solve_dual_typed<double, CGAL::Gmpzf>(p, zero_objective);
  return solve_dual_typed<CGAL::Gmpz, CGAL::Gmpz>(p, zero_objective);
}

// Farkas certificate on the caller's rows from a direction w >= 0 of the
// scaled dual: sum w_i (scale_i a_i) = 0 and sum w_i (scale_i b_i) < 0.
RowCombination farkas_from_direction(const ScaledProgram& p, const DualAnswer& dual) {
  RowCombination farkas;
  for (const auto& [i, w] : dual.y) {
    if (sgn(w) < 0) fail("negative entry in CGAL's unbounded direction");
    farkas.emplace_back(i, to_rational(mpq_class(w * p.rows[i].scale)));
  }
  return farkas;
}

Vector to_vector(const IntegerPoint& p) {
  Vector x;
  x.reserve(p.num.size());
  for (const mpz_class& v : p.num) x.push_back(to_rational(v, p.den));
  return x;
}

// Answers without CGAL where its program would be empty.
bool solve_trivial(const std::vector<Halfspace>& rows, std::size_t dimension, const Vector& objective,
                   LinearProgramResult& result) {
  if (dimension == 0) {
    // Every row reads 0 <= b.
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].b.sign() < 0) {
        result.status = LinearProgramResult::Status::infeasible;
        result.farkas = {{i, Rational(1)}};
        return true;
      }
    }
    result.status = LinearProgramResult::Status::optimal;
    result.point.clear();
    result.value = Rational(0);
    return true;
  }
  if (rows.empty()) {
    if (is_zero(objective)) {
      result.status = LinearProgramResult::Status::optimal;
      result.point.assign(dimension, Rational(0));
      result.value = Rational(0);
    } else {
      result.status = LinearProgramResult::Status::unbounded;
    }
    return true;
  }
  return false;
}

}  // namespace

LinearProgramResult cgal_minimize(const std::vector<Halfspace>& rows, std::size_t dimension, const Vector& objective) {
  if (objective.size() != dimension) throw std::invalid_argument("cgal_minimize: objective has wrong dimension");
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].a.size() != dimension)
      throw std::invalid_argument("cgal_minimize: row " + std::to_string(i) + " has wrong dimension");

  LinearProgramResult result;
  if (solve_trivial(rows, dimension, objective, result)) {
    if (result.status == LinearProgramResult::Status::infeasible) verify_farkas(rows, dimension, result.farkas);
    return result;
  }

  const ScaledProgram program = scale_program(rows, dimension, objective);
  const DualAnswer dual = solve_dual(program, /*zero_objective=*/false);

  if (dual.status == DualStatus::optimal) {
    verify_feasible(rows, dual.x);
    result.point = to_vector(dual.x);
    result.value = dot(objective, result.point);
    // mu_i = y_i * scale_i / scale_c: the dual solution on the caller's rows.
    RowCombination mu;
    for (const auto& [i, y] : dual.y)
      mu.emplace_back(i, to_rational(mpq_class(y * program.rows[i].scale / program.objective.scale)));
    verify_dual(rows, objective, result.value, mu);
    result.status = LinearProgramResult::Status::optimal;
    return result;
  }

  if (dual.status == DualStatus::unbounded) {
    result.status = LinearProgramResult::Status::infeasible;
    result.farkas = farkas_from_direction(program, dual);
    verify_farkas(rows, dimension, result.farkas);
    return result;
  }

  // Dual infeasible: the rows admit the ray; decide feasibility with c = 0.
  verify_ray(rows, objective, dual.x);
  const DualAnswer feasibility = solve_dual(program, /*zero_objective=*/true);
  if (feasibility.status == DualStatus::optimal) {
    verify_feasible(rows, feasibility.x);
    result.status = LinearProgramResult::Status::unbounded;
    return result;
  }
  if (feasibility.status == DualStatus::unbounded) {
    result.status = LinearProgramResult::Status::infeasible;
    result.farkas = farkas_from_direction(program, feasibility);
    verify_farkas(rows, dimension, result.farkas);
    return result;
  }
  fail("CGAL reports the zero-objective dual infeasible");
}

LexminResult cgal_lexmin(const std::vector<Halfspace>& rows, std::size_t dimension) {
  LexminResult result;
  if (dimension == 0) {
    const LinearProgramResult lp = cgal_minimize(rows, 0, Vector{});
    if (lp.status == LinearProgramResult::Status::infeasible) {
      result.status = LpStatus::infeasible;
      result.farkas = lp.farkas;
    } else {
      result.status = LpStatus::optimal;
    }
    return result;
  }
  std::vector<Halfspace> table = rows;
  table.reserve(rows.size() + 2 * dimension);
  Vector point;
  // Minimise x[d-1] first, then x[d-2], ..., x[0] (lex_priority's order),
  // fixing each coordinate at its minimum before the next LP.
  for (std::size_t k = dimension; k-- > 0;) {
    Vector objective(dimension);
    objective[k] = Rational(1);
    LinearProgramResult lp = cgal_minimize(table, dimension, objective);
    if (lp.status == LinearProgramResult::Status::infeasible) {
      // Only the first LP can be infeasible: each later one contains the
      // previous optimum. Its certificate uses the caller's rows only.
      if (table.size() != rows.size())
        throw std::logic_error("cgal_lexmin: fixing a coordinate made the LP infeasible");
      result.status = LpStatus::infeasible;
      result.farkas = std::move(lp.farkas);
      return result;
    }
    if (lp.status == LinearProgramResult::Status::unbounded) throw std::invalid_argument("unbounded");
    // x[k] = value as two inequalities.
    Vector e(dimension);
    e[k] = Rational(1);
    table.push_back(Halfspace{e, lp.value});
    e[k] = Rational(-1);
    table.push_back(Halfspace{e, -lp.value});
    point = std::move(lp.point);
  }
  // The last LP's point satisfies every fixing, i.e. is the lexicographic minimum.
  result.status = LpStatus::optimal;
  result.point = std::move(point);
  return result;
}

std::size_t cgal_lp_count() { return g_lp_count.load(); }

}  // namespace interlock
