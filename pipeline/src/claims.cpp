#include "interlock/pipeline/claims.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <utility>

#include "field_check.h"
#include "interlock/blocking/multi_hand.h"
#include "interlock/blocking/pair_cones.h"
#include "interlock/check/certificate_check.h"
#include "interlock/io/input_error.h"
#include "interlock/pipeline/contacts.h"
#include "interlock/pipeline/solve.h"

namespace interlock {
namespace {

bool same_point_planes(const std::vector<PointPlane>& a, const std::vector<PointPlane>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const PointPlane& x, const PointPlane& y) {
    return x.point == y.point && x.normal == y.normal;
  });
}

// The same parts and the same contacts in the same order, exactly.
bool same_contacts(const ContactSet& a, const ContactSet& b) {
  const auto same_contact = [](const Contact& x, const Contact& y) {
    return x.moving == y.moving && x.fixed == y.fixed && x.point == y.point && x.normal == y.normal;
  };
  const auto same_union = [](const UnionContact& x, const UnionContact& y) {
    return x.moving == y.moving && x.fixed == y.fixed &&
           std::equal(x.alternatives.begin(), x.alternatives.end(), y.alternatives.begin(), y.alternatives.end(),
                      same_point_planes);
  };
  return a.ambient == b.ambient && a.parts == b.parts &&
         std::equal(a.contacts.begin(), a.contacts.end(), b.contacts.begin(), b.contacts.end(), same_contact) &&
         std::equal(a.union_contacts.begin(), a.union_contacts.end(), b.union_contacts.begin(), b.union_contacts.end(),
                    same_union);
}

ClaimVerdict verdict_of(Verdict verdict, ClaimProblem problem) {
  ClaimVerdict out;
  out.verdict = verdict;
  out.problem = problem;
  return out;
}

ClaimVerdict invalid(ClaimProblem problem) { return verdict_of(Verdict::invalid, problem); }
ClaimVerdict undecided(ClaimProblem problem) { return verdict_of(Verdict::undecided, problem); }

// A claim's bodies and ground, and the engine's options for it.
struct ClaimSetting {
  std::vector<std::size_t> ground;
  Bodies bodies;
  PartitionOptions options;
};

ClaimSetting setting_of(const ClaimsInput& input, const Claim& claim) {
  ClaimSetting out;
  out.ground = claim.fixed ? *claim.fixed : input.fixed;
  out.options.motion = claim.motion;
  out.options.method = PartitionMethod::automatic;
  out.options.groups = input.groups;
  out.options.groups.insert(out.options.groups.end(), claim.groups.begin(), claim.groups.end());
  if (!out.ground.empty()) out.options.groups.push_back(out.ground);
  out.options.stationary = out.ground;
  out.bodies = glue(input.contacts.assembly.parts.size(), out.options.groups);
  return out;
}

// Whether parts of one body have different twists.
bool splits_a_body(const Bodies& bodies, const std::vector<Vector>& field) {
  return std::any_of(bodies.members.begin(), bodies.members.end(), [&](const std::vector<std::size_t>& body) {
    return std::any_of(body.begin(), body.end(), [&](std::size_t p) { return field[p] != field[body.front()]; });
  });
}

bool all_alike(const std::vector<Vector>& field) {
  return std::all_of(field.begin(), field.end(), [&](const Vector& x) { return x == field.front(); });
}

class Evaluation {
 public:
  Evaluation(const ClaimsInput& input, const std::string& source) : input_(input), source_(source) {}

  VerifyResult verify(MotionKind motion, const std::vector<std::size_t>& subset, const Vector& twist) {
    if (!bounds_matter(motion)) return verify_separation(input_.contacts.assembly, space(motion), subset, twist);
    VerifyResult out = verify_separation(inner().assembly, space(motion), subset, twist);
    out.violated_unions = field_violations(inner(), space(motion), field_of(Separation{subset, twist}), true).unions;
    out.valid = !out.zero_twist && out.violated.empty() && out.violated_unions.empty();
    return out;
  }

  ClaimVerdict judge(const Claim& claim) {
    ClaimVerdict verdict = judge_exactly(claim);
    if (claim.motion == MotionKind::rigid && input_.file_bound)
      return within_file_bound(claim, std::move(verdict), *input_.file_bound);
    return verdict;
  }

 private:
  ClaimVerdict judge_exactly(const Claim& claim) {
    const ClaimSetting setting = setting_of(input_, claim);
    try {
      switch (claim.kind) {
        case ClaimKind::separable:
          return judge_separable(claim, setting);
        case ClaimKind::mobile:
          return judge_field(claim.motion, setting, claim.motion_field);
        default:
          if (claim.certificate) return judge_certificate(claim, setting);
          return claim.kind == ClaimKind::interlocked ? decide_interlocked(setting) : decide_locked(setting);
      }
    } catch (const std::invalid_argument& e) {  // fewer than two bodies
      throw InputError(source_, claim.place, e.what());
    }
  }

