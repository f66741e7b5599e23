#include "interlock/apps/solve.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <sstream>

#include "interlock/apps/report.h"
#include "interlock/blocking/pair_cones.h"
#include "interlock/blocking/verify.h"

namespace interlock {
namespace {

// Segment union contacts between different bodies: where the bounds differ.
std::vector<std::string> segment_contacts(const ContactAnalysis& contacts, const PartitionOptions& options) {
  const Bodies bodies = glue(contacts.assembly.parts.size(), options.groups);
  std::vector<std::string> out;
  for (std::size_t u = 0; u < contacts.union_notes.size(); ++u) {
    const UnionContact& c = contacts.assembly.union_contacts[u];
    if (contacts.union_notes[u].from_segment && bodies.body_of_part[c.moving] != bodies.body_of_part[c.fixed])
      out.push_back(contacts.union_notes[u].description);
  }
  return out;
}

// A twist whose rotation part (the components after the first `ambient`) is zero.
bool is_translation(const Vector& twist, std::size_t ambient) {
  return std::all_of(twist.begin() + static_cast<std::ptrdiff_t>(ambient), twist.end(),
                     [](const Rational& x) { return x.is_zero(); });
}

std::string row_description(const ContactSet& a, std::size_t row) {
  const Contact& c = a.contacts[row];
  return "\"" + a.parts[c.moving] + "\" / \"" + a.parts[c.fixed] + "\": point contact " + join_exact(c.point) +
         ", normal " + join_exact(c.normal);
}

// The contacts of the inner bound that the outer bound's separation breaks:
// the bound must be loosened exactly there for that separation to count, so
// these decide between the two answers. Checked exactly (verify_separation).
std::vector<std::string> responsible_contacts(const ContactAnalysis& inner, MotionKind motion,
                                              const Separation& tried) {
  const MotionSpace space{inner.assembly.ambient, motion};
  const VerifyResult check = verify_separation(inner.assembly, space, tried.subset, tried.twist);
  std::vector<std::string> out;
  for (std::size_t u : check.violated_unions)
    out.push_back(u < inner.union_notes.size() ? inner.union_notes[u].description
                                               : "union contact " + std::to_string(u) + " of the inner bound");
  for (std::size_t row : check.violated) out.push_back(row_description(inner.assembly, row));
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json kinds_json(const ContactKinds& k) {
  return {{"regions", k.regions},
          {"face_face_polygons", k.face_face_polygons},
          {"face_face_vertices", k.face_face_vertices},
          {"edge_face", k.edge_face},
          {"vertex_face", k.vertex_face},
          {"crossing_edge_edge", k.crossing_edge_edge},
          {"collinear_edge_edge", k.collinear_edge_edge},
          {"vertex_edge", k.vertex_edge},
          {"vertex_vertex", k.vertex_vertex},
          {"other", k.other}};
}

nlohmann::json pair_json(const ContactAnalysis& contacts, const PairSummary& s) {
  nlohmann::json out = {{"moving", contacts.assembly.parts[s.moving]},
                        {"fixed", contacts.assembly.parts[s.fixed]},
                        {"contacts", s.contacts},
                        {"union_contacts", s.union_contacts},
                        {"planes", s.planes},
                        {"regular_points", s.regular_points},
                        {"regular_segments", s.regular_segments},
                        {"degenerate_points", s.degenerate_points},
                        {"degenerate_segments", s.degenerate_segments}};
  if (s.kinds_recorded) out["kinds"] = kinds_json(s.kinds);
  return out;
}

// "1 region: 1 face-face polygon (4 vertices)": the nonzero kinds only.
std::string kinds_text(const ContactKinds& k) {
  std::string out = std::to_string(k.regions) + (k.regions == 1 ? " region:" : " regions:");
  const auto add = [&](std::size_t count, const char* name) {
    if (count) out += std::string(out.back() == ':' ? " " : ", ") + std::to_string(count) + " " + name;
  };
  add(k.face_face_polygons, k.face_face_polygons == 1 ? "face-face polygon" : "face-face polygons");
  if (k.face_face_polygons) out += " (" + std::to_string(k.face_face_vertices) + " vertices)";
  add(k.edge_face, "edge-face");
  add(k.vertex_face, "vertex-face");
  add(k.crossing_edge_edge, "crossing edge-edge");
  add(k.collinear_edge_edge, "collinear edge-edge");
  add(k.vertex_edge, "vertex-edge");
  add(k.vertex_vertex, "vertex-vertex");
  add(k.other, "other");
  return out;
}

std::string pair_line(const ContactSet& a, const PairSummary& s) {
  std::ostringstream out;
  out << "  " << a.parts[s.moving] << " / " << a.parts[s.fixed] << ": " << s.contacts << " point contacts on "
      << s.planes << " planes, " << s.union_contacts << " union contacts";
  if (s.regular_points + s.regular_segments + s.degenerate_points + s.degenerate_segments > 0)
    out << " (analysed: " << s.regular_points << " regular points, " << s.regular_segments << " regular segments, "
        << s.degenerate_points << " degenerate points, " << s.degenerate_segments << " degenerate segments)";
  if (s.kinds_recorded) out << "; " << kinds_text(s.kinds);
  out << "\n";
  return out.str();
}

nlohmann::json analysis_member(const ContactAnalysis& contacts) {
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [name, value] : contacts.counts) counts[name] = value;
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairSummary& s : contacts.pairs) pairs.push_back(pair_json(contacts, s));
  nlohmann::json unions = nlohmann::json::array();
  for (const UnionContactNote& note : contacts.union_notes)
    unions.push_back({{"from_segment", note.from_segment}, {"description", note.description}});
  nlohmann::json out = {{"counts", counts}, {"pairs", pairs}, {"union_contacts", unions}, {"notes", contacts.notes}};
  if (!contacts.tolerance.empty()) out["tolerance"] = contacts.tolerance;
  return out;
}

// Up to ten lines of `lines`, indented, and how many more there are.
void list_lines(std::ostringstream& out, const std::vector<std::string>& lines) {
  for (std::size_t i = 0; i < lines.size() && i < 10; ++i) out << "    " << lines[i] << "\n";
  if (lines.size() > 10) out << "    ... and " << lines.size() - 10 << " more (see --json)\n";
}

std::string undecided_text(const SolveResult& result, const MotionSpace& space) {
  const ContactSet& a = result.contacts.assembly;
  const Separation& tried = result.partition.separations.front();
  std::ostringstream out;
  out << "UNDECIDED under infinitesimal rigid motion: interlocked with the inner bound of the segment contacts, "
         "separable with the outer bound\n";
  out << "  outer bound's separation: {";
  for (std::size_t i = 0; i < tried.subset.size(); ++i) out << (i ? ", " : "") << a.parts[tried.subset[i]];
  out << "} moves with twist " << join_exact(tried.twist) << " (" << describe_twist(space, tried.twist) << ")\n";
  out << "  responsible: the " << result.reasons.size() << " inner-bound contacts it violates:\n";
  list_lines(out, result.reasons);
  out << "  segment contacts between different bodies (outer bound): " << result.segment_contacts.size() << "\n";
  list_lines(out, result.segment_contacts);
  return out.str();
}

}  // namespace

