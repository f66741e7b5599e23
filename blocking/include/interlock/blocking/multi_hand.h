// The multi-handed test (TopoLite's interlocking question, exactly): can the
// bodies move at all, each with its own infinitesimal twist, the ground body
// staying, without violating a contact, other than all together?
//
// The variables are the twists of the bodies other than the ground body (the
// one holding the fixed parts, else body 0), relative to it, in body order:
// D = D_motion x (bodies - 1). A contact whose moving part is in body i and
// fixed part in body j != i gives the row a on X_i and -a on X_j (the ground
// contributes nothing). MOBILE iff the twists allowed by every regular
// contact and some alternative of every union contact between different
// bodies are more than {0}. If the regular rows (with the alternatives
// chosen so far) allow only 0, that is locked, proved by a zero combination
// (certificate.h; found by peeling bodies and LPs in doubles solved
// exactly, else by exact LPs: docs/method.md 7b); else a nonzero allowed X
// satisfies every union contact (mobile) or violates one, which is branched
// on, one option per alternative.
#pragma once

#include <cstddef>

#include "interlock/blocking/certificate.h"
#include "interlock/blocking/partition.h"
#include "interlock/model/contact_set.h"

namespace interlock {

struct MultiHandResult {
  // Claim locked (with the tree) or mobile (with the motion field: every
  // part's twist relative to the ground, a primitive integer vector over
  // all components, checked exactly against every contact); any_hands.
  Certificate certificate;
  std::size_t lps = 0;
};

// Uses options.motion, groups and stationary. Throws std::invalid_argument
// for fewer than two bodies.
MultiHandResult multi_hand(const ContactSet& assembly, const PartitionOptions& options);

// Whether every contact allows the motion field (a twist per part) and not
// every part has the same twist; exact, independent of the rows above.
bool motion_field_allowed(const ContactSet& assembly, const MotionSpace& space, const std::vector<Vector>& field);

}  // namespace interlock
