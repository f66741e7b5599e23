#include "triangulate.h"

namespace interlock {
namespace {

struct Point2 {
  Rational u, v;
};

bool operator==(const Point2& a, const Point2& b) { return a.u == b.u && a.v == b.v; }

// Twice the signed area of (a, b, c): > 0 counter-clockwise.
int turn(const Point2& a, const Point2& b, const Point2& c) {
  return ((b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u)).sign();
}

}  // namespace

std::optional<std::vector<std::array<std::size_t, 3>>> triangulate_face(const std::vector<Vec3>& points,
                                                                        const std::vector<std::size_t>& loop) {
  Vec3 newell{Rational(0), Rational(0), Rational(0)};
  for (std::size_t i = 0; i < loop.size(); ++i)
    newell = newell + cross(points[loop[i]], points[loop[(i + 1) % loop.size()]]);
  int drop = 0;
  for (int k = 1; k < 3; ++k)
    if (newell[k].abs() > newell[drop].abs()) drop = k;
  if (newell[drop].is_zero()) return std::nullopt;
  // The projection keeps the loop's orientation as the sign of that component.
  const int orientation = newell[drop].sign();
  std::vector<Point2> projected;
  for (const std::size_t v : loop) projected.push_back({points[v][(drop + 1) % 3], points[v][(drop + 2) % 3]});

  std::vector<std::size_t> remaining;  // positions in loop
  for (std::size_t i = 0; i < loop.size(); ++i) remaining.push_back(i);
  std::vector<std::array<std::size_t, 3>> triangles;
  std::size_t start = 0;
  while (remaining.size() >= 3) {
    const std::size_t n = remaining.size();
    bool cut = false;
    for (std::size_t step = 0; step < n && !cut; ++step) {
      const std::size_t i = (start + step) % n;
      const std::size_t p = remaining[(i + n - 1) % n], v = remaining[i], q = remaining[(i + 1) % n];
      const Point2 &a = projected[p], &b = projected[v], &c = projected[q];
      if (turn(a, b, c) != orientation) continue;  // reflex or straight: not an ear
      bool blocked = false;
      for (const std::size_t w : remaining) {
        const Point2& x = projected[w];
        if (x == a || x == b || x == c) continue;  // repeated positions (bridges) do not block
        if (turn(a, b, x) != -orientation && turn(b, c, x) != -orientation && turn(c, a, x) != -orientation) {
          blocked = true;
          break;
        }
      }
      if (blocked) continue;
      triangles.push_back({loop[p], loop[v], loop[q]});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
      start = i;  // continue near the last ear: fans out evenly on convex faces
      cut = true;
    }
    if (cut) continue;
    // No ear: fine if what is left has zero area (an antenna), else not simple.
    for (std::size_t i = 0; i < n; ++i)
      if (turn(projected[remaining[i]], projected[remaining[(i + 1) % n]], projected[remaining[(i + 2) % n]]) != 0)
        return std::nullopt;
    break;
  }
  return triangles;
}

}  // namespace interlock
