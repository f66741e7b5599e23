#include "interlock/apps/note_text.h"

#include "interlock/io/message_text.h"

namespace interlock {
namespace {

std::string part_text(const std::string& name, std::size_t max_bytes = 80) {
  return "part " + in_quotes(name, max_bytes);
}

std::string printable_list(const std::vector<std::string>& names, std::size_t max_bytes, bool quoted) {
  std::vector<std::string> shown;
  for (const std::string& name : names)
    shown.push_back(quoted ? in_quotes(name, max_bytes) : printable(name, max_bytes));
  return capped_list(shown);
}

// "(1, 0, 1/2)" for meshes, "(1,0,2)" for voxel cells and corners.
std::string point_text(const Vec3& p, UnionContactNote::Source source) {
  const char* separator = source == UnionContactNote::Source::voxels ? "," : ", ";
  return "(" + p[0].to_string() + separator + p[1].to_string() + separator + p[2].to_string() + ")";
}

std::string mesh_union_text(const UnionContactNote& note, const std::string& a, const std::string& b) {
  const auto point = [&](const Vec3& p) { return point_text(p, note.source); };
  const std::string planes = std::to_string(note.planes) + " separating planes";
  std::string text = "\"" + a + "\" / \"" + b + "\":";
  for (const UnionContactPlace& place : note.places) {
    if (place.kind == UnionContactPlace::Kind::point) {
      text += " point " + point(place.from) + ", " + planes;
    } else {
      text += " segment " + point(place.from) + "-" + point(place.to) + ", " + planes;
      text += place.bound == ContactBound::inner ? ", inner bound (one plane for the whole segment)"
                                                 : ", outer bound at " + point(place.outer_at);
    }
  }
  return text;
}

std::string voxel_union_text(const UnionContactNote& note, const std::string& a, const std::string& b) {
  const auto point = [&](const Vec3& p) { return point_text(p, note.source); };
  std::string text = a + " / " + b + ":";
  for (std::size_t i = 0; i < note.places.size(); ++i) {
    const UnionContactPlace& place = note.places[i];
    text += i == 0 ? " " : "; ";
    if (place.kind == UnionContactPlace::Kind::point) {
      text += "vertex " + point(place.from);
    } else {
      text += "edge " + point(place.from) + "-" + point(place.to);
      text += place.bound == ContactBound::outer ? ", outer bound at " + point(place.outer_at)
                                                 : ", inner bound (one plane along the edge)";
    }
    text += " [cells " + point(place.moving_cell) + " of " + a + ", " + point(place.fixed_cell) + " of " + b + "]";
  }
  return text;
}

}  // namespace

std::string note_text(const Note& note) {
  const std::string count = std::to_string(note.count);
  switch (note.kind) {
    case Note::Kind::directory_manifest:
      return "read the directory's manifest " + printable(note.file, 1000);
    case Note::Kind::stl_solids:
      return printable(note.file, 200) + ": " + std::to_string(note.names.size()) +
             " solids, read as one part each: " + printable_list(note.names, 60, true);
    case Note::Kind::ignored_files:
      return "ignored " + ignored_files_text(note.names);
    case Note::Kind::disconnected_shells:
      return part_text(note.part, 60) + " has " + count +
             " disconnected shells (separate bodies, or walls of cavities); they move as one part";
    case Note::Kind::reflecting_transform:
      return part_text(note.part) + ": the transform reflects (det R = " + note.value.to_string() +
             "); the vertex order of its faces was reversed to keep them outward";
    case Note::Kind::compas_supports:
      return "fixed: supports " + printable_list(note.names, 40, false) + " (COMPAS is_support)";
    case Note::Kind::compas_skipped_nodes:
      return "skipped " + std::to_string(note.names.size()) + (note.names.size() == 1 ? " node" : " nodes") +
             " without a block: " + printable_list(note.names, 40, false);
    case Note::Kind::repeated_points:
      return part_text(note.part) + ": dropped " + count + " repeated consecutive points (zero-length edges)";
    case Note::Kind::clockwise_polygon:
      return part_text(note.part) + ": clockwise polygon reversed to counter-clockwise";
    case Note::Kind::flipped_faces:
      return "part \"" + note.part + "\": faces were oriented inward; flipped all of them";
    case Note::Kind::merged_vertices:
      return "part \"" + note.part + "\": merged " + count + " duplicated vertex(es) (equal coordinates)";
    case Note::Kind::zero_area_faces:
      return "part \"" + note.part + "\": ignored " + count + " face(s) of zero area";
  }
  return to_string(note.kind);
}

std::vector<std::string> note_lines(const std::vector<Note>& notes) {
  std::vector<std::string> out;
  for (const Note& note : notes) out.push_back(note_text(note));
  return out;
}

std::string union_note_text(const UnionContactNote& note, const std::vector<std::string>& parts) {
  const std::string& a = parts.at(note.moving);
  const std::string& b = parts.at(note.fixed);
  return note.source == UnionContactNote::Source::voxels ? voxel_union_text(note, a, b) : mesh_union_text(note, a, b);
}

std::string shortcut_text(Shortcut shortcut) {
  switch (shortcut) {
    case Shortcut::none:
      return "";
    case Shortcut::disconnected:
      return "disconnected contact graph";
    case Shortcut::every_body_locked:
      return "every body is locked to its neighbours: no relative motion at all";
    case Shortcut::translation_separates:
      return "a translation separates";
  }
  return "";
}

}  // namespace interlock
