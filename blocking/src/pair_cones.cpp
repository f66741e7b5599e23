#include "interlock/blocking/pair_cones.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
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

std::vector<PairCone> pair_cones(const Assembly& assembly, const MotionSpace& space, const Bodies& bodies) {
  std::map<std::pair<std::size_t, std::size_t>, std::set<Vector, RowLess>> rows_of_pair;
  for (const Contact& c : assembly.contacts) {
    const std::size_t i = bodies.body_of_part[c.moving];
    const std::size_t j = bodies.body_of_part[c.fixed];
    if (i == j) continue;  // inside one body: no relative motion
    Vector g = contact_row(space, c.point, c.normal);
    if (i > j) g = -g;  // X of i relative to j is minus X of j relative to i
    make_primitive(g);
    rows_of_pair[{std::min(i, j), std::max(i, j)}].insert(std::move(g));
  }
  std::vector<PairCone> cones;
  for (auto& [pair, rows] : rows_of_pair) {
    PairCone cone;
    cone.first = pair.first;
    cone.second = pair.second;
    // A zero row (zero normal) constrains nothing but still marks contact.
    for (const Vector& g : rows)
      if (!is_zero(g)) cone.rows.push_back(g);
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

}  // namespace interlock
