#include "interlock/apps/solve_report.h"

#include <algorithm>
#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "interlock/apps/note_text.h"
#include "interlock/apps/report.h"
#include "interlock/io/writers.h"

namespace interlock {
namespace {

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
  out << "  " << a.parts[s.moving] << " / " << a.parts[s.fixed] << ": " << counted(s.contacts, "point contact")
      << " on " << counted(s.planes, "plane") << ", " << counted(s.union_contacts, "union contact");
  if (s.regular_points + s.regular_segments + s.degenerate_points + s.degenerate_segments > 0)
    out << " (analysed: " << counted(s.regular_points, "regular point") << ", "
        << counted(s.regular_segments, "regular segment") << ", " << counted(s.degenerate_points, "degenerate point")
        << ", " << counted(s.degenerate_segments, "degenerate segment") << ")";
  if (s.kinds_recorded) out << "; " << kinds_text(s.kinds);
  out << "\n";
  return out.str();
}

// Tolerance mode's report (contact/tolerance.h) as text: a summary line,
// then one line per changed relation, plane and repair.
std::string short_number(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

std::vector<std::string> tolerance_lines(const ToleranceReport& r, const std::vector<std::string>& parts) {
  std::vector<std::string> lines;
  lines.push_back(
      "tolerance " + short_number(r.distance.to_double()) + ", angle " + short_number(r.max_angle) + " rad" +
      (r.rotated_frame ? ", in a rotated frame" : "") + ": " + std::to_string(r.normal_clusters.size()) +
      " normal cluster(s), " + std::to_string(r.planes.size()) + " plane(s), " + std::to_string(r.contact_planes) +
      " contact plane(s), " + std::to_string(r.snapped_face_pairs) + " face pair(s) snapped, " +
      std::to_string(r.moved_vertices) + " vertex(es) moved (largest move " + short_number(r.largest_move) +
      "), largest angle change " + short_number(r.largest_angle_change) + ", largest offset change " +
      short_number(r.largest_offset_change) + ", largest gap " + short_number(r.largest_gap) + ", largest overlap " +
      short_number(r.largest_overlap) + ", " + std::to_string(r.triangulated_faces) + " face(s) triangulated");
  const auto face = [&](std::size_t part, std::size_t f) {
    return "\"" + parts[part] + "\" face " + std::to_string(f + 1);
  };
  static const std::map<ToleranceChange, std::string> verbs = {
      {ToleranceChange::made_parallel, "made parallel to"},
      {ToleranceChange::made_coplanar, "made coplanar with"},
      {ToleranceChange::gap_closed, "gap closed to"},
      {ToleranceChange::overlap_removed, "overlap removed with"},
      {ToleranceChange::moved_onto_face, "has a vertex moved onto it from"}};
  for (const ToleranceRelation& c : r.changes)
    lines.push_back(face(c.part_a, c.face_a) + " " + verbs.at(c.change) + " " + face(c.part_b, c.face_b) + " (" +
                    (c.change == ToleranceChange::made_parallel ? "angle " : "distance ") + short_number(c.before) +
                    ")");
  for (std::size_t i = 0; i < r.planes.size(); ++i) {
    const TolerancePlane& p = r.planes[i];
    std::string names;
    for (const std::size_t part : p.parts) names += (names.empty() ? "\"" : ", \"") + parts[part] + "\"";
    lines.push_back("plane " + std::to_string(i + 1) + ": normal " + join_exact(p.normal) + ", offset " +
                    p.offset.to_string() + " (parts " + names + "; " + std::to_string(p.faces) + " face(s), " +
                    (p.given ? "exact already" : std::to_string(p.moved_vertices) + " vertex(es) moved onto it") + ")");
  }
  for (const PartRepairs& p : r.repairs)
    lines.push_back("part \"" + parts[p.part] + "\": merged " + std::to_string(p.merged_vertices) +
                    " duplicated vertex(es), inserted " + std::to_string(p.inserted_vertices) +
                    " vertex(es) into face edges (T-junctions), dropped " + std::to_string(p.dropped_faces) +
                    " face(s) of zero area");
  return lines;
}

nlohmann::json tolerance_json(const ToleranceReport& r) {
  const auto exact_strings = [](const Vector& v) {
    nlohmann::json out = nlohmann::json::array();
    for (const Rational& x : v) out.push_back(x.to_string());
    return out;
  };
  nlohmann::json clusters = nlohmann::json::array(), planes = nlohmann::json::array(),
                 changes = nlohmann::json::array(), repairs = nlohmann::json::array();
  for (const NormalCluster& c : r.normal_clusters)
    clusters.push_back({{"normal", exact_strings(c.normal)},
                        {"faces", c.faces},
                        {"planes", c.planes},
                        {"given", c.given},
                        {"largest_angle_change", c.largest_angle_change}});
  for (const TolerancePlane& p : r.planes)
    planes.push_back({{"cluster", p.cluster},
                      {"normal", exact_strings(p.normal)},
                      {"offset", p.offset.to_string()},
                      {"parts", p.parts},
                      {"faces", p.faces},
                      {"touching", p.touching},
                      {"given", p.given},
                      {"largest_offset_change", p.largest_offset_change},
                      {"moved_vertices", p.moved_vertices}});
  for (const ToleranceRelation& c : r.changes)
    changes.push_back({{"change", to_string(c.change)},
                       {"part_a", c.part_a},
                       {"face_a", c.face_a},
                       {"part_b", c.part_b},
                       {"face_b", c.face_b},
                       {"before", c.before}});
  for (const PartRepairs& p : r.repairs)
    repairs.push_back({{"part", p.part},
                       {"merged_vertices", p.merged_vertices},
                       {"inserted_vertices", p.inserted_vertices},
                       {"dropped_faces", p.dropped_faces}});
  nlohmann::json out = {{"distance", r.distance.to_string()},
                        {"max_angle", r.max_angle},
                        {"rotated_frame", r.rotated_frame},
                        {"normal_clusters", clusters},
                        {"planes", planes},
                        {"changes", changes},
                        {"repairs", repairs},
                        {"contact_planes", r.contact_planes},
                        {"snapped_face_pairs", r.snapped_face_pairs},
                        {"moved_vertices", r.moved_vertices},
                        {"t_junction_vertices", r.t_junction_vertices},
                        {"triangulated_faces", r.triangulated_faces},
                        {"largest_gap", r.largest_gap},
                        {"largest_overlap", r.largest_overlap},
                        {"largest_move", r.largest_move},
                        {"largest_angle_change", r.largest_angle_change},
                        {"largest_offset_change", r.largest_offset_change}};
  if (r.rotated_frame) {
    out["frame_rotation"] = nlohmann::json::array();
    for (const Vector& row : r.frame_rotation) out["frame_rotation"].push_back(exact_strings(row));
    out["frame_origin"] = exact_strings(r.frame_origin);
  }
  return out;
}

// The twist (v, w) seen in tolerance mode's rotated frame (world = R p + o):
// w' = R^T w and v' = R^T (v + w x o), as a primitive integer vector; the
// design's directions are small integers there. nullopt without such a frame.
std::optional<Vector> twist_in_frame(const SolveResult& result, const MotionSpace& space, const Vector& twist) {
  const std::optional<ToleranceReport>& r = result.contacts.tolerance;
  if (!r || !r->rotated_frame || space.ambient != 3) return std::nullopt;
  const auto transposed_times = [&](const Vector& x) {
    Vector out(3);
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) out[j] += r->frame_rotation[i][j] * x[i];
    return out;
  };
  Vector v(twist.begin(), twist.begin() + 3), w(twist.begin() + 3, twist.end());
  if (!w.empty()) {
    const Vector& o = r->frame_origin;
    v = {v[0] + w[1] * o[2] - w[2] * o[1], v[1] + w[2] * o[0] - w[0] * o[2], v[2] + w[0] * o[1] - w[1] * o[0]};
  }
  Vector out = transposed_times(v);
  if (!w.empty()) {
    const Vector turned = transposed_times(w);
    out.insert(out.end(), turned.begin(), turned.end());
  }
  make_primitive(out);
  return out;
}

nlohmann::json exact_point(const Vec3& p) { return {p[0].to_string(), p[1].to_string(), p[2].to_string()}; }

// The data of a note, beside its sentence: the kind and its fields.
nlohmann::json note_json(const Note& note) {
  nlohmann::json out = {{"kind", to_string(note.kind)}};
  if (!note.part.empty()) out["part"] = note.part;
  switch (note.kind) {
    case Note::Kind::disconnected_shells:
    case Note::Kind::repeated_points:
    case Note::Kind::merged_vertices:
    case Note::Kind::zero_area_faces:
      out["count"] = note.count;
      break;
    case Note::Kind::reflecting_transform:
      out["det"] = note.value.to_string();
      break;
    default:
      break;
  }
  if (!note.names.empty()) out["names"] = note.names;
  if (!note.file.empty()) out["file"] = note.file;
  return out;
}

nlohmann::json notes_json(const std::vector<Note>& notes) {
  nlohmann::json out = nlohmann::json::array();
  for (const Note& note : notes) out.push_back(note_json(note));
  return out;
}

nlohmann::json place_json(const UnionContactPlace& place, UnionContactNote::Source source) {
  const bool segment = place.kind == UnionContactPlace::Kind::segment;
  nlohmann::json out = {{"kind", segment ? "segment" : "point"}, {"point", exact_point(place.from)}};
  if (segment) {
    out["end"] = exact_point(place.to);
    out["bound"] = to_string(place.bound);
    if (place.bound == ContactBound::outer) out["outer_at"] = exact_point(place.outer_at);
  }
  if (source == UnionContactNote::Source::voxels)
    out["cells"] = {exact_point(place.moving_cell), exact_point(place.fixed_cell)};
  return out;
}

// A union contact's origin: the sentence ("description") and its data.
nlohmann::json union_note_json(const UnionContactNote& note, const std::vector<std::string>& parts) {
  nlohmann::json places = nlohmann::json::array();
  for (const UnionContactPlace& place : note.places) places.push_back(place_json(place, note.source));
  nlohmann::json out = {{"from_segment", note.from_segment},
                        {"description", union_note_text(note, parts)},
                        {"source", note.source == UnionContactNote::Source::voxels ? "voxels" : "meshes"},
                        {"moving", parts.at(note.moving)},
                        {"fixed", parts.at(note.fixed)},
                        {"places", places}};
  if (note.source == UnionContactNote::Source::meshes) out["planes"] = note.planes;
  return out;
}

nlohmann::json analysis_member(const ContactAnalysis& contacts) {
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [name, value] : contacts.counts) counts[name] = value;
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairSummary& s : contacts.pairs) pairs.push_back(pair_json(contacts, s));
  nlohmann::json unions = nlohmann::json::array();
  for (const UnionContactNote& note : contacts.union_notes)
    unions.push_back(union_note_json(note, contacts.assembly.parts));
  nlohmann::json out = {{"counts", counts},
                        {"pairs", pairs},
                        {"union_contacts", unions},
                        {"notes", note_lines(contacts.notes)},
                        {"note_data", notes_json(contacts.notes)}};
  if (contacts.tolerance) out["tolerance"] = tolerance_json(*contacts.tolerance);
  return out;
}

