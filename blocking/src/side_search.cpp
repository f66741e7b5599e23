#include "side_search.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iterator>
#include <memory>
#include <optional>
#include <unordered_map>

#include "charts.h"
#include "interlock/arrangement/covered_cells.h"
#include "interlock/blocking/blocking_graph.h"
#include "interlock/lp/filtered_lexmin.h"
#include "interlock/lp/lexmin.h"

namespace interlock {
namespace {

enum class Side : signed char { undecided, staying, moving };

// The rows of one constraint set (a pair's shared rows, or one of its
// pieces) in a chart. Each pair has a block of rows per direction, for X of
// its first body relative to its second (forward) and for the opposite twist
// (backward): its shared rows, then every other row of its pieces once.
// A set picks ranges of its block. The layout is the same in every chart.
struct ConstraintRows {
  std::size_t forward = 0, backward = 0;  // the first row of each block
  std::vector<RowRange> picks;            // relative to the block's first row
};

class SideSearch {
 public:
  SideSearch(const std::vector<PairCone>& cones, std::size_t body_count, const MotionSpace& space,
             const SeparationSink& on_separation, PartitionStats& stats, std::optional<std::size_t> lp_budget,
             const std::atomic<bool>* cancelled, const std::function<void(const PartitionStats&)>& progress,
             SearchRecorder* recorder, const BudgetExtension& extend_budget)
      : cones_(cones),
        body_count_(body_count),
        dimension_(static_cast<std::size_t>(space.dimension())),
        on_separation_(on_separation),
        stats_(stats),
        lp_budget_(lp_budget),
        cancelled_(cancelled),
        progress_(progress),
        recorder_(recorder),
        extend_budget_(extend_budget),
        pairs_of_body_(body_count) {
    for (std::size_t p = 0; p < cones.size(); ++p) {
      pairs_of_body_[cones[p].first].push_back(p);
      pairs_of_body_[cones[p].second].push_back(p);
    }
    build_tables();
  }

  void run(std::size_t root) {
    stats_.charts += dimension_;
    Node node;
    node.side.assign(body_count_, Side::undecided);
    node.score.assign(body_count_, {0, 0});
    for (std::size_t k = 0; k < dimension_; ++k) {
      const std::size_t d = dimension_ - 1;
      spend_lp();
      const LexSimplex start =
          start_at_lexmin(tables_[k], {0, 2 * d}, Box{Vector(d, Rational(-1)), Vector(d, Rational(1))});
      stats_.pivots += start.pivots();
      const auto shared = std::make_shared<const FilteredLexSimplex>(start);
      node.states.push_back(shared);
      node.states.push_back(shared);
    }
    node.seen.assign(node.states.size(), 0);
    node.empty_because.resize(node.states.size());
    node.has_key.assign(2 * constraint_rows_.size(), false);
    assign(node, root, Side::staying);
    branch(node, 0);
  }

 private:
  // Counts one LP, or throws if the budget is spent (and not extended).
  void spend_lp() {
    if (cancelled_ && cancelled_->load(std::memory_order_relaxed)) throw LpBudgetExhausted();
    while (lp_budget_ && work(stats_) >= *lp_budget_) {
      lp_budget_ = extend_budget_ ? extend_budget_() : std::nullopt;
      if (!lp_budget_) throw LpBudgetExhausted();
    }
    ++stats_.lps;
  }

  using BodyScore = std::pair<std::uint32_t, std::uint32_t>;

  struct Node {
    std::vector<Side> side;
    std::size_t moving = 0;
    std::vector<std::pair<std::size_t, bool>> constraints;  // (constraint rows, the pair's first body moves)
    // Per half-chart h (chart h / 2, fixed coordinate +1 for even h, -1 for
    // odd): the lexicographic minimum so far; nullopt once empty, which stays
    // so below this node.
    // Shared with the parent until an LP changes it (copies are not cheap).
    std::vector<std::shared_ptr<const FilteredLexSimplex>> states;
    std::vector<std::size_t> seen;  // states[h] is the minimum under constraints[0, seen[h])
    // For an empty half-chart: the constraints (keys) its Farkas certificate uses.
    std::vector<std::vector<std::size_t>> empty_because;
    std::vector<bool> has_key;  // by constraint key
    // Per body: its pairs with a moving body, with a decided one (next_body).
    std::vector<BodyScore> score;
  };

  // A constraint as a key: constraint rows id, and which of the pair moves.
  static std::size_t key_of(std::size_t id, bool first_moves) { return 2 * id + (first_moves ? 1 : 0); }

