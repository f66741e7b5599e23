// A part's mesh prepared for exact contact analysis (internal).
//
// make_solid merges vertices with equal coordinates, drops repeated
// consecutive vertices and faces of zero area, checks that every face is
// planar and that the faces form a closed, consistently oriented surface
// (T-junctions allowed: along every line, the directed edges cancel), and
// orients the surface outward (positive volume), flipping it if needed.
// Merges, dropped faces and flips are listed in Solid::notes.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "broad_phase.h"
#include "exact3.h"
#include "interlock/model/mesh.h"
#include "interlock/model/note.h"
#include "plane_view.h"

namespace interlock {

struct SolidFace {
  std::vector<std::size_t> loop;  // vertex indices, counter-clockwise from outside
  Vec3 normal;                    // outward, primitive integer vector
  Rational offset;                // normal . x == offset on the face
  int drop_axis = 2;              // the 2-D view drops this coordinate (largest |normal|)
  Vec3 box_lo, box_hi;
  std::array<double, 3> approx_normal{};  // nearest doubles, for plane_side's filter
  double approx_offset = 0;
  bool exact_doubles = false;  // approx_normal and approx_offset are exact
};

struct Solid {
  std::string name;
  std::string source;
  std::vector<Vec3> vertices;
  std::vector<std::array<double, 3>> approx_vertices;  // nearest doubles of `vertices`
  std::vector<bool> exact_vertices;                    // approx_vertices[v] is vertices[v] exactly
  std::vector<SolidFace> faces;
  // The real edges (distinct, undirected): where the surface bends; see check_closed.
  std::vector<std::array<std::size_t, 2>> edges;
  // Outward-rounded double boxes of `edges` and `faces`, for the broad phases.
  std::vector<OuterBox> edge_boxes, face_boxes;
  Vec3 box_lo, box_hi;
  std::vector<Note> notes;  // repairs made
};

// Thrown for meshes that cannot be a solid's boundary; what() names the
// part, point() the exact point it names (empty if none).
class MeshError : public std::runtime_error {
 public:
  explicit MeshError(const std::string& what, Vector point = {}) : std::runtime_error(what), point_(std::move(point)) {}
  MeshError(const std::string& what, const Vec3& point) : MeshError(what, to_vector(point)) {}
  const Vector& point() const { return point_; }

 private:
  Vector point_;
};

// A part's mesh over its distinct points (equal vertices merged), each face
// as a loop without repeated consecutive vertices; faces of zero area (fewer
// than three vertices or a zero Newell normal) are left out and counted.
// make_solid and the tolerance mode both start from it. Throws MeshError for
// a vertex index out of range.
struct MergedMesh {
  std::vector<Vec3> points;
  std::vector<std::size_t> input_vertex;  // an input index of each point
  std::vector<std::vector<std::size_t>> loops;
  std::vector<std::size_t> input_face;  // of each loop
  std::size_t merged_vertices = 0;      // input vertices that repeated an earlier one
  std::size_t dropped_faces = 0;
};

MergedMesh merge_equal_vertices(const PartMesh& mesh);

// The sum of the loop's edge cross products: twice its area vector.
Vec3 newell_normal(const std::vector<Vec3>& points, const std::vector<std::size_t>& loop);

Solid make_solid(const PartMesh& mesh);

// p (on f's plane) lies in the closed polygon f.
bool face_contains(const Solid& solid, const SolidFace& f, const Vec3& p);
// The same with p's view in f's plane (project(p, f.drop_axis) or better).
bool face_contains(const Solid& solid, const SolidFace& f, const Vec3& p, const Point2& q);

// For p in the closed face f and a direction x in f's plane: whether p + e x
// lies in f's relative interior for all small e > 0; nullopt when p + e x
// runs along f's boundary (x is along an edge of f through p).
std::optional<bool> face_interior_along(const Solid& solid, const SolidFace& f, const Vec3& p, const Vec3& x);
// The same with p's view in f's plane (project(p, f.drop_axis) or better).
std::optional<bool> face_interior_along(const Solid& solid, const SolidFace& f, const Vec3& p, const Point2& q,
                                        const Vec3& x);

// Sign of normal . v - offset for vertex v of `solid` and a face f (of any
// solid): a double evaluation decides when its error bound
// allows, else the exact one.
int plane_side(const SolidFace& f, const Solid& solid, std::size_t v);

enum class Location { inside, outside, boundary };
// Exact point location by ray parity (rays that graze edges are replaced).
Location locate(const Solid& solid, const Vec3& q);

}  // namespace interlock
