// From an assembly to the answer: contact analysis, then partitioning.
//
// Under rigid motion, union contacts along a degenerate segment (e.g. parts
// sharing only an edge) have no exact polyhedral form; the engine is run on
// the outer bound (the union at each endpoint: more motions allowed) and, if
// that separates only with a turn, on the inner bound (one separating plane
// for the whole segment: fewer allowed). Outer interlocked means
// interlocked; an outer separation by translation is exact (with no turn the
// bounds agree); inner separable means separable; otherwise the answer is
// undecided, with the responsible contacts named: those whose inner bound
// the outer bound's separation violates. Translations need no bounds: the
// velocity is the same at every point of a segment.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "interlock/apps/input_files.h"
#include "interlock/blocking/partition.h"
#include "interlock/contact/contact_analysis.h"

namespace interlock {

enum class Answer { separable, interlocked, undecided };

const char* to_string(Answer answer);

struct SolveResult {
  Answer answer = Answer::interlocked;
  ContactAnalysis contacts;   // the contacts the deciding run used
  PartitionResult partition;  // the deciding run (the outer bound's when undecided)
  std::string bound;          // "exact", "inner" or "outer": which contacts decided
  // Undecided: the responsible contacts, i.e. those of the inner bound that
  // the outer bound's separation (partition.separations.front()) violates,
  // checked exactly; each is one line naming the parts and the geometry.
  std::vector<std::string> reasons;
  std::vector<std::string> segment_contacts;  // undecided: every segment contact between different bodies
  double contact_seconds = 0;        // time in contact analysis (all runs)
  double partition_seconds = 0;      // time in the engine (all runs)
};

// `analyse(bound)` computes the contacts with the given bound for segment
// union contacts (called once with outer, and once with inner if needed).
SolveResult solve(const std::function<ContactAnalysis(ContactBound)>& analyse, const PartitionOptions& options);

std::string solve_text(const SolveResult& result, MotionKind motion);
std::string solve_json(const SolveResult& result, MotionKind motion);
// The contacts file (interlock-contacts/1) with an informational "analysis"
// member: counts, per-pair summaries, notes and the union contacts' origins.
// `settings` as in contacts_json (report.h).
std::string analysis_json(const ContactAnalysis& contacts, const std::string& description,
                          const ContactsFileSettings& settings = {});
// The same information for people.
std::string analysis_text(const ContactAnalysis& contacts);

}  // namespace interlock
