#include "interlock/apps/report.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "interlock/apps/note_text.h"

namespace interlock {

std::string join_exact(const Vector& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i].to_string();
  return "(" + out + ")";
}

namespace {

nlohmann::json exact_strings(const Vector& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const Rational& x : v) out.push_back(x.to_string());
  return out;
}

nlohmann::json part_names(const ContactSet& assembly, const std::vector<std::size_t>& parts) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t p : parts) out.push_back(assembly.parts[p]);
  return out;
}

nlohmann::json stats_json(const PartitionStats& s) {
  return {{"bodies", s.bodies},
          {"locked", s.locked},
          {"pairs", s.pairs},
          {"constraints", s.constraints},
          {"charts", s.charts},
          {"candidates", s.candidates},
          {"lps", s.lps},
          {"pivots", s.pivots},
          {"covering_sets", s.covering_sets},
          {"strongly_connected", s.strongly_connected},
          {"pruned", s.pruned},
          {"seconds", s.seconds},
          {"lock_hits", s.lock_hits},
          {"dbg_seconds", s.dbg_seconds},
          {"abandoned_attempts", s.abandoned_attempts},
          {"abandoned_work", s.abandoned_work},
          {"containment_checks", s.containment_checks}};
}

// What the search that found nothing examined, per method.
std::string interlocked_evidence(const PartitionResult& result) {
  const PartitionStats& st = result.stats;
  std::ostringstream out;
  switch (result.method) {
    case PartitionMethod::mcc:
      if (st.covering_sets > 0)
        out << counted(st.covering_sets, "blocking graph") << " tested, "
            << (st.covering_sets == 1 ? "strongly connected" : "all strongly connected");
      if (st.pruned)
        out << (st.covering_sets > 0 ? "; " : "every part of the search excluded: ") << counted(st.pruned, "part")
            << " of the search whose most permissive blocking graph is strongly connected";
      if (st.covering_sets == 0 && st.pruned == 0) out << "no direction to test: every pair blocks every twist";
      break;
    case PartitionMethod::sides:
      out << "every assignment of the bodies to two sides ruled out (" << counted(st.candidates, "search node");
      if (st.pruned) out << ", " << st.pruned << " of them cutting pairs whose cones meet only in the zero twist";
      if (st.covering_sets)
        out << "; " << counted(st.covering_sets, "witness blocking graph") << ", "
            << (st.covering_sets == 1 ? "strongly connected" : "all strongly connected");
      out << ")";
      break;
    case PartitionMethod::subsets:
      out << "every subset tried (" << st.candidates << "): none has a nonzero twist";
      break;
    case PartitionMethod::automatic:  // never the method that decided
      break;
  }
  return out.str();
}

// Whether `subset` touches no other part (no contact, regular or union).
bool touches_nothing(const ContactSet& assembly, const std::vector<std::size_t>& subset) {
  std::vector<bool> in(assembly.parts.size(), false);
  for (std::size_t p : subset) in[p] = true;
  const auto across = [&](std::size_t a, std::size_t b) { return in[a] != in[b]; };
  return std::none_of(assembly.contacts.begin(), assembly.contacts.end(),
                      [&](const Contact& c) { return across(c.moving, c.fixed); }) &&
         std::none_of(assembly.union_contacts.begin(), assembly.union_contacts.end(),
                      [&](const UnionContact& c) { return across(c.moving, c.fixed); });
}

// The parts that move, for people: "{a, b}", or "everything except {c}"
// when the list is long and the rest shorter; long lists end in "and N more".
std::string moving_parts_text(const ContactSet& assembly, const std::vector<std::size_t>& subset) {
  constexpr std::size_t kShown = 20;
  constexpr std::size_t kShort = 10;
  const auto braced = [&](const std::vector<std::size_t>& parts) {
    std::string out;
    for (std::size_t i = 0; i < parts.size() && i < kShown; ++i) out += (i ? ", " : "") + assembly.parts[parts[i]];
    if (parts.size() > kShown) out += ", and " + std::to_string(parts.size() - kShown) + " more (see --json)";
    return "{" + out + "}";
  };
  if (subset.size() <= kShort || 2 * subset.size() <= assembly.parts.size()) return braced(subset);
  std::vector<std::size_t> rest;
  for (std::size_t p = 0, i = 0; p < assembly.parts.size(); ++p) {
    if (i < subset.size() && subset[i] == p)
      ++i;
    else
      rest.push_back(p);
  }
  return "everything except " + braced(rest);
}

}  // namespace

std::string counted(std::size_t count, const std::string& singular, const std::string& plural) {
  return std::to_string(count) + " " + (count == 1 ? singular : plural.empty() ? singular + "s" : plural);
}