  void build_tables() {
    std::vector<PairRows> pairs;
    std::size_t rows = 3 * (dimension_ - 1);  // the box, and the cold start's artificial rows (start_at_lexmin)
    for (const PairCone& cone : cones_) {
      pairs.push_back(pair_rows(cone));
      rows += 2 * pairs.back().rows.size();
    }
    tables_.resize(dimension_);
    for (std::size_t k = 0; k < dimension_; ++k) {
      tables_[k] = unit_box(dimension_ - 1);
      tables_[k].reserve(rows);
    }
    row_owner_.reserve(rows);
    row_owner_.assign(tables_[0].size(), RowOwner{kNoConstraint, true, false});
    chosen_piece_.resize(cones_.size());
    for (std::size_t p = 0; p < cones_.size(); ++p) add_pair(p, pairs[p]);
  }

  // A pair's rows: its shared rows, then the other rows of its pieces (each
  // part sorted, each row once); a piece as the positions of its rows beyond
  // the shared ones. A piece is only added where its pair is cut, so the
  // shared rows are active already: a piece repeating them would add no
  // constraint, only table rows (and never an entering row: the first of
  // equally violated rows enters).
  struct PairRows {
    Matrix rows;
    std::size_t shared = 0;
    std::vector<std::vector<std::size_t>> pieces;  // none for a single-piece cone
  };

  static PairRows pair_rows(const PairCone& cone) {
    PairRows pair{shared_rows(cone), 0, {}};
    pair.shared = pair.rows.size();
    if (cone.pieces.size() == 1) return pair;
    const auto shared_begin = pair.rows.begin(), shared_end = pair.rows.end();
    Matrix beyond;
    for (const Matrix& piece : cone.pieces)
      std::set_difference(piece.begin(), piece.end(), shared_begin, shared_end, std::back_inserter(beyond));
    std::sort(beyond.begin(), beyond.end());
    beyond.erase(std::unique(beyond.begin(), beyond.end()), beyond.end());
    for (const Matrix& piece : cone.pieces) {
      std::vector<std::size_t> positions;
      for (const Vector& g : piece)
        if (!std::binary_search(shared_begin, shared_end, g))
          positions.push_back(pair.shared + static_cast<std::size_t>(std::lower_bound(beyond.begin(), beyond.end(), g) -
                                                                     beyond.begin()));
      pair.pieces.push_back(std::move(positions));
    }
    pair.rows.insert(pair.rows.end(), beyond.begin(), beyond.end());
    return pair;
  }

  // Positions as ranges, consecutive ones merged.
  static std::vector<RowRange> ranges_of(const std::vector<std::size_t>& positions) {
    std::vector<RowRange> ranges;
    for (std::size_t i : positions) {
      if (ranges.empty() || ranges.back().second != i) ranges.emplace_back(i, i);
      ++ranges.back().second;
    }
    return ranges;
  }

  void add_pair(std::size_t p, const PairRows& pair) {
    ConstraintRows block;
    for (bool forward : {true, false}) {
      (forward ? block.forward : block.backward) = tables_[0].size();
      for (std::size_t k = 0; k < dimension_; ++k)
        for (const Vector& g : pair.rows) tables_[k].push_back(chart_halfspace(forward ? g : -g, k));
      row_owner_.resize(row_owner_.size() + pair.shared, RowOwner{constraint_rows_.size(), forward, false});
      row_owner_.resize(tables_[0].size(), RowOwner{p, forward, true});
    }
    const auto add = [&](std::vector<RowRange> picks) {
      ConstraintRows rows = block;
      rows.picks = std::move(picks);
      constraint_rows_.push_back(std::move(rows));
      pair_of_constraint_.push_back(p);
      return constraint_rows_.size() - 1;
    };
    shared_id_.push_back(add(pair.shared == 0 ? std::vector<RowRange>{} : std::vector<RowRange>{{0, pair.shared}}));
    std::vector<std::size_t> pieces;
    for (const std::vector<std::size_t>& positions : pair.pieces) pieces.push_back(add(ranges_of(positions)));
    piece_ids_.push_back(std::move(pieces));
  }

  // Appends the table rows of constraint set `id` for the given direction.
  void append_rows(std::size_t id, bool forward, std::vector<RowRange>& out) const {
    const ConstraintRows& rows = constraint_rows_[id];
    const std::size_t first = forward ? rows.forward : rows.backward;
    for (const RowRange& pick : rows.picks) out.emplace_back(first + pick.first, first + pick.second);
  }

