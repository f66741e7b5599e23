// Motion spaces and the contact -> constraint map.
//
// A twist X of a part relative to another is a vector of the motion space:
//   planar translation   D=2  X = (vx, vy)
//   planar rigid         D=3  X = (vx, vy, w)            velocity of p: v + w (-py, px)
//   spatial translation  D=3  X = (vx, vy, vz)
//   spatial rigid        D=6  X = (vx, vy, vz, wx, wy, wz)  velocity of p: v + w x p
// A point contact (p, n), n pointing from the fixed part into the moving one,
// allows exactly the twists with n . velocity(p) >= 0, i.e. a_c . X >= 0.
#pragma once

#include <string>
#include <vector>

#include "interlock/kernel/linear_algebra.h"

namespace interlock {

enum class MotionKind { translation, rigid };

struct MotionSpace {
  int ambient = 3;  // 2 (planar) or 3 (spatial)
  MotionKind kind = MotionKind::translation;

  // D, the dimension of the twist vector.
  int dimension() const;
  // Names of the twist components in output order ("vx", ..., "w" or "wz").
  std::vector<std::string> component_names() const;
};

const char* to_string(MotionKind kind);

// a_c for a contact at `point` with `normal` (both of size space.ambient).
Vector contact_row(const MotionSpace& space, const Vector& point, const Vector& normal);

// velocity of `point` under twist X (size space.ambient).
Vector point_velocity(const MotionSpace& space, const Vector& twist, const Vector& point);

}  // namespace interlock
