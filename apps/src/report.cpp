#include "interlock/apps/report.h"

#include <nlohmann/json.hpp>
#include <sstream>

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
  return {{"bodies", s.bodies},       {"locked", s.locked},       {"pairs", s.pairs},
          {"constraints", s.constraints}, {"charts", s.charts},
          {"candidates", s.candidates}, {"lps", s.lps},
          {"pivots", s.pivots},       {"covering_sets", s.covering_sets},
          {"strongly_connected", s.strongly_connected}, {"pruned", s.pruned}, {"seconds", s.seconds},
          {"lock_hits", s.lock_hits}, {"dbg_seconds", s.dbg_seconds},
          {"abandoned_attempts", s.abandoned_attempts}, {"abandoned_work", s.abandoned_work},
          {"containment_checks", s.containment_checks}};
}

// What the search that found nothing examined, per method.
std::string interlocked_evidence(const PartitionResult& result) {
  const PartitionStats& st = result.stats;
  std::ostringstream out;
  switch (result.method) {
    case PartitionMethod::mcc:
      out << st.covering_sets << " blocking graphs tested, all strongly connected";
      if (st.pruned)
        out << "; " << st.pruned
            << " parts of the search excluded because their most permissive blocking graph is strongly connected";
      break;
    case PartitionMethod::sides:
      out << "every assignment of the bodies to two sides ruled out (" << st.candidates << " search nodes, " << st.pruned
          << " of them cutting pairs whose cones meet only in the zero twist; " << st.covering_sets
          << " witness blocking graphs, all strongly connected)";
      break;
    case PartitionMethod::subsets:
      out << "every subset tried (" << st.candidates << "): none has a nonzero twist";
      break;
    case PartitionMethod::automatic:  // never the method that decided
      break;
  }
  return out.str();
}

}  // namespace

std::string describe_twist(const MotionSpace& space, const Vector& twist) {
  const std::size_t a = static_cast<std::size_t>(space.ambient);
  const Vector v(twist.begin(), twist.begin() + static_cast<std::ptrdiff_t>(a));
  const Vector w(twist.begin() + static_cast<std::ptrdiff_t>(a), twist.end());
  if (w.empty() || is_zero(w)) return "translation along " + join_exact(v);
  if (a == 2) {
    // v + w (-py, px) = 0 at the centre.
    const Rational& omega = w[0];
    const Vector centre = {-v[1] / omega, v[0] / omega};
    return std::string(omega.sign() > 0 ? "counter-clockwise" : "clockwise") + " rotation about " +
           join_exact(centre);
  }
  const Rational w2 = dot(w, w);
  const Vector w_cross_v = {w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2], w[0] * v[1] - w[1] * v[0]};
  Vector point;
  for (const Rational& x : w_cross_v) point.push_back(x / w2);
  const Rational pitch = dot(w, v) / w2;
  return "screw about axis " + join_exact(w) + " through " + join_exact(point) + ", pitch " + pitch.to_string();
}

std::string partition_text(const ContactSet& assembly, const MotionSpace& space, const PartitionResult& result) {
  std::ostringstream out;
  if (!result.separable) {
    out << "INTERLOCKED under infinitesimal " << to_string(space.kind) << ": no proper subset can move\n";
    if (!result.shortcut.empty()) {
      out << "  evidence: " << result.shortcut << "\n";
    } else {
      out << "  evidence: " << interlocked_evidence(result) << "\n";
    }
  }
  for (const Separation& s : result.separations) {
    out << "SEPARABLE: {";
    for (std::size_t i = 0; i < s.subset.size(); ++i) out << (i ? ", " : "") << assembly.parts[s.subset[i]];
    out << "} moves with twist " << join_exact(s.twist) << " while the rest stays\n";
    out << "  " << describe_twist(space, s.twist) << "\n";
  }
  if (result.separable && !result.shortcut.empty()) out << "  (" << result.shortcut << ")\n";
  const PartitionStats& st = result.stats;
  out << "stats: bodies " << st.bodies;
  if (st.locked) out << " (" << st.locked << " more glued: locked to others)";
  out << ", ordered pairs " << st.pairs << ", constraints " << st.constraints
      << ", charts " << st.charts << ", candidates " << st.candidates << ", LPs " << st.lps
      << ", covering sets " << st.covering_sets << ", " << st.seconds << " s";
  out << ", method " << to_string(result.method);
  if (st.abandoned_attempts)
    out << " (auto, after " << st.abandoned_attempts << (st.abandoned_attempts == 1 ? " run" : " runs")
        << " over budget, work " << st.abandoned_work << ")";
  out << "\n";
  return out.str();
}

std::string partition_json(const ContactSet& assembly, const MotionSpace& space, const PartitionResult& result) {
  nlohmann::json out;
  out["result"] = result.separable ? "separable" : "interlocked";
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
  if (!result.shortcut.empty()) out["shortcut"] = result.shortcut;
  out["stats"] = stats_json(result.stats);
  return out.dump(2) + "\n";
}

std::string contacts_json(const ContactSet& assembly, const std::string& description) {
  const auto point_plane = [](const Vector& point, const Vector& normal) {
    return nlohmann::json{{"point", exact_strings(point)}, {"normal", exact_strings(normal)}};
  };
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact& c : assembly.contacts) {
    nlohmann::json entry = point_plane(c.point, c.normal);
    entry["moving"] = assembly.parts[c.moving];
    entry["fixed"] = assembly.parts[c.fixed];
    contacts.push_back(entry);
  }
  nlohmann::json out = {{"format", "interlock-contacts/1"}, {"parts", assembly.parts}, {"contacts", contacts}};
  if (!description.empty()) out["description"] = description;
  if (!assembly.union_contacts.empty()) {
    nlohmann::json unions = nlohmann::json::array();
    for (const UnionContact& u : assembly.union_contacts) {
      nlohmann::json any_of = nlohmann::json::array();
      for (const std::vector<PointPlane>& alternative : u.alternatives) {
        nlohmann::json all_of = nlohmann::json::array();
        for (const PointPlane& c : alternative) all_of.push_back(point_plane(c.point, c.normal));
        any_of.push_back(all_of);
      }
      unions.push_back({{"moving", assembly.parts[u.moving]}, {"fixed", assembly.parts[u.fixed]}, {"any_of", any_of}});
    }
    out["union_contacts"] = unions;
  }
  return out.dump(1) + "\n";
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
  out << "stats: candidates " << s.candidates << ", LPs " << s.lps << ", empty " << s.empty
      << ", covering sets " << s.covering_sets << "\n";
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

}  // namespace interlock
