// The facade, as a program outside the tree uses it.
#include "interlock/interlock.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

const std::filesystem::path kExamples = std::filesystem::path(INTERLOCK_SOURCE_DIR) / "examples";

std::vector<interlock::Rational> twist(std::initializer_list<long> values) { return {values.begin(), values.end()}; }

interlock::CertificateClaim interlocked_or_separable(interlock::Result result) {
  return result == interlock::Result::separable ? interlock::CertificateClaim::separable
                                                : interlock::CertificateClaim::interlocked;
}

TEST(Interlock, DecidesBothMotionsWithExactTwists) {
  const interlock::ContactSet contacts = interlock::read_contacts(kExamples / "contacts" / "square_in_frame_2d.json");
  EXPECT_EQ(contacts.explanation, nullptr);  // read, not found
  const interlock::Partition translation = interlock::partition(contacts, interlock::Motion::translation);
  EXPECT_EQ(translation.result, interlock::Result::interlocked);
  EXPECT_TRUE(translation.subset.empty());
  const interlock::Partition rigid = interlock::partition(contacts, interlock::Motion::rigid);
  ASSERT_EQ(rigid.result, interlock::Result::separable);
  EXPECT_EQ(rigid.subset, (std::vector<std::string>{"A"}));
  EXPECT_EQ(rigid.twist, twist({0, 0, 1}));
  EXPECT_EQ(rigid.bound, interlock::SolveBound::exact);
}

TEST(Interlock, VerifiesARightClaimAndRejectsAWrongOne) {
  const interlock::ContactSet peg = interlock::read_contacts(kExamples / "contacts" / "peg_in_hole.json");
  const interlock::Verification up = interlock::verify(peg, interlock::Motion::translation, {"peg"}, twist({0, 0, 1}));
  EXPECT_TRUE(up.valid);
  EXPECT_EQ(up.contacts_checked, 20u);
  const interlock::Verification sideways =
      interlock::verify(peg, interlock::Motion::translation, {"peg"}, twist({1, 0, 0}));
  EXPECT_FALSE(sideways.valid);
  EXPECT_FALSE(sideways.violated.empty());
  EXPECT_THROW(interlock::verify(peg, interlock::Motion::translation, {"nail"}, twist({0, 0, 1})),
               std::invalid_argument);
  EXPECT_THROW(interlock::verify(peg, interlock::Motion::rigid, {"peg"}, twist({0, 0, 1})), std::invalid_argument);
}

TEST(Interlock, SolvesAnAssemblyAndWritesItsContacts) {
  const interlock::Assembly dovetail = interlock::read_assembly(kExamples / "dovetail" / "assembly.json");
  const interlock::Partition solved = interlock::solve(dovetail, interlock::Motion::rigid);
  ASSERT_EQ(solved.result, interlock::Result::separable);
  EXPECT_EQ(solved.subset, std::vector<std::string>{"tail"});
  ASSERT_EQ(solved.twist.size(), 6u);
  EXPECT_EQ(solved.contacts.parts.size(), 2u);
  const interlock::ContactSet found = interlock::find_contacts(dovetail);
  ASSERT_NE(found.explanation, nullptr);
  EXPECT_FALSE(found.explanation->pairs.empty());
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "interlock_facade_contacts.json";
  interlock::write_contacts(found, file);
  const interlock::ContactSet read = interlock::read_contacts(file);
  std::filesystem::remove(file);
  EXPECT_EQ(read.contacts.size(), found.contacts.size());
  const interlock::Partition again = interlock::partition(read, interlock::Motion::translation);
  EXPECT_EQ(again.result, interlock::Result::separable);
  EXPECT_EQ(again.subset, std::vector<std::string>{"tail"});
}

TEST(Interlock, BadInputThrowsInputErrorWithFilePlaceAndProblem) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "interlock_facade_bad.json";
  std::ofstream(file) << R"({"format": "interlock-contacts/1", "parts": ["A", "B"], "contacts": [
    {"moving": "A", "fixed": "B", "point": [0, 0], "normal": [0, "1/0"]}]})";
  try {
    interlock::read_contacts(file);
    ADD_FAILURE() << "no InputError";
  } catch (const interlock::InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.place(), "/contacts/0/normal/1");
    EXPECT_FALSE(e.problem().empty());
    EXPECT_EQ(std::string(e.what()), e.file() + ": " + e.place() + ": " + e.problem());
  }
  std::filesystem::remove(file);
}

