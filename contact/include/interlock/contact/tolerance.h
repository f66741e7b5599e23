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
// Method (deterministic; what it did is listed in ToleranceReport):
//  1. Per part, vertices with equal coordinates are merged, repeated
//     consecutive vertices and faces of zero area dropped (as the exact
//     analysis does). A T-junction whose vertex lies within EPS of an edge
//     that no neighbouring face matches is closed by inserting the vertex
//     into that edge, so that the faces on both sides share it and it moves
//     with both.
//  2. Every face is triangulated (exact ear clipping in its projection along
//     the axis its normal is largest on): triangles stay planar wherever
//     their vertices go, and the surface stays closed.
//  3. Two triangles of DIFFERENT parts touch when, in floating point (this
//     is the tolerance decision itself):
//       - their outward normals are opposite within max_angle: the angle
//         between one normal and the reverse of the other is at most
//         max_angle (faces tilted against each other by more never snap,
//         however close they are);
//       - their projections onto the first one's plane overlap with
//         positive area; and
//       - over that overlap, the second one's plane lies within EPS of the
//         first one's, on either side (a gap or an overlap of at most EPS).
//  4. Clusters (union-find) of touching triangles and of triangles of the
//     same part that share a vertex, face the same way within max_angle and
//     each lie within EPS of the other's plane. Each cluster that contains a
//     touching pair gets one exact plane: if all its vertices lie exactly on
//     one plane already, that plane (nothing moves); otherwise the
//     area-weighted mean plane, rounded to the coarsest integer normal that
//     tilts it by at most EPS/64 over the cluster and an offset on the
//     coarsest dyadic grid that shifts it by at most EPS/128 (so that
//     coordinates stay small: a nearly axis-parallel plane becomes exactly
//     axis-parallel, z = 1.000000001 becomes z = 1).
//  5. Every vertex on triangles of k clusters moves to the nearest point of
//     the intersection of their planes (exact orthogonal projection). If at
//     some vertex these planes have no common point, or it is farther than
//     max_move_factor * EPS, and two of its clusters there face the same way
//     within max_angle (one surface bent by more than EPS, e.g. a face split
//     in two by rounded vertices), those two clusters are merged and steps 4
//     and 5 repeat; otherwise it is an error.
//  6. Each face is output as it was (with the vertices of step 1) if its
//     vertices are still exactly coplanar, otherwise as its triangles
//     (counted in triangulated_faces). Faces that were not exactly planar
//     (float noise) thus become triangles even where nothing moved.
//
// Choosing EPS: above the largest gap or overlap between faces meant to
// touch (the data's noise; the report's largest_gap and largest_overlap say
// what was found), and well below the smallest feature and the thinnest
// intended clearance. Too small an EPS leaves overlaps that the exact
// analysis rejects, or faces bent beyond it that step 5 cannot reconcile.
//
// Guarantees. The output meshes have the parts, names and sources of the
// input, exact rational coordinates and exactly planar faces; they are
// closed and consistently oriented if the input was, up to the T-junctions
// closed in step 1. Every pair of faces found touching lies on one exact
// plane. No vertex moves farther than max_move_factor * EPS. Exactly
// coplanar touching faces stay as they are, so exact input gives the same
// contacts as exact mode. Faces farther apart than EPS are left as they are:
// an overlap deeper than EPS stays an interpenetration, which the exact
// analysis reports naming both parts. Not guaranteed: moves (at most
// max_move_factor * EPS) may create or remove contacts elsewhere at that
// scale, and triangles much smaller than EPS may fold over.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "interlock/model/mesh.h"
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
  double largest_gap = 0;               // largest positive distance between two faces that were snapped together
  double largest_overlap = 0;           // largest penetration depth that was snapped away
  double largest_move = 0;              // largest vertex displacement
  // A human-readable account, one line each: a summary, one line per
  // snapped face pair (faces numbered from 1 in input order, with its gap or
  // overlap), one per plane (its equation, parts, vertices moved), then the
  // repairs (duplicated vertices merged, T-junctions closed, faces dropped,
  // clusters merged).
  std::vector<std::string> lines;
};

// The snapped meshes, in input order with the same names and sources, exact
// rationals (equal vertices of a part merged into one). Throws
// std::invalid_argument (what() one line, naming the part and vertex or
// face) when the snapping cannot be done consistently: a vertex on contact
// planes that have no common point (parallel, or four or more not through one
// point) or whose common point is farther than max_move_factor * EPS, when
// step 5 finds no clusters to merge there; a face whose projection cannot be
// triangulated; invalid options (distance <= 0, max_angle outside
// (0, pi/2), max_move_factor < 1).
std::vector<PartMesh> snap_to_tolerance(const std::vector<PartMesh>& parts, const ToleranceOptions& options,
                                        ToleranceReport& report);

}  // namespace interlock
