// An assembly as the engine sees it: named parts and point-plane contacts.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "interlock/kernel/linear_algebra.h"

namespace interlock {

// A point-plane constraint: `normal` points from the fixed part into the
// moving one (any positive length); the twist X of the moving part relative
// to the fixed part must satisfy normal . velocity(point) >= 0.
struct PointPlane {
  Vector point;
  Vector normal;
};

// A regular contact: one point-plane constraint.
struct Contact {
  std::size_t moving = 0;
  std::size_t fixed = 0;
  Vector point;
  Vector normal;
};

// A degenerate contact (vertex-vertex, vertex-edge, parallel edge-edge):
// the allowed set is a union. The twist must satisfy at least one
// alternative; an alternative is a conjunction of point-plane constraints.
struct UnionContact {
  std::size_t moving = 0;
  std::size_t fixed = 0;
  std::vector<std::vector<PointPlane>> alternatives;  // nonempty, each nonempty
};

struct ContactSet {
  int ambient = 3;  // 2 = planar, 3 = spatial
  std::vector<std::string> parts;
  std::vector<Contact> contacts;
  std::vector<UnionContact> union_contacts;
};

}  // namespace interlock
