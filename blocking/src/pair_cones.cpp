#include "interlock/blocking/pair_cones.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>

namespace interlock {
namespace {

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Rationals have no std::less of their own vectors; order rows exactly.
struct RowLess {
  bool operator()(const Vector& a, const Vector& b) const {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const int c = compare(a[i], b[i]);
      if (c != 0) return c < 0;
    }
    return false;
  }
};

using RowSet = std::set<Vector, RowLess>;

// The contact's row for X of body min(i,j) relative to max(i,j), primitive.
// A zero row (zero normal) constrains nothing and is dropped.
void add_row(RowSet& rows, const MotionSpace& space, const PointPlane& c, bool reversed) {
  Vector g = contact_row(space, c.point, c.normal);
  if (reversed) g = -g;  // X of i relative to j is minus X of j relative to i
  make_primitive(g);
  if (!is_zero(g)) rows.insert(std::move(g));
}

struct PairData {
  RowSet regular;
  std::vector<std::vector<RowSet>> unions;  // alternatives of each union contact
};

bool is_subset(const RowSet& a, const RowSet& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end(), RowLess());
}

// Expands the unions into convex pieces (sets of rows), dropping pieces that
// another piece contains (fewer rows = larger cone).
std::vector<RowSet> expand(const PairData& data, const std::string& pair_name) {
  std::vector<RowSet> pieces = {data.regular};
  for (const std::vector<RowSet>& alternatives : data.unions) {
    // Implied: some alternative holds wherever the regular rows hold.
    if (std::any_of(alternatives.begin(), alternatives.end(),
                    [&](const RowSet& alt) { return is_subset(alt, data.regular); }))
      continue;
    std::vector<RowSet> next;
    for (const RowSet& piece : pieces) {
      for (const RowSet& alt : alternatives) {
        RowSet merged = piece;
        merged.insert(alt.begin(), alt.end());
        next.push_back(std::move(merged));
      }
    }
    std::sort(next.begin(), next.end(), [](const RowSet& a, const RowSet& b) {
      return a.size() != b.size() ? a.size() < b.size()
                                  : std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), RowLess());
    });
    pieces.clear();
    for (RowSet& candidate : next) {
      const bool covered = std::any_of(pieces.begin(), pieces.end(),
                                       [&](const RowSet& kept) { return is_subset(kept, candidate); });
      if (!covered) pieces.push_back(std::move(candidate));
    }
    if (pieces.size() > kMaxPiecesPerPair)
      throw std::invalid_argument("the union contacts of " + pair_name + " expand to more than " +
                                  std::to_string(kMaxPiecesPerPair) + " convex pieces");
  }
  return pieces;
}

}  // namespace

Bodies glue(std::size_t part_count, const std::vector<std::vector<std::size_t>>& groups) {
  std::vector<std::size_t> parent(part_count);
  std::iota(parent.begin(), parent.end(), 0);
  for (const std::vector<std::size_t>& group : groups)
    for (std::size_t k = 1; k < group.size(); ++k)
      parent[find_root(parent, group[k])] = find_root(parent, group[0]);
  Bodies bodies;
  bodies.body_of_part.assign(part_count, 0);
  std::map<std::size_t, std::size_t> body_of_root;
  for (std::size_t p = 0; p < part_count; ++p) {
    const auto [it, fresh] = body_of_root.emplace(find_root(parent, p), bodies.members.size());
    if (fresh) bodies.members.emplace_back();
    bodies.members[it->second].push_back(p);
    bodies.body_of_part[p] = it->second;
  }
  return bodies;
}

std::vector<PairCone> pair_cones(const ContactSet& assembly, const MotionSpace& space, const Bodies& bodies) {
  std::map<std::pair<std::size_t, std::size_t>, PairData> pairs;
  for (const Contact& c : assembly.contacts) {
    const std::size_t i = bodies.body_of_part[c.moving], j = bodies.body_of_part[c.fixed];
    if (i == j) continue;  // inside one body: no relative motion
    add_row(pairs[{std::min(i, j), std::max(i, j)}].regular, space, PointPlane{c.point, c.normal}, i > j);
  }
  for (const UnionContact& u : assembly.union_contacts) {
    const std::size_t i = bodies.body_of_part[u.moving], j = bodies.body_of_part[u.fixed];
    if (i == j) continue;
    std::vector<RowSet> alternatives;
    for (const std::vector<PointPlane>& alternative : u.alternatives) {
      RowSet rows;
      for (const PointPlane& c : alternative) add_row(rows, space, c, i > j);
      alternatives.push_back(std::move(rows));
    }
    pairs[{std::min(i, j), std::max(i, j)}].unions.push_back(std::move(alternatives));
  }
  std::vector<PairCone> cones;
  for (const auto& [pair, data] : pairs) {
    PairCone cone;
    cone.first = pair.first;
    cone.second = pair.second;
    const std::string name = "bodies " + std::to_string(pair.first) + " and " + std::to_string(pair.second);
    RowSet all = data.regular;
    for (const RowSet& piece : expand(data, name)) {
      all.insert(piece.begin(), piece.end());
      cone.pieces.emplace_back(piece.begin(), piece.end());
    }
    cone.distinct_rows = all.size();
    cones.push_back(std::move(cone));
  }
  return cones;
}

std::vector<std::size_t> contact_components(std::size_t body_count, const std::vector<PairCone>& cones) {
  std::vector<std::size_t> parent(body_count);
  std::iota(parent.begin(), parent.end(), 0);
  for (const PairCone& cone : cones) parent[find_root(parent, cone.second)] = find_root(parent, cone.first);
  std::vector<std::size_t> component(body_count);
  std::map<std::size_t, std::size_t> id_of_root;
  for (std::size_t b = 0; b < body_count; ++b)
    component[b] = id_of_root.emplace(find_root(parent, b), id_of_root.size()).first->second;
  return component;
}

std::vector<std::pair<std::size_t, std::size_t>> blocking_arcs(const std::vector<PairCone>& cones, const Vector& twist) {
  const auto allows = [](const PairCone& cone, const Vector& x) {
    return std::any_of(cone.pieces.begin(), cone.pieces.end(), [&](const Matrix& piece) {
      return std::all_of(piece.begin(), piece.end(), [&](const Vector& g) { return dot(g, x).sign() >= 0; });
    });
  };
  std::vector<std::pair<std::size_t, std::size_t>> arcs;
  for (const PairCone& cone : cones) {
    if (!allows(cone, twist)) arcs.emplace_back(cone.first, cone.second);
    if (!allows(cone, -twist)) arcs.emplace_back(cone.second, cone.first);
  }
  std::sort(arcs.begin(), arcs.end());
  return arcs;
}

Matrix shared_rows(const PairCone& cone) {
  Matrix shared = cone.pieces.front();
  for (const Matrix& piece : cone.pieces) {
    Matrix kept;
    for (const Vector& g : shared)
      if (std::binary_search(piece.begin(), piece.end(), g)) kept.push_back(g);
    shared = std::move(kept);
  }
  return shared;
}

}  // namespace interlock
