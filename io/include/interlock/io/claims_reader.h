// The reader of interlock-claims/1 documents (docs/formats.md): what other
// solvers state about an assembly, to be checked by pipeline/claims.h.
// Parts are named as in the assembly they are about; numbers are read
// exactly as written ("0.1" and the literal 0.1 are both 1/10). Every
// problem (malformed file, unknown part, wrong number of components, an
// embedded certificate or contacts document that does not parse) raises
// InputError "FILE: POINTER: PROBLEM".
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "interlock/io/input_error.h"
#include "interlock/kernel/motion.h"
#include "interlock/model/contact_set.h"

namespace interlock {

enum class ClaimKind { separable, interlocked, mobile, locked };

const char* to_string(ClaimKind kind);  // "separable", "interlocked", "mobile", "locked"

// An interlock-certificate/1 document attached to a claim: its text for the
// checker (check/certificate_check.h) and the members that say what it is
// about, which the claim must match.
struct ClaimCertificate {
  std::string text;
  std::string source;  // the file, or "CLAIMS#/claims/I/certificate" when embedded
  ClaimKind claim = ClaimKind::interlocked;
  MotionKind motion = MotionKind::translation;
  bool any_hands = false;
  ContactSet contacts;                           // the embedded interlock-contacts/1 document
  std::vector<std::vector<std::size_t>> bodies;  // part indices into contacts.parts
  std::vector<std::size_t> fixed;                // sorted
};

struct Claim {
  ClaimKind kind = ClaimKind::separable;
  MotionKind motion = MotionKind::translation;
  std::string place;  // its JSON pointer, /claims/I
  // "fixed": part indices (sorted), replacing the input's ground when given.
  std::optional<std::vector<std::size_t>> fixed;
  std::vector<std::vector<std::size_t>> groups;  // "group": added to the input's groups
  std::vector<std::size_t> subset;               // separable: sorted, neither empty nor every part
  Vector twist;                                  // separable
  std::vector<Vector> motion_field;              // mobile: one twist per part (zero when not listed)
  std::optional<ClaimCertificate> certificate;   // interlocked and locked only
};

struct ClaimsFile {
  std::string source;
  std::vector<Claim> claims;
};

// `parts` and `ambient` (2 or 3) are those of the assembly the claims are
// about. A certificate given by path is read relative to the directory of
// `source` (parse_claims) or `path`.
ClaimsFile parse_claims(const std::string& text, const std::string& source, const std::vector<std::string>& parts,
                        int ambient);
ClaimsFile read_claims_file(const std::string& path, const std::vector<std::string>& parts, int ambient);

}  // namespace interlock