  // Whether the point of `state` satisfies constraint set `id` in the given direction.
  bool contains(const FilteredLexSimplex& state, std::size_t id, bool forward) const {
    const ConstraintRows& rows = constraint_rows_[id];
    const std::size_t first = forward ? rows.forward : rows.backward;
    return std::all_of(rows.picks.begin(), rows.picks.end(), [&](const RowRange& pick) {
      return state.filter().all_contain(first + pick.first, first + pick.second, state.point(),
                                        state.approximate_point());
    });
  }

  std::vector<RowRange> active_ranges(const Node& node, std::size_t h) const {
    const bool negative = h % 2 == 1;
    std::vector<RowRange> active = {{0, 2 * (dimension_ - 1)}};
    for (const auto& [id, first_moves] : node.constraints) append_rows(id, first_moves != negative, active);
    return active;
  }

  Vector witness(const Node& node, std::size_t h) const {
    Vector twist = embed_chart_point(node.states[h]->point(), h / 2);
    if (h % 2 == 1) twist = -twist;
    return twist;
  }

  // A half-chart whose state is a point of every constraint, or nullopt if
  // the constraints allow no twist but 0. A state whose point satisfies the
  // constraints added since it was computed is still the minimum (a smaller
  // set, the same point), so LPs are solved only when no state's point does.
  std::optional<std::size_t> feasible_half_chart(Node& node, std::size_t first_new) {
    for (std::size_t h = 0; h < node.states.size(); ++h) {
      if (!node.states[h]) continue;
      if (node.seen[h] == node.constraints.size() || satisfies_new_constraints(node, h)) {
        node.seen[h] = node.constraints.size();
        return h;
      }
    }
    if (known_lock(node, first_new)) return std::nullopt;
    for (std::size_t h = 0; h < node.states.size(); ++h) {
      if (!node.states[h]) continue;
      spend_lp();
      auto state = std::make_shared<FilteredLexSimplex>(*node.states[h]);
      const std::size_t before = state->pivots();
      const LexminResult result = state->solve(active_ranges(node, h));
      stats_.pivots += state->pivots() - before;
      if (result.status != LpStatus::optimal) {
        node.states[h].reset();
        node.empty_because[h] = certificate_keys(result.farkas, h % 2 == 1);
        continue;
      }
      node.states[h] = std::move(state);
      node.seen[h] = node.constraints.size();
      try_witness(node, h);
      return h;
    }
    remember_lock(node);
    return std::nullopt;
  }

  // The pairs whose constraints lock `lock` uses (for the recorder).
  std::vector<std::size_t> pairs_of_lock(std::size_t lock) const {
    std::vector<std::size_t> pairs;
    for (std::size_t key : locks_[lock]) pairs.push_back(pair_of_constraint_[key / 2]);
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
  }

  // The constraints whose rows a Farkas certificate of half-chart h combines.
  std::vector<std::size_t> certificate_keys(const RowCombination& farkas, bool negative) const {
    std::vector<std::size_t> keys;
    for (const auto& [row, weight] : farkas) {
      if (row >= row_owner_.size() || row_owner_[row].id == kNoConstraint) continue;  // box or artificial row
      const RowOwner& owner = row_owner_[row];
      keys.push_back(key_of(owner.of_pieces ? chosen_piece_[owner.id] : owner.id, owner.forward != negative));
    }
    return keys;
  }

  // Every half-chart is empty: the constraints their certificates use allow
  // only the zero twist wherever they all appear. Remember them as a lock.
  void remember_lock(const Node& node) {
    std::vector<std::size_t> lock;
    for (const std::vector<std::size_t>& keys : node.empty_because) lock.insert(lock.end(), keys.begin(), keys.end());
    std::sort(lock.begin(), lock.end());
    lock.erase(std::unique(lock.begin(), lock.end()), lock.end());
    for (std::size_t key : lock) locks_with_key_[key].push_back(locks_.size());
    last_lock_ = locks_.size();
    locks_.push_back(std::move(lock));
  }

  // Whether a remembered lock lies within the node's constraints; only locks
  // with a constraint added since the parent can be new here.
  bool known_lock(const Node& node, std::size_t first_new) {
    for (std::size_t c = first_new; c < node.constraints.size(); ++c) {
      const auto it = locks_with_key_.find(key_of(node.constraints[c].first, node.constraints[c].second));
      if (it == locks_with_key_.end()) continue;
      for (std::size_t lock : it->second) {
        bool inside = true;
        for (std::size_t key : locks_[lock]) inside = inside && node.has_key[key];
        if (inside) {
          ++stats_.lock_hits;
          last_lock_ = lock;
          return true;
        }
      }
    }
    return false;
  }

