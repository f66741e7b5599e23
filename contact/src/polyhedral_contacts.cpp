#include "interlock/contact/polyhedral_contacts.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "boundary_intersection.h"
#include "broad_phase.h"
#include "contact_kinds.h"
#include "exact3.h"
#include "local_cone.h"
#include "plane_view.h"
#include "solid.h"

namespace interlock {
namespace {

using PointPlane3 = std::pair<Vec3, Vec3>;  // (point, normal)
using Alternative3 = std::vector<PointPlane3>;

bool point_plane_less(const PointPlane3& x, const PointPlane3& y) {
  if (lex_less(x.first, y.first)) return true;
  if (lex_less(y.first, x.first)) return false;
  return lex_less(x.second, y.second);
}
bool alternative_less(const Alternative3& x, const Alternative3& y) {
  return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(), point_plane_less);
}
bool alternatives_less(const std::vector<Alternative3>& x, const std::vector<Alternative3>& y) {
  return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(), alternative_less);
}

// A contact plane of a pair: the normal and the plane's offset normal . p.
struct PlaneKey {
  Vec3 normal;
  Rational offset;
  friend bool operator<(const PlaneKey& x, const PlaneKey& y) {
    if (lex_less(x.normal, y.normal)) return true;
    if (lex_less(y.normal, x.normal)) return false;
    return x.offset < y.offset;
  }
};

struct Point2 {
  Rational u, v;
  Vec3 point;
};

int drop_axis_of(const Vec3& n) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (n[k].abs() > n[axis].abs()) axis = k;
  return axis;
}

Rational turn(const Point2& o, const Point2& a, const Point2& b) {
  return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
}

// Vertices of the convex hull of coplanar points (strictly convex; one or
// two points for degenerate sets), counter-clockwise in the 2-D view.
std::vector<Point2> hull_2d(const std::vector<Vec3>& points, int drop_axis) {
  std::vector<Point2> p;
  for (const Vec3& x : points) p.push_back({x[(drop_axis + 1) % 3], x[(drop_axis + 2) % 3], x});
  std::sort(p.begin(), p.end(),
            [](const Point2& a, const Point2& b) { return a.u < b.u || (a.u == b.u && a.v < b.v); });
  p.erase(std::unique(p.begin(), p.end(), [](const Point2& a, const Point2& b) { return a.u == b.u && a.v == b.v; }),
          p.end());
  if (p.size() <= 2) return p;
  std::vector<Point2> hull(2 * p.size());
  std::size_t k = 0;
  for (const Point2& x : p) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], x).sign() <= 0) --k;
    hull[k++] = x;
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], p[i]).sign() <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool in_hull(const std::vector<Point2>& hull, const Vec3& x, int drop_axis) {
  const Point2 q{x[(drop_axis + 1) % 3], x[(drop_axis + 2) % 3], x};
  if (hull.size() == 1) return hull[0].u == q.u && hull[0].v == q.v;
  if (hull.size() == 2) {
    if (!turn(hull[0], hull[1], q).is_zero()) return false;
    const Rational along = (q.u - hull[0].u) * (hull[1].u - hull[0].u) + (q.v - hull[0].v) * (hull[1].v - hull[0].v);
    const Rational length =
        (hull[1].u - hull[0].u) * (hull[1].u - hull[0].u) + (hull[1].v - hull[0].v) * (hull[1].v - hull[0].v);
    return along.sign() >= 0 && along <= length;
  }
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (turn(hull[i], hull[(i + 1) % hull.size()], q).sign() < 0) return false;
  return true;
}

// The local cones of every solid at the points queried so far, shared by
// the pairs on all threads: a vertex of a part often touches several
// neighbours, and its cone depends only on the part and the point. Entries
// are never erased, and std::map keeps an element in place while others
// are inserted, so a returned reference stays valid.
class LocalConeCache {
 public:
  explicit LocalConeCache(std::size_t solids) : shards_(solids) {}

