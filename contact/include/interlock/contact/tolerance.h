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
//     the axis its normal is largest on). Facets: triangles of one part that
//     share a vertex, face the same way within max_angle and each lie within
//     EPS of the other's plane (a face, or a flat region split into faces).
//     Touching: two triangles of DIFFERENT parts whose outward normals are
//     opposite within max_angle, whose projections overlap with positive
//     area and whose planes lie within EPS of each other over that overlap
//     (a gap or an overlap of at most EPS). A facet with a touching triangle
//     is a contact facet.
//  3. Directions, across all parts: facets are clustered by normal (and its
//     opposite) within max_angle, largest facets first, each joining the
//     first cluster whose first facet's line it is within max_angle of.
//     Every facet of a cluster gets the same exact normal, so parallel faces
//     stay exactly parallel and opposite walls stay opposite. The frame: if
//     every cluster's mean direction is within its tilt bound (below) of an
//     integer vector with entries of at most 8 (or the cluster is exactly
//     one direction already), the model's own axes; otherwise, if two
//     clusters are perpendicular within max_angle, the frame they span, or
//     else (no right angles: wedges, tetrahedra) the frame that maps the
//     simplest pair of small integer vectors whose angle matches that of
//     the first cluster and the first one not parallel to it (within their
//     tilt bounds) onto those two, rounded to an exact rational rotation
//     (from an integer quaternion, so it is exactly orthogonal) when more
//     clusters are small integer vectors in it. All snapping below happens in that frame, with the
//     origin at the simplest point within EPS / 16 of the first vertex of
//     the first part, and the result is mapped back exactly: a rotated
//     design keeps one rotated frame, shared by all its parts, and its right
//     angles and incidences exactly. (Clusters are found through a grid of
//     max_angle over the unit vectors, not by comparing all pairs.)
//     Each cluster's exact normal is the integer vector with the smallest
//     largest entry whose direction is within min(max_angle, EPS / (8 r))
//     of the cluster's area-weighted mean (r: the largest distance of a
//     vertex from its facet's centroid), so a tilt moves no vertex by more
//     than EPS / 8; a cluster that is exactly one direction keeps it.
//  4. Offsets, per cluster: facets whose offsets along the cluster's normal
//     differ by at most EPS (sorted, in chains), facets that touch, and
//     facets of one part that share a vertex (one surface bent by rounded
//     vertices) form one plane; its offset is the simplest rational (the
//     smallest denominator) within EPS / 8 of the area-weighted mean, or the
//     exact offset if all its vertices lay on one such plane already. (The
//     shifts are kept small because where planes meet at small angles their
//     common point moves many times as far.)
//     Coplanar faces of different parts thus become one exact plane.
//  5. Vertices: each moves to the nearest point of the intersection of a
//     set of planes (exact orthogonal projection), the first of these sets
//     whose planes have a common point within max_move_factor * EPS: (a)
//     all its facets' planes plus the planes of other parts' facets it lies
//     within EPS of (seen along their normal, over the facet, and not
//     parallel to a facet of its own: contacts along lines and points, such
//     as a tail standing proud of its socket); (b) its contact facets' planes plus those; (c) all its
//     facets' planes; (d) its contact facets' planes. (Four or more planes
//     that met at a point in the design may no longer do so; touching
//     another part matters more than keeping a face of its own planar.) A
//     vertex with contact facets and no such set is an error; one without
//     stays as it was.
//  6. Each face is output as it was (with the vertices of step 1) if its
//     vertices are still exactly coplanar, otherwise as its triangles
//     (counted in triangulated_faces).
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
// closed in step 1. Faces of one cluster are exactly parallel and touching
// faces lie on one exact plane wherever step 5 kept all their vertices'
// planes (it drops only planes that no longer meet). No vertex moves farther than
// max_move_factor * EPS. Exact input whose clusters are each exactly one
// direction and whose planes are exact stays as it is, so it gives the same
// contacts as exact mode. An overlap deeper than EPS stays an
// interpenetration, which the exact analysis reports naming both parts. Not
// guaranteed: moves (at most max_move_factor * EPS) may create or remove
// contacts elsewhere at that scale, and triangles much smaller than EPS may
// fold over.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "interlock/kernel/rational.h"
#include "interlock/model/mesh.h"
#include "interlock/model/tolerance_report.h"

namespace interlock {

struct ToleranceOptions {
  Rational distance;            // EPS > 0, in model units
  double max_angle = 0.01;      // radians: faces whose (opposite) normals differ by more never snap
  double max_move_factor = 10;  // a vertex moving farther than this times EPS is an error
};

// The snapped meshes, in input order with the same names and sources, exact
// rationals (equal vertices of a part merged into one). Throws
// std::invalid_argument (what() one line, naming the part and vertex or
// face) when the snapping cannot be done consistently: a vertex on contact
// planes that have no common point (parallel, or four or more not through one
// point) or whose common point is farther than max_move_factor * EPS; a face
// whose projection cannot be triangulated; invalid options (distance <= 0,
// max_angle outside (0, pi/2), max_move_factor < 1).
std::vector<PartMesh> snap_to_tolerance(const std::vector<PartMesh>& parts, const ToleranceOptions& options,
                                        ToleranceReport& report);

}  // namespace interlock
