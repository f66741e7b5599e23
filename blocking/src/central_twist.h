// A central, simple twist of a separating cone, for the answer people read
// (internal to blocking/; called where partition reports a separation).
#pragma once

#include <cstddef>

#include "interlock/kernel/linear_algebra.h"

namespace interlock {

// `rows`: the constraints g . X >= 0 on the twist X of the moving side (the
// contacts it has with the rest); `twist`: a nonzero X satisfying all of
// them. Returns a primitive integer X in the same cone, chosen to be seen at
// a glance: the rows split into those positive somewhere on the cone and
// those zero on all of it; among the X in [-1, 1]^D that maximise the
// smallest clearance g . X / |g|_1 over the first kind, the one of least
// |X|_1 (exact LPs; not the search's, so not in its counts or budget); then the first of
// round(k X / |X|_inf), k = 1, 2, ..., kMaxScale, that keeps exactly which
// rows are positive and which zero, else X itself made primitive. Without
// rows that can be positive (the cone is a subspace), `twist` itself is
// simplified so. Deterministic.
Vector central_twist(Matrix rows, const Vector& twist);

inline constexpr long kMaxScale = 12;

}  // namespace interlock
