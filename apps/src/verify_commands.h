// `interlock verify` on a contacts file or an assembly, and its --claims
// mode (internal to the interlock executable).
#pragma once

#include <optional>
#include <string>

#include "interlock/contact/tolerance.h"

#include "interlock/pipeline/claims.h"

namespace interlock {

// The contacts verify judges: a contacts file's, or an assembly's as solve
// finds them (pipeline/claims.h), after snapping with `tolerance` if given
// (an input error for a contacts file).
ClaimsInput verify_input(const std::string& path, const std::optional<ToleranceOptions>& tolerance);

// A verdict per claim of the interlock-claims/1 file, one line each or the
// verdicts JSON; exit status 0 when every claim is valid, else 1.
int run_claims(const ClaimsInput& input, const std::string& claims_path, bool json);

}  // namespace interlock
