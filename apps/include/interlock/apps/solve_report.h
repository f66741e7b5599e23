// Human-readable and JSON renderings of contact analyses and of solve's
// answers (pipeline/solve.h).
#pragma once

#include <string>

#include "interlock/model/contact_analysis.h"
#include "interlock/pipeline/solve.h"

namespace interlock {

std::string solve_text(const SolveResult& result, MotionKind motion);
std::string solve_json(const SolveResult& result, MotionKind motion);
// The contacts file (interlock-contacts/1) with an informational "analysis"
// member: counts, per-pair summaries, notes and the union contacts' origins.
std::string analysis_json(const ContactAnalysis& contacts, const std::string& description);
// The same information for people.
std::string analysis_text(const ContactAnalysis& contacts);

}  // namespace interlock