  const LocalCone& at(const Solid& solid, std::size_t index, const Vec3& p, const std::vector<std::size_t>& faces) {
    Shard& shard = shards_[index];
    {
      const std::lock_guard<std::mutex> lock(shard.mutex);
      const auto it = shard.cones.find(p);
      if (it != shard.cones.end()) return it->second;
    }
    LocalCone cone = local_cone(solid, p, faces);  // outside the lock; throws are not cached
    const std::lock_guard<std::mutex> lock(shard.mutex);
    return shard.cones.emplace(p, std::move(cone)).first->second;
  }

 private:
  struct Shard {
    std::mutex mutex;
    std::map<Vec3, LocalCone, Vec3Less> cones;
  };
  std::vector<Shard> shards_;  // one per solid
};

struct PendingUnion {
  std::vector<Alternative3> alternatives;
  UnionContactNote note;
};

class PairAnalysis {
 public:
  PairAnalysis(const Solid& a, const Solid& b, std::size_t ia, std::size_t ib, ContactBound bound,
               LocalConeCache& cones)
      : a_(a), b_(b), bound_(bound), cones_(cones) {
    summary_.moving = ia;
    summary_.fixed = ib;
  }

  void analyse(const BoundaryIntersection& set) {
    std::vector<Vec3> queries = set.points;
    for (const std::array<Vec3, 2>& s : set.segments) queries.push_back(Rational(1, 2) * (s[0] + s[1]));
    const std::vector<std::vector<std::size_t>> faces_a = faces_containing(a_, queries);
    const std::vector<std::vector<std::size_t>> faces_b = faces_containing(b_, queries);
    summary_.kinds = contact_kinds(a_, b_, set, faces_a, faces_b);
    summary_.kinds_recorded = true;
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const LocalConstraint c = constraint_at(queries[q], faces_a[q], faces_b[q]);
      if (q < set.points.size()) {
        add_point(queries[q], c);
      } else {
        add_segment(set.segments[q - set.points.size()], c);
      }
    }
  }

  // Appends the pair's rows and union contacts.
  void emit(ContactAnalysis& out) {
    std::map<PlaneKey, std::vector<Point2>> hulls;
    for (const auto& [key, points] : regular_) {
      std::vector<Point2>& hull = hulls[key] = hull_2d(points, drop_axis_of(key.normal));
      for (const Point2& h : hull)
        out.assembly.contacts.push_back({summary_.moving, summary_.fixed, to_vector(h.point), to_vector(key.normal)});
      summary_.contacts += hull.size();
    }
    summary_.planes = hulls.size();
    const auto implied = [&](const Alternative3& alternative) {
      return std::all_of(alternative.begin(), alternative.end(), [&](const PointPlane3& pp) {
        const auto it = hulls.find({pp.second, dot(pp.second, pp.first)});
        return it != hulls.end() && in_hull(it->second, pp.first, drop_axis_of(pp.second));
      });
    };
    const auto contains = [](const Alternative3& big, const Alternative3& small) {
      return std::includes(big.begin(), big.end(), small.begin(), small.end(), point_plane_less);
    };
    // Alternatives are made an antichain (X or (X and Y) is X); identical
    // unions merge (a segment's note wins: the bound matters); a union
    // implied by another one (each of the other's alternatives contains one
    // of its alternatives) is dropped. Distinct antichains never imply each
    // other both ways, so no two unions drop each other.
    std::map<std::vector<Alternative3>, UnionContactNote, decltype(&alternatives_less)> merged(&alternatives_less);
    for (PendingUnion& u : unions_) {
      for (Alternative3& alternative : u.alternatives)
        std::sort(alternative.begin(), alternative.end(), point_plane_less);
      std::sort(u.alternatives.begin(), u.alternatives.end(), alternative_less);
      u.alternatives.erase(std::unique(u.alternatives.begin(), u.alternatives.end()), u.alternatives.end());
      std::vector<Alternative3> antichain;
      for (const Alternative3& a : u.alternatives)
        if (std::none_of(u.alternatives.begin(), u.alternatives.end(),
                         [&](const Alternative3& b) { return b != a && contains(a, b); }))
          antichain.push_back(a);
      u.alternatives = std::move(antichain);
      if (std::any_of(u.alternatives.begin(), u.alternatives.end(), implied)) continue;
      const auto [it, added] = merged.emplace(u.alternatives, u.note);
      if (!added && u.note.from_segment && !it->second.from_segment) it->second = u.note;
    }
    const auto implies = [&](const std::vector<Alternative3>& u1, const std::vector<Alternative3>& u2) {
      return std::all_of(u1.begin(), u1.end(), [&](const Alternative3& a1) {
        return std::any_of(u2.begin(), u2.end(), [&](const Alternative3& a2) { return contains(a1, a2); });
      });
    };
    std::vector<std::pair<std::vector<Alternative3>, UnionContactNote>> kept;
    for (const auto& [alternatives, note] : merged) {
      const bool dominated = std::any_of(merged.begin(), merged.end(), [&](const auto& other) {
        return other.first != alternatives && implies(other.first, alternatives);
      });
      if (!dominated) kept.emplace_back(alternatives, note);
    }
    std::sort(kept.begin(), kept.end(),
              [](const auto& x, const auto& y) { return alternatives_less(x.first, y.first); });
    for (auto& [alternatives, note] : kept) {
      UnionContact contact{summary_.moving, summary_.fixed, {}};
      for (const Alternative3& alternative : alternatives) {
        std::vector<PointPlane> conjunction;
        for (const auto& [point, normal] : alternative) conjunction.push_back({to_vector(point), to_vector(normal)});
        contact.alternatives.push_back(std::move(conjunction));
      }
      out.assembly.union_contacts.push_back(std::move(contact));
      out.union_notes.push_back(std::move(note));
    }
    summary_.union_contacts = kept.size();
    if (summary_.contacts + summary_.union_contacts > 0) out.pairs.push_back(summary_);
  }

 private:
  std::string names() const { return "\"" + a_.name + "\" / \"" + b_.name + "\""; }

  UnionContactNote note(bool from_segment, std::size_t planes, const UnionContactPlace& place) const {
    return {UnionContactNote::Source::meshes, summary_.moving, summary_.fixed, from_segment, planes, {place}};
  }

  // For each query point, the faces of `solid` that contain it.
  static std::vector<std::vector<std::size_t>> faces_containing(const Solid& solid, const std::vector<Vec3>& queries) {
    std::vector<OuterBox> point_boxes;
    std::vector<Doubles3> doubles;  // once per point for all its faces' views
    for (const Vec3& q : queries) {
      point_boxes.push_back(outer_box(q, q));
      doubles.push_back(doubles_of(q));
    }
    std::vector<std::vector<std::size_t>> out(queries.size());
    for (const auto& [q, f] : overlapping_pairs(point_boxes, solid.face_boxes)) {
      const SolidFace& face = solid.faces[f];
      if (dot(face.normal, queries[q]) == face.offset &&
          face_contains(solid, face, queries[q], project(queries[q], doubles[q], face.drop_axis)))
        out[q].push_back(f);
    }
    return out;
  }

  LocalConstraint constraint_at(const Vec3& p, const std::vector<std::size_t>& faces_a,
                                const std::vector<std::size_t>& faces_b) const {
    try {
      const LocalCone& moving = cones_.at(a_, summary_.moving, p, faces_a);
      const LocalCone& fixed = cones_.at(b_, summary_.fixed, p, faces_b);
      LocalConstraint c = local_constraint(moving, fixed);
      if (c.overlap) throw overlap_error(p, *c.overlap, faces_a, faces_b);
      return c;
    } catch (const MeshError& e) {
      throw ContactError(e.what(), e.point());
    }
  }

  void add_point(const Vec3& p, const LocalConstraint& c) {
    (c.unions.empty() ? summary_.regular_points : summary_.degenerate_points) += 1;
    for (const Vec3& n : c.regular) regular_[{n, dot(n, p)}].push_back(p);
    for (const std::vector<Vec3>& u : c.unions) {
      PendingUnion pending;
      for (const Vec3& n : u) pending.alternatives.push_back({{p, n}});
      pending.note = note(false, u.size(), UnionContactPlace::point(p));
      unions_.push_back(std::move(pending));
    }
  }

  void add_segment(const std::array<Vec3, 2>& s, const LocalConstraint& c) {
    (c.unions.empty() ? summary_.regular_segments : summary_.degenerate_segments) += 1;
    for (const Vec3& n : c.regular)
      for (const Vec3& q : s) regular_[{n, dot(n, q)}].push_back(q);
    for (const std::vector<Vec3>& u : c.unions) add_segment_union(s, u);
  }

  // A point inside both parts near p, along the common interior direction
  // d, and the overlap's depth there: how far the point where p + t d
  // first leaves a part lies from the planes of the faces through p (the
  // least positive distance; the exit's distance from p if none).
  ContactError overlap_error(const Vec3& p, const Vec3& d, const std::vector<std::size_t>& faces_a,
                             const std::vector<std::size_t>& faces_b) const {
    const Rational exit = std::min(first_exit(a_, p, d), first_exit(b_, p, d));
    double depth = exit.to_double() * std::sqrt(dot(d, d).to_double());
    for (const auto& [solid, faces] : {std::pair{&a_, &faces_a}, std::pair{&b_, &faces_b}})
      for (const std::size_t f : *faces) {
        const Vec3& n = solid->faces[f].normal;
        const double across = exit.to_double() * std::fabs(dot(n, d).to_double()) / std::sqrt(dot(n, n).to_double());
        if (across > 0) depth = std::min(depth, across);
      }
    char deep[64];
    std::snprintf(deep, sizeof deep, "; they overlap ~%.3g deep there", depth);
    Rational scale(1);
    for (const Rational& x : d) scale = std::max(scale, x.abs());
    Rational step = Rational(1) / scale;
    for (int halvings = 0; halvings < 200; ++halvings, step /= Rational(2)) {
      const Vec3 q = p + step * d;
      if (locate(a_, q) == Location::inside && locate(b_, q) == Location::inside)
        return ContactError("parts " + names() + " overlap: the point " + to_decimal_text(q) + " is inside both" + deep,
                            to_vector(q));
    }
    return ContactError(
        "parts " + names() + " overlap near " + to_decimal_text(p) + " in direction " + to_decimal_text(d) + deep,
        to_vector(p));
  }

  // The smallest t > 0 where p + t d meets the boundary of s (p is on it, d
  // points into s).
  static Rational first_exit(const Solid& s, const Vec3& p, const Vec3& d) {
    std::optional<Rational> best;
    for (const SolidFace& f : s.faces) {
      const Rational along = dot(f.normal, d);
      if (along.is_zero()) continue;
      const Rational t = (f.offset - dot(f.normal, p)) / along;
      if (t.sign() <= 0 || (best && *best <= t)) continue;
      if (face_contains(s, f, p + t * d)) best = t;
    }
    if (!best) throw std::logic_error("overlap: a ray into part \"" + s.name + "\" never leaves it");
    return *best;
  }

  void add_segment_union(const std::array<Vec3, 2>& s, const std::vector<Vec3>& u) {
    if (bound_ == ContactBound::inner) {
      PendingUnion pending;
      for (const Vec3& n : u) pending.alternatives.push_back({{s[0], n}, {s[1], n}});
      pending.note = note(true, u.size(), UnionContactPlace::segment(s[0], s[1], bound_, s[0]));
      unions_.push_back(std::move(pending));
      return;
    }
    for (const Vec3& q : s) {
      PendingUnion pending;
      for (const Vec3& n : u) pending.alternatives.push_back({{q, n}});
      pending.note = note(true, u.size(), UnionContactPlace::segment(s[0], s[1], bound_, q));
      unions_.push_back(std::move(pending));
    }
  }

  const Solid& a_;
  const Solid& b_;
  ContactBound bound_;
  LocalConeCache& cones_;
  PairSummary summary_;
  std::map<PlaneKey, std::vector<Vec3>> regular_;
  std::vector<PendingUnion> unions_;
};

