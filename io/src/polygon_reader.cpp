// interlock-polygons/1: planar parts, each a simple polygon, checked exactly.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "assembly_formats.h"
#include "interlock/kernel/linear_algebra.h"

namespace interlock {
namespace {

using json = nlohmann::json;

// A point of the polygon and its index in the file (for messages).
struct Corner {
  Vector point;
  std::size_t index;
};

// Twice the signed area of the triangle o, a, b: positive if counter-clockwise.
Rational cross(const Vector& o, const Vector& a, const Vector& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

std::string point_text(const Vector& p) { return "(" + p[0].to_string() + ", " + p[1].to_string() + ")"; }

bool lex_less(const Vector& a, const Vector& b) { return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]); }
const Vector& lex_min(const Vector& a, const Vector& b) { return lex_less(b, a) ? b : a; }
const Vector& lex_max(const Vector& a, const Vector& b) { return lex_less(a, b) ? b : a; }

// Whether p, known to lie on the line through a and b, lies on the segment.
bool within(const Vector& p, const Vector& a, const Vector& b) {
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= p[1] &&
         p[1] <= std::max(a[1], b[1]);
}

// How the closed segments ab and cd (each of positive length) meet, in words;
// "" if they are disjoint.
std::string meeting(const Vector& a, const Vector& b, const Vector& c, const Vector& d) {
  const Rational abc = cross(a, b, c), abd = cross(a, b, d), cda = cross(c, d, a), cdb = cross(c, d, b);
  if (abc.sign() * abd.sign() < 0 && cda.sign() * cdb.sign() < 0) {
    const Rational t = cda / (cda - cdb);  // where the signed distance to line cd vanishes
    return "cross at " + point_text({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
  }
  if (abc.is_zero() && abd.is_zero()) {  // on one line: compare as intervals
    const Vector& lo = lex_max(lex_min(a, b), lex_min(c, d));
    const Vector& hi = lex_min(lex_max(a, b), lex_max(c, d));
    if (lex_less(hi, lo)) return "";
    if (lo == hi) return "touch at " + point_text(lo);
    return "overlap from " + point_text(lo) + " to " + point_text(hi);
  }
  // Not on one line: they meet in at most one point, an end point of one of them.
  if (abc.is_zero() && within(c, a, b)) return "touch at " + point_text(c);
  if (abd.is_zero() && within(d, a, b)) return "touch at " + point_text(d);
  if (cda.is_zero() && within(a, c, d)) return "touch at " + point_text(a);
  if (cdb.is_zero() && within(b, c, d)) return "touch at " + point_text(b);
  return "";
}

std::vector<Corner> read_corners(const JsonDocument& doc, const json& polygon, const std::string& pointer) {
  std::vector<Corner> corners;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const std::string point_pointer = json_pointer_child(pointer, k);
    const json& point = doc.require_array(polygon[k], point_pointer, "a point [x, y]");
    if (point.size() != 2) doc.fail(point_pointer, std::to_string(point.size()) + " coordinates; a planar point has 2");
    corners.push_back({{doc.number(point[0], json_pointer_child(point_pointer, 0)),
                        doc.number(point[1], json_pointer_child(point_pointer, 1))},
                       k});
  }
  return corners;
}

// Fails unless the closed polygon through `corners` (no two consecutive
// equal) is simple. Edge i runs from corners[i] to the next corner.
void check_simple(const JsonDocument& doc, const std::vector<Corner>& corners, const std::string& pointer) {
  const std::size_t m = corners.size();
  const auto at = [&](std::size_t i) -> const Vector& { return corners[i % m].point; };
  const auto edge = [&](std::size_t i) { return std::to_string(corners[i % m].index); };
  // Adjacent edges share their common corner; they overlap beyond it only
  // where the boundary turns straight back.
  for (std::size_t i = 0; i < m; ++i) {
    const Vector &from = at(i), &corner = at(i + 1), &to = at(i + 2);
    const Rational forward = (corner[0] - from[0]) * (to[0] - corner[0]) + (corner[1] - from[1]) * (to[1] - corner[1]);
    if (cross(from, corner, to).is_zero() && forward.sign() < 0)
      doc.fail(pointer, "not simple: edges " + edge(i) + " and " + edge(i + 1) +
                            " overlap (the boundary turns back at " + point_text(corner) + ")");
  }
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;  // adjacent through corner 0
      const std::string how = meeting(at(i), at(i + 1), at(j), at(j + 1));
      if (!how.empty()) doc.fail(pointer, "not simple: edges " + edge(i) + " and " + edge(j) + " " + how);
    }
}

PolygonPart read_polygon(const JsonDocument& doc, const json& part, const std::string& pointer, std::string name,
                         std::vector<Note>& notes) {
  const std::string polygon_pointer = json_pointer_child(pointer, "polygon");
  const json& polygon = doc.require_array(doc.require_key(part, pointer, "polygon", "the part's boundary"),
                                          polygon_pointer, "an array of points [x, y]");
  const std::vector<Corner> read = read_corners(doc, polygon, polygon_pointer);
  if (read.size() < 3) doc.fail(polygon_pointer, std::to_string(read.size()) + " points; a polygon needs at least 3");
  // Keeping a point only if the next one differs keeps edge numbers: edge k
  // of the result is edge k of the file.
  std::vector<Corner> corners;
  for (std::size_t k = 0; k < read.size(); ++k)
    if (read[k].point != read[(k + 1) % read.size()].point) corners.push_back(read[k]);
  if (corners.size() < 3)
    doc.fail(polygon_pointer, "only " + std::to_string(corners.size()) +
                                  " distinct points once consecutive repeats are dropped; a polygon needs at least 3");
  if (corners.size() < read.size())
    notes.push_back(Note::on_part(Note::Kind::repeated_points, name, read.size() - corners.size()));
  check_simple(doc, corners, polygon_pointer);

  PolygonPart out;
  for (Corner& c : corners) out.boundary.push_back(std::move(c.point));
  Rational twice_area;
  for (std::size_t i = 0; i < out.boundary.size(); ++i) {
    const Vector& p = out.boundary[i];
    const Vector& q = out.boundary[(i + 1) % out.boundary.size()];
    twice_area.add_product(p[0], q[1]);
    twice_area.sub_product(p[1], q[0]);
  }
  // A simple polygon encloses positive area, so the sign is never 0 here.
  if (twice_area.sign() < 0) {
    std::reverse(out.boundary.begin(), out.boundary.end());
    notes.push_back(Note::on_part(Note::Kind::clockwise_polygon, name));
  }
  out.source = doc.source() + " (part " + name + ")";
  out.name = std::move(name);
  return out;
}

}  // namespace

Assembly read_polygons(const JsonDocument& doc) {
  const json& root = doc.root();
  doc.check_keys(root, "", {"format", "description", "parts", "groups", "fixed"}, "an interlock-polygons/1 file");
  if (const auto it = root.find("description"); it != root.end())
    doc.require_text(*it, "/description", "a description");

  const json& parts = doc.require_array(doc.require_key(root, "", "parts", "the list of parts"), "/parts",
                                        "an array of parts {\"name\", \"polygon\"}");
  if (parts.empty()) doc.fail("/parts", "no parts; at least one part is needed");
  Assembly out;
  out.ambient = 2;
  PartPointers pointers;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string pointer = json_pointer_child("/parts", i);
    const json& part = doc.require_object(parts[i], pointer, "a part {\"name\", \"polygon\"}");
    doc.check_keys(part, pointer, {"name", "polygon"}, "a part");
    std::string name = read_part_name(doc, part, pointer, pointers);
    out.polygons.push_back(read_polygon(doc, part, pointer, std::move(name), out.notes));
  }
  read_groups_and_fixed(doc, pointers, out);
  return out;
}

}  // namespace interlock