// Up to ten lines of `lines`, indented, and how many more there are.
void list_lines(std::ostringstream& out, const std::vector<std::string>& lines) {
  for (std::size_t i = 0; i < lines.size() && i < 10; ++i) out << "    " << lines[i] << "\n";
  if (lines.size() > 10) out << "    ... and " << lines.size() - 10 << " more (see --json)\n";
}

std::string row_description(const ContactSet& a, std::size_t row) {
  const Contact& c = a.contacts[row];
  return "\"" + a.parts[c.moving] + "\" / \"" + a.parts[c.fixed] + "\": point contact " + join_exact(c.point) +
         ", normal " + join_exact(c.normal);
}

// The descriptions of union contacts `unions` of `contacts`.
std::vector<std::string> union_lines(const ContactAnalysis& contacts, const std::vector<std::size_t>& unions) {
  std::vector<std::string> out;
  for (std::size_t u : unions)
    out.push_back(u < contacts.union_notes.size() ? union_note_text(contacts.union_notes[u], contacts.assembly.parts)
                                                  : "union contact " + std::to_string(u) + " of the inner bound");
  return out;
}

// Undecided: the inner-bound contacts the tried separation violates, one
// line each. Never empty in theory (the inner run is complete); if it were,
// the segment contacts are the only candidates left.
std::vector<std::string> reason_lines(const SolveResult& result) {
  std::vector<std::string> out = union_lines(result.inner, result.violated_unions);
  for (std::size_t row : result.violated_contacts) out.push_back(row_description(result.inner.assembly, row));
  if (out.empty()) out = union_lines(result.contacts, result.segment_contacts);
  return out;
}

