// The data sets' meshes, from the files to the decision (SOURCES.md,
// tests/data/datasets/README.md): TopoLite's OBJ parts (T-junctions) agree
// with the same puzzles as voxels, and the known answers come out.
#include <gtest/gtest.h>

#include <algorithm>

#include "interlock/blocking/verify.h"
#include "interlock/contact/tolerance.h"
#include "interlock/contact/voxel_contacts.h"
#include "interlock/io/assembly_input.h"
#include "interlock/io/puz_reader.h"
#include "interlock/pipeline/contacts.h"
#include "interlock/pipeline/solve.h"
#include "support/decisions.h"

namespace interlock {
namespace {

std::string data(const std::string& name) { return std::string(INTERLOCK_TEST_DATA_DIR) + "/datasets/" + name; }

std::size_t index_of(const Assembly& input, const std::string& name) {
  const std::vector<std::string> names = part_names(input);
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return static_cast<std::size_t>(it - names.begin());
}

TEST(MeshDataSets, CubeObjPartsWithTJunctionsMatchTheVoxelPuzzle) {
  const Assembly input = read_assembly_file(data("topolite/cube4x4x4_K9"));
  ASSERT_EQ(input.parts.size(), 9u);
  const ContactAnalysis mesh = analyse_contacts(input, ContactBound::outer);
  const ContactAnalysis voxel = voxel_analysis(read_puz_file(data("topolite/Cube_4x4x4_K9.puz")), ContactBound::outer);
  // The meshes are a rigid image of the voxels: the same numbers of rows.
  EXPECT_EQ(mesh.assembly.contacts.size(), voxel.assembly.contacts.size());
  EXPECT_EQ(mesh.assembly.union_contacts.size(), voxel.assembly.union_contacts.size());
  EXPECT_EQ(mesh.pairs.size(), voxel.pairs.size());
  std::vector<std::string> movable;
  for (std::size_t p = 0; p < mesh.assembly.parts.size(); ++p)
    if (testing::single_part_moves(mesh.assembly, p, MotionKind::translation))
      movable.push_back(mesh.assembly.parts[p]);
  EXPECT_EQ(movable, std::vector<std::string>{"cube4x4x4_K9_part_1"});
}

TEST(MeshDataSets, BunnyObjParts) {
  const Assembly input = read_assembly_file(data("topolite/bunny"));
  ASSERT_EQ(input.parts.size(), 80u);
  const ContactAnalysis outer = analyse_contacts(input, ContactBound::outer);
  const ContactAnalysis voxel =
      voxel_analysis(read_puz_file(data("topolite/bunny_15x14x11_K80.puz")), ContactBound::outer);
  EXPECT_EQ(outer.assembly.contacts.size(), voxel.assembly.contacts.size());
  EXPECT_EQ(outer.assembly.union_contacts.size(), voxel.assembly.union_contacts.size());

  // Parts 1 and 2 glued as the ground: interlocked under translation
  // (TopoLite's expectation, two-handed consequence).
  PartitionOptions options;
  options.stationary = {index_of(input, "part_1"), index_of(input, "part_2")};
  std::sort(options.stationary.begin(), options.stationary.end());
  options.groups = {options.stationary};
  const SolveResult glued = solve([&](ContactBound) { return outer; }, options);
  EXPECT_EQ(glued.result, Result::interlocked);
  options.method = PartitionMethod::sides;
  EXPECT_EQ(solve([&](ContactBound) { return outer; }, options).result, Result::interlocked);

  options.method = PartitionMethod::mcc;

  // Only part 1 fixed: the two-handed answer is "separable": everything
  // but part 1 translates away from it.
  options.stationary = {index_of(input, "part_1")};
  options.groups = {options.stationary};
  const SolveResult one = solve([&](ContactBound) { return outer; }, options);
  ASSERT_EQ(one.result, Result::separable);
  const Separation& s = one.partition.separations.front();
  EXPECT_EQ(s.subset.size(), 79u);
  EXPECT_TRUE(verify_separation(outer.assembly, {3, MotionKind::translation}, s.subset, s.twist).valid);
}

// Parts 1 and 2 glued as the ground under rigid motion (TopoLite's "both
// motions"): interlocked. The outer bound (more motions allowed along edge
// contacts) is interlocked already, so the inner one is never needed.
// mcc's d = 5 search over the 1260 pair polytopes takes far too long here
// (docs/results.md); the side search decides it. Release only: run-tests
// leaves it out of the sanitizer pass (about a minute there).
TEST(MeshDataSets, BunnyRigidGluedBaseIsInterlocked) {
  const Assembly input = read_assembly_file(data("topolite/bunny"));
  PartitionOptions options;
  options.motion = MotionKind::rigid;
  options.method = PartitionMethod::sides;
  options.stationary = {index_of(input, "part_1"), index_of(input, "part_2")};
  std::sort(options.stationary.begin(), options.stationary.end());
  options.groups = {options.stationary};
  const SolveResult rigid = solve([&](ContactBound b) { return analyse_contacts(input, b); }, options);
  EXPECT_EQ(rigid.result, Result::interlocked);
  EXPECT_EQ(rigid.bound, SolveBound::outer);
  EXPECT_EQ(rigid.partition.stats.bodies, 79u);
}

TEST(MeshDataSets, CompasBlocksLiftOff) {
  for (const char* name : {"compas_assembly/stack_assembly.json", "compas_assembly/two-blocks_assembly.json",
                           "compas_assembly/arch_assembly.json", "compas_assembly/wall.json"}) {
    SCOPED_TRACE(name);
    const Assembly input = read_assembly_file(data(name));
    const ContactAnalysis contacts = analyse_contacts(input, ContactBound::outer);
    EXPECT_TRUE(contacts.assembly.union_contacts.empty());  // face-face contacts only
    EXPECT_FALSE(contacts.assembly.contacts.empty());
    // The highest block (largest contact-free top) moves alone: find the
    // part that is never the fixed part of a contact with an upward normal.
    std::vector<bool> supports_something(contacts.assembly.parts.size(), false);
    for (const Contact& c : contacts.assembly.contacts) {
      // normal points from fixed into moving; upward means fixed is below.
      if (c.normal[2].sign() > 0) supports_something[c.fixed] = true;
      if (c.normal[2].sign() < 0) supports_something[c.moving] = true;
    }
    std::size_t lifted = 0;
    for (std::size_t p = 0; p < contacts.assembly.parts.size(); ++p) {
      if (supports_something[p]) continue;
      EXPECT_TRUE(testing::single_part_moves(contacts.assembly, p, MotionKind::translation))
          << contacts.assembly.parts[p];
      ++lifted;
    }
    EXPECT_GT(lifted, 0u);
  }
}

TEST(MeshDataSets, FloatMeshesAreRefusedInExactMode) {
  // Ania_200417_multihand has faces that are planar only up to float noise.
  try {
    analyse_contacts(read_assembly_file(data("topolite/Ania_200417_multihand")), ContactBound::outer);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not planar"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace interlock

namespace interlock {
namespace {

ToleranceOptions tolerance(long numerator, long denominator) {
  ToleranceOptions options;
  options.distance = Rational(numerator, denominator);
  return options;
}

TEST(MeshDataSets, BetweenbarsInToleranceModeLetsTheTriangleMove) {
  // SOURCES.md: with every part fixed except piece4_tri it is not
  // interlocking (TopoLite's 6-DOF model): piece4_tri moves.
  const std::string dir = data("topolite/Ania_200127_betweenbars");
  EXPECT_THROW(analyse_contacts(read_assembly_file(dir), ContactBound::outer),
               InputError);  // exact: overlapping floats
  const ToleranceOptions options = tolerance(1, 100000);
  Assembly input = read_assembly_file(dir);
  apply_tolerance(input, options);
  const ContactAnalysis contacts = analyse_contacts(input, ContactBound::outer);
  ASSERT_TRUE(contacts.tolerance);
  EXPECT_GT(contacts.tolerance->largest_overlap, 0);
  PartitionOptions p;
  p.stationary = {index_of(input, "piece0"), index_of(input, "piece1"), index_of(input, "piece2"),
                  index_of(input, "piece3")};
  p.groups = {p.stationary};
  p.motion = MotionKind::rigid;
  const SolveResult rigid = solve([&](ContactBound) { return contacts; }, p);
  ASSERT_EQ(rigid.result, Result::separable);
  EXPECT_EQ(rigid.partition.separations.front().subset, std::vector<std::size_t>{index_of(input, "piece4_tri")});
  // It has to turn: no translation frees it.
  p.motion = MotionKind::translation;
  EXPECT_EQ(solve([&](ContactBound) { return contacts; }, p).result, Result::interlocked);
}

TEST(MeshDataSets, MultihandInToleranceModeIsInterlocked) {
  // No stated answer (SOURCES.md); recorded: with EPS = 1e-4 (its
  // coordinates are rounded to about 5e-5) no proper subset moves, by
  // translation or rigid motion.
  const ToleranceOptions options = tolerance(1, 10000);
  Assembly input = read_assembly_file(data("topolite/Ania_200417_multihand"));
  apply_tolerance(input, options);
  for (const MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
    PartitionOptions p;
    p.motion = motion;
    EXPECT_EQ(solve([&](ContactBound b) { return analyse_contacts(input, b); }, p).result, Result::interlocked);
  }
}

}  // namespace
}  // namespace interlock
