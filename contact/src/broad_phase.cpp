#include "broad_phase.h"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace interlock {
namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

std::vector<Box> to_cgal(const std::vector<OuterBox>& boxes) {
  std::vector<Box> out;
  out.reserve(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    double lo[3] = {boxes[i].lo[0], boxes[i].lo[1], boxes[i].lo[2]};
    double hi[3] = {boxes[i].hi[0], boxes[i].hi[1], boxes[i].hi[2]};
    out.emplace_back(lo, hi, i);
  }
  return out;
}

}  // namespace

OuterBox outer_box(const Vec3& lo, const Vec3& hi) {
  // to_double is within one unit in the last place; one step outward covers it.
  OuterBox box;
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = std::nextafter(lo[k].to_double(), -inf);
    box.hi[k] = std::nextafter(hi[k].to_double(), inf);
  }
  return box;
}

std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<OuterBox>& a,
                                                                   const std::vector<OuterBox>& b) {
  std::vector<Box> boxes_a = to_cgal(a), boxes_b = to_cgal(b);
  std::vector<std::pair<std::size_t, std::size_t>> out;
  CGAL::box_intersection_d(
      boxes_a.begin(), boxes_a.end(), boxes_b.begin(), boxes_b.end(),
      [&](const Box& x, const Box& y) { out.emplace_back(x.info(), y.info()); }, std::ptrdiff_t(10),
      CGAL::Box_intersection_d::CLOSED, CGAL::Box_intersection_d::BIPARTITE);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> overlapping_pairs(const std::vector<OuterBox>& boxes) {
  std::vector<Box> cgal_boxes = to_cgal(boxes);
  std::vector<std::pair<std::size_t, std::size_t>> out;
  CGAL::box_self_intersection_d(cgal_boxes.begin(), cgal_boxes.end(), [&](const Box& x, const Box& y) {
    out.emplace_back(std::min(x.info(), y.info()), std::max(x.info(), y.info()));
  });
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace interlock
