// The multi-handed LP, exact against floating point: the rows of the
// multi-handed test (one twist per non-ground part, a on the moving part's
// twist, -a on the fixed part's) proved to allow only zero by interlock's
// exact proof (an LP in doubles, an exact solve), and the same cone solved
// by CLP in doubles (what TopoLite uses): max s . X over rows . X >= 0,
// s . X <= 1, with s the sum of the rows (optimum 0 iff the cone is {0}).
//
//     bench_multi_hand_lp [ASSEMBLY [FIXED,...]]   (default: the bunny, parts 1 and 2 fixed)
//
// Prints one CSV line per motion: CPU seconds of each (best of three) and
// their ratio exact / CLP. Contacts: the outer bound, as solve's first step.
#include <ClpSimplex.hpp>

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cpu_time.h"
#include "interlock/io/assembly_input.h"
#include "interlock/kernel/motion.h"
#include "interlock/pipeline/contacts.h"
#include "nonzero_cone.h"

namespace interlock {
namespace {

// The rows, primitive and without repeated directions, as the test has them.
Matrix multi_hand_rows(const ContactSet& assembly, const MotionSpace& space, const std::vector<bool>& ground) {
  const std::size_t block = static_cast<std::size_t>(space.dimension());
  std::vector<std::size_t> offset(assembly.parts.size(), 0);
  std::size_t dimension = 0;
  for (std::size_t p = 0; p < assembly.parts.size(); ++p)
    if (!ground[p]) offset[p] = dimension, dimension += block;
  std::set<Vector> rows;
  for (const Contact& c : assembly.contacts) {
    if (ground[c.moving] && ground[c.fixed]) continue;
    const Vector a = contact_row(space, c.point, c.normal);
    Vector row(dimension);
    for (std::size_t l = 0; l < block; ++l) {
      if (!ground[c.moving]) row[offset[c.moving] + l] += a[l];
      if (!ground[c.fixed]) row[offset[c.fixed] + l] -= a[l];
    }
    make_primitive(row);
    rows.insert(row);
  }
  return {rows.begin(), rows.end()};
}

struct ClpAnswer {
  bool optimal = false;
  double value = 0;
  double worst_violation = 0;
};

ClpAnswer clp_cone(const Matrix& rows) {
  const int d = static_cast<int>(rows.front().size()), m = static_cast<int>(rows.size());
  std::vector<double> sum(static_cast<std::size_t>(d), 0.0);
  std::vector<int> starts = {0}, indices;
  std::vector<double> values;
  // Column-major: column l holds the entries of coordinate l of every row,
  // then of the normalising row s . X <= 1.
  std::vector<std::vector<std::pair<int, double>>> columns(static_cast<std::size_t>(d));
  for (int i = 0; i < m; ++i)
    for (int l = 0; l < d; ++l) {
      const double v = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(l)].to_double();
      if (v == 0) continue;
      columns[static_cast<std::size_t>(l)].emplace_back(i, v);
      sum[static_cast<std::size_t>(l)] += v;
    }
  for (int l = 0; l < d; ++l) {
    for (const auto& [i, v] : columns[static_cast<std::size_t>(l)]) indices.push_back(i), values.push_back(v);
    if (sum[static_cast<std::size_t>(l)] != 0) indices.push_back(m), values.push_back(sum[static_cast<std::size_t>(l)]);
    starts.push_back(static_cast<int>(indices.size()));
  }
  std::vector<double> column_lower(static_cast<std::size_t>(d), -COIN_DBL_MAX),
      column_upper(static_cast<std::size_t>(d), COIN_DBL_MAX);
  std::vector<double> row_lower(static_cast<std::size_t>(m) + 1, 0.0),
      row_upper(static_cast<std::size_t>(m) + 1, COIN_DBL_MAX);
  row_lower.back() = -COIN_DBL_MAX;
  row_upper.back() = 1.0;
  std::vector<double> objective(sum.size());
  for (std::size_t l = 0; l < sum.size(); ++l) objective[l] = -sum[l];  // minimise -s . X
  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(d, m + 1, starts.data(), indices.data(), values.data(), column_lower.data(), column_upper.data(),
                    objective.data(), row_lower.data(), row_upper.data());
  model.dual();
  // The rows' worst violation at CLP's point (rows are primitive integers).
  const double* x = model.primalColumnSolution();
  double worst = 0;
  for (const Vector& row : rows) {
    double value = 0;
    for (std::size_t l = 0; l < row.size(); ++l) value += row[l].to_double() * x[l];
    worst = std::max(worst, -value);
  }
  return {model.isProvenOptimal(), -model.objectiveValue(), worst};
}

template <typename F>
double best_of_three(F&& run) {
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    const double start = bench::thread_cpu_seconds();
    run();
    best = std::min(best, bench::thread_cpu_seconds() - start);
  }
  return best;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

}  // namespace
}  // namespace interlock

int main(int argc, char** argv) {
  using namespace interlock;
  const std::string path =
      argc > 1 ? argv[1] : std::string(INTERLOCK_SOURCE_DIR) + "/tests/data/datasets/topolite/bunny";
  const std::vector<std::string> fixed = split(argc > 2 ? argv[2] : "part_1,part_2");
  const ContactSet assembly = analyse_contacts(read_assembly_file(path), ContactBound::outer).assembly;
  std::vector<bool> ground(assembly.parts.size(), false);
  for (const std::string& name : fixed)
    for (std::size_t p = 0; p < assembly.parts.size(); ++p) ground[p] = ground[p] || assembly.parts[p] == name;
  std::printf("motion,rows,dimension,exact_answer,exact_s,clp_answer,clp_s,ratio\n");
  for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    const MotionSpace space{assembly.ambient, motion};
    const Matrix rows = multi_hand_rows(assembly, space, ground);
    const std::size_t d = rows.front().size();
    bool locked = false;
    const double exact = best_of_three([&] {
      std::size_t lps = 0;
      locked = zero_cone_proof(rows, d, lps).has_value();
    });
    ClpAnswer clp;
    const double floating = best_of_three([&] { clp = clp_cone(rows); });
    std::printf("%s,%zu,%zu,%s,%.4f,%s,%.4f,%.2f\n", motion == MotionKind::rigid ? "rigid" : "translation", rows.size(),
                d, locked ? "locked" : "not proved", exact,
                clp.optimal ? (clp.value < 1e-6 ? "locked" : "mobile") : "no optimum", floating, exact / floating);
    std::fprintf(stderr, "%s: CLP's optimum %g, its worst row violation %g\n",
                 motion == MotionKind::rigid ? "rigid" : "translation", clp.value, clp.worst_violation);
  }
}
