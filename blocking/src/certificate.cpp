#include "interlock/blocking/certificate.h"

#include <algorithm>
#include <exception>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>

#include "certificate_rows.h"
#include "interlock/blocking/pair_cones.h"
#include "nonzero_cone.h"
#include "side_search.h"

namespace interlock {
namespace {

enum class Side : signed char { undecided, staying, moving };

using BodyPairs = std::vector<std::pair<std::size_t, std::size_t>>;

// Proves a leaf of the side search: the contacts cut by a side assignment
// allow only the zero twist.
class LeafProver {
 public:
  LeafProver(const ContactSet& assembly, const MotionSpace& space, const Bodies& bodies)
      : assembly_(assembly), bodies_(bodies), dimension_(static_cast<std::size_t>(space.dimension())) {
    for (std::size_t k = 0; k < assembly.contacts.size(); ++k) {
      const Contact& c = assembly.contacts[k];
      contact_rows_.push_back(contact_row(space, c.point, c.normal));
      const std::size_t i = bodies.body_of_part[c.moving], j = bodies.body_of_part[c.fixed];
      if (i != j) contacts_of_pair_[{std::min(i, j), std::max(i, j)}].push_back(k);
    }
    for (const UnionContact& u : assembly.union_contacts) {
      std::vector<Matrix> alternatives;
      for (const std::vector<PointPlane>& alternative : u.alternatives) {
        Matrix rows;
        for (const PointPlane& c : alternative) rows.push_back(contact_row(space, c.point, c.normal));
        alternatives.push_back(std::move(rows));
      }
      union_rows_.push_back(std::move(alternatives));
    }
  }

  // The leaf at `side`; the search pruned it with the rows of `lock_pairs`
  // (pairs of bodies), which are tried alone first.
  CertificateNode prove(const std::vector<Side>& side, const BodyPairs& lock_pairs) {
    side_ = &side;
    bool moves = false, decided = true;
    for (Side s : side) moves = moves || s == Side::moving, decided = decided && s != Side::undecided;
    if (!moves && decided) return CertificateNode{};  // no_mover
    if (!lock_pairs.empty())
      if (std::optional<CertificateNode> node = prove_lock(lock_pairs)) return std::move(*node);
    LeafRows rows;
    for (std::size_t k = 0; k < assembly_.contacts.size(); ++k) add_contact(rows, k);
    std::vector<std::size_t> unions;
    for (std::size_t u = 0; u < assembly_.union_contacts.size(); ++u)
      if (orientation(assembly_.union_contacts[u].moving, assembly_.union_contacts[u].fixed) != 0) unions.push_back(u);
    return prove_rows(rows, unions);
  }

  std::size_t lps() const { return lps_; }

 private:
  // The rows of the pairs the search's pruning used, if they lock alone.
  // Leaves pruned by the same lock with the same sides of its pairs have
  // the same rows: their proof is remembered.
  std::optional<CertificateNode> prove_lock(const BodyPairs& lock_pairs) {
    std::vector<std::pair<std::pair<std::size_t, std::size_t>, bool>> key;
    for (const auto& pair : lock_pairs) key.emplace_back(pair, (*side_)[pair.first] == Side::moving);
    const auto known = proofs_of_locks_.find(key);
    if (known != proofs_of_locks_.end()) return known->second;
    LeafRows rows;
    for (const auto& pair : lock_pairs)
      for (std::size_t k : contacts_of_pair_[pair]) add_contact(rows, k);
    const std::optional<ZeroProof> proof = zero_cone_proof(rows.rows, dimension_, lps_);
    if (!proof) return std::nullopt;
    return proofs_of_locks_.emplace(std::move(key), zero_node(rows, *proof)).first->second;
  }

  // +1 if the contact's moving part moves and its fixed part stays, -1 the
  // other way round, 0 unless they are decided on opposite sides.
  int orientation(std::size_t moving, std::size_t fixed) const {
    const Side a = (*side_)[bodies_.body_of_part[moving]], b = (*side_)[bodies_.body_of_part[fixed]];
    if (a == Side::undecided || b == Side::undecided || a == b) return 0;
    return a == Side::moving ? 1 : -1;
  }

  void add_contact(LeafRows& rows, std::size_t k) const {
    const Contact& c = assembly_.contacts[k];
    if (const int sign = orientation(c.moving, c.fixed))
      rows.add(CertificateRow{false, k, 0}, sign > 0 ? contact_rows_[k] : -contact_rows_[k]);
  }

  Vector oriented_union_row(std::size_t u, std::size_t alternative, std::size_t c) const {
    const Vector& row = union_rows_[u][alternative][c];
    return orientation(assembly_.union_contacts[u].moving, assembly_.union_contacts[u].fixed) > 0 ? row : -row;
  }

