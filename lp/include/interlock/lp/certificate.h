// Independent checks of LP answers, in rationals, sharing no code with any
// solver: a returned answer is trusted only after it passes these.
#pragma once

#include <string>
#include <vector>

#include "interlock/lp/halfspace.h"
#include "interlock/lp/lexmin.h"

namespace interlock {

struct CertificateCheck {
  bool valid = false;
  std::string reason;  // why not, when !valid
  explicit operator bool() const { return valid; }
};

// rows[i] for i in `active` are the LP. Checks for an optimal result: the point
// satisfies every active row, the basis rows are active, tight and independent,
// and the dual multipliers of the lexicographic objective are lex-positive.
// For an infeasible result: the Farkas combination uses active rows with
// nonnegative weights, cancels a exactly, and has negative right-hand side.
CertificateCheck check_lexmin(const std::vector<Halfspace>& table, const std::vector<RowRange>& active,
                              const LexminResult& result);

// Lexicographic dual feasibility of a basis, given A_B^{-1} (column k pairs
// with basis row k, whose index `basis[k]` names it in the reason): the
// multipliers of the lexicographic objective, row k's being
// (-A_B^{-1}[order[t]][k])_t with order = lex_priority(d), are all
// lexicographically positive.
CertificateCheck check_lex_multipliers(const Matrix& basis_inverse, const std::vector<std::size_t>& basis);
// The same from the signs of A_B^{-1}'s entries, which is all it needs.
CertificateCheck check_lex_multiplier_signs(const std::vector<std::vector<int>>& inverse_signs,
                                            const std::vector<std::size_t>& basis);

// Farkas certificate alone: proves { x : rows } empty.
CertificateCheck check_farkas(const std::vector<Halfspace>& table, const RowCombination& farkas);

}  // namespace interlock