  bool satisfies_new_constraints(const Node& node, std::size_t h) const {
    const FilteredLexSimplex& state = *node.states[h];
    const bool negative = h % 2 == 1;
    for (std::size_t c = node.seen[h]; c < node.constraints.size(); ++c) {
      const auto& [id, first_moves] = node.constraints[c];
      if (!contains(state, id, first_moves != negative)) return false;
    }
    return true;
  }

  // The blocking graph of the whole assembly at the witness of half-chart h:
  // its sink components separate, whatever the search has decided so far.
  // Piece membership is read off the chart's rows with the certified filter
  // (exact signs, mostly in doubles).
  void try_witness(const Node& node, std::size_t h) {
    const auto start = std::chrono::steady_clock::now();
    ++stats_.covering_sets;
    const FilteredLexSimplex& state = *node.states[h];
    const bool negative = h % 2 == 1;
    const auto allows = [&](std::size_t p, bool first_moves) {
      const auto holds = [&](std::size_t id) { return contains(state, id, first_moves != negative); };
      if (!holds(shared_id_[p])) return false;
      return piece_ids_[p].empty() || std::any_of(piece_ids_[p].begin(), piece_ids_[p].end(), holds);
    };
    const bool connected = reaches_all_both_ways(allows);
    if (connected) ++stats_.strongly_connected;
    stats_.dbg_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (connected) return;
    std::vector<Arc> arcs;
    for (std::size_t p = 0; p < cones_.size(); ++p) {
      if (!allows(p, true)) arcs.emplace_back(cones_[p].first, cones_[p].second);
      if (!allows(p, false)) arcs.emplace_back(cones_[p].second, cones_[p].first);
    }
    const Vector twist = witness(node, h);
    for (const std::vector<std::size_t>& sink : sink_components(body_count_, arcs))
      if (!stopped_ && !on_separation_(sink, twist)) stopped_ = true;
  }

  // Whether the blocking graph (an arc from a pair's body to the other where
  // `allows` says that body cannot move alone) is strongly connected: body 0
  // reaches every body and every body reaches it. An arc is tested only
  // where it would reach a body not reached yet, since each test costs a
  // containment test per row of the pair.
  template <typename Allows>
  bool reaches_all_both_ways(const Allows& allows) const {
    for (bool outwards : {true, false}) {
      std::vector<bool> reached(body_count_, false);
      std::vector<std::size_t> stack = {0};
      reached[0] = true;
      std::size_t count = 1;
      while (!stack.empty()) {
        const std::size_t body = stack.back();
        stack.pop_back();
        for (std::size_t p : pairs_of_body_[body]) {
          const bool body_first = cones_[p].first == body;
          const std::size_t other = body_first ? cones_[p].second : cones_[p].first;
          // outwards: the arc body -> other; inwards: other -> body.
          if (reached[other] || allows(p, outwards == body_first)) continue;
          reached[other] = true;
          ++count;
          stack.push_back(other);
        }
      }
      if (count < body_count_) return false;
    }
    return true;
  }

  void assign(Node& node, std::size_t body, Side side) {
    node.side[body] = side;
    if (side == Side::moving) ++node.moving;
    for (std::size_t p : pairs_of_body_[body]) {
      const PairCone& cone = cones_[p];
      const std::size_t other_body = cone.first == body ? cone.second : cone.first;
      if (side == Side::moving) ++node.score[other_body].first;
      ++node.score[other_body].second;
      const Side other = node.side[other_body];
      if (other == Side::undecided || other == side) continue;
      add_constraint(node, shared_id_[p], node.side[cone.first] == Side::moving);
    }
  }

  void add_constraint(Node& node, std::size_t id, bool first_moves) {
    if (constraint_rows_[id].picks.empty()) return;  // no rows
    node.constraints.emplace_back(id, first_moves);
    node.has_key[key_of(id, first_moves)] = true;
  }

  // The undecided body with the most contacts to moving bodies, then to
  // decided ones: its assignment constrains the most.
  std::optional<std::size_t> next_body(const Node& node) const {
    std::optional<std::size_t> best;
    BodyScore best_score{0, 0};
    for (std::size_t b = 0; b < body_count_; ++b) {
      if (node.side[b] != Side::undecided) continue;
      if (!best || node.score[b] > best_score) {
        best = b;
        best_score = node.score[b];
      }
    }
    return best;
  }

  void visit() {
    ++stats_.candidates;
    if (progress_ && stats_.candidates % 256 == 1) progress_(stats_);  // the first at once
  }