  // A union contact none of whose alternatives the rows already imply.
  std::optional<std::size_t> union_to_choose(const LeafRows& rows, std::vector<std::size_t>& unions) const {
    for (std::size_t i = 0; i < unions.size(); ++i) {
      const std::size_t u = unions[i];
      bool implied = false;
      for (std::size_t a = 0; a < union_rows_[u].size() && !implied; ++a) {
        implied = true;
        for (std::size_t c = 0; c < union_rows_[u][a].size(); ++c)
          implied = implied && rows.has(oriented_union_row(u, a, c));
      }
      if (implied) continue;
      unions.erase(unions.begin() + static_cast<std::ptrdiff_t>(i));
      return u;
    }
    return std::nullopt;
  }

  CertificateNode prove_rows(const LeafRows& rows, std::vector<std::size_t> unions) {
    CertificateNode node;
    if (const std::optional<ZeroProof> proof = zero_cone_proof(rows.rows, dimension_, lps_))
      return zero_node(rows, *proof);
    const std::optional<std::size_t> u = union_to_choose(rows, unions);
    if (!u) throw std::logic_error("certificate: a leaf of the side search allows a nonzero twist");
    node.kind = CertificateNode::Kind::choose;
    node.index = *u;
    for (std::size_t a = 0; a < union_rows_[*u].size(); ++a) {
      LeafRows chosen = rows;
      for (std::size_t c = 0; c < union_rows_[*u][a].size(); ++c)
        chosen.add(CertificateRow{true, *u, c}, oriented_union_row(*u, a, c));
      node.children.push_back(prove_rows(chosen, unions));
    }
    return node;
  }

  const ContactSet& assembly_;
  const Bodies& bodies_;
  std::size_t dimension_;
  std::map<std::vector<std::pair<std::pair<std::size_t, std::size_t>, bool>>, CertificateNode> proofs_of_locks_;
  Matrix contact_rows_;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> contacts_of_pair_;  // of bodies i < j
  std::vector<std::vector<Matrix>> union_rows_;  // per union contact, per alternative
  const std::vector<Side>* side_ = nullptr;
  std::size_t lps_ = 0;
};

// Builds the certificate tree from the search's depth-first events, body
// indices mapped by `index` (from the tree's bodies to the certificate's).
class TreeBuilder {
 public:
  using Prove = std::function<CertificateNode(const std::vector<Side>&, const BodyPairs&)>;
  TreeBuilder(Prove prove, std::size_t body_count, std::size_t root, const std::vector<std::size_t>& index)
      : prove_(std::move(prove)), body_count_(body_count), root_(root), index_(index) {}

  CertificateNode build(const std::vector<SidesTreeEvent>& events) {
    for (const SidesTreeEvent& event : events) {
      if (event.split) {
        CertificateNode node;
        node.kind = CertificateNode::Kind::split;
        node.index = index_[event.body];
        open_.push_back(std::move(node));
        continue;
      }
      BodyPairs pairs;
      for (const auto& [i, j] : event.lock_pairs)
        pairs.emplace_back(std::min(index_[i], index_[j]), std::max(index_[i], index_[j]));
      attach(prove_(current_sides(), pairs));
    }
    if (!tree_ || !open_.empty()) throw std::logic_error("certificate: the side search ended inside its tree");
    return std::move(*tree_);
  }

 private:
  // An open split node's body moves until its first subtree is complete.
  std::vector<Side> current_sides() const {
    std::vector<Side> side(body_count_, Side::undecided);
    side[root_] = Side::staying;
    for (const CertificateNode& node : open_) side[node.index] = node.children.empty() ? Side::moving : Side::staying;
    return side;
  }

  void attach(CertificateNode node) {
    while (!open_.empty()) {
      open_.back().children.push_back(std::move(node));
      if (open_.back().children.size() < 2) return;
      node = std::move(open_.back());
      open_.pop_back();
    }
    tree_ = std::move(node);
  }

