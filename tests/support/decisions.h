// Small helpers for tests that compare contact sets and decisions.
#pragma once

#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "interlock/blocking/partition.h"

namespace interlock::testing {

// The regular rows of an assembly as comparable text (normals primitive).
inline std::set<std::tuple<std::size_t, std::size_t, std::vector<std::string>>> rows_of(const ContactSet& assembly) {
  std::set<std::tuple<std::size_t, std::size_t, std::vector<std::string>>> rows;
  for (const Contact& c : assembly.contacts) {
    Vector n = c.normal;
    make_primitive(n);
    std::vector<std::string> text;
    for (const Rational& x : c.point) text.push_back(x.to_string());
    for (const Rational& x : n) text.push_back(x.to_string());
    rows.insert({c.moving, c.fixed, text});
  }
  return rows;
}

// Can part p alone move away from all the others (glued together)?
inline bool single_part_moves(const ContactSet& assembly, std::size_t p, MotionKind motion) {
  PartitionOptions options;
  options.motion = motion;
  std::vector<std::size_t> rest;
  for (std::size_t q = 0; q < assembly.parts.size(); ++q)
    if (q != p) rest.push_back(q);
  options.groups = {rest};
  return partition(assembly, options).separable;
}

}  // namespace interlock::testing
