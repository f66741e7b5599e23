#include "interlock/blocking/verify.h"

#include <algorithm>
#include <stdexcept>

namespace interlock {

VerifyResult verify_separation(const ContactSet& assembly, const MotionSpace& space,
                               const std::vector<std::size_t>& subset, const Vector& twist) {
  if (twist.size() != static_cast<std::size_t>(space.dimension()))
    throw std::invalid_argument("twist of the wrong length");
  std::vector<bool> moves(assembly.parts.size(), false);
  for (std::size_t p : subset) moves.at(p) = true;
  // n . (velocity of the moving part relative to the fixed one at p) >= 0.
  const auto holds = [&](std::size_t moving, const PointPlane& c) {
    Vector u = point_velocity(space, twist, c.point);
    if (!moves[moving]) u = -u;
    return dot(c.normal, u).sign() >= 0;
  };
  VerifyResult result;
  result.zero_twist = is_zero(twist);
  for (std::size_t c = 0; c < assembly.contacts.size(); ++c) {
    const Contact& contact = assembly.contacts[c];
    if (moves[contact.moving] == moves[contact.fixed]) continue;
    ++result.contacts_checked;
    if (!holds(contact.moving, PointPlane{contact.point, contact.normal})) result.violated.push_back(c);
  }
  for (std::size_t c = 0; c < assembly.union_contacts.size(); ++c) {
    const UnionContact& contact = assembly.union_contacts[c];
    if (moves[contact.moving] == moves[contact.fixed]) continue;
    ++result.contacts_checked;
    const bool some_alternative_holds = std::any_of(
        contact.alternatives.begin(), contact.alternatives.end(), [&](const std::vector<PointPlane>& alternative) {
          return std::all_of(alternative.begin(), alternative.end(),
                             [&](const PointPlane& c) { return holds(contact.moving, c); });
        });
    if (!some_alternative_holds) result.violated_unions.push_back(c);
  }
  result.valid = !result.zero_twist && result.violated.empty() && result.violated_unions.empty();
  return result;
}

}  // namespace interlock
