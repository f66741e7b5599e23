// Certificates: proofs of the engine's two-handed answers that a short
// program checks without any LP (interlock-certificate/1, docs/formats.md).
//
// An interlocked answer is proved by a tree over the sides of the bodies
// (the parts glued by the user's groups and the ground; bodies the engine
// glues because they lock each other are split like any other and proved
// by the tree): every assignment with the ground body staying reaches a
// leaf whose cut contacts allow only the zero twist, shown by strictly
// positive weights combining their rows to 0 and D independent rows among
// them. Union contacts between the two sides are branched on, one option
// per alternative, where the regular rows do not lock alone.
#pragma once

#include <cstddef>
#include <vector>

#include "interlock/blocking/partition.h"
#include "interlock/kernel/motion.h"
#include "interlock/model/contact_set.h"

namespace interlock {

// Two-handed (a subset moves, the rest stays): interlocked or separable.
// Multi-handed (hands "any": each body its own twist, multi_hand.h): locked
// or mobile.
enum class CertificateClaim { interlocked, separable, locked, mobile };

const char* to_string(CertificateClaim claim);

// A constraint row: regular contact `contact`, or (from_union) constraint
// `constraint` of the alternative chosen for union contact `contact` on the
// path. Its row is the contact's, negated when the contact's moving part
// stays.
struct CertificateRow {
  bool from_union = false;
  std::size_t contact = 0;
  std::size_t constraint = 0;
};

// weights[i] > 0, sum weights[i] row[i] = 0, and rows[basis[0..D)] are
// linearly independent.
struct ZeroCombination {
  std::vector<CertificateRow> rows;
  Vector weights;
  std::vector<std::size_t> basis;
};

struct CertificateNode {
  enum class Kind { split, choose, zero, no_mover };
  Kind kind = Kind::no_mover;
  std::size_t index = 0;                  // split: the body; choose: the union contact
  std::vector<CertificateNode> children;  // split: moves, stays; choose: one per alternative
  ZeroCombination zero;                   // kind zero
};

struct Certificate {
  CertificateClaim claim = CertificateClaim::interlocked;
  MotionKind motion = MotionKind::translation;
  std::vector<std::vector<std::size_t>> bodies;  // parts, each exactly once
  std::vector<std::size_t> fixed;                // parts of the ground body
  bool any_hands = false;                        // claims locked and mobile
  Separation separation;                         // claim separable
  std::vector<Vector> motion_field;              // claim mobile: the twist of every part
  CertificateNode tree;                          // claims interlocked and locked
  std::size_t lps = 0;                           // exact LPs the interlocked proof took
};

// The certificate of `result`, the answer of partition(assembly, options).
// Separable: its first separation. Interlocked: the tree of the sides
// search, with an exact LP per leaf for the weights: the decision's own
// (result.sides_tree, with options.certificate) when it searched the
// bodies of options.groups (no bodies glued as locked) from the same root,
// else a certifying run over those bodies, rooted at the ground body (else
// the body with the most contacts, listed first). Throws std::logic_error
// if that run separates (an engine error).
Certificate make_certificate(const ContactSet& assembly, const PartitionOptions& options,
                             const PartitionResult& result);

}  // namespace interlock