std::string undecided_text(const SolveResult& result, const MotionSpace& space) {
  const ContactSet& a = result.contacts.assembly;
  const Separation& tried = result.partition.separations.front();
  const std::vector<std::string> reasons = reason_lines(result);
  const std::vector<std::string> segments = union_lines(result.contacts, result.segment_contacts);
  std::ostringstream out;
  out << "UNDECIDED under infinitesimal rigid motion: interlocked with the inner bound of the segment contacts, "
         "separable with the outer bound\n";
  out << "  outer bound's separation: {";
  for (std::size_t i = 0; i < tried.subset.size(); ++i) out << (i ? ", " : "") << a.parts[tried.subset[i]];
  out << "} moves with twist " << join_exact(tried.twist) << " (" << describe_twist(space, tried.twist) << ")\n";
  out << "  responsible: the " << counted(reasons.size(), "inner-bound contact") << " it violates:\n";
  list_lines(out, reasons);
  out << "  segment contacts between different bodies (outer bound): " << segments.size() << "\n";
  list_lines(out, segments);
  return out.str();
}

}  // namespace

std::string analysis_text(const ContactAnalysis& contacts) {
  std::ostringstream out;
  const ContactSet& a = contacts.assembly;
  out << "contacts: " << counted(a.parts.size(), "part") << ", pairs in contact: " << contacts.pairs.size() << ", "
      << counted(a.contacts.size(), "point contact") << ", " << counted(a.union_contacts.size(), "union contact")
      << "\n";
  for (const Note& note : contacts.notes) out << "note: " << note_text(note) << "\n";
  if (contacts.tolerance)
    for (const std::string& line : tolerance_lines(*contacts.tolerance, a.parts)) out << "snapped: " << line << "\n";
  for (const PairSummary& s : contacts.pairs) out << pair_line(a, s);
  return out.str();
}