  // The motion a verdict is about: the claim's, or the counterexample's.
  static std::vector<Vector> motion_of(const Claim& claim, const ClaimVerdict& v) {
    if (v.separation) return {v.separation->twist};
    if (!v.motion_field.empty()) return v.motion_field;
    if (claim.kind == ClaimKind::separable) return {claim.twist};
    return claim.kind == ClaimKind::mobile ? claim.motion_field : std::vector<Vector>{};
  }

  bool translates_only(const std::vector<Vector>& field) const {
    const auto ambient = static_cast<std::ptrdiff_t>(input_.contacts.assembly.ambient);
    return !field.empty() && std::all_of(field.begin(), field.end(), [&](const Vector& x) {
      return std::all_of(x.begin() + ambient, x.end(), [](const Rational& c) { return c.is_zero(); });
    });
  }

  // A contacts file holding one bound of its segment contacts decides under
  // rotation what that bound decides exactly: the outer bound (it allows
  // more) interlocked, locked and violated; the inner bound moves and
  // violated point contacts. Without a turn the bounds agree.
  static bool bound_decides(const Claim& claim, const ClaimVerdict& v, bool outer) {
    switch (v.problem) {
      case ClaimProblem::none:
        return outer == (claim.kind == ClaimKind::interlocked || claim.kind == ClaimKind::locked);
      case ClaimProblem::violates_contacts:
        return outer || !v.violated.empty();
      case ClaimProblem::separates:
      case ClaimProblem::moves:
        return !outer;
      default:
        return true;
    }
  }

  ClaimVerdict within_file_bound(const Claim& claim, ClaimVerdict v, ContactBound bound) const {
    if (translates_only(motion_of(claim, v)) || bound_decides(claim, v, bound == ContactBound::outer)) return v;
    return undecided(ClaimProblem::one_bound);
  }

  bool has_segments() const {
    const std::vector<UnionContactNote>& notes = input_.contacts.union_notes;
    return std::any_of(notes.begin(), notes.end(), [](const UnionContactNote& n) { return n.from_segment; });
  }

  // Whether the exact contact set differs from `contacts` for this motion.
  bool bounds_matter(MotionKind motion) const { return motion == MotionKind::rigid && input_.inner && has_segments(); }

  const ContactAnalysis& inner() {
    if (!inner_) inner_ = input_.inner();
    return *inner_;
  }

  MotionSpace space(MotionKind motion) const { return {input_.contacts.assembly.ambient, motion}; }

  // The field's violated contacts in the exact contact set.
  FieldViolations exact_violations(MotionKind motion, const std::vector<Vector>& field) {
    if (!bounds_matter(motion)) return field_violations(input_.contacts, space(motion), field, false);
    return field_violations(inner(), space(motion), field, true);
  }

  ClaimVerdict judge_separable(const Claim& claim, const ClaimSetting& setting) {
    if (is_zero(claim.twist)) return invalid(ClaimProblem::no_motion);
    return judge_field(claim.motion, setting, field_of(Separation{claim.subset, claim.twist}));
  }

  ClaimVerdict judge_field(MotionKind motion, const ClaimSetting& setting, const std::vector<Vector>& field) {
    if (std::any_of(setting.ground.begin(), setting.ground.end(), [&](std::size_t p) { return !is_zero(field[p]); }))
      return invalid(ClaimProblem::moves_fixed_part);
    if (splits_a_body(setting.bodies, field)) return invalid(ClaimProblem::splits_body);
    if (all_alike(field)) return invalid(ClaimProblem::no_motion);
    FieldViolations violations = exact_violations(motion, field);
    if (violations.none()) return {};
    ClaimVerdict out = invalid(ClaimProblem::violates_contacts);
    out.violated = std::move(violations.contacts);
    out.violated_unions = std::move(violations.unions);
    return out;
  }

  std::vector<Vector> field_of(const Separation& s) const {
    std::vector<Vector> field(input_.contacts.assembly.parts.size(), Vector(s.twist.size(), Rational(0)));
    for (const std::size_t p : s.subset) field[p] = s.twist;
    return field;
  }

  ClaimVerdict counterexample(Separation separation) const {
    ClaimVerdict out = invalid(ClaimProblem::separates);
    out.separation = std::move(separation);
    return out;
  }

  ClaimVerdict counterexample(std::vector<Vector> field) const {
    ClaimVerdict out = invalid(ClaimProblem::moves);
    out.motion_field = std::move(field);
    return out;
  }