std::vector<Solid> make_solids(const std::vector<PartMesh>& parts, std::vector<Note>& notes) {
  std::vector<Solid> solids;
  for (const PartMesh& part : parts) {
    try {
      solids.push_back(make_solid(part));
    } catch (const MeshError& e) {
      throw ContactError(e.what(), e.point());
    }
    notes.insert(notes.end(), solids.back().notes.begin(), solids.back().notes.end());
  }
  return solids;
}

// The analysis of one pair of parts whose boxes overlap.
struct PairOutput {
  ContactAnalysis rows;  // only the pair's contacts, unions, notes and summary
  bool touching = false;
  std::size_t points = 0, segments = 0;
  std::exception_ptr error;
};

PairOutput analyse_pair(const std::vector<Solid>& solids, std::size_t i, std::size_t j, ContactBound bound,
                        LocalConeCache& cones) {
  PairOutput out;
  const BoundaryIntersection set = boundary_intersection(solids[i], solids[j]);
  if (set.points.empty()) {
    // Boundaries apart: the parts are disjoint unless one holds the other.
    for (const auto& [inner, outer] : {std::pair{i, j}, std::pair{j, i}})
      if (locate(solids[outer], solids[inner].vertices[0]) == Location::inside)
        throw ContactError("parts \"" + solids[inner].name + "\" and \"" + solids[outer].name + "\" overlap: \"" +
                               solids[inner].name + "\" lies inside \"" + solids[outer].name + "\" (its vertex " +
                               to_decimal_text(solids[inner].vertices[0]) + " is inside)",
                           to_vector(solids[inner].vertices[0]));
    return out;
  }
  out.touching = true;
  out.points = set.points.size();
  out.segments = set.segments.size();
  PairAnalysis pair(solids[i], solids[j], i, j, bound, cones);
  pair.analyse(set);
  pair.emit(out.rows);
  return out;
}

