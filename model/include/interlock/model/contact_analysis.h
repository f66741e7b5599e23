// The result of a contact analysis, whatever the input (voxels, meshes,
// polygons): the engine's contact set plus what is needed to explain it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "interlock/kernel/vec3.h"
#include "interlock/model/contact_set.h"
#include "interlock/model/note.h"
#include "interlock/model/tolerance_report.h"

namespace interlock {

// Which polyhedral bound to use for union contacts along a segment under
// rigid motion (exact for translations); see solve.h.
enum class ContactBound { outer, inner };

const char* to_string(ContactBound bound);  // "outer", "inner"

// One degenerate place of a contact set behind a union contact.
struct UnionContactPlace {
  enum class Kind { point, segment };
  Kind kind = Kind::point;
  Vec3 from{}, to{};  // the point (to == from), or the segment's ends
  // Segments: the bound the union contact belongs to; the outer bound
  // requires the union at one end, `outer_at`.
  ContactBound bound = ContactBound::outer;
  Vec3 outer_at{};
  // Voxel puzzles: the cells (cube coordinates) of the moving and the fixed part's cubes.
  Vec3 moving_cell{}, fixed_cell{};

  static UnionContactPlace point(const Vec3& p) {
    UnionContactPlace place;
    place.from = place.to = place.outer_at = p;
    return place;
  }
  static UnionContactPlace segment(const Vec3& from, const Vec3& to, ContactBound bound, const Vec3& outer_at) {
    UnionContactPlace place;
    place.kind = Kind::segment;
    place.from = from;
    place.to = to;
    place.bound = bound;
    place.outer_at = outer_at;
    return place;
  }
};

// Where a union contact comes from: data for an explanation (the CLI phrases it).
struct UnionContactNote {
  enum class Source { meshes, voxels };
  Source source = Source::meshes;
  std::size_t moving = 0, fixed = 0;  // the parts, as in the union contact
  // The union comes from a contact segment: under rigid motion it is part of
  // a bound (outer or inner), not of the exact allowed set.
  bool from_segment = false;
  std::size_t planes = 0;  // meshes: the separating planes at the place
  // Meshes: the one place; voxels: every degenerate cube pair whose union
  // contact this is (identical ones merged).
  std::vector<UnionContactPlace> places;
};

// What a pair's contact set is made of, told apart by the local geometry at
// each analysed point and segment: where it lies on each part (inside a
// face, on an edge, at a vertex) and whether coplanar faces overlap beside
// it. Regions are the connected pieces of the contact set's points and
// segments (an area is joined through its boundary, so an area with a hole
// counts once per boundary loop). A region with area is one face-face
// polygon; every maximal straight run of the other segments (of one kind)
// and every isolated point counts once (the ends of a run are not counted).
struct ContactKinds {
  std::size_t regions = 0;
  std::size_t face_face_polygons = 0;
  std::size_t face_face_vertices = 0;   // corners of those polygons: where the boundary turns
  std::size_t edge_face = 0;            // an edge lying on a face (runs)
  std::size_t vertex_face = 0;          // a vertex on a face (isolated points)
  std::size_t crossing_edge_edge = 0;   // two edges crossing at one point
  std::size_t collinear_edge_edge = 0;  // degenerate: edges along each other (runs)
  std::size_t vertex_edge = 0;          // degenerate: a vertex on an edge (isolated points)
  std::size_t vertex_vertex = 0;        // degenerate: two vertices (isolated points)
  std::size_t other = 0;                // none of the above (not expected from valid solids)
};

// Per pair of parts in contact (moving < fixed, as in the assembly).
struct PairSummary {
  std::size_t moving = 0;
  std::size_t fixed = 0;
  std::size_t contacts = 0;  // regular point-plane rows
  std::size_t union_contacts = 0;
  std::size_t planes = 0;          // distinct contact planes (normal and offset) of the regular rows
  std::size_t regular_points = 0;  // analysed points of the contact set with one separating plane
  std::size_t regular_segments = 0;
  std::size_t degenerate_points = 0;  // several separating planes: a union
  std::size_t degenerate_segments = 0;
  bool kinds_recorded = false;  // the polyhedral analysis tells kinds apart; others leave them zero
  ContactKinds kinds;
};

// What a contact analysis tells about the contacts it found.
struct ContactExplanation {
  std::vector<UnionContactNote> union_notes;  // parallel to the union contacts
  std::vector<PairSummary> pairs;
  std::vector<std::pair<std::string, std::size_t>> counts;  // named statistics, in report order
  std::vector<Note> notes;                                  // repairs and assumptions
  std::optional<ToleranceReport> tolerance;                 // tolerance mode only: what snapping did
};

struct ContactAnalysis : ContactExplanation {
  ContactSet assembly;  // the contacts (without an explanation: it is the rest of this)
};

// The contacts with the explanation attached (ContactSet::explanation).
ContactSet explained(ContactAnalysis&& analysis);

// contacts, union_contacts and planes of every pair with constraints (the
// kind counts are left zero), in the order of first appearance.
std::vector<PairSummary> pair_summaries(const ContactSet& assembly);

}  // namespace interlock