const char* to_string(Answer answer) {
  switch (answer) {
    case Answer::separable:
      return "separable";
    case Answer::interlocked:
      return "interlocked";
    default:
      return "undecided";
  }
}

SolveResult solve(const std::function<ContactAnalysis(ContactBound)>& analyse, const PartitionOptions& options) {
  SolveResult result;
  auto start = std::chrono::steady_clock::now();
  ContactAnalysis outer = analyse(ContactBound::outer);
  result.contact_seconds = seconds_since(start);
  const std::vector<std::string> segments = segment_contacts(outer, options);
  if (options.motion == MotionKind::translation || segments.empty()) {
    start = std::chrono::steady_clock::now();
    result.partition = partition(outer.assembly, options);
    result.partition_seconds = seconds_since(start);
    result.bound = "exact";
    result.answer = result.partition.separable ? Answer::separable : Answer::interlocked;
    result.contacts = std::move(outer);
    return result;
  }
  // The outer bound first: interlocked there is interlocked, and separations
  // that are all translations are exact (at zero rotation both bounds are the
  // exact union), so the inner analysis is needed only for turning ones.
  start = std::chrono::steady_clock::now();
  PartitionResult outer_result = partition(outer.assembly, options);
  result.partition_seconds = seconds_since(start);
  const std::size_t ambient = static_cast<std::size_t>(outer.assembly.ambient);
  if (!outer_result.separable || std::all_of(outer_result.separations.begin(), outer_result.separations.end(),
                                             [ambient](const Separation& s) { return is_translation(s.twist, ambient); })) {
    result.answer = outer_result.separable ? Answer::separable : Answer::interlocked;
    result.bound = "outer";
    result.partition = std::move(outer_result);
    result.contacts = std::move(outer);
    return result;
  }
  start = std::chrono::steady_clock::now();
  ContactAnalysis inner = analyse(ContactBound::inner);
  result.contact_seconds += seconds_since(start);
  start = std::chrono::steady_clock::now();
  PartitionResult inner_result = partition(inner.assembly, options);
  result.partition_seconds += seconds_since(start);
  if (inner_result.separable) {
    result.answer = Answer::separable;
    result.bound = "inner";
    result.partition = std::move(inner_result);
    result.contacts = std::move(inner);
    return result;
  }
  result.answer = Answer::undecided;
  result.bound = "outer";
  result.partition = std::move(outer_result);
  result.contacts = std::move(outer);
  result.reasons = responsible_contacts(inner, options.motion, result.partition.separations.front());
  // Never empty in theory (the inner run is complete); if it were, the
  // segment contacts are the only candidates left.
  if (result.reasons.empty()) result.reasons = segments;
  result.segment_contacts = segments;
  return result;
}