// The solid's faces grouped by the connected piece of the surface they
// lie on (faces joined where they share a vertex), each as a mesh named
// after the part and its shell's number; an empty list for one shell.
std::vector<PartMesh> shells_of(const Solid& solid) {
  std::vector<std::size_t> parent(solid.vertices.size());
  for (std::size_t v = 0; v < parent.size(); ++v) parent[v] = v;
  const auto root = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const SolidFace& f : solid.faces)
    for (const std::size_t v : f.loop) parent[root(v)] = root(f.loop[0]);
  std::map<std::size_t, std::size_t> shell_of_root;
  std::vector<PartMesh> shells;
  std::vector<std::map<std::size_t, std::size_t>> index_in_shell;
  for (const SolidFace& f : solid.faces) {
    const auto [it, added] = shell_of_root.emplace(root(f.loop[0]), shells.size());
    if (added) {
      shells.emplace_back();
      shells.back().name = solid.name + " shell " + std::to_string(shells.size());
      shells.back().source = solid.source;
      index_in_shell.emplace_back();
    }
    PartMesh& shell = shells[it->second];
    std::vector<std::size_t> loop;
    for (const std::size_t v : f.loop) {
      const auto [at, fresh] = index_in_shell[it->second].emplace(v, shell.vertices.size());
      if (fresh) shell.vertices.push_back(solid.vertices[v]);
      loop.push_back(at->second);
    }
    shell.faces.push_back(std::move(loop));
  }
  if (shells.size() < 2) return {};
  return shells;
}

