// The rows of a proof's leaf, and its sparse zero combination (internal to
// blocking/: certificate.cpp, multi_hand.cpp).
#pragma once

#include <set>
#include <utility>
#include <vector>

#include "interlock/blocking/certificate.h"
#include "nonzero_cone.h"

namespace interlock {

// The rows of a leaf: at most one per direction (a parallel row adds
// nothing), each kept primitive for the LP (small numbers) with the factor
// from the contact's row to it.
struct LeafRows {
  std::vector<CertificateRow> refs;
  Matrix rows;    // primitive
  Vector scales;  // rows[i] = scales[i] * (the row of refs[i])
  std::set<Vector> directions;

  void add(const CertificateRow& ref, const Vector& row) {
    Vector direction = row;
    make_primitive(direction);
    if (!directions.insert(direction).second) return;
    std::size_t l = 0;
    while (row[l].sign() == 0) ++l;
    refs.push_back(ref);
    scales.push_back(direction[l] / row[l]);
    rows.push_back(std::move(direction));
  }
  bool has(const Vector& row) const {
    Vector direction = row;
    make_primitive(direction);
    return directions.count(direction) > 0;
  }
};

// The rows of positive weight of `proof` (on the primitive rows), and its
// basis among them.
inline ZeroCombination sparse_combination(const LeafRows& rows, const ZeroProof& proof) {
  ZeroCombination out;
  std::vector<std::size_t> position(rows.refs.size());
  for (std::size_t i = 0; i < rows.refs.size(); ++i) {
    if (proof.weights[i].sign() <= 0) continue;
    position[i] = out.rows.size();
    out.rows.push_back(rows.refs[i]);
    out.weights.push_back(proof.weights[i] * rows.scales[i]);
  }
  for (std::size_t b : proof.basis) out.basis.push_back(position[b]);
  return out;
}

inline CertificateNode zero_node(const LeafRows& rows, const ZeroProof& proof) {
  CertificateNode node;
  node.kind = CertificateNode::Kind::zero;
  node.zero = sparse_combination(rows, proof);
  return node;
}

}  // namespace interlock