std::string analysis_text(const ContactAnalysis& contacts) {
  std::ostringstream out;
  const ContactSet& a = contacts.assembly;
  out << "contacts: " << a.parts.size() << " parts, pairs in contact: " << contacts.pairs.size() << ", "
      << a.contacts.size() << " point contacts, " << a.union_contacts.size() << " union contacts\n";
  for (const std::string& note : contacts.notes) out << "note: " << note << "\n";
  for (const std::string& line : contacts.tolerance) out << "snapped: " << line << "\n";
  for (const PairSummary& s : contacts.pairs) out << pair_line(a, s);
  return out.str();
}

std::string analysis_json(const ContactAnalysis& contacts, const std::string& description) {
  nlohmann::json out = nlohmann::json::parse(contacts_json(contacts.assembly, description));
  out["analysis"] = analysis_member(contacts);
  return out.dump(1) + "\n";
}

std::string solve_text(const SolveResult& result, MotionKind motion) {
  const MotionSpace space{result.contacts.assembly.ambient, motion};
  std::ostringstream out;
  const ContactSet& a = result.contacts.assembly;
  out << "contacts: " << a.parts.size() << " parts, pairs in contact: " << result.contacts.pairs.size() << ", "
      << a.contacts.size() << " point contacts, " << a.union_contacts.size() << " union contacts (" << result.bound
      << " bound)\n";
  for (const std::string& note : result.contacts.notes) out << "note: " << note << "\n";
  if (!result.contacts.tolerance.empty())
    out << "snapped: " << result.contacts.tolerance.front() << " (details: interlock contacts --summary)\n";
  // The pairs, as `contacts --summary` gives them; only the first few for
  // big assemblies.
  const std::vector<PairSummary>& pairs = result.contacts.pairs;
  for (std::size_t i = 0; i < pairs.size() && i < 10; ++i) out << pair_line(a, pairs[i]);
  if (pairs.size() > 10) out << "  ... and " << pairs.size() - 10 << " more pairs (interlock contacts --summary)\n";
  if (result.answer == Answer::undecided) {
    out << undecided_text(result, space);
    return out.str();
  }
  out << partition_text(a, space, result.partition);
  return out.str();
}

std::string solve_json(const SolveResult& result, MotionKind motion) {
  const MotionSpace space{result.contacts.assembly.ambient, motion};
  nlohmann::json out = nlohmann::json::parse(partition_json(result.contacts.assembly, space, result.partition));
  out["result"] = to_string(result.answer);
  out["bound"] = result.bound;
  if (result.answer == Answer::undecided) {
    // The outer bound's separation is not an answer, only what was tried.
    out["tried"] = {{"subset", out["subset"]}, {"twist", out["twist"]}, {"description", out["description"]}};
    for (const char* key : {"subset", "twist", "description", "separations"}) out.erase(key);
    out["reasons"] = result.reasons;
    out["segment_contacts"] = result.segment_contacts;
  }
  nlohmann::json contacts = {{"parts", result.contacts.assembly.parts.size()},
                             {"pairs_in_contact", result.contacts.pairs.size()},
                             {"point_contacts", result.contacts.assembly.contacts.size()},
                             {"union_contacts", result.contacts.assembly.union_contacts.size()}};
  for (const auto& [name, value] : result.contacts.counts) contacts[name] = value;
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairSummary& s : result.contacts.pairs) pairs.push_back(pair_json(result.contacts, s));
  contacts["pairs"] = pairs;
  contacts["notes"] = result.contacts.notes;
  if (!result.contacts.tolerance.empty()) contacts["tolerance"] = result.contacts.tolerance;
  out["contacts"] = contacts;
  out["seconds"] = {{"contacts", result.contact_seconds}, {"partition", result.partition_seconds}};
  return out.dump(2) + "\n";
}

}  // namespace interlock