// Six times the volume a shell's faces enclose as oriented (negative: a
// cavity's wall, the faces being the part's outward ones).
Rational enclosed_volume6(const PartMesh& shell) {
  Rational volume6;
  for (const std::vector<std::size_t>& f : shell.faces)
    for (std::size_t i = 1; i + 1 < f.size(); ++i)
      volume6 += dot(shell.vertices[f[0]], cross(shell.vertices[f[i]], shell.vertices[f[i + 1]]));
  return volume6;
}

// A part whose surface has several shells is a union of bodies only if
// the bodies do not overlap: each pair of shells that enclose volume (not
// cavities' walls) is analysed as two parts, and an overlap is an error.
// (A cavity reaching out of its body is not detected here, nor are shells
// that are closed only together.)
void check_shells_apart(const Solid& solid) {
  std::vector<Solid> bodies;
  for (const PartMesh& shell : shells_of(solid))
    if (enclosed_volume6(shell).sign() > 0) try {
        bodies.push_back(make_solid(shell));
      } catch (const MeshError&) {
        return;  // closed only together with another shell (edges along one line): nothing to compare
      }
  if (bodies.size() < 2) return;
  std::vector<OuterBox> boxes;
  for (const Solid& s : bodies) boxes.push_back(outer_box(s.box_lo, s.box_hi));
  LocalConeCache cones(bodies.size());
  for (const auto& [i, j] : overlapping_pairs(boxes)) {
    try {
      analyse_pair(bodies, i, j, ContactBound::outer, cones);
    } catch (const ContactError& e) {
      throw ContactError("part \"" + solid.name + "\" (" + solid.source + "): its shells overlap: " + e.what(),
                         e.point());
    }
  }
}

}  // namespace

