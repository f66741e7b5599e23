// interlock as a library: read an assembly or a contacts file, find the
// contacts, decide whether some proper subset of the parts can move by an
// infinitesimal translation or rigid motion, and check claims, exactly.
//
//   #include <interlock/interlock.h>
//   const interlock::ContactSet contacts = interlock::read_contacts("peg_in_hole.json");
//   const interlock::Partition p = interlock::partition(contacts, interlock::Motion::translation);
//   if (p.result == interlock::Result::separable) ... p.subset moves with the exact twist p.twist
//
// Errors in input files throw interlock::InputError (file(), place(),
// problem()); nothing here prints. docs/library.md has a worked example.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interlock/blocking/certificate.h"
#include "interlock/blocking/partition.h"
#include "interlock/blocking/verify.h"
#include "interlock/contact/tolerance.h"
#include "interlock/io/input_error.h"
#include "interlock/kernel/motion.h"
#include "interlock/kernel/parse_number.h"
#include "interlock/kernel/rational.h"
#include "interlock/model/assembly.h"
#include "interlock/model/contact_analysis.h"
#include "interlock/model/contact_set.h"
#include "interlock/pipeline/solve.h"

namespace interlock {

// translation: the twist is a velocity (D = 2 or 3); rigid: velocity and
// angular velocity (D = 3 planar, 6 spatial).
using Motion = MotionKind;

struct ReadOptions {
  // Snap faces of (float) meshes within this distance to common planes
  // before the exact analysis (contact/tolerance.h).
  std::optional<ToleranceOptions> tolerance;
};

struct ContactOptions {
  // Under rigid motion, contacts along segments with several separating
  // planes have an outer bound (more motions allowed) and an inner one
  // (fewer); solve uses both. Translations are exact with either.
  ContactBound bound = ContactBound::outer;
  std::function<void(std::size_t, std::size_t)> progress;  // (pairs done, pairs) during mesh analysis
};

// The command's defaults: method auto (sides and mcc in turn, PartitionOptions
// itself defaults to mcc), threads as the machine allows.
inline PartitionOptions default_partition_options() {
  PartitionOptions options;
  options.method = PartitionMethod::automatic;
  return options;
}

struct SolveOptions {
  // The motion is solve's argument (partition.motion is ignored); the
  // assembly's own groups and ground are added to partition.groups and
  // partition.stationary (unless that is set).
  PartitionOptions partition = default_partition_options();
  std::function<void(std::size_t, std::size_t)> contact_progress;
};

struct Partition {
  Result result = Result::interlocked;
  std::vector<std::string> subset;                // separable: parts that move (the side without the ground, if any)
  std::vector<Rational> twist;                    // separable: exact, D components (a primitive integer vector)
  SolveBound bound = SolveBound::exact;           // which contacts decided (partition: always exact)
  PartitionMethod method = PartitionMethod::mcc;  // the engine's method that decided
  PartitionStats stats;
  std::vector<Separation> separations;  // every separation found (one unless options.all); part indices
  // solve only: the contacts that decided (indices below refer to them).
  ContactSet contacts;
  // Undecided (solve, rigid motion): what the outer bound's separation tried,
  // the inner bound's contacts and those of them it violates (indices into
  // inner.contacts and inner.union_contacts), and the segment contacts
  // between different bodies (indices into contacts.union_contacts).
  std::vector<std::string> tried_subset;
  std::vector<Rational> tried_twist;
  ContactSet inner;
  std::vector<std::size_t> violated_contacts;
  std::vector<std::size_t> violated_unions;
  std::vector<std::size_t> segment_contacts;
  double contact_seconds = 0;
  double partition_seconds = 0;
  // With options.certificate (the engine's option for certificates):
  // the proof of the answer (certificate.h; pipeline/certificate_json.h
  // writes it about `contacts`, solve's, or partition's argument); none
  // when undecided.
  std::optional<Certificate> certificate;
};

// valid (no violated contact and a nonzero twist), violated (indices into
// contacts, increasing), violated_unions, zero_twist, contacts_checked.
using Verification = VerifyResult;

// An interlock-contacts/1 file.
ContactSet read_contacts(const std::filesystem::path& path);
// A mesh directory or file, manifest, COMPAS assembly, planar polygons or
// voxel puzzle: all that solve reads.
Assembly read_assembly(const std::filesystem::path& path, const ReadOptions& options = {});
// The exact contacts, with their explanation (ContactSet::explanation).
ContactSet find_contacts(const Assembly& assembly, const ContactOptions& options = {});
// `motion` decides (options.motion is ignored). Throws
// std::invalid_argument for fewer than two bodies (and for what
// partition.h lists).
Partition partition(const ContactSet& contacts, Motion motion,
                    const PartitionOptions& options = default_partition_options());
// find_contacts, then partition; under rigid motion with both bounds.
Partition solve(const Assembly& assembly, Motion motion, const SolveOptions& options = {});
// The multi-handed test (--hands any): can parts move, each with its own
// twist, the ground staying? Locked or mobile (result.certificate holds the
// proof or the motion field), from an assembly under rigid motion also
// undecided (pipeline/solve.h). std::invalid_argument as partition.
MultiHandSolve partition_any_hands(const ContactSet& contacts, Motion motion,
                                   const PartitionOptions& options = default_partition_options());
MultiHandSolve solve_any_hands(const Assembly& assembly, Motion motion, const SolveOptions& options = {});
// Does `subset` (part names), moved with `twist` while the rest stays,
// violate no contact to first order? std::invalid_argument for an unknown
// part or a twist without D components.
Verification verify(const ContactSet& contacts, Motion motion, const std::vector<std::string>& subset,
                    const std::vector<Rational>& twist);
// "1/3", "-2", "0": exact.
inline std::string to_string(const Rational& value) { return value.to_string(); }
// "1/3", "2e-5", "0.1" (exactly 1/10), ...; NumberSyntaxError
// (std::invalid_argument) for anything else.
inline Rational parse_rational(std::string_view text) { return parse_number(text); }
// An interlock-contacts/1 file that read_contacts reads back exactly.
void write_contacts(const ContactSet& contacts, const std::filesystem::path& path);

}  // namespace interlock
