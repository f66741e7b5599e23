#include "interlock/contact/planar_contacts.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace interlock {
namespace {

PartMesh prism(const PolygonPart& part) {
  PartMesh mesh;
  mesh.name = part.name;
  mesh.source = part.source;
  const std::size_t n = part.boundary.size();
  for (const Rational& z : {Rational(0), Rational(1)})
    for (const Vector& p : part.boundary) mesh.vertices.push_back({p[0], p[1], z});
  std::vector<std::size_t> bottom, top;
  for (std::size_t i = 0; i < n; ++i) {
    bottom.push_back(n - 1 - i);
    top.push_back(n + i);
    mesh.faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  }
  mesh.faces.push_back(bottom);
  mesh.faces.push_back(top);
  return mesh;
}

PointPlane flatten(const PointPlane& c) {
  if (!c.normal[2].is_zero())
    throw std::logic_error("planar_contacts: a prism contact with a vertical normal component");
  return {{c.point[0], c.point[1]}, {c.normal[0], c.normal[1]}};
}

bool point_plane_less(const PointPlane& a, const PointPlane& b) {
  return a.point < b.point || (a.point == b.point && a.normal < b.normal);
}
bool point_plane_equal(const PointPlane& a, const PointPlane& b) { return a.point == b.point && a.normal == b.normal; }

// A message about the prisms, about the polygons: every point "(x, y, z)"
// it names becomes "(x, y)" (a prism's height says nothing about its polygon).
std::string without_heights(const std::string& message) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t open = message.find('('); open != std::string::npos; open = message.find('(', at)) {
    const std::size_t close = message.find(')', open);
    if (close == std::string::npos) break;
    const std::string inside = message.substr(open + 1, close - open - 1);
    const std::size_t first = inside.find(", ");
    const std::size_t second = first == std::string::npos ? first : inside.find(", ", first + 2);
    const bool triple = second != std::string::npos && inside.find(", ", second + 2) == std::string::npos &&
                        inside.find('(') == std::string::npos;
    out += message.substr(at, open - at) + "(" + (triple ? inside.substr(0, second) : inside) + ")";
    at = close + 1;
  }
  return out + message.substr(at);
}

}  // namespace

ContactAnalysis planar_contacts(const std::vector<PolygonPart>& parts, const PolyhedralContactOptions& options) {
  std::vector<PartMesh> prisms;
  for (const PolygonPart& part : parts) prisms.push_back(prism(part));
  ContactAnalysis spatial;
  try {
    spatial = polyhedral_contacts(prisms, options);
  } catch (const ContactError& e) {
    Vector point = e.point();
    if (!point.empty()) point.pop_back();  // the prism's height
    throw ContactError(without_heights(e.what()), std::move(point));
  }
  ContactAnalysis out;
  out.assembly.ambient = 2;
  out.assembly.parts = spatial.assembly.parts;
  for (const Contact& c : spatial.assembly.contacts) {
    const PointPlane flat = flatten({c.point, c.normal});
    const Contact row{c.moving, c.fixed, flat.point, flat.normal};
    if (std::none_of(out.assembly.contacts.begin(), out.assembly.contacts.end(), [&](const Contact& k) {
          return k.moving == row.moving && k.fixed == row.fixed && k.point == row.point && k.normal == row.normal;
        }))
      out.assembly.contacts.push_back(row);
  }
  for (std::size_t u = 0; u < spatial.assembly.union_contacts.size(); ++u) {
    UnionContact flat{spatial.assembly.union_contacts[u].moving, spatial.assembly.union_contacts[u].fixed, {}};
    for (const std::vector<PointPlane>& alternative : spatial.assembly.union_contacts[u].alternatives) {
      std::vector<PointPlane> conjunction;
      for (const PointPlane& c : alternative) conjunction.push_back(flatten(c));
      std::sort(conjunction.begin(), conjunction.end(), point_plane_less);
      conjunction.erase(std::unique(conjunction.begin(), conjunction.end(), point_plane_equal), conjunction.end());
      flat.alternatives.push_back(std::move(conjunction));
    }
    const bool seen =
        std::any_of(out.assembly.union_contacts.begin(), out.assembly.union_contacts.end(), [&](const UnionContact& k) {
          if (k.moving != flat.moving || k.fixed != flat.fixed || k.alternatives.size() != flat.alternatives.size())
            return false;
          for (std::size_t a = 0; a < k.alternatives.size(); ++a)
            if (!std::equal(k.alternatives[a].begin(), k.alternatives[a].end(), flat.alternatives[a].begin(),
                            flat.alternatives[a].end(), point_plane_equal))
              return false;
          return true;
        });
    if (seen) continue;
    out.assembly.union_contacts.push_back(std::move(flat));
    // In the plane a degenerate contact is a vertex touching a vertex: one
    // point (the prisms' vertical edge), so its union is exact for rigid
    // motions too.
    out.union_notes.push_back(spatial.union_notes[u]);
    out.union_notes.back().from_segment = false;
  }
  out.pairs = pair_summaries(out.assembly);
  out.counts = spatial.counts;
  for (auto& [name, value] : out.counts) {
    if (name == "point_contacts") value = out.assembly.contacts.size();
    if (name == "union_contacts") value = out.assembly.union_contacts.size();
  }
  out.notes = spatial.notes;
  return out;
}

}  // namespace interlock
