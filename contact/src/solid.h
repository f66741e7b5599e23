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
#include <vector>

#include "broad_phase.h"
#include "exact3.h"
#include "interlock/model/mesh.h"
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
  std::vector<bool> exact_vertices;                     // approx_vertices[v] is vertices[v] exactly
  std::vector<SolidFace> faces;
  // The real edges (distinct, undirected): where the surface bends; see check_closed.
  std::vector<std::array<std::size_t, 2>> edges;
  // Outward-rounded double boxes of `edges` and `faces`, for the broad phases.
  std::vector<OuterBox> edge_boxes, face_boxes;
  Vec3 box_lo, box_hi;
  std::vector<std::string> notes;  // repairs made, one line each
};

// Thrown for meshes that cannot be a solid's boundary; what() names the part.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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
