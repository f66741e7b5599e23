// `interlock check` and `--certificate`: the CLI writes certificates that
// the checkers accept, and `check` exits as docs/cli.md says.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "support/assemblies.h"
#include "support/certificates.h"
#include "support/cli.h"

namespace interlock {
namespace {

using json = nlohmann::json;

TEST(CertificateCli, ExitStatusesOfCheck) {
  const json frame = json::parse(testing::certificate_text(testing::rotation_only_planar()));
  const std::string valid = testing::write_certificate_file("cli_valid", frame.dump());
  EXPECT_EQ(testing::run_cli("check " + valid).status, 0);
  json mutated = frame;
  mutated["tree"].erase("moves");
  const std::string invalid = testing::write_certificate_file("cli_invalid", mutated.dump(), true);
  const testing::CliRun run = testing::run_cli("check " + invalid);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.out.find("at /tree: the split of body"), std::string::npos) << run.out;
  const testing::CliRun missing = testing::run_cli("check /nonexistent/c.json");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("/nonexistent/c.json: cannot read file"), std::string::npos) << missing.out;
}

// Interlocked and separable answers of examples and data sets, unions under
// rigid motion (the outer bound's contacts) included; the Python checker's
// test checks them too.
TEST(CertificateCli, CertificatesOfExamplesAndDataSets) {
  const std::string source = INTERLOCK_SOURCE_DIR;
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"square_in_frame", "partition " + source + "/examples/contacts/square_in_frame_2d.json"},
      {"burr3_rigid", "solve " + source + "/examples/voxels/burr3.puz --motion rigid"},
      {"six_tetrahedra", "solve " + source + "/examples/six_tetrahedra/assembly.json"},
      {"ti_plate_rigid", "solve " + source + "/examples/ti_plate/assembly.json --motion rigid"},
      {"desia_cube_rigid", "solve " + source + "/tests/data/datasets/desia/Cube_4x4x4_K9.puz --motion rigid"}};
  for (const auto& [name, command] : runs) {
    const std::string path = std::string(INTERLOCK_CERTIFICATE_DIR) + "/cli_" + name + ".json";
    const testing::CliRun run = testing::run_cli(command + " --quiet --certificate " + path);
    ASSERT_EQ(run.status, 0) << run.out;
    const testing::CliRun check = testing::run_cli("check " + path);
    EXPECT_EQ(check.status, 0) << check.out;
    const bool interlocked = run.out.find("INTERLOCKED") != std::string::npos;
    EXPECT_NE(check.out.find(interlocked ? "valid certificate: interlocked" : "valid certificate: separable"),
              std::string::npos)
        << name << ": " << check.out;
  }
}

// The multi-handed test on the data sets, with what their authors state:
// the DESIA and TopoLite voxel puzzles come apart (a key part first), the
// TopoLite bunny with only part 1 fixed is not interlocking; burr3 is locked.
TEST(CertificateCli, MultiHandedOnDataSets) {
  const std::string data = std::string(INTERLOCK_SOURCE_DIR) + "/tests/data/datasets/";
  const std::vector<std::tuple<std::string, std::string, std::string>> runs = {
      {"desia_cube", data + "desia/Cube_4x4x4_K9.puz --motion rigid", "MOBILE"},
      {"desia_dog", data + "desia/cartoon_dog.puz --motion rigid", "MOBILE"},
      {"topolite_cube", data + "topolite/Cube_4x4x4_K9.puz --motion rigid", "MOBILE"},
      {"topolite_bunny_part_1", data + "topolite/bunny --fixed part_1 --motion rigid", "MOBILE"},
      {"burr3", std::string(INTERLOCK_SOURCE_DIR) + "/examples/voxels/burr3.puz --motion rigid", "LOCKED"}};
  for (const auto& [name, arguments, answer] : runs) {
    const std::string path = std::string(INTERLOCK_CERTIFICATE_DIR) + "/cli_any_" + name + ".json";
    const testing::CliRun run = testing::run_cli("solve " + arguments + " --hands any --quiet --certificate " + path);
    ASSERT_EQ(run.status, 0) << run.out;
    EXPECT_EQ(run.out.rfind(answer, 0), 0u) << name << ": " << run.out;
    EXPECT_EQ(testing::run_cli("check " + path).status, 0) << name;
  }
  const testing::CliRun one_part = testing::run_cli("solve " + data + "desia/Cube_4x4x4_origin.puz --hands any");
  EXPECT_EQ(one_part.status, 2);
  EXPECT_NE(one_part.out.find("Cube_4x4x4_origin.puz: only one part"), std::string::npos) << one_part.out;
}

}  // namespace
}  // namespace interlock