ContactAnalysis polyhedral_contacts(const std::vector<PartMesh>& parts, const PolyhedralContactOptions& options) {
  ContactAnalysis out;
  out.assembly.ambient = 3;
  for (const PartMesh& part : parts) out.assembly.parts.push_back(part.name);
  const std::vector<Solid> solids = make_solids(parts, out.notes);
  for (const Solid& s : solids) check_shells_apart(s);
  std::vector<OuterBox> boxes;
  for (const Solid& s : solids) boxes.push_back(outer_box(s.box_lo, s.box_hi));
  const std::vector<std::pair<std::size_t, std::size_t>> candidates = overlapping_pairs(boxes);

  // Pairs are independent: analyse them on every core, then merge in pair
  // order, so that the output (and the first error) does not depend on the
  // threads.
  std::vector<PairOutput> results(candidates.size());
  LocalConeCache cones(solids.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  const auto work = [&] {
    for (std::size_t k; (k = next++) < candidates.size();) {
      try {
        results[k] = analyse_pair(solids, candidates[k].first, candidates[k].second, options.bound, cones);
      } catch (...) {
        results[k].error = std::current_exception();
      }
      const std::size_t finished = ++done;
      if (options.progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(finished, candidates.size());
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), 8);
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads && t < candidates.size(); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();

  std::size_t touching = 0, points = 0, segments = 0;
  for (PairOutput& r : results) {
    if (r.error) std::rethrow_exception(r.error);
    touching += r.touching;
    points += r.points;
    segments += r.segments;
    ContactSet& a = r.rows.assembly;
    out.assembly.contacts.insert(out.assembly.contacts.end(), a.contacts.begin(), a.contacts.end());
    out.assembly.union_contacts.insert(out.assembly.union_contacts.end(), a.union_contacts.begin(),
                                       a.union_contacts.end());
    out.union_notes.insert(out.union_notes.end(), r.rows.union_notes.begin(), r.rows.union_notes.end());
    out.pairs.insert(out.pairs.end(), r.rows.pairs.begin(), r.rows.pairs.end());
  }
  out.counts = {{"parts", parts.size()},
                {"box_overlapping_pairs", candidates.size()},
                {"touching_pairs", touching},
                {"contact_points_analysed", points},
                {"contact_segments_analysed", segments},
                {"point_contacts", out.assembly.contacts.size()},
                {"union_contacts", out.assembly.union_contacts.size()}};
  return out;
}

}  // namespace interlock
