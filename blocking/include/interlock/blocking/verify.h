// Exact check of a claimed separation: does `subset`, moved with `twist`
// while the other parts stay, violate no contact to first order?
#pragma once

#include <cstddef>
#include <vector>

#include "interlock/kernel/motion.h"
#include "interlock/model/contact_set.h"

namespace interlock {

struct VerifyResult {
  bool valid = false;  // no violated contact and a nonzero twist
  bool zero_twist = false;
  std::vector<std::size_t> violated;         // indices into contacts, increasing
  std::vector<std::size_t> violated_unions;  // indices into union_contacts: no alternative holds
  std::size_t contacts_checked = 0;          // contacts (regular and union) between subset and rest
};

// `subset` holds part indices; `twist` has space.dimension() components.
VerifyResult verify_separation(const ContactSet& assembly, const MotionSpace& space,
                               const std::vector<std::size_t>& subset, const Vector& twist);

}  // namespace interlock
