#include "interlock/blocking/verify.h"

#include <stdexcept>

namespace interlock {

VerifyResult verify_separation(const Assembly& assembly, const MotionSpace& space,
                               const std::vector<std::size_t>& subset, const Vector& twist) {
  if (twist.size() != static_cast<std::size_t>(space.dimension()))
    throw std::invalid_argument("twist of the wrong length");
  std::vector<bool> moves(assembly.parts.size(), false);
  for (std::size_t p : subset) moves.at(p) = true;
  VerifyResult result;
  result.zero_twist = is_zero(twist);
  for (std::size_t c = 0; c < assembly.contacts.size(); ++c) {
    const Contact& contact = assembly.contacts[c];
    if (moves[contact.moving] == moves[contact.fixed]) continue;
    ++result.contacts_checked;
    // The moving part's velocity relative to the fixed part at the contact.
    Vector u = point_velocity(space, twist, contact.point);
    if (!moves[contact.moving]) u = -u;
    if (dot(contact.normal, u).sign() < 0) result.violated.push_back(c);
  }
  result.valid = !result.zero_twist && result.violated.empty();
  return result;
}

}  // namespace interlock
