// The voxel data sets' known answers (tests/data/datasets/README.md), from
// the .puz file to the decision.
#include <gtest/gtest.h>

#include <numeric>

#include "interlock/blocking/verify.h"
#include "interlock/contact/voxel_contacts.h"
#include "interlock/io/puz_reader.h"
#include "interlock/pipeline/contacts.h"
#include "interlock/pipeline/solve.h"
#include "support/decisions.h"

namespace interlock {
namespace {

std::string data(const std::string& name) { return std::string(INTERLOCK_TEST_DATA_DIR) + "/datasets/" + name; }

const char* const kPuzzles[] = {"desia/Cube_4x4x4_K9.puz", "desia/Cube_Hollow_4x4x4_K7", "desia/cube_5x5x5_K16.puz",
                                "desia/cartoon_dog.puz", "desia/bunny_15x14x11_K80.puz"};

TEST(VoxelDataSets, TheKeyPartTranslatesOutAndNoOtherSinglePartMoves) {
  for (const char* name : kPuzzles) {
    SCOPED_TRACE(name);
    const VoxelGrid grid = read_puz_file(data(name));
    const ContactSet assembly = voxel_contacts(grid, ContactBound::outer).assembly;
    std::vector<std::string> movable;
    for (std::size_t p = 0; p < assembly.parts.size(); ++p)
      if (testing::single_part_moves(assembly, p, MotionKind::translation)) movable.push_back(assembly.parts[p]);
    EXPECT_EQ(movable, std::vector<std::string>{"1"});
    RecordProperty(name, "movable single parts under translation: " +
                             std::accumulate(movable.begin(), movable.end(), std::string(),
                                             [](std::string a, const std::string& b) { return a + b + " "; }));
  }
}

TEST(VoxelDataSets, WholePuzzlesSeparateBothMotions) {
  for (const char* name : kPuzzles) {
    SCOPED_TRACE(name);
    const VoxelGrid grid = read_puz_file(data(name));
    for (MotionKind motion : {MotionKind::translation, MotionKind::rigid}) {
      PartitionOptions options;
      options.motion = motion;
      const SolveResult r = solve([&](ContactBound b) { return voxel_analysis(grid, b); }, options);
      ASSERT_EQ(r.result, Result::separable);
      const Separation& s = r.partition.separations.front();
      EXPECT_TRUE(verify_separation(r.contacts.assembly, {3, motion}, s.subset, s.twist).valid);
    }
  }
}

TEST(VoxelDataSets, BunnyWithPartsOneAndTwoFixedIsInterlockedUnderTranslation) {
  // TopoLite's expectation (multi-handed, parts 1 and 2 fixed): interlocking,
  // which implies the two-handed answer with 1 and 2 glued.
  const VoxelGrid grid = read_puz_file(data("topolite/bunny_15x14x11_K80.puz"));
  PartitionOptions options;
  options.groups = {{0, 1}};  // ids "1" and "2"
  ASSERT_EQ(grid.ids[0], "1");
  ASSERT_EQ(grid.ids[1], "2");
  const SolveResult r = solve([&](ContactBound b) { return voxel_analysis(grid, b); }, options);
  EXPECT_EQ(r.result, Result::interlocked);
  // With only part 1 fixed the key part still moves: the two-handed answer.
  options.groups = {};
  options.stationary = {0};
  const SolveResult one = solve([&](ContactBound b) { return voxel_analysis(grid, b); }, options);
  ASSERT_EQ(one.result, Result::separable);
  EXPECT_EQ(one.partition.separations.front().subset.size(), 79u);  // everything but part 1 moves
}

}  // namespace
}  // namespace interlock
