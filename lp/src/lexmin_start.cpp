#include <algorithm>
#include <stdexcept>

#include "interlock/lp/cgal_lp.h"
#include "interlock/lp/lexmin.h"

namespace interlock {

std::optional<Box> bounding_box(const std::vector<Halfspace>& rows, std::size_t dimension) {
  Box box{Vector(dimension), Vector(dimension)};
  for (std::size_t l = 0; l < dimension; ++l) {
    for (int sign : {1, -1}) {
      Vector objective(dimension);
      objective[l] = sign;
      const LinearProgramResult r = cgal_minimize(rows, dimension, objective);
      if (r.status == LinearProgramResult::Status::infeasible) return std::nullopt;
      if (r.status == LinearProgramResult::Status::unbounded) throw std::invalid_argument("the domain is unbounded");
      (sign > 0 ? box.lower : box.upper)[l] = r.point[l];
    }
  }
  return box;
}

std::optional<LexSimplex> start_at_lexmin(std::vector<Halfspace>& table, RowRange rows, std::size_t dimension) {
  const std::vector<Halfspace> set(table.begin() + static_cast<std::ptrdiff_t>(rows.first),
                                   table.begin() + static_cast<std::ptrdiff_t>(rows.second));
  const std::optional<Box> box = bounding_box(set, dimension);
  if (!box) return std::nullopt;
  return start_at_lexmin(table, rows, *box);
}

LexSimplex start_at_lexmin(std::vector<Halfspace>& table, RowRange rows, const Box& box) {
  const std::size_t dimension = box.lower.size();
  Rational radius;  // every point of the set has |x_l| < radius
  for (std::size_t l = 0; l < dimension; ++l) radius = std::max({radius, box.lower[l].abs(), box.upper[l].abs()});
  radius += Rational(1);
  const std::size_t artificial_begin = table.size();
  std::vector<std::size_t> basis;
  for (std::size_t l = 0; l < dimension; ++l) {
    Vector a(dimension);
    a[l] = -1;
    basis.push_back(table.size());
    table.push_back(Halfspace{std::move(a), radius});
  }
  LexSimplex state(table, basis);
  if (state.solve({rows, {artificial_begin, table.size()}}).status != LpStatus::optimal)
    throw std::logic_error("lexicographic simplex found empty a set that CGAL found nonempty");
  for (std::size_t index : state.basis())
    if (index >= artificial_begin) throw std::logic_error("artificial row left in the basis");
  return state;
}

}  // namespace interlock
