#include "interlock/blocking/pair_cones.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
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

// A set of a pair's rows as sorted indices into the pair's distinct rows
// (numbered in RowLess order, so index order is row order), with a 64-bit
// signature (bit i % 64 for each index i) that rules out most non-subsets.
struct RowIds {
  std::vector<std::uint32_t> ids;
  std::uint64_t signature = 0;

  void add_signature() {
    signature = 0;
    for (const std::uint32_t i : ids) signature |= std::uint64_t{1} << (i % 64);
  }
  bool subset_of(const RowIds& other) const {
    return (signature & ~other.signature) == 0 && ids.size() <= other.ids.size() &&
           std::includes(other.ids.begin(), other.ids.end(), ids.begin(), ids.end());
  }
  // Fewer rows first, then lexicographically by row.
  friend bool operator<(const RowIds& a, const RowIds& b) {
    return a.ids.size() != b.ids.size() ? a.ids.size() < b.ids.size() : a.ids < b.ids;
  }
};

// The pair's distinct rows in order, and each row set of it as RowIds.
class RowNumbering {
 public:
  explicit RowNumbering(const PairData& data) {
    RowSet all = data.regular;
    for (const std::vector<RowSet>& alternatives : data.unions)
      for (const RowSet& alt : alternatives) all.insert(alt.begin(), alt.end());
    rows_.assign(all.begin(), all.end());
  }
  RowIds ids(const RowSet& rows) const {
    RowIds out;
    for (const Vector& g : rows)
      out.ids.push_back(
          static_cast<std::uint32_t>(std::lower_bound(rows_.begin(), rows_.end(), g, RowLess()) - rows_.begin()));
    out.add_signature();
    return out;
  }
  Matrix rows(const RowIds& ids) const {
    Matrix out;
    for (const std::uint32_t i : ids.ids) out.push_back(rows_[i]);
    return out;
  }

 private:
  std::vector<Vector> rows_;
};

RowIds merged(const RowIds& a, const RowIds& b) {
  RowIds out;
  out.ids.reserve(a.ids.size() + b.ids.size());
  std::set_union(a.ids.begin(), a.ids.end(), b.ids.begin(), b.ids.end(), std::back_inserter(out.ids));
  out.signature = a.signature | b.signature;
  return out;
}

// Expands the unions into convex pieces (sets of rows), dropping pieces that
// another piece contains (fewer rows = larger cone).
std::vector<Matrix> expand(const PairData& data, const std::string& pair_name) {
  const RowNumbering numbering(data);
  const RowIds regular = numbering.ids(data.regular);
  std::vector<RowIds> pieces = {regular};
  for (const std::vector<RowSet>& union_alternatives : data.unions) {
    std::vector<RowIds> alternatives;
    for (const RowSet& alt : union_alternatives) alternatives.push_back(numbering.ids(alt));
    // Implied: some alternative holds wherever the regular rows hold.
    if (std::any_of(alternatives.begin(), alternatives.end(),
                    [&](const RowIds& alt) { return alt.subset_of(regular); }))
      continue;
    std::vector<RowIds> next;
    for (const RowIds& piece : pieces)
      for (const RowIds& alt : alternatives) next.push_back(merged(piece, alt));
    std::sort(next.begin(), next.end());
    pieces.clear();
    for (RowIds& candidate : next) {
      const bool covered =
          std::any_of(pieces.begin(), pieces.end(), [&](const RowIds& kept) { return kept.subset_of(candidate); });
      if (!covered) pieces.push_back(std::move(candidate));
    }
    if (pieces.size() > kMaxPiecesPerPair)
      throw std::invalid_argument("the union contacts of " + pair_name + " expand to more than " +
                                  std::to_string(kMaxPiecesPerPair) + " convex pieces");
  }
  std::vector<Matrix> out;
  for (const RowIds& piece : pieces) out.push_back(numbering.rows(piece));
  return out;
}

// "part NAME", or "the body of parts A, B, C and 4 more" for glued parts.
std::string body_name(const ContactSet& assembly, const Bodies& bodies, std::size_t body) {
  const std::vector<std::size_t>& members = bodies.members[body];
  if (members.size() == 1) return "part " + assembly.parts[members.front()];
  std::string text = "the body of parts ";
  const std::size_t shown = std::min<std::size_t>(members.size(), 3);
  for (std::size_t k = 0; k < shown; ++k) text += (k == 0 ? "" : ", ") + assembly.parts[members[k]];
  if (members.size() > shown) text += " and " + std::to_string(members.size() - shown) + " more";
  return text;
}

}  // namespace

Bodies glue(std::size_t part_count, const std::vector<std::vector<std::size_t>>& groups) {
  std::vector<std::size_t> parent(part_count);
  std::iota(parent.begin(), parent.end(), 0);
  for (const std::vector<std::size_t>& group : groups)
    for (std::size_t k = 1; k < group.size(); ++k) parent[find_root(parent, group[k])] = find_root(parent, group[0]);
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
    const std::string name =
        body_name(assembly, bodies, pair.first) + " and " + body_name(assembly, bodies, pair.second);
    RowSet all = data.regular;
    for (Matrix& piece : expand(data, name)) {
      all.insert(piece.begin(), piece.end());
      cone.pieces.push_back(std::move(piece));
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

std::vector<std::pair<std::size_t, std::size_t>> blocking_arcs(const std::vector<PairCone>& cones,
                                                               const Vector& twist) {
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
