// An assembly as the engine sees it: named parts and point-plane contacts.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "interlock/kernel/linear_algebra.h"

namespace interlock {

// Part `moving` touches part `fixed` at `point`; `normal` points from the
// fixed part into the moving one (any positive length). Allowed twists X of
// `moving` relative to `fixed`: normal . velocity(point) >= 0.
struct Contact {
  std::size_t moving = 0;
  std::size_t fixed = 0;
  Vector point;
  Vector normal;
};

struct Assembly {
  int ambient = 3;  // 2 = planar, 3 = spatial
  std::vector<std::string> parts;
  std::vector<Contact> contacts;
};

}  // namespace interlock