std::string analysis_json(const ContactAnalysis& contacts, const std::string& description,
                          const ContactsFileSettings& settings) {
  nlohmann::json out = nlohmann::json::parse(contacts_json(contacts.assembly, description, settings));
  out["analysis"] = analysis_member(contacts);
  return out.dump(1) + "\n";
}

std::string solve_text(const SolveResult& result, MotionKind motion) {
  const MotionSpace space{result.contacts.assembly.ambient, motion};
  std::ostringstream out;
  const ContactSet& a = result.contacts.assembly;
  out << "contacts: " << counted(a.parts.size(), "part") << ", pairs in contact: " << result.contacts.pairs.size()
      << ", " << counted(a.contacts.size(), "point contact") << ", "
      << counted(a.union_contacts.size(), "union contact") << " (" << to_string(result.bound) << " bound)\n";
  for (const Note& note : result.contacts.notes) out << "note: " << note_text(note) << "\n";
  if (result.contacts.tolerance)
    out << "snapped: " << tolerance_lines(*result.contacts.tolerance, a.parts).front()
        << " (details: interlock contacts --summary)\n";
  // The pairs, as `contacts --summary` gives them; only the first few for
  // big assemblies.
  const std::vector<PairSummary>& pairs = result.contacts.pairs;
  for (std::size_t i = 0; i < pairs.size() && i < 10; ++i) out << pair_line(a, pairs[i]);
  if (pairs.size() > 10) out << "  ... and " << pairs.size() - 10 << " more pairs (interlock contacts --summary)\n";
  if (result.result == Result::undecided) {
    out << undecided_text(result, space);
    return out.str();
  }
  std::string answer = partition_text(a, space, result.partition);
  if (result.partition.separable)
    if (const std::optional<Vector> turned =
            twist_in_frame(result, space, result.partition.separations.front().twist)) {
      const std::size_t stats = answer.rfind("stats: ");  // beside the world frame's twist, before the stats
      answer.insert(stats == std::string::npos ? answer.size() : stats,
                    "  in the snapped frame: " + describe_twist(space, *turned) + "\n");
    }
  out << answer;
  return out.str();
}

std::string solve_json(const SolveResult& result, MotionKind motion) {
  const MotionSpace space{result.contacts.assembly.ambient, motion};
  nlohmann::json out = nlohmann::json::parse(partition_json(result.contacts.assembly, space, result.partition));
  out["result"] = to_string(result.result);
  out["bound"] = to_string(result.bound);
  if (result.partition.separable && result.result != Result::undecided)
    if (const std::optional<Vector> turned =
            twist_in_frame(result, space, result.partition.separations.front().twist)) {
      out["frame_twist"] = nlohmann::json::array();
      for (const Rational& x : *turned) out["frame_twist"].push_back(x.to_string());
    }
  if (result.result == Result::undecided) {
    // The outer bound's separation is not an answer, only what was tried.
    out["tried"] = {{"subset", out["subset"]}, {"twist", out["twist"]}, {"description", out["description"]}};
    for (const char* key : {"subset", "twist", "description", "separations"}) out.erase(key);
    out["reasons"] = reason_lines(result);
    out["segment_contacts"] = union_lines(result.contacts, result.segment_contacts);
  }
  nlohmann::json contacts = {{"parts", result.contacts.assembly.parts.size()},
                             {"pairs_in_contact", result.contacts.pairs.size()},
                             {"point_contacts", result.contacts.assembly.contacts.size()},
                             {"union_contacts", result.contacts.assembly.union_contacts.size()}};
  for (const auto& [name, value] : result.contacts.counts) contacts[name] = value;
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairSummary& s : result.contacts.pairs) pairs.push_back(pair_json(result.contacts, s));
  contacts["pairs"] = pairs;
  contacts["notes"] = note_lines(result.contacts.notes);
  contacts["note_data"] = notes_json(result.contacts.notes);
  if (result.contacts.tolerance) contacts["tolerance"] = tolerance_json(*result.contacts.tolerance);
  out["contacts"] = contacts;
  out["seconds"] = {{"contacts", result.contact_seconds}, {"partition", result.partition_seconds}};
  return out.dump(2) + "\n";
}

}  // namespace interlock