std::string describe_twist(const MotionSpace& space, const Vector& twist) {
  const std::size_t a = static_cast<std::size_t>(space.ambient);
  const Vector v(twist.begin(), twist.begin() + static_cast<std::ptrdiff_t>(a));
  const Vector w(twist.begin() + static_cast<std::ptrdiff_t>(a), twist.end());
  if (w.empty() || is_zero(w)) return "translation along " + join_exact(v);
  if (a == 2) {
    // v + w (-py, px) = 0 at the centre.
    const Rational& omega = w[0];
    const Vector centre = {-v[1] / omega, v[0] / omega};
    return std::string(omega.sign() > 0 ? "counter-clockwise" : "clockwise") + " rotation about " + join_exact(centre);
  }
  const Rational w2 = dot(w, w);
  const Vector w_cross_v = {w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2], w[0] * v[1] - w[1] * v[0]};
  Vector point;
  for (const Rational& x : w_cross_v) point.push_back(x / w2);
  const Rational pitch = dot(w, v) / w2;
  return "screw about axis " + join_exact(w) + " through " + join_exact(point) + ", pitch " + pitch.to_string();
}

bool is_translation(const MotionSpace& space, const Vector& twist) {
  return std::all_of(twist.begin() + space.ambient, twist.end(), [](const Rational& x) { return x.is_zero(); });
}

namespace {

// Contacts with one bound of segment unions decide only when the other
// bound would answer the same: interlocked with the outer bound (it allows
// the most), or a separation with the inner bound (it allows the least), or
// a translation (both bounds are exact without a turn).
std::optional<ContactBound> undecided_bound(std::optional<ContactBound> bound, const MotionSpace& space,
                                            const PartitionResult& result) {
  if (!bound || space.kind != MotionKind::rigid) return std::nullopt;
  if (*bound == ContactBound::inner) return result.separable ? std::nullopt : bound;
  const bool turns = std::any_of(result.separations.begin(), result.separations.end(),
                                 [&](const Separation& s) { return !is_translation(space, s.twist); });
  return turns ? bound : std::nullopt;
}

std::string subset_names(const ContactSet& assembly, const std::vector<std::size_t>& subset) {
  std::string out;
  for (std::size_t i = 0; i < subset.size(); ++i) out += (i ? ", " : "") + assembly.parts[subset[i]];
  return "{" + out + "}";
}

// The two undecided answers of partition_text, first line and what was found.
std::string undecided_text(const ContactSet& assembly, const MotionSpace& space, const PartitionResult& result,
                           ContactBound bound) {
  std::ostringstream out;
  out << "UNDECIDED under infinitesimal rigid motion: ";
  if (bound == ContactBound::outer) {
    const Separation& tried = result.separations.front();
    out << "separable with a turn, but the file holds the outer bound of its segment contacts (more motions than "
           "the parts allow)\n";
    out << "  outer bound's separation: " << subset_names(assembly, tried.subset) << " moves with twist "
        << join_exact(tried.twist) << " (" << describe_twist(space, tried.twist) << ")\n";
    out << "  `interlock solve` on the assembly decides with the inner bound as well\n";
  } else {
    out << "interlocked, but the file holds the inner bound of its segment contacts (fewer motions than the parts "
           "allow)\n";
    out << "  `interlock solve` on the assembly decides with the outer bound as well\n";
  }
  return out.str();
}

}  // namespace

const char* motion_words(MotionKind kind) { return kind == MotionKind::rigid ? "rigid motion" : "translation"; }

std::string partition_text(const ContactSet& assembly, const MotionSpace& space, const PartitionResult& result,
                           std::optional<ContactBound> bound) {
  std::ostringstream out;
  if (const std::optional<ContactBound> only = undecided_bound(bound, space, result)) {
    out << undecided_text(assembly, space, result, *only);
  } else if (!result.separable) {
    out << "INTERLOCKED under infinitesimal " << motion_words(space.kind) << ": no proper subset can move\n";
    if (result.shortcut != Shortcut::none) {
      out << "  evidence: " << shortcut_text(result.shortcut) << "\n";
    } else {
      out << "  evidence: " << interlocked_evidence(result) << "\n";
    }
  }
  for (const Separation& s : undecided_bound(bound, space, result) ? std::vector<Separation>{} : result.separations) {
    out << "SEPARABLE: " << moving_parts_text(assembly, s.subset) << " moves with twist " << join_exact(s.twist)
        << " while the rest stays\n";
    out << "  " << describe_twist(space, s.twist) << "\n";
    if (touches_nothing(assembly, s.subset)) out << "  it moves because nothing touches it: no contact with the rest\n";
  }
  if (result.separable && result.shortcut != Shortcut::none) out << "  (" << shortcut_text(result.shortcut) << ")\n";
  const PartitionStats& st = result.stats;
  out << "stats: bodies " << st.bodies;
  if (st.locked) out << " (" << st.locked << " more glued: locked to others)";
  out << ", ordered pairs " << st.pairs << ", constraints " << st.constraints << ", charts " << st.charts
      << ", candidates " << st.candidates << ", LPs " << st.lps << ", covering sets " << st.covering_sets << ", "
      << st.seconds << " s";
  out << ", method " << to_string(result.method);
  if (st.abandoned_attempts)
    out << " (auto, after " << st.abandoned_attempts << (st.abandoned_attempts == 1 ? " run" : " runs")
        << " over budget, work " << st.abandoned_work << ")";
  out << "\n";
  return out.str();
}

