#include "interlock/pipeline/solve.h"

#include <algorithm>
#include <chrono>
#include <cstddef>

#include "interlock/blocking/pair_cones.h"
#include "interlock/blocking/verify.h"

namespace interlock {
namespace {

// Segment union contacts between different bodies (the ground is one):
// where the bounds differ.
std::vector<std::size_t> segment_contacts(const ContactAnalysis& contacts, const PartitionOptions& options) {
  std::vector<std::vector<std::size_t>> groups = options.groups;
  groups.push_back(options.stationary);
  const Bodies bodies = glue(contacts.assembly.parts.size(), groups);
  std::vector<std::size_t> out;
  for (std::size_t u = 0; u < contacts.union_notes.size(); ++u) {
    const UnionContact& c = contacts.assembly.union_contacts[u];
    if (contacts.union_notes[u].from_segment && bodies.body_of_part[c.moving] != bodies.body_of_part[c.fixed])
      out.push_back(u);
  }
  return out;
}

// A twist whose rotation part (the components after the first `ambient`) is zero.
bool is_translation(const Vector& twist, std::size_t ambient) {
  return std::all_of(twist.begin() + static_cast<std::ptrdiff_t>(ambient), twist.end(),
                     [](const Rational& x) { return x.is_zero(); });
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs the engine, adding its time to the result's.
PartitionResult timed_partition(const ContactSet& contacts, const PartitionSettings& settings, SolveResult& result) {
  const auto start = std::chrono::steady_clock::now();
  PartitionResult out = partition(contacts, settings);
  result.partition_seconds += seconds_since(start);
  return out;
}

ContactAnalysis timed_analysis(const std::function<ContactAnalysis(ContactBound)>& analyse, ContactBound bound,
                               SolveResult& result) {
  const auto start = std::chrono::steady_clock::now();
  ContactAnalysis out = analyse(bound);
  result.contact_seconds += seconds_since(start);
  return out;
}

void decide(SolveResult& result, SolveBound bound, ContactAnalysis&& contacts, PartitionResult&& partition) {
  result.result = partition.separable ? Result::separable : Result::interlocked;
  result.bound = bound;
  result.contacts = std::move(contacts);
  result.partition = std::move(partition);
}

// The contacts of the inner bound that the outer bound's separation breaks:
// the bound must be loosened exactly there for that separation to count, so
// these decide between the two answers. Checked exactly (verify_separation).
void find_responsible(SolveResult& result, MotionKind motion) {
  const Separation& tried = result.partition.separations.front();
  const MotionSpace space{result.inner.assembly.ambient, motion};
  VerifyResult check = verify_separation(result.inner.assembly, space, tried.subset, tried.twist);
  result.violated_contacts = std::move(check.violated);
  result.violated_unions = std::move(check.violated_unions);
}

}  // namespace

const char* to_string(Result result) {
  switch (result) {
    case Result::separable:
      return "separable";
    case Result::interlocked:
      return "interlocked";
    default:
      return "undecided";
  }
}

const char* to_string(SolveBound bound) {
  switch (bound) {
    case SolveBound::exact:
      return "exact";
    case SolveBound::outer:
      return "outer";
    default:
      return "inner";
  }
}

SolveResult solve(const std::function<ContactAnalysis(ContactBound)>& analyse, const PartitionOptions& options,
                  const PartitionTuning& tuning) {
  const PartitionSettings settings{options, tuning};
  SolveResult result;
  ContactAnalysis outer = timed_analysis(analyse, ContactBound::outer, result);
  std::vector<std::size_t> segments = segment_contacts(outer, options);
  if (options.motion == MotionKind::translation || segments.empty()) {
    PartitionResult exact = timed_partition(outer.assembly, settings, result);
    decide(result, SolveBound::exact, std::move(outer), std::move(exact));
    return result;
  }
  // The outer bound first: interlocked there is interlocked, and separations
  // that are all translations are exact (at zero rotation both bounds are the
  // exact union), so the inner analysis is needed only for turning ones.
  PartitionResult outer_result = timed_partition(outer.assembly, settings, result);
  const std::size_t ambient = static_cast<std::size_t>(outer.assembly.ambient);
  if (!outer_result.separable ||
      std::all_of(outer_result.separations.begin(), outer_result.separations.end(),
                  [ambient](const Separation& s) { return is_translation(s.twist, ambient); })) {
    decide(result, SolveBound::outer, std::move(outer), std::move(outer_result));
    return result;
  }
  ContactAnalysis inner = timed_analysis(analyse, ContactBound::inner, result);
  PartitionResult inner_result = timed_partition(inner.assembly, settings, result);
  if (inner_result.separable) {
    decide(result, SolveBound::inner, std::move(inner), std::move(inner_result));
    return result;
  }
  decide(result, SolveBound::outer, std::move(outer), std::move(outer_result));
  result.result = Result::undecided;
  result.inner = std::move(inner);
  result.segment_contacts = std::move(segments);
  find_responsible(result, options.motion);
  return result;
}

const char* to_string(MultiHandAnswer answer) {
  switch (answer) {
    case MultiHandAnswer::locked:
      return "locked";
    case MultiHandAnswer::mobile:
      return "mobile";
    default:
      return "undecided";
  }
}

MultiHandSolve solve_multi_hand(const ContactSet& contacts, const PartitionOptions& options) {
  MultiHandSolve out;
  const auto start = std::chrono::steady_clock::now();
  out.result = multi_hand(contacts, options);
  out.seconds = seconds_since(start);
  out.answer =
      out.result.certificate.claim == CertificateClaim::locked ? MultiHandAnswer::locked : MultiHandAnswer::mobile;
  out.contacts = contacts;
  return out;
}

MultiHandSolve solve_multi_hand(const std::function<ContactAnalysis(ContactBound)>& analyse,
                                const PartitionOptions& options) {
  const ContactAnalysis outer = analyse(ContactBound::outer);
  MultiHandSolve run = solve_multi_hand(outer.assembly, options);
  if (options.motion == MotionKind::translation || segment_contacts(outer, options).empty()) return run;
  run.bound = SolveBound::outer;
  if (run.answer == MultiHandAnswer::locked) return run;
  MultiHandSolve inner = solve_multi_hand(analyse(ContactBound::inner).assembly, options);
  inner.bound = SolveBound::inner;
  inner.seconds += run.seconds;
  if (inner.answer == MultiHandAnswer::locked) inner.answer = MultiHandAnswer::undecided;
  return inner;
}

}  // namespace interlock