  // solve() on the input's bounds; an undecided answer's separation is
  // then checked exactly.
  ClaimVerdict decide_interlocked(const ClaimSetting& setting) {
    const auto analyse = [this, &setting](ContactBound bound) {
      return bound == ContactBound::inner && bounds_matter(setting.options.motion) ? inner() : input_.contacts;
    };
    SolveResult solved = solve(analyse, setting.options);
    if (solved.result == Result::interlocked) return {};
    const Separation& found = solved.partition.separations.front();
    if (solved.result == Result::separable || exact_violations(setting.options.motion, field_of(found)).none())
      return counterexample(found);
    return undecided(ClaimProblem::bounds_disagree);
  }

  ClaimVerdict decide_locked(const ClaimSetting& setting) {
    const MotionKind motion = setting.options.motion;
    MultiHandResult outer = multi_hand(input_.contacts.assembly, setting.options);
    if (outer.certificate.claim == CertificateClaim::locked) return {};
    if (!bounds_matter(motion) || exact_violations(motion, outer.certificate.motion_field).none())
      return counterexample(std::move(outer.certificate.motion_field));
    MultiHandResult in = multi_hand(inner().assembly, setting.options);
    if (in.certificate.claim == CertificateClaim::mobile) return counterexample(std::move(in.certificate.motion_field));
    return undecided(ClaimProblem::bounds_disagree);
  }

  // Every body of the certificate lies in one of the claim's; with a ground,
  // the certificate's ground body lies in the claim's.
  static bool bodies_fit(const ClaimCertificate& c, const ClaimSetting& setting) {
    const std::vector<std::size_t>& of = setting.bodies.body_of_part;
    for (const std::vector<std::size_t>& body : c.bodies)
      if (!body.empty() &&
          std::any_of(body.begin(), body.end(), [&](std::size_t p) { return of[p] != of[body.front()]; }))
        return false;
    if (setting.ground.empty() || !c.any_hands) return true;
    const auto ground_body = std::find_if(c.bodies.begin(), c.bodies.end(), [&](const std::vector<std::size_t>& b) {
      return c.fixed.empty() ? &b == &c.bodies.front() : std::find(b.begin(), b.end(), c.fixed.front()) != b.end();
    });
    return ground_body != c.bodies.end() && !ground_body->empty() &&
           of[ground_body->front()] == of[setting.ground.front()];
  }

  ClaimVerdict judge_certificate(const Claim& claim, const ClaimSetting& setting) const {
    const ClaimCertificate& c = *claim.certificate;
    if (c.claim != claim.kind || c.motion != claim.motion || c.any_hands != (claim.kind == ClaimKind::locked))
      return invalid(ClaimProblem::certificate_claim);
    if (!same_contacts(c.contacts, input_.contacts.assembly)) return invalid(ClaimProblem::certificate_contacts);
    if (!bodies_fit(c, setting)) return invalid(ClaimProblem::certificate_bodies);
    const CertificateVerdict checked = check_certificate(c.text, c.source);
    if (checked.valid) return {};
    ClaimVerdict out = invalid(ClaimProblem::certificate_invalid);
    out.certificate_path = checked.path;
    out.certificate_reason = checked.reason;
    return out;
  }

  const ClaimsInput& input_;
  std::string source_;
  std::optional<ContactAnalysis> inner_;
};

}  // namespace

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::valid:
      return "valid";
    case Verdict::invalid:
      return "invalid";
    default:
      return "undecided";
  }
}

ClaimsInput claims_input(const ContactSet& contacts, const ContactsFileSettings& settings) {
  ClaimsInput out;
  out.contacts.assembly = contacts;
  out.groups = settings.groups;
  out.fixed = settings.fixed;
  out.file_bound = settings.bound;
  return out;
}

ClaimsInput claims_input(const Assembly& assembly) {
  ClaimsInput out;
  out.contacts = analyse_contacts(assembly, ContactBound::outer);
  const std::vector<std::string>& parts = out.contacts.assembly.parts;
  for (const std::vector<std::string>& group : assembly.groups)
    out.groups.push_back(part_indices(parts, group, assembly.source, "groups"));
  out.fixed = part_indices(parts, assembly.fixed, assembly.source, "fixed");
  const auto kept = std::make_shared<const Assembly>(assembly);
  out.inner = [kept] { return analyse_contacts(*kept, ContactBound::inner); };
  return out;
}

VerifyResult verify_claimed_separation(const ClaimsInput& input, MotionKind motion,
                                       const std::vector<std::size_t>& subset, const Vector& twist) {
  return Evaluation(input, "").verify(motion, subset, twist);
}

std::vector<ClaimVerdict> evaluate_claims(const ClaimsInput& input, const ClaimsFile& claims) {
  Evaluation evaluation(input, claims.source);
  std::vector<ClaimVerdict> out;
  for (const Claim& claim : claims.claims) out.push_back(evaluation.judge(claim));
  return out;
}

}  // namespace interlock