std::string partition_json(const ContactSet& assembly, const MotionSpace& space, const PartitionResult& result,
                           std::optional<ContactBound> bound) {
  nlohmann::json out;
  out["result"] = result.separable ? "separable" : "interlocked";
  if (bound) out["bound"] = *bound == ContactBound::outer ? "outer" : "inner";
  out["motion"] = to_string(space.kind);
  out["method"] = to_string(result.method);
  out["twist_components"] = space.component_names();
  if (result.separable) {
    out["subset"] = part_names(assembly, result.separations.front().subset);
    out["twist"] = exact_strings(result.separations.front().twist);
    out["description"] = describe_twist(space, result.separations.front().twist);
    nlohmann::json all = nlohmann::json::array();
    for (const Separation& s : result.separations)
      all.push_back({{"subset", part_names(assembly, s.subset)}, {"twist", exact_strings(s.twist)}});
    out["separations"] = all;
  }
  if (undecided_bound(bound, space, result)) {
    out["result"] = "undecided";
    if (result.separable) {  // the outer bound's separation is not an answer, only what was tried
      out["tried"] = {{"subset", out["subset"]}, {"twist", out["twist"]}, {"description", out["description"]}};
      for (const char* key : {"subset", "twist", "description", "separations"}) out.erase(key);
    }
  }
  if (result.shortcut != Shortcut::none) {
    out["shortcut"] = shortcut_text(result.shortcut);
    out["shortcut_kind"] = to_string(result.shortcut);
  }
  out["stats"] = stats_json(result.stats);
  return out.dump(2) + "\n";
}

bool answer_undecided(std::optional<ContactBound> bound, const MotionSpace& space, const PartitionResult& result) {
  return undecided_bound(bound, space, result).has_value();
}

std::string verify_text(const VerifyResult& result) {
  std::ostringstream out;
  out << (result.valid ? "VALID" : "INVALID");
  if (result.zero_twist) out << ": the twist is zero";
  const char* separator = result.zero_twist ? "; " : ": ";
  if (!result.violated.empty()) {
    out << separator << "violated contacts";
    for (std::size_t c : result.violated) out << " " << c;
    separator = "; ";
  }
  if (!result.violated_unions.empty()) {
    out << separator << "violated union contacts";
    for (std::size_t c : result.violated_unions) out << " " << c;
  }
  out << " (" << result.contacts_checked << " contacts between the subset and the rest checked)\n";
  return out.str();
}

std::string verify_json(const VerifyResult& result) {
  nlohmann::json out = {{"valid", result.valid},
                        {"zero_twist", result.zero_twist},
                        {"violated_contacts", result.violated},
                        {"violated_union_contacts", result.violated_unions},
                        {"contacts_checked", result.contacts_checked}};
  return out.dump(2) + "\n";
}

std::string cells_text(const std::vector<std::string>& names, const CoveredCellsResult& result) {
  std::ostringstream out;
  out << result.maximal.size() << " maximal covering sets\n";
  for (const CoveringSet& cell : result.maximal) {
    out << "{";
    for (std::size_t i = 0; i < cell.cover.size(); ++i) out << (i ? ", " : "") << names[cell.cover[i]];
    out << "} at " << join_exact(cell.point) << "\n";
  }
  const CoveredCellsStats& s = result.stats;
  out << "stats: candidates " << s.candidates << ", LPs " << s.lps << ", empty " << s.empty << ", covering sets "
      << s.covering_sets << "\n";
  return out.str();
}

std::string cells_json(const std::vector<std::string>& names, const CoveredCellsResult& result, double seconds) {
  nlohmann::json cells = nlohmann::json::array();
  for (const CoveringSet& cell : result.maximal) {
    nlohmann::json cover = nlohmann::json::array();
    for (std::size_t r : cell.cover) cover.push_back(names[r]);
    cells.push_back({{"cover", cover}, {"point", exact_strings(cell.point)}});
  }
  const CoveredCellsStats& s = result.stats;
  nlohmann::json out = {{"cells", cells},
                        {"stats",
                         {{"candidates", s.candidates},
                          {"lps", s.lps},
                          {"pivots", s.pivots},
                          {"empty", s.empty},
                          {"pair_lps", s.pair_lps},
                          {"covering_sets", s.covering_sets},
                          {"seconds", seconds}}}};
  return out.dump(2) + "\n";
}

std::string input_error_json(const InputError& error) {
  nlohmann::json out = {{"file", error.file()}, {"place", error.place()}, {"problem", error.problem()}};
  if (!error.point().empty()) {
    out["point"] = nlohmann::json::array();
    for (const Rational& x : error.point()) out["point"].push_back(x.to_string());
  }
  return nlohmann::json{{"error", out}}.dump() + "\n";
}

}  // namespace interlock