  // Searches below `node`, which it uses up (the last child takes it over).
  void branch(Node& node, std::size_t first_new) {
    visit();
    if (!feasible_half_chart(node, first_new)) {
      ++stats_.pruned;
      if (recorder_) recorder_->leaf(pairs_of_lock(last_lock_));
      return;
    }
    if (stopped_) return;
    const std::optional<std::size_t> body = next_body(node);
    if (recorder_) body ? recorder_->split(*body) : recorder_->leaf({});
    if (!body) {
      if (node.moving > 0) decide_pieces(node, cut_unions(node), 0);
      return;
    }
    const std::size_t first_of_child = node.constraints.size();
    Node moving = node;
    assign(moving, *body, Side::moving);
    branch(moving, first_of_child);
    if (stopped_) return;
    assign(node, *body, Side::staying);  // the node itself is not needed after its last child
    branch(node, first_of_child);
  }

  // Cut pairs whose cone is a union of several pieces.
  std::vector<std::size_t> cut_unions(const Node& node) const {
    std::vector<std::size_t> unions;
    for (std::size_t p = 0; p < cones_.size(); ++p)
      if (!piece_ids_[p].empty() && node.side[cones_[p].first] != node.side[cones_[p].second]) unions.push_back(p);
    return unions;
  }

  // Complete assignment: some choice of one piece per cut union pair must
  // leave a nonzero twist. Returns true once one is found (and reported).
  bool decide_pieces(Node& node, const std::vector<std::size_t>& unions, std::size_t next) {
    if (next == unions.size()) {
      const std::optional<std::size_t> h = feasible_half_chart(node, node.constraints.size());
      std::vector<std::size_t> moving;
      for (std::size_t b = 0; b < body_count_; ++b)
        if (node.side[b] == Side::moving) moving.push_back(b);
      if (!stopped_ && !on_separation_(moving, witness(node, *h))) stopped_ = true;
      return true;
    }
    const PairCone& cone = cones_[unions[next]];
    for (std::size_t id : piece_ids_[unions[next]]) {
      chosen_piece_[unions[next]] = id;
      Node child = node;
      add_constraint(child, id, child.side[cone.first] == Side::moving);
      visit();
      if (!feasible_half_chart(child, node.constraints.size())) {
        ++stats_.pruned;
        continue;
      }
      if (stopped_ || decide_pieces(child, unions, next + 1)) return true;
    }
    return false;
  }

  const std::vector<PairCone>& cones_;
  std::size_t body_count_;
  std::size_t dimension_;
  const SeparationSink& on_separation_;
  PartitionStats& stats_;
  std::optional<std::size_t> lp_budget_;
  const std::atomic<bool>* cancelled_;
  const std::function<void(const PartitionStats&)>& progress_;
  SearchRecorder* recorder_;
  const BudgetExtension& extend_budget_;
  std::vector<std::vector<std::size_t>> pairs_of_body_;
  std::vector<std::vector<Halfspace>> tables_;  // per chart
  std::vector<ConstraintRows> constraint_rows_;
  struct RowOwner {
    std::size_t id;  // constraint rows id, the pair's index (of_pieces), or kNoConstraint
    bool forward;
    bool of_pieces;  // a row of the pair's pieces beyond the shared ones
  };
  static constexpr std::size_t kNoConstraint = static_cast<std::size_t>(-1);
  std::vector<RowOwner> row_owner_;              // per table row (the same layout in every chart)
  std::vector<std::vector<std::size_t>> locks_;  // sorted constraint keys allowing only the zero twist
  std::unordered_map<std::size_t, std::vector<std::size_t>> locks_with_key_;
  std::size_t last_lock_ = 0;                        // the lock of the latest pruning
  std::vector<std::size_t> pair_of_constraint_;      // per constraint rows id
  std::vector<std::size_t> shared_id_;               // per pair
  std::vector<std::vector<std::size_t>> piece_ids_;  // per pair; empty for single-piece cones
  // Per pair: the piece on the current path of decide_pieces (at most one
  // per pair is active), which owns the rows of_pieces.
  std::vector<std::size_t> chosen_piece_;
  bool stopped_ = false;
};

}  // namespace

void side_search(const std::vector<PairCone>& cones, std::size_t body_count, const MotionSpace& space, std::size_t root,
                 const SeparationSink& on_separation, PartitionStats& stats, std::optional<std::size_t> lp_budget,
                 const std::atomic<bool>* cancelled, const std::function<void(const PartitionStats&)>& progress,
                 SearchRecorder* recorder, const BudgetExtension& extend_budget) {
  SideSearch(cones, body_count, space, on_separation, stats, lp_budget, cancelled, progress, recorder, extend_budget)
      .run(root);
}

}  // namespace interlock
