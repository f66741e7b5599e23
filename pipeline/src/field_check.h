// The exact check of a motion field (one twist per part) against a contact
// set, segment union contacts included (internal to pipeline/claims.cpp).
#pragma once

#include <cstddef>
#include <vector>

#include "interlock/kernel/motion.h"
#include "interlock/model/contact_analysis.h"

namespace interlock {

struct FieldViolations {
  std::vector<std::size_t> contacts;  // regular contacts, increasing
  std::vector<std::size_t> unions;    // union contacts, increasing
  bool none() const { return contacts.empty() && unions.empty(); }
};

// The contacts of `set` that the field violates to first order. With
// `exact_segments`, `set` holds the inner bound, and its segment union
// contacts (the notes' from_segment; one separating plane per alternative,
// at both ends of the segment) are judged exactly: they hold when every
// point of the segment respects one of the planes.
FieldViolations field_violations(const ContactAnalysis& set, const MotionSpace& space, const std::vector<Vector>& field,
                                 bool exact_segments);

}  // namespace interlock
