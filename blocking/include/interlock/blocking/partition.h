// The partitioning engine: is there a nonempty proper subset of the bodies
// that moves, as one rigid body, with an infinitesimal twist without
// colliding (to first order) with the rest?
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "interlock/arrangement/covered_cells.h"
#include "interlock/kernel/motion.h"
#include "interlock/model/contact_set.h"

namespace interlock {

enum class PartitionMethod {
  mcc,        // maximally covered cells: lexmin vertices of <= d pair polytopes per chart
  subsets,    // baseline: one exact LP per subset (up to complement); n <= 20 bodies
  sides,      // branch and bound over the side of each body, pruned when the cut pairs allow no twist
  automatic,  // "auto": sides and mcc in turn with growing work budgets until one decides
};

// "mcc", "subsets", "sides", "auto"; nullopt for other names.
std::optional<PartitionMethod> parse_partition_method(const std::string& name);

struct PartitionStats {
  std::size_t bodies = 0;       // after gluing (groups, and bodies locked to each other)
  std::size_t locked = 0;       // bodies glued to others because no relative motion is possible
  std::size_t pairs = 0;        // ordered pairs in contact (the paper's K)
  std::size_t constraints = 0;  // distinct contact rows over all pairs (the paper's N)
  std::size_t charts = 0;       // charts of the direction sphere searched
  std::size_t candidates = 0;   // candidate sets visited (mcc) or subsets tried
  std::size_t lps = 0;          // exact LPs solved
  std::size_t pivots = 0;
  std::size_t covering_sets = 0;  // distinct covering sets examined (DBGs tested)
  std::size_t pruned = 0;         // subtrees skipped: no blocking graph below could be separating
  std::size_t strongly_connected = 0;
  std::size_t lock_hits = 0;           // sides: subtrees pruned by a remembered set of cut pairs that allows no twist
  std::size_t containment_checks = 0;  // mcc: point-in-polytope tests (CoveredCellsStats)
  std::size_t abandoned_attempts = 0;  // auto: runs that hit their budget before this one decided
  std::size_t abandoned_work = 0;      // the work those runs did (see work(); not included above)
  double seconds = 0;
  double dbg_seconds = 0;  // of which building and testing blocking graphs (pruning tests included)
  // For progress displays: the method counting, and its work budget (auto's round; 0: none).
  PartitionMethod running = PartitionMethod::mcc;
  std::size_t budget = 0;
};

// The sides search's tree in depth-first order, for certificates
// (certificate.h proves its leaves): a split of a body is followed by its
// subtree with the body moving, then staying; a leaf carries the pairs of
// bodies (first < second) whose rows its pruning used (none: every body
// decided).
struct SidesTreeEvent {
  bool split = false;
  std::size_t body = 0;  // split
  std::vector<std::pair<std::size_t, std::size_t>> lock_pairs;
};

struct SidesTree {
  std::vector<std::vector<std::size_t>> bodies;  // the parts of the bodies the events index
  std::size_t root = 0;                          // the body that stays
  std::vector<SidesTreeEvent> events;
};

struct PartitionOptions {
  MotionKind motion = MotionKind::translation;
  PartitionMethod method = PartitionMethod::mcc;
  bool all = false;                              // report every distinct movable subset found, not only the first
  std::vector<std::vector<std::size_t>> groups;  // parts glued into one body
  // Parts that stay (the ground): a separation is reported from the side
  // without them. Otherwise from the side without the base (the one part
  // with the most contacts), else the smaller side, else the side whose
  // twist rises (its last nonzero translation component is positive).
  std::vector<std::size_t> stationary;
  bool check_certificates = false;  // re-verify every LP answer
  // auto: with 2 threads, each round runs sides and mcc side by side and
  // keeps what one-after-the-other would (sides if it decided, else mcc), so
  // the answer, the separation and the counts do not depend on it. 0: 2 if
  // the machine has two cores; 1: one after the other.
  std::size_t threads = 0;
  // Keep what make_certificate (certificate.h) needs to prove the answer:
  // when the sides search decides, its tree (PartitionResult::sides_tree).
  bool certificate = false;
  // Called now and then with the running statistics (for progress displays).
  std::function<void(const PartitionStats&)> progress;
};

struct Separation {
  std::vector<std::size_t> subset;  // parts that move with the twist, sorted
  // Primitive integer vector, length D: a central twist of the separating
  // cone, made simple (blocking/src/central_twist.h); a translation when a
  // translation separates.
  Vector twist;
};

// How an answer came without search.
enum class Shortcut {
  none,                  // it needed the search
  disconnected,          // the contact graph is not connected: any twist separates its components
  every_body_locked,     // every body is locked to its neighbours: no relative motion at all
  translation_separates  // rigid motion: a translation (found by the translation search) separates
};

// The shortcut's name, as in JSON: "disconnected".
const char* to_string(Shortcut shortcut);

struct PartitionResult {
  PartitionMethod method = PartitionMethod::mcc;  // the method that decided (never automatic)
  bool separable = false;
  std::vector<Separation> separations;  // first (or every, with `all`) separation found
  Shortcut shortcut = Shortcut::none;
  PartitionStats stats;
  // With options.certificate, when the sides search decided: its tree.
  std::shared_ptr<const SidesTree> sides_tree;
};

// (Work budgets and test hooks: partition_internal.h.)
// Throws std::invalid_argument for fewer than two bodies, and for
// `subsets` with more than kMaxSubsetBodies bodies. Every reported
// separation is checked with verify_separation; a failure throws
// std::logic_error (an internal error, which the tests show cannot happen).
PartitionResult partition(const ContactSet& assembly, const PartitionOptions& options);

// Work in LP equivalents, what PartitionTuning::lp_budget limits: LPs plus one per
// kChecksPerLp point-in-polytope tests (covered_cells.h).
inline std::size_t work(const PartitionStats& stats) { return stats.lps + stats.containment_checks / kChecksPerLp; }

inline constexpr std::size_t kMaxSubsetBodies = 20;

const char* to_string(PartitionMethod method);

}  // namespace interlock
