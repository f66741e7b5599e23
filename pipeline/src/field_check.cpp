#include "field_check.h"

#include <algorithm>
#include <optional>

namespace interlock {
namespace {

// The moving part's twist relative to the fixed part's.
Vector relative_twist(const std::vector<Vector>& field, std::size_t moving, std::size_t fixed) {
  Vector out = field[moving];
  for (std::size_t i = 0; i < out.size(); ++i) out[i] -= field[fixed][i];
  return out;
}

// n . velocity(p): the constraint's value, >= 0 where it holds.
Rational value(const MotionSpace& space, const Vector& twist, const PointPlane& c) {
  return dot(c.normal, point_velocity(space, twist, c.point));
}

bool all_hold(const MotionSpace& space, const Vector& twist, const std::vector<PointPlane>& constraints) {
  return std::all_of(constraints.begin(), constraints.end(),
                     [&](const PointPlane& c) { return value(space, twist, c).sign() >= 0; });
}

// Where along a segment, t in [0, 1] from `start`, one plane holds: its
// value is affine in t, a at the start and b at the end.
struct Interval {
  Rational from, to;
  bool empty = false;
};

Interval where_plane_holds(const Rational& a, const Rational& b) {
  if (a.sign() >= 0 && b.sign() >= 0) return {Rational(0), Rational(1)};
  if (a.sign() < 0 && b.sign() < 0) return {Rational(0), Rational(0), true};
  const Rational root = a / (a - b);
  return a.sign() >= 0 ? Interval{Rational(0), root} : Interval{root, Rational(1)};
}

// The alternative's interval when it is one plane at both ends of the
// segment; otherwise (not a segment's shape) all of it or nothing, as the
// inner bound says.
Interval alternative_interval(const MotionSpace& space, const Vector& twist, const std::vector<PointPlane>& alt,
                              const Vector& start) {
  if (alt.size() == 2 && alt[0].normal == alt[1].normal && alt[0].point != alt[1].point) {
    const bool forward = alt[0].point == start;
    const Rational a = value(space, twist, alt[forward ? 0 : 1]);
    const Rational b = value(space, twist, alt[forward ? 1 : 0]);
    return where_plane_holds(a, b);
  }
  return all_hold(space, twist, alt) ? Interval{Rational(0), Rational(1)} : Interval{Rational(0), Rational(0), true};
}

// Whether the intervals of the alternatives cover [0, 1]: each is [0, 1],
// [0, x] or [y, 1] (a plane's value is affine), so they cover iff one is
// whole or some y <= some x.
bool segment_union_holds(const MotionSpace& space, const Vector& twist, const UnionContact& contact) {
  const Vector& start = contact.alternatives.front().front().point;
  std::optional<Rational> latest_end, earliest_start;
  for (const std::vector<PointPlane>& alt : contact.alternatives) {
    const Interval i = alternative_interval(space, twist, alt, start);
    if (i.empty) continue;
    if (i.from.is_zero() && i.to == Rational(1)) return true;
    if (i.from.is_zero()) latest_end = latest_end ? std::max(*latest_end, i.to) : i.to;
    if (i.to == Rational(1)) earliest_start = earliest_start ? std::min(*earliest_start, i.from) : i.from;
  }
  return latest_end && earliest_start && *earliest_start <= *latest_end;
}

bool union_holds(const MotionSpace& space, const Vector& twist, const UnionContact& contact, bool segment) {
  if (segment) return segment_union_holds(space, twist, contact);
  return std::any_of(contact.alternatives.begin(), contact.alternatives.end(),
                     [&](const std::vector<PointPlane>& alt) { return all_hold(space, twist, alt); });
}

}  // namespace

FieldViolations field_violations(const ContactAnalysis& set, const MotionSpace& space, const std::vector<Vector>& field,
                                 bool exact_segments) {
  FieldViolations out;
  const ContactSet& contacts = set.assembly;
  for (std::size_t c = 0; c < contacts.contacts.size(); ++c) {
    const Contact& contact = contacts.contacts[c];
    const Vector twist = relative_twist(field, contact.moving, contact.fixed);
    if (value(space, twist, PointPlane{contact.point, contact.normal}).sign() < 0) out.contacts.push_back(c);
  }
  for (std::size_t u = 0; u < contacts.union_contacts.size(); ++u) {
    const UnionContact& contact = contacts.union_contacts[u];
    const bool segment = exact_segments && u < set.union_notes.size() && set.union_notes[u].from_segment;
    if (!union_holds(space, relative_twist(field, contact.moving, contact.fixed), contact, segment))
      out.unions.push_back(u);
  }
  return out;
}

}  // namespace interlock
