// Float exports of exact examples through the tolerance pipeline (snap,
// exact contacts, partition): the exact example's answer at every EPS, along
// the design's directions, or a clear refusal when EPS is below the noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <random>
#include <stdexcept>

#include "interlock/blocking/partition.h"
#include "interlock/contact/polyhedral_contacts.h"
#include "interlock/contact/tolerance.h"
#include "support/float_exports.h"
#include "support/meshes.h"

namespace interlock {
namespace {

using test::ExportKind;
using test::Placement;

struct ExampleCase {
  std::string name;
  std::vector<PartMesh> parts;
  std::vector<std::string> fixed;
};

PartMesh example_part(const std::string& example, const std::string& part) {
  return test::read_exact_off(std::string(INTERLOCK_SOURCE_DIR) + "/examples/" + example + "/parts/" + part + ".off",
                              part);
}

ExampleCase example(const std::string& name, const std::vector<std::string>& parts,
                    const std::vector<std::string>& fixed = {}) {
  ExampleCase c{name, {}, fixed};
  for (const std::string& part : parts) c.parts.push_back(example_part(name, part));
  return c;
}

ExampleCase peg_in_blind_hole() { return {"peg_in_blind_hole", test::peg_in_blind_hole(), {"block"}}; }

// The dovetail with the tail one unit longer than the socket: its side faces
// meet the socket's top face (z = 4) along lines.
ExampleCase proud_dovetail() {
  ExampleCase c = example("dovetail", {"tail", "socket"}, {"socket"});
  c.name = "proud_dovetail";
  for (Vec3& v : c.parts[0].vertices)
    if (v[2] == Rational(4)) v[2] = Rational(5);
  return c;
}

std::vector<ExampleCase> cases() {
  return {peg_in_blind_hole(), example("dovetail", {"tail", "socket"}, {"socket"}), proud_dovetail(),
          example("burr6", {"key", "x2", "y1", "y2", "z1", "z2"}),
          example("six_tetrahedra", {"P1", "P2", "P3", "P4", "P5", "P6"})};
}

struct Outcome {
  std::optional<std::string> error;  // the refusal, one line
  bool separable = false;
  std::vector<std::size_t> subset;
  Vector twist;
};

Outcome solve(const ExampleCase& c, const std::vector<PartMesh>& parts, MotionKind motion,
              const ToleranceOptions* tolerance) {
  Outcome out;
  try {
    std::vector<PartMesh> meshes = parts;
    if (tolerance) {
      ToleranceReport report;
      meshes = snap_to_tolerance(parts, *tolerance, report);
    }
    const ContactAnalysis analysis = polyhedral_contacts(meshes, {});
    PartitionOptions options;
    options.motion = motion;
    for (std::size_t p = 0; p < parts.size(); ++p)
      if (std::find(c.fixed.begin(), c.fixed.end(), parts[p].name) != c.fixed.end()) options.stationary.push_back(p);
    const PartitionResult result = partition(analysis.assembly, options);
    out.separable = result.separable;
    if (result.separable) {
      out.subset = result.separations.front().subset;
      out.twist = result.separations.front().twist;
    }
  } catch (const std::invalid_argument& e) {
    out.error = e.what();
  } catch (const ContactError& e) {
    out.error = e.what();
  }
  return out;
}

std::array<double, 3> approx3(const Vector& v) { return {v[0].to_double(), v[1].to_double(), v[2].to_double()}; }

// The sine of the angle between the lines along a and b.
double line_angle(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const std::array<double, 3> c = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  const auto length = [](const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  return length(c) / (length(a) * length(b));
}

std::vector<std::size_t> complement(const std::vector<std::size_t>& subset, std::size_t parts) {
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < parts; ++p)
    if (!std::binary_search(subset.begin(), subset.end(), p)) out.push_back(p);
  return out;
}

std::string to_text_twist(const Vector& v) {
  std::string text;
  for (const Rational& x : v) text += (text.empty() ? "" : ", ") + x.to_string();
  return "(" + text + ")";
}

struct Tally {
  std::size_t runs = 0, right = 0, refused = 0, wrong = 0;
};

// One export at one EPS and motion against the exact answer; failures say which.
void check(const ExampleCase& c, const Outcome& exact, const Outcome& snapped, MotionKind motion,
           const Placement& placement, bool rotated, double eps, double noise, const std::string& label, Tally& tally) {
  ++tally.runs;
  if (snapped.error) {
    ++tally.refused;
    std::cout << "refused: " << label << ": " << snapped.error->substr(0, 200) << "\n";
    // A refusal is an answer only when EPS is not clearly above the noise.
    EXPECT_LT(eps, 16 * noise) << label << ": refused: " << *snapped.error;
    return;
  }
  const bool same_answer = snapped.separable == exact.separable;
  // The design's direction, where the same bodies move (another subset may
  // be found first: the search order depends on the coordinates).
  const bool same_subset = snapped.subset == exact.subset || snapped.subset == complement(exact.subset, c.parts.size());
  bool design_direction = true;
  if (same_answer && same_subset && exact.separable && motion == MotionKind::translation) {
    if (rotated) {
      const std::array<double, 3> expected = test::place({placement.rotation, {}}, approx3(exact.twist));
      design_direction = line_angle(approx3(snapped.twist), expected) < 1e-5;
    } else {
      design_direction = snapped.twist == exact.twist || snapped.twist == -exact.twist;
    }
  }
  if (same_answer && design_direction) {
    ++tally.right;
    return;
  }
  ++tally.wrong;
  ADD_FAILURE() << label << ": " << (snapped.separable ? "separable" : "interlocked")
                << " (exact: " << (exact.separable ? "separable" : "interlocked") << ")"
                << (same_answer ? ", direction " + to_text_twist(snapped.twist) + " not the design's" : "");
}

// Every case exported with each seed, both placements and both kinds, at
// each EPS and motion, checked against the exact example.
Tally run_exports(const std::vector<MotionKind>& motions, const std::vector<unsigned>& seeds,
                  const std::vector<double>& epsilons) {
  Tally tally;
  for (const ExampleCase& c : cases())
    for (const MotionKind motion : motions) {
      const Outcome exact = solve(c, c.parts, motion, nullptr);
      EXPECT_FALSE(exact.error) << c.name << ": " << *exact.error;
      for (const bool rotated : {false, true})
        for (const ExportKind kind : {ExportKind::float32, ExportKind::noisy})
          for (const unsigned seed : seeds) {
            std::mt19937 rng(seed);
            const Placement placement = rotated ? test::random_placement(rng, 10) : test::identity_placement(rng, 10);
            double noise = 0;
            const std::vector<PartMesh> exported = test::float_export(c.parts, placement, kind, rng, noise);
            for (const double eps : epsilons) {
              ToleranceOptions options;
              options.distance = Rational::from_double(eps);
              const Outcome snapped = solve(c, exported, motion, &options);
              const std::string label =
                  c.name + (motion == MotionKind::rigid ? " rigid" : " translation") +
                  (rotated ? " rotated" : " unrotated") + (kind == ExportKind::float32 ? " float32" : " noisy") +
                  " seed " + std::to_string(seed) + " eps " + std::to_string(eps) + " (noise " + std::to_string(noise) +
                  ")" + (snapped.error ? "" : " twist " + to_text_twist(snapped.twist));
              check(c, exact, snapped, motion, placement, rotated, eps, noise, label, tally);
            }
          }
    }
  std::cout << "float exports: " << tally.runs << " runs, " << tally.right << " the exact answer, " << tally.refused
            << " refused, " << tally.wrong << " wrong\n";
  return tally;
}

TEST(FloatExports, GiveTheExactExamplesAnswerAtEveryTolerance) {
  const Tally tally = run_exports({MotionKind::translation, MotionKind::rigid}, {1, 2}, {1e-5, 1e-4, 1e-3});
  EXPECT_EQ(tally.runs, 240u);
  EXPECT_GE(tally.right, 200u);  // refusals only where EPS is near the noise (checked in each run)
}

TEST(FloatExports, ExactExamplesStayAsTheyAre) {
  for (const ExampleCase& c : cases()) {
    ToleranceOptions options;
    options.distance = Rational(1, 10000);
    ToleranceReport report;
    const std::vector<PartMesh> snapped = snap_to_tolerance(c.parts, options, report);
    EXPECT_EQ(report.moved_vertices, 0u) << c.name;
    EXPECT_FALSE(report.rotated_frame) << c.name;
    for (std::size_t p = 0; p < c.parts.size(); ++p)
      for (const Vec3& v : snapped[p].vertices)
        EXPECT_NE(std::find(c.parts[p].vertices.begin(), c.parts[p].vertices.end(), v), c.parts[p].vertices.end());
  }
}

// Monotone in practice: a finer grid of EPS from just above the noise to
// 1e-3 on other exports gives the exact answer at every step.
TEST(FloatExports, GiveOneAnswerFromJustAboveTheNoiseTo1em3) {
  const Tally tally = run_exports({MotionKind::translation}, {3, 4}, {2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3});
  EXPECT_EQ(tally.refused, 0u);
}

// A tetrahedron and a smaller mirror image standing on its face: no two
// face normals are perpendicular, yet all are small integer vectors in the
// design's frame. Rotated and exported, they used to get no shared frame
// (normals with 14-digit entries); now the frame is matched from the two
// largest clusters.
TEST(FloatExports, ARotatedDesignWithoutRightAnglesKeepsItsFrame) {
  const auto tetrahedron = [](const std::string& name, const std::array<Vec3, 4>& corners) {
    PartMesh m;
    m.name = name;
    m.source = "test " + name;
    m.vertices = {corners.begin(), corners.end()};
    m.faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
    return m;
  };
  using test::point3;
  const std::vector<PartMesh> design = {
      tetrahedron("base", {point3(3, 3, 3), point3(3, -3, -3), point3(-3, 3, -3), point3(-3, -3, 3)}),
      tetrahedron("top", {point3(-3, -3, -3), point3(1, -2, -2), point3(-2, 1, -2), point3(-2, -2, 1)})};
  std::mt19937 rng(5);
  const Placement placement = test::random_placement(rng, 10);
  double noise = 0;
  const std::vector<PartMesh> exported = test::float_export(design, placement, ExportKind::float32, rng, noise);
  for (const double eps : {1e-5, 1e-3}) {
    ToleranceOptions options;
    options.distance = Rational::from_double(eps);
    ToleranceReport report;
    const std::vector<PartMesh> snapped = snap_to_tolerance(exported, options, report);
    ASSERT_TRUE(report.rotated_frame) << eps;
    ASSERT_EQ(report.frame_rotation.size(), 3u);
    const auto in_frame = [&](const Vector& world) {  // R^T world, primitive
      Vector out(3);
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) out[j] += report.frame_rotation[i][j] * world[i];
      make_primitive(out);
      return out;
    };
    const auto small = [](const Vector& v) {
      return std::all_of(v.begin(), v.end(),
                         [](const Rational& x) { return x.is_integer() && x.abs() <= Rational(8); });
    };
    for (const NormalCluster& c : report.normal_clusters) EXPECT_TRUE(small(in_frame(c.normal))) << eps;
    const ContactAnalysis analysis = polyhedral_contacts(snapped, {});
    PartitionOptions partition_options;
    partition_options.stationary = {0};
    const PartitionResult result = partition(analysis.assembly, partition_options);
    ASSERT_TRUE(result.separable) << eps;
    EXPECT_EQ(result.separations.front().subset, std::vector<std::size_t>{1}) << eps;
  }
}

}  // namespace
}  // namespace interlock
