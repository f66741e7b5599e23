// Tolerance mode: snapping float meshes whose touching faces are not exactly
// coplanar (CAD exports, scans) so that the exact contact analysis can run.
//
// Exact mode (the default) takes every coordinate as given: two faces touch
// only if they are exactly coplanar, a gap of 1e-9 is a gap and an overlap of
// 1e-9 is an interpenetration. Tolerance mode, asked for explicitly with a
// distance EPS, decides once, in floating point, which faces of different
// parts touch, moves their vertices onto common exact planes, and hands the
// resulting exact meshes to the exact analysis; every decision after that is
// exact again. Nothing here runs unless asked for.
//
// Method (deterministic; every step is reported in ToleranceReport):
//  1. Per part, vertices with equal coordinates are merged, repeated
//     consecutive vertices and faces of zero area dropped (as the exact
//     analysis does). T-junctions whose vertex lies within EPS of an edge
//     that no neighbouring face matches are closed by inserting the vertex
//     into that edge, so that it moves with the face.
//  2. Every face is triangulated (exact ear clipping in its projection along
//     the axis its normal is largest on): triangles stay planar wherever
//     their vertices go, and the surface stays closed.
//  3. Two triangles of DIFFERENT parts touch when (floating point, the
//     tolerance decision itself):
//       - their outward normals are opposite within `max_angle` (the angle
//         between one normal and the reverse of the other is at most
//         max_angle),
//       - every vertex of each lies within EPS of the other's plane, and
//       - their projections onto the first one's plane overlap with
//         positive area.
//     Faces tilted against each other by more than max_angle never snap,
//     however close they are.
//  4. Clusters (union-find): touching triangles, and triangles of the same
//     part that share a vertex, have the same orientation within max_angle
//     and lie within EPS of each other's plane. Each cluster containing a
//     touching pair gets one exact plane: if all its vertices already lie
//     exactly on one plane, that plane (nothing moves); otherwise the
//     area-weighted mean plane, rounded to the simplest integer normal and
//     dyadic offset that are within EPS/64 of it over the cluster (so that
//     coordinates stay small: a nearly axis-parallel plane becomes exactly
//     axis-parallel).
//  5. Every vertex on triangles of k clusters moves to the nearest point of
//     the intersection of their planes (exact orthogonal projection).
//  6. Each original face is output as it was if its vertices are still
//     exactly coplanar, otherwise as its triangles (counted in
//     triangulated_faces). Faces that were not planar exactly (float noise)
//     thus become triangles even if nothing moved.
//
// Guarantees. The output meshes have the parts, names and sources of the
// input, exact rational coordinates, planar faces, and are closed and
// consistently oriented whenever the input was (up to T-junctions closed in
// step 1). Every snapped pair of faces lies on one exact plane. No vertex
// moves by more than max_move_factor * EPS (otherwise std::invalid_argument).
// Faces farther apart than EPS are left as they are: an overlap deeper than
// EPS therefore stays an interpenetration, which the exact analysis reports
// naming both parts. Not guaranteed: triangles much smaller than EPS may fold
// over when their vertices move.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "interlock/contact/mesh.h"
#include "interlock/kernel/rational.h"

namespace interlock {

struct ToleranceOptions {
  Rational distance;            // EPS > 0, in model units
  double max_angle = 0.01;      // radians: faces whose (opposite) normals differ by more never snap
  double max_move_factor = 10;  // a vertex moving farther than this times EPS is an error
};

struct ToleranceReport {
  Rational distance;
  double max_angle = 0;
  std::size_t contact_planes = 0;       // clusters given a common exact plane
  std::size_t snapped_face_pairs = 0;   // pairs of input faces of different parts found touching
  std::size_t moved_vertices = 0;       // distinct vertices (after merging equal ones) that moved
  std::size_t t_junction_vertices = 0;  // vertices inserted into face edges (step 1)
  std::size_t triangulated_faces = 0;   // input faces output as triangles (non-planar, or bent by moves)
  double largest_gap = 0;      // largest positive distance between two faces that were snapped together
  double largest_overlap = 0;  // largest penetration depth that was snapped away
  double largest_move = 0;     // largest vertex displacement
  // A human-readable account, one line each: one per snapped face pair
  // (faces numbered from 1 in input order), one per plane, and the repairs.
  std::vector<std::string> lines;
};

// The snapped meshes, in input order with the same names and sources, exact
// rationals (equal vertices of a part merged into one). Throws
// std::invalid_argument (what() one line, naming the part and vertex or
// face) when the snapping cannot be done consistently: a vertex on contact
// planes that have no common point (parallel, or four or more not through one
// point), a vertex that would move by more than max_move_factor * EPS, a face
// whose projection cannot be triangulated, or invalid options (distance <= 0,
// max_angle outside (0, pi/2), max_move_factor < 1).
std::vector<PartMesh> snap_to_tolerance(const std::vector<PartMesh>& parts, const ToleranceOptions& options,
                                        ToleranceReport& report);

}  // namespace interlock