TEST(Interlock, ToleranceOnAVoxelPuzzleIsAnInputError) {
  const std::filesystem::path puzzle =
      std::filesystem::path(INTERLOCK_SOURCE_DIR) / "tests" / "data" / "datasets" / "desia" / "Cube_4x4x4_K9.puz";
  interlock::ReadOptions options;
  options.tolerance = interlock::ToleranceOptions{interlock::Rational(1, 1000)};
  try {
    interlock::read_assembly(puzzle, options);
    ADD_FAILURE() << "no InputError";
  } catch (const interlock::InputError& e) {
    EXPECT_EQ(e.file(), puzzle.string());
    EXPECT_NE(e.problem().find("voxel puzzles are exact"), std::string::npos) << e.what();
  }
  // Without it the puzzle is read and solved (it comes apart: DESIA's puzzles do).
  const interlock::Partition p = interlock::solve(interlock::read_assembly(puzzle), interlock::Motion::translation);
  EXPECT_EQ(p.result, interlock::Result::separable);
  EXPECT_EQ(p.contacts.parts.size(), 9u);
}

TEST(Interlock, ReadsAndWritesExactNumbers) {
  EXPECT_EQ(interlock::parse_rational("2e-5"), interlock::Rational(1, 50000));
  EXPECT_EQ(interlock::to_string(interlock::parse_rational("0.5")), "1/2");
  EXPECT_EQ(interlock::to_string(interlock::parse_rational("-6/4")), "-3/2");
  EXPECT_THROW(interlock::parse_rational("nan"), std::invalid_argument);
}

}  // namespace

TEST(Interlock, CertificatesComeWhenAsked) {
  const interlock::ContactSet square = interlock::read_contacts(kExamples / "contacts" / "square_in_frame_2d.json");
  EXPECT_FALSE(interlock::partition(square, interlock::Motion::translation).certificate);
  interlock::PartitionOptions options = interlock::default_partition_options();
  options.certificate = true;
  const interlock::Partition proved = interlock::partition(square, interlock::Motion::translation, options);
  ASSERT_TRUE(proved.certificate);
  EXPECT_EQ(proved.certificate->claim, interlock::CertificateClaim::interlocked);
  EXPECT_EQ(proved.certificate->motion, interlock::Motion::translation);

  interlock::SolveOptions solve_options;
  solve_options.partition.certificate = true;
  const interlock::Assembly six = interlock::read_assembly(kExamples / "six_tetrahedra" / "assembly.json");
  const interlock::Partition turn = interlock::solve(six, interlock::Motion::rigid, solve_options);
  ASSERT_TRUE(turn.certificate);
  EXPECT_EQ(turn.certificate->claim, interlocked_or_separable(turn.result));
  EXPECT_EQ(turn.certificate->separation.twist, turn.twist);
}

TEST(Interlock, AnyHandsIsLockedOrMobileWithAMotionField) {
  const interlock::ContactSet square = interlock::read_contacts(kExamples / "contacts" / "square_in_frame_2d.json");
  interlock::PartitionOptions frame = interlock::default_partition_options();
  frame.stationary = {1, 2};  // B1, B2
  frame.groups = {frame.stationary};
  const interlock::MultiHandSolve turns = interlock::partition_any_hands(square, interlock::Motion::rigid, frame);
  EXPECT_EQ(turns.answer, interlock::MultiHandAnswer::mobile);
  EXPECT_EQ(turns.bound, interlock::SolveBound::exact);
  ASSERT_EQ(turns.result.certificate.motion_field.size(), 3u);
  EXPECT_EQ(turns.result.certificate.motion_field[0], twist({0, 0, 1}));
  EXPECT_EQ(interlock::partition_any_hands(square, interlock::Motion::translation).answer,
            interlock::MultiHandAnswer::locked);

  const interlock::Assembly burr = interlock::read_assembly(kExamples / "voxels" / "burr3.puz");
  const interlock::MultiHandSolve locked = interlock::solve_any_hands(burr, interlock::Motion::rigid);
  EXPECT_EQ(locked.answer, interlock::MultiHandAnswer::locked);
  EXPECT_EQ(locked.bound, interlock::SolveBound::outer);  // segment contacts: the outer bound proves it
  const interlock::Assembly dovetail = interlock::read_assembly(kExamples / "dovetail" / "assembly.json");
  const interlock::MultiHandSolve slides = interlock::solve_any_hands(dovetail, interlock::Motion::rigid);
  EXPECT_EQ(slides.answer, interlock::MultiHandAnswer::mobile);
  EXPECT_EQ(slides.bound, interlock::SolveBound::inner);  // mobile with the outer bound: the inner one decides
  EXPECT_EQ(slides.contacts.parts, (std::vector<std::string>{"tail", "socket"}));
}
