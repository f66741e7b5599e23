// Assemblies for tests: hand-made cases with answers known by reasoning, and
// seeded random generators (regular and degenerate).
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <string>

#include "interlock/model/contact_set.h"

namespace interlock::testing {

inline Vector ints(std::initializer_list<long> values) {
  Vector v;
  for (long x : values) v.emplace_back(x);
  return v;
}

inline void add_contact(ContactSet& a, std::size_t moving, std::size_t fixed, Vector point, Vector normal) {
  a.contacts.push_back(Contact{moving, fixed, std::move(point), std::move(normal)});
}

// Square A in a channel of B: walls left and right, a floor, and a union
// contact on top (vy <= 0, or vx - vy >= 0). Each alternative locks A, the
// regular contacts alone do not (A rises): a proof must choose.
inline ContactSet channel_with_union() {
  ContactSet a;
  a.ambient = 2;
  a.parts = {"A", "B"};
  add_contact(a, 0, 1, ints({0, 0}), ints({1, 0}));
  add_contact(a, 0, 1, ints({2, 0}), ints({-1, 0}));
  add_contact(a, 0, 1, ints({1, 0}), ints({0, 1}));
  a.union_contacts.push_back(
      UnionContact{0, 1, {{PointPlane{ints({1, 1}), ints({0, -1})}}, {PointPlane{ints({1, 1}), ints({1, -1})}}}});
  return a;
}

// Unit cube A (part 0) resting on table B (part 1).
inline ContactSet block_on_table() {
  ContactSet a;
  a.ambient = 3;
  a.parts = {"block", "table"};
  for (auto [x, y] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) add_contact(a, 0, 1, ints({x, y, 0}), ints({0, 0, 1}));
  return a;
}

// Square peg [-1,1]^2 x [0,3] in a closed-bottom hole of block H: it can only rise.
inline ContactSet peg_in_hole() {
  ContactSet a;
  a.ambient = 3;
  a.parts = {"peg", "holed_block"};
  for (long z : {0, 2}) {
    for (long t : {-1, 1}) {
      add_contact(a, 0, 1, ints({1, t, z}), ints({-1, 0, 0}));
      add_contact(a, 0, 1, ints({-1, t, z}), ints({1, 0, 0}));
      add_contact(a, 0, 1, ints({t, 1, z}), ints({0, -1, 0}));
      add_contact(a, 0, 1, ints({t, -1, z}), ints({0, 1, 0}));
    }
  }
  for (auto [x, y] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
    add_contact(a, 0, 1, ints({x, y, 0}), ints({0, 0, 1}));
  return a;
}

// Drawer [0,2]x[0,3]x[0,1] in a cabinet open towards +y: it slides out along +y only.
inline ContactSet drawer() {
  ContactSet a;
  a.ambient = 3;
  a.parts = {"drawer", "cabinet"};
  for (long y : {0, 3}) {
    for (long z : {0, 1}) {
      add_contact(a, 0, 1, ints({0, y, z}), ints({1, 0, 0}));   // left wall
      add_contact(a, 0, 1, ints({2, y, z}), ints({-1, 0, 0}));  // right wall
    }
    for (long x : {0, 2}) {
      add_contact(a, 0, 1, ints({x, y, 0}), ints({0, 0, 1}));   // floor
      add_contact(a, 0, 1, ints({x, y, 1}), ints({0, 0, -1}));  // top
    }
  }
  for (long x : {0, 2})
    for (long z : {0, 1}) add_contact(a, 0, 1, ints({x, 0, z}), ints({0, 1, 0}));  // back wall
  return a;
}

// Planar: square A in a frame made of B1 and B2 pinned together. Every
// translation is blocked; the rotation about the origin is free.
inline ContactSet rotation_only_planar() {
  ContactSet a;
  a.ambient = 2;
  a.parts = {"A", "B1", "B2"};
  // 2x the half-unit points so that coordinates stay integers: square [-2,2]^2.
  add_contact(a, 0, 2, ints({2, 1}), ints({-1, 0}));
  add_contact(a, 0, 1, ints({-2, -1}), ints({1, 0}));
  add_contact(a, 0, 1, ints({-1, 2}), ints({0, -1}));
  add_contact(a, 0, 2, ints({1, -2}), ints({0, 1}));
  // B1-B2: a pin (opposite normals) at (6,0) and (8,0): no relative motion.
  for (long x : {6, 8}) {
    add_contact(a, 1, 2, ints({x, 0}), ints({0, 1}));
    add_contact(a, 1, 2, ints({x, 0}), ints({0, -1}));
  }
  add_contact(a, 1, 2, ints({6, 0}), ints({1, 0}));
  add_contact(a, 1, 2, ints({6, 0}), ints({-1, 0}));
  return a;
}

struct RandomAssemblyOptions {
  std::size_t min_parts = 2, max_parts = 5;
  int ambient = 3;
  std::size_t max_contacts_per_pair = 4;
  bool degenerate = false;  // coplanar repeats, opposite normals, axis normals, lines/planes of motion
  std::size_t min_contacts_per_pair = 1;
  std::size_t extra_pairs = 0;  // pairs beyond the chain: this many, or if 0 a random number up to n
  long normal_range = 2;        // normal coordinates in [-r, r]; larger r, more distinct translation rows
  // Every normal of pair (i, j) lies within 45 degrees of a random axis of
  // C_ij, so (without `degenerate`) the cone keeps the 45-degree cone about
  // the axis however many contacts the pair has: benchmarks grow contacts
  // per pair without the pair cones shrinking to nothing or bodies locking.
  bool open_pair_cones = false;
  bool distinct_pairs = false;  // an extra pair drawn again is dropped, so no pair pools more contacts
};

// Parts in a chain (connected contact graph) plus random extra pairs; integer data.
inline ContactSet random_assembly(std::mt19937& rng, const RandomAssemblyOptions& options) {
  std::uniform_int_distribution<long> coord(-3, 3), small(-options.normal_range, options.normal_range), coin(0, 1);
  ContactSet a;
  a.ambient = options.ambient;
  const std::size_t n = options.min_parts + rng() % (options.max_parts - options.min_parts + 1);
  for (std::size_t i = 0; i < n; ++i) a.parts.push_back("P" + std::to_string(i));
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i + 1 < n; ++i) pairs.emplace_back(i, i + 1);
  for (std::size_t extra = options.extra_pairs ? options.extra_pairs : rng() % (n + 1); extra > 0; --extra) {
    const std::size_t i = rng() % n, j = rng() % n;
    const auto same_pair = [&](const std::pair<std::size_t, std::size_t>& p) {
      return std::minmax(p.first, p.second) == std::minmax(i, j);
    };
    if (i != j && !(options.distinct_pairs && std::any_of(pairs.begin(), pairs.end(), same_pair)))
      pairs.emplace_back(i, j);
  }
  const auto random_vector = [&](std::uniform_int_distribution<long>& dist, bool nonzero) {
    for (;;) {
      Vector v;
      for (int k = 0; k < options.ambient; ++k) v.emplace_back(dist(rng));
      if (!nonzero || !is_zero(v)) return v;
    }
  };
  std::map<std::pair<std::size_t, std::size_t>, Vector> axes;  // open_pair_cones: axis of C_ij for i < j
  for (auto [i, j] : pairs) {
    const std::size_t count =
        options.min_contacts_per_pair + rng() % (options.max_contacts_per_pair - options.min_contacts_per_pair + 1);
    Vector plane_normal = random_vector(small, true);
    Vector axis;  // of C_ij, one per unordered pair however often the pair was drawn
    if (options.open_pair_cones) {
      const auto [known, fresh] = axes.try_emplace({std::min(i, j), std::max(i, j)});
      if (fresh) known->second = random_vector(small, true);
      axis = i < j ? known->second : -known->second;
    }
    const auto normal_along_axis = [&] {
      for (;;) {
        Vector n = random_vector(small, true);
        const Rational along = dot(n, axis);
        if (along.sign() > 0 && 2 * along * along >= dot(n, n) * dot(axis, axis)) return n;
      }
    };
    if (options.degenerate && coin(rng)) {  // axis-aligned, as in voxel puzzles
      plane_normal = Vector(static_cast<std::size_t>(options.ambient));
      plane_normal[rng() % static_cast<std::size_t>(options.ambient)] = coin(rng) ? 1 : -1;
    }
    for (std::size_t c = 0; c < count; ++c) {
      Vector point = random_vector(coord, false);
      Vector normal = options.degenerate && c > 0 && coin(rng) ? plane_normal
                      : options.open_pair_cones                ? normal_along_axis()
                                                               : random_vector(small, true);
      const bool flip = coin(rng);
      if (options.open_pair_cones && flip) normal = -normal;  // stated from j's side: the same halfspace of C_ij
      add_contact(a, flip ? j : i, flip ? i : j, point, normal);
      if (options.degenerate && rng() % 4 == 0) add_contact(a, i, j, point, -normal);  // bilateral: a line or plane
      if (options.degenerate && rng() % 5 == 0) add_contact(a, i, j, point, normal);   // repeated
    }
    if (options.degenerate && rng() % 3 == 0) {  // a vertex-edge-like union: 2-3 alternatives
      UnionContact u;
      u.moving = i;
      u.fixed = j;
      const Vector point = random_vector(coord, false);
      for (std::size_t k = 2 + rng() % 2; k > 0; --k) {
        std::vector<PointPlane> alternative = {PointPlane{point, random_vector(small, true)}};
        if (rng() % 3 == 0) alternative.push_back(PointPlane{random_vector(coord, false), random_vector(small, true)});
        u.alternatives.push_back(std::move(alternative));
      }
      a.union_contacts.push_back(std::move(u));
    }
  }
  return a;
}

}  // namespace interlock::testing