  Prove prove_;
  std::size_t body_count_;
  std::size_t root_;
  const std::vector<std::size_t>& index_;
  std::vector<CertificateNode> open_;
  std::optional<CertificateNode> tree_;
};

// The bodies of `groups`, the root of the search first: the ground body,
// else (as the engine's sides search) the body with the most contacts.
Bodies ordered_bodies(const ContactSet& assembly, const MotionSpace& space, const PartitionOptions& options) {
  std::vector<std::vector<std::size_t>> groups = options.groups;
  groups.push_back(options.stationary);  // the ground is one body
  const Bodies bodies = glue(assembly.parts.size(), groups);
  std::size_t root = 0;
  if (!options.stationary.empty()) {
    root = bodies.body_of_part[options.stationary.front()];
  } else {
    std::vector<std::size_t> degree(bodies.members.size(), 0);
    for (const PairCone& cone : pair_cones(assembly, space, bodies)) ++degree[cone.first], ++degree[cone.second];
    root = static_cast<std::size_t>(std::max_element(degree.begin(), degree.end()) - degree.begin());
  }
  Bodies ordered = bodies;
  std::rotate(ordered.members.begin(), ordered.members.begin() + static_cast<std::ptrdiff_t>(root),
              ordered.members.begin() + static_cast<std::ptrdiff_t>(root) + 1);
  for (std::size_t b = 0; b < ordered.members.size(); ++b)
    for (std::size_t p : ordered.members[b]) ordered.body_of_part[p] = b;
  return ordered;
}

// The proofs of the leaves, leaf k on thread k % threads, each thread with
// its own prover (the same proof whichever thread makes it).
std::vector<CertificateNode> prove_leaves(const ContactSet& assembly, const MotionSpace& space, const Bodies& bodies,
                                          const std::vector<std::pair<std::vector<Side>, BodyPairs>>& leaves,
                                          std::size_t& lps) {
  const std::size_t threads = std::thread::hardware_concurrency() >= 2 && leaves.size() >= 32 ? 2 : 1;
  std::vector<CertificateNode> proofs(leaves.size());
  std::vector<std::size_t> thread_lps(threads, 0);
  std::vector<std::exception_ptr> errors(threads);
  const auto work = [&](std::size_t t) {
    try {
      LeafProver prover(assembly, space, bodies);
      for (std::size_t k = t; k < leaves.size(); k += threads)
        proofs[k] = prover.prove(leaves[k].first, leaves[k].second);
      thread_lps[t] = prover.lps();
    } catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  for (std::size_t n : thread_lps) lps += n;
  return proofs;
}

// A certifying run of the sides search over `bodies`, rooted at body 0.
SidesTree certifying_search(const ContactSet& assembly, const MotionSpace& space, const Bodies& bodies,
                            std::size_t& lps) {
  SidesTree tree{bodies.members, 0, {}};
  const std::vector<PairCone> cones = pair_cones(assembly, space, bodies);
  SidesTreeRecorder recorder(tree, cones);
  PartitionStats stats;
  side_search(
      cones, bodies.members.size(), space, 0,
      [](const std::vector<std::size_t>&, const Vector&) -> bool {
        throw std::logic_error("certificate: the certifying search separates an interlocked assembly");
      },
      stats, std::nullopt, nullptr, nullptr, &recorder);
  lps += stats.lps;
  return tree;
}

// The certificate's index of each body of `tree`, if its bodies are the
// certificate's (no bodies glued as locked) and its root is the
// certificate's root, body 0.
std::optional<std::vector<std::size_t>> body_index(const SidesTree& tree, const Bodies& bodies) {
  if (tree.bodies.size() != bodies.members.size()) return std::nullopt;
  std::vector<std::size_t> index;
  for (const std::vector<std::size_t>& members : tree.bodies) {
    const std::size_t b = bodies.body_of_part[members.front()];
    if (bodies.members[b] != members) return std::nullopt;
    index.push_back(b);
  }
  if (index[tree.root] != 0) return std::nullopt;
  return index;
}

CertificateNode interlocked_tree(const ContactSet& assembly, const PartitionOptions& options, const Bodies& bodies,
                                 const PartitionResult& result, std::size_t& lps) {
  const MotionSpace space{assembly.ambient, options.motion};
  std::optional<std::vector<std::size_t>> index;
  if (result.sides_tree) index = body_index(*result.sides_tree, bodies);
  std::optional<SidesTree> own;
  if (!index) {
    own = certifying_search(assembly, space, bodies, lps);
    index = body_index(*own, bodies);
  }
  const std::vector<SidesTreeEvent>& events = own ? own->events : result.sides_tree->events;
  // First the leaves, then their proofs (independent: on two threads where
  // the machine has two cores), then the tree with them.
  std::vector<std::pair<std::vector<Side>, BodyPairs>> leaves;
  TreeBuilder(
      [&](const std::vector<Side>& side, const BodyPairs& pairs) {
        leaves.emplace_back(side, pairs);
        return CertificateNode{};
      },
      bodies.members.size(), 0, *index)
      .build(events);
  std::vector<CertificateNode> proofs = prove_leaves(assembly, space, bodies, leaves, lps);
  std::size_t next = 0;
  return TreeBuilder([&](const std::vector<Side>&, const BodyPairs&) { return std::move(proofs[next++]); },
                     bodies.members.size(), 0, *index)
      .build(events);
}

}  // namespace

const char* to_string(CertificateClaim claim) {
  switch (claim) {
    case CertificateClaim::interlocked:
      return "interlocked";
    case CertificateClaim::separable:
      return "separable";
    case CertificateClaim::locked:
      return "locked";
    case CertificateClaim::mobile:
      break;
  }
  return "mobile";
}

Certificate make_certificate(const ContactSet& assembly, const PartitionOptions& options,
                             const PartitionResult& result) {
  Certificate certificate;
  certificate.motion = options.motion;
  const Bodies bodies = ordered_bodies(assembly, MotionSpace{assembly.ambient, options.motion}, options);
  certificate.bodies = bodies.members;
  certificate.fixed = options.stationary;
  if (result.separable) {
    certificate.claim = CertificateClaim::separable;
    certificate.separation = result.separations.front();
    return certificate;
  }
  certificate.claim = CertificateClaim::interlocked;
  certificate.tree = interlocked_tree(assembly, options, bodies, result, certificate.lps);
  return certificate;
}

}  // namespace interlock
