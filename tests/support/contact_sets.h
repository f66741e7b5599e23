// A contact analysis's output as sets, so that tests compare it with
// hand-computed constraints whatever the order of rows, unions and
// alternatives.
#pragma once

#include <set>
#include <utility>

#include "interlock/model/contact_analysis.h"

namespace interlock::test {

// (point, normal) pairs: the regular rows, or one alternative of a union
// (a conjunction of point-plane constraints).
using PointPlanes = std::set<std::pair<Vector, Vector>>;
// One union contact: its alternatives.
using UnionPieces = std::set<PointPlanes>;

inline PointPlanes rows_of(const ContactAnalysis& c) {
  PointPlanes out;
  for (const Contact& k : c.assembly.contacts) out.insert({k.point, k.normal});
  return out;
}

inline std::set<UnionPieces> unions_of(const ContactAnalysis& c) {
  std::set<UnionPieces> out;
  for (const UnionContact& u : c.assembly.union_contacts) {
    UnionPieces pieces;
    for (const std::vector<PointPlane>& alternative : u.alternatives) {
      PointPlanes conjunction;
      for (const PointPlane& pp : alternative) conjunction.insert({pp.point, pp.normal});
      pieces.insert(conjunction);
    }
    out.insert(pieces);
  }
  return out;
}

}  // namespace interlock::test
