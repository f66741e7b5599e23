#include "interlock/blocking/multi_hand.h"

#include <optional>
#include <stdexcept>

#include "block_cone.h"
#include "certificate_rows.h"
#include "interlock/blocking/pair_cones.h"

namespace interlock {
namespace {

class MultiHand {
 public:
  MultiHand(const ContactSet& assembly, const PartitionOptions& options)
      : assembly_(assembly), space_{assembly.ambient, options.motion} {
    std::vector<std::vector<std::size_t>> groups = options.groups;
    groups.push_back(options.stationary);  // the ground is one body
    bodies_ = glue(assembly.parts.size(), groups);
    if (bodies_.members.size() < 2) throw std::invalid_argument("fewer than two bodies: nothing can move");
    ground_ = options.stationary.empty() ? 0 : bodies_.body_of_part[options.stationary.front()];
    motion_dimension_ = static_cast<std::size_t>(space_.dimension());
    dimension_ = motion_dimension_ * (bodies_.members.size() - 1);
    certificate_.motion = options.motion;
    certificate_.any_hands = true;
    certificate_.bodies = bodies_.members;
    certificate_.fixed = options.stationary;
  }

  // Peeling and LPs in doubles (checked exactly) often prove it locked;
  // otherwise the two-handed engine looks for a motion before the exact
  // LPs over what is left.
  MultiHandResult run(const PartitionOptions& options) {
    LeafRows rows;
    for (std::size_t k = 0; k < assembly_.contacts.size(); ++k) {
      const Contact& c = assembly_.contacts[k];
      if (body(c.moving) != body(c.fixed))
        rows.add(CertificateRow{false, k, 0}, expand(contact_row(space_, c.point, c.normal), c.moving, c.fixed));
    }
    BlockCone cone(rows.rows, dimension_, motion_dimension_);
    if (!cone.locks_quickly(lps_)) {
      mobile_ = two_handed_motion(options);
      if (mobile_) return finish({});
    }
    std::vector<bool> chosen(assembly_.union_contacts.size(), false);
    return finish(decide(rows, cone, chosen));
  }

 private:
  MultiHandResult finish(CertificateNode tree) {
    if (mobile_) {
      certificate_.claim = CertificateClaim::mobile;
      certificate_.motion_field = motion_field(*mobile_);
      if (!motion_field_allowed(assembly_, space_, certificate_.motion_field))
        throw std::logic_error("multi-handed test: the motion field found fails the exact check");
    } else {
      certificate_.claim = CertificateClaim::locked;
      certificate_.tree = std::move(tree);
    }
    return {std::move(certificate_), lps_};
  }

  // A two-handed separation is a multi-handed motion (the moving side's
  // bodies with its twist, the others still), and the engine finds one fast:
  // as a vector of the variables, with the ground body on the staying side.
  std::optional<Vector> two_handed_motion(PartitionOptions options) {
    options.all = false;
    options.progress = nullptr;
    const PartitionResult result = partition(assembly_, options);
    lps_ += result.stats.lps;
    if (!result.separable) return std::nullopt;
    const Separation& s = result.separations.front();
    std::vector<bool> moves(bodies_.members.size(), false);
    for (std::size_t p : s.subset) moves[body(p)] = true;
    const bool flip = moves[ground_];  // then the rest moves with the opposite twist
    Vector x(dimension_);
    for (std::size_t b = 0; b < moves.size(); ++b) {
      if (b == ground_ || moves[b] == flip) continue;
      const std::size_t offset = offset_of(b);
      for (std::size_t l = 0; l < motion_dimension_; ++l) x[offset + l] = flip ? -s.twist[l] : s.twist[l];
    }
    return x;
  }

  std::size_t body(std::size_t part) const { return bodies_.body_of_part[part]; }
  // Where the twist of body b (not the ground) starts among the variables.
  std::size_t offset_of(std::size_t b) const { return (b < ground_ ? b : b - 1) * motion_dimension_; }

  // a on the twist of the moving part's body, -a on the fixed part's.
  Vector expand(const Vector& a, std::size_t moving, std::size_t fixed) const {
    Vector row(dimension_);
    const auto place = [&](std::size_t part, int sign) {
      const std::size_t b = body(part);
      if (b == ground_) return;
      const std::size_t offset = offset_of(b);
      for (std::size_t l = 0; l < motion_dimension_; ++l) row[offset + l] = sign > 0 ? a[l] : -a[l];
    };
    place(moving, 1);
    place(fixed, -1);
    return row;
  }

