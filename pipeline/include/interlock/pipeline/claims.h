// Checking other solvers' claims (interlock-claims/1, io/claims_reader.h)
// exactly: a verdict per claim, with the contacts it violates or the
// counterexample the engine found.
//
// A claim's bodies are the input's groups plus the claim's "group" lists,
// and its ground the claim's "fixed" parts (else the input's). Separations
// and motion fields are judged against the exact contact set: under rigid
// motion, a segment union contact (contact_analysis.h) holds when at every
// point of the segment one of its separating planes is respected, which is
// decided exactly from its velocities at the two ends (the velocity along a
// segment is affine). Interlocked and locked claims are decided on the outer
// bound of the segment contacts (more motions allowed: interlocked or
// locked there is exact) and, if that moves only with a motion the exact
// check rejects, on the inner bound (fewer allowed: a motion there is
// exact); when the bounds still disagree the verdict is undecided. A
// certificate is checked against the contacts decided on: the outer bound.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "interlock/blocking/partition.h"
#include "interlock/blocking/verify.h"
#include "interlock/io/claims_reader.h"
#include "interlock/io/input_files.h"
#include "interlock/model/assembly.h"
#include "interlock/model/contact_analysis.h"

namespace interlock {

enum class Verdict { valid, invalid, undecided };

const char* to_string(Verdict verdict);  // "valid", "invalid", "undecided"

// Why a claim is not valid.
enum class ClaimProblem {
  none,
  violates_contacts,     // the separation or motion field violates contacts
  no_motion,             // a zero twist, or every part with the same twist
  moves_fixed_part,      // a fixed part is in the subset or has a nonzero twist
  splits_body,           // parts of one body (a group, the ground) move differently
  separates,             // claimed interlocked: the counterexample separation moves
  moves,                 // claimed locked: the counterexample motion field moves
  certificate_claim,     // the certificate proves another claim or motion
  certificate_contacts,  // the certificate is about other contacts
  certificate_bodies,    // the certificate glues parts the claim does not (or has another ground)
  certificate_invalid,   // the checker rejects the certificate
  bounds_disagree,       // undecided: outer and inner bound of segment contacts answer differently
  one_bound,             // undecided: a contacts file holds only one bound of its segment contacts
};

struct ClaimVerdict {
  Verdict verdict = Verdict::valid;
  ClaimProblem problem = ClaimProblem::none;
  std::vector<std::size_t> violated;         // violates_contacts: regular contacts, increasing
  std::vector<std::size_t> violated_unions;  // violates_contacts: union contacts of the set judged on
  std::optional<Separation> separation;      // separates: the counterexample (exact, checked)
  std::vector<Vector> motion_field;          // moves: one twist per part (exact, checked)
  std::string certificate_path;              // certificate_invalid: the checker's failing node
  std::string certificate_reason;            // certificate_invalid: the checker's reason
};

// What the claims are about.
struct ClaimsInput {
  // The contacts: exact, or with the outer bound for segment union contacts.
  ContactAnalysis contacts;
  // The inner bound's contacts; called at most once, and only for rigid
  // claims when `contacts` has segment union contacts. Empty: `contacts` has none.
  std::function<ContactAnalysis()> inner;
  std::vector<std::vector<std::size_t>> groups;  // the input's own bodies
  std::vector<std::size_t> fixed;                // the input's own ground
  // A contacts file's "bound": its segment contacts are that bound's, so
  // under rotation only what the bound decides exactly is decided.
  std::optional<ContactBound> file_bound;
};

// A contacts file's contacts (exact, or the bound its "bound" names), groups and ground.
ClaimsInput claims_input(const ContactSet& contacts, const ContactsFileSettings& settings);
// An assembly's contacts as solve finds them (the outer bound, the inner on
// demand), groups and ground; contact problems raise InputError.
ClaimsInput claims_input(const Assembly& assembly);

// One verdict per claim, in order. A certificate that does not parse or a
// claim that leaves fewer than two bodies raises InputError.
std::vector<ClaimVerdict> evaluate_claims(const ClaimsInput& input, const ClaimsFile& claims);

// A claimed separation (`subset` moving with `twist`, the other parts
// staying, groups ignored) checked against the exact contacts as a
// separable claim is: verify_separation's answer on them, its union
// contacts those of the set judged on.
VerifyResult verify_claimed_separation(const ClaimsInput& input, MotionKind motion,
                                       const std::vector<std::size_t>& subset, const Vector& twist);

}  // namespace interlock
