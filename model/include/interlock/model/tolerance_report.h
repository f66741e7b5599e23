// What tolerance mode did to the meshes (contact/tolerance.h), as data: the
// normal clusters and planes it snapped to, the relations it changed, the
// repairs per part and the largest changes. The CLI renders it.
#pragma once

#include <cstddef>
#include <vector>

#include "interlock/kernel/linear_algebra.h"
#include "interlock/kernel/rational.h"

namespace interlock {

// What snapping changed between two input faces (parts and faces are input
// indices).
enum class ToleranceChange {
  made_parallel,    // two faces in one normal cluster, on different planes; before: the angle (radians)
  made_coplanar,    // two faces put on one plane; before: their distance along the normal
  gap_closed,       // touching faces of different parts; before: the largest gap
  overlap_removed,  // touching faces of different parts; before: the largest penetration
  moved_onto_face,  // a vertex of part_b (face_b: one of its faces) moved onto face_a of part_a; before: its distance
};

const char* to_string(ToleranceChange change);  // "made_parallel", ...

struct ToleranceRelation {
  ToleranceChange change = ToleranceChange::made_coplanar;
  std::size_t part_a = 0, face_a = 0, part_b = 0, face_b = 0;
  double before = 0;
};

struct NormalCluster {
  Vector normal;                    // exact direction shared by the cluster's faces, world frame, primitive integer
  std::size_t faces = 0;            // input faces in the cluster
  std::size_t planes = 0;           // distinct planes of the cluster
  bool given = false;               // its faces had exactly this direction already
  double largest_angle_change = 0;  // radians, over its faces
};

struct TolerancePlane {
  std::size_t cluster = 0;  // index into normal_clusters
  Vector normal;            // normal . x = offset, world frame (a multiple of the cluster's normal)
  Rational offset;
  std::vector<std::size_t> parts;    // parts with faces on it, sorted
  std::size_t faces = 0;             // input faces on it
  bool touching = false;             // faces of different parts touch on it
  bool given = false;                // all its vertices lay exactly on it already
  double largest_offset_change = 0;  // largest distance of a face's mean plane from it
  std::size_t moved_vertices = 0;    // vertices moved onto it
};

struct PartRepairs {
  std::size_t part = 0;
  std::size_t merged_vertices = 0;    // duplicated vertices (equal coordinates) merged
  std::size_t inserted_vertices = 0;  // T-junctions closed (step 1)
  std::size_t dropped_faces = 0;      // faces of zero area dropped
};

struct ToleranceReport {
  Rational distance;
  double max_angle = 0;
  bool rotated_frame = false;  // directions were snapped in a rotated frame (step 3)
  // With rotated_frame: that frame exactly, world = rotation * p + origin
  // (rotation as rows, exactly orthogonal); empty otherwise.
  std::vector<Vector> frame_rotation;
  Vector frame_origin;
  std::vector<NormalCluster> normal_clusters;
  std::vector<TolerancePlane> planes;
  std::vector<ToleranceRelation> changes;
  std::vector<PartRepairs> repairs;     // parts that needed one
  std::size_t contact_planes = 0;       // planes on which faces of different parts touch
  std::size_t snapped_face_pairs = 0;   // pairs of input faces of different parts found touching
  std::size_t moved_vertices = 0;       // distinct vertices (after merging equal ones) that moved
  std::size_t t_junction_vertices = 0;  // vertices inserted into face edges (step 1)
  std::size_t triangulated_faces = 0;   // input faces output as triangles (non-planar, or bent by moves)
  double largest_gap = 0;               // largest positive distance between two faces that were snapped together
  double largest_overlap = 0;           // largest penetration depth that was snapped away
  double largest_move = 0;              // largest vertex displacement
  double largest_angle_change = 0;      // largest turn of a face's normal (radians)
  double largest_offset_change = 0;     // largest shift of a face's mean plane
};

}  // namespace interlock
