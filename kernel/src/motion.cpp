#include "interlock/kernel/motion.h"

#include <stdexcept>

namespace interlock {

int MotionSpace::dimension() const {
  if (kind == MotionKind::translation) return ambient;
  return ambient == 2 ? 3 : 6;
}

std::vector<std::string> MotionSpace::component_names() const {
  std::vector<std::string> names = {"vx", "vy"};
  if (ambient == 3) names.push_back("vz");
  if (kind == MotionKind::rigid) {
    if (ambient == 2) {
      names.push_back("w");
    } else {
      names.insert(names.end(), {"wx", "wy", "wz"});
    }
  }
  return names;
}

const char* to_string(MotionKind kind) { return kind == MotionKind::translation ? "translation" : "rigid"; }

namespace {

void check_sizes(const MotionSpace& space, const Vector& a, const Vector& b) {
  if ((space.ambient != 2 && space.ambient != 3) || a.size() != static_cast<std::size_t>(space.ambient) ||
      b.size() != static_cast<std::size_t>(space.ambient))
    throw std::invalid_argument("motion space: wrong number of components");
}

}  // namespace

Vector contact_row(const MotionSpace& space, const Vector& p, const Vector& n) {
  check_sizes(space, p, n);
  Vector row = n;  // n . v
  if (space.kind == MotionKind::rigid) {
    if (space.ambient == 2) {
      row.push_back(p[0] * n[1] - p[1] * n[0]);  // n . (w (-py, px))
    } else {
      row.push_back(p[1] * n[2] - p[2] * n[1]);  // n . (w x p) = w . (p x n)
      row.push_back(p[2] * n[0] - p[0] * n[2]);
      row.push_back(p[0] * n[1] - p[1] * n[0]);
    }
  }
  return row;
}

Vector point_velocity(const MotionSpace& space, const Vector& x, const Vector& p) {
  if (x.size() != static_cast<std::size_t>(space.dimension())) throw std::invalid_argument("twist of the wrong length");
  Vector u(x.begin(), x.begin() + space.ambient);
  if (space.kind == MotionKind::rigid) {
    if (space.ambient == 2) {
      u[0] -= x[2] * p[1];
      u[1] += x[2] * p[0];
    } else {
      const Rational &wx = x[3], &wy = x[4], &wz = x[5];
      u[0] += wy * p[2] - wz * p[1];
      u[1] += wz * p[0] - wx * p[2];
      u[2] += wx * p[1] - wy * p[0];
    }
  }
  return u;
}

}  // namespace interlock