  Vector alternative_row(const UnionContact& u, const PointPlane& c) const {
    return expand(contact_row(space_, c.point, c.normal), u.moving, u.fixed);
  }

  // A union contact between different bodies, not chosen, that x violates.
  std::optional<std::size_t> violated_union(const Vector& x, const std::vector<bool>& chosen) const {
    for (std::size_t u = 0; u < assembly_.union_contacts.size(); ++u) {
      const UnionContact& contact = assembly_.union_contacts[u];
      if (chosen[u] || body(contact.moving) == body(contact.fixed)) continue;
      bool satisfied = false;
      for (const std::vector<PointPlane>& alternative : contact.alternatives) {
        bool all = true;
        for (const PointPlane& c : alternative) all = all && dot(alternative_row(contact, c), x).sign() >= 0;
        satisfied = satisfied || all;
      }
      if (!satisfied) return u;
    }
    return std::nullopt;
  }

  // The proof that `rows` with some alternative of every open union contact
  // allow only 0; or, if they do not, sets mobile_.
  CertificateNode decide(const LeafRows& rows, BlockCone& cone, std::vector<bool>& chosen) {
    BlockConeAnswer answer = cone.decide(lps_);
    if (answer.proof) return zero_node(rows, *answer.proof);
    const std::optional<Vector>& x = answer.element;
    const std::optional<std::size_t> u = violated_union(*x, chosen);
    if (!u) {
      mobile_ = x;
      return {};
    }
    CertificateNode node;
    node.kind = CertificateNode::Kind::choose;
    node.index = *u;
    chosen[*u] = true;
    const UnionContact& contact = assembly_.union_contacts[*u];
    for (const std::vector<PointPlane>& alternative : contact.alternatives) {
      LeafRows option = rows;
      for (std::size_t c = 0; c < alternative.size(); ++c)
        option.add(CertificateRow{true, *u, c}, alternative_row(contact, alternative[c]));
      BlockCone option_cone(option.rows, dimension_, motion_dimension_);
      node.children.push_back(decide(option, option_cone, chosen));
      if (mobile_) break;
    }
    chosen[*u] = false;
    return node;
  }

  std::vector<Vector> motion_field(Vector x) const {
    make_primitive(x);
    std::vector<Vector> field;
    for (std::size_t p = 0; p < assembly_.parts.size(); ++p) {
      const std::size_t b = body(p);
      Vector twist(motion_dimension_);
      if (b != ground_) {
        const std::size_t offset = offset_of(b);
        for (std::size_t l = 0; l < motion_dimension_; ++l) twist[l] = x[offset + l];
      }
      field.push_back(std::move(twist));
    }
    return field;
  }

  const ContactSet& assembly_;
  MotionSpace space_;
  Bodies bodies_;
  std::size_t ground_ = 0;
  std::size_t motion_dimension_ = 0;
  std::size_t dimension_ = 0;
  Certificate certificate_;
  std::optional<Vector> mobile_;
  std::size_t lps_ = 0;
};

// n . (velocity of p under the moving twist - under the fixed one) >= 0.
bool allows(const MotionSpace& space, const PointPlane& c, const Vector& moving, const Vector& fixed) {
  const Vector u = point_velocity(space, moving, c.point), w = point_velocity(space, fixed, c.point);
  Rational value;
  for (std::size_t l = 0; l < u.size(); ++l) value += c.normal[l] * (u[l] - w[l]);
  return value.sign() >= 0;
}

}  // namespace

MultiHandResult multi_hand(const ContactSet& assembly, const PartitionOptions& options) {
  return MultiHand(assembly, options).run(options);
}

bool motion_field_allowed(const ContactSet& assembly, const MotionSpace& space, const std::vector<Vector>& field) {
  bool all_same = true;
  for (const Vector& twist : field) all_same = all_same && twist == field.front();
  if (all_same) return false;
  for (const Contact& c : assembly.contacts)
    if (!allows(space, PointPlane{c.point, c.normal}, field[c.moving], field[c.fixed])) return false;
  for (const UnionContact& u : assembly.union_contacts) {
    bool satisfied = false;
    for (const std::vector<PointPlane>& alternative : u.alternatives) {
      bool all = true;
      for (const PointPlane& c : alternative) all = all && allows(space, c, field[u.moving], field[u.fixed]);
      satisfied = satisfied || all;
    }
    if (!satisfied) return false;
  }
  return true;
}

}  // namespace interlock
