// The generated examples (examples/generator): the committed files are what
// the generator writes, and each example gives the answer its README
// derives, under translation and rigid motion, with the cross-check by
// `--method subsets` where that is fast enough.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using interlock::testing::CliRun;
using interlock::testing::run_cli;
using Names = std::set<std::string>;

fs::path example_dir(const std::string& name) { return fs::path(INTERLOCK_SOURCE_DIR) / "examples" / name; }
std::string manifest(const std::string& name) { return (example_dir(name) / "assembly.json").string(); }

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every generated file below `dir` (the manifest and the parts), relative.
Names generated_files(const fs::path& dir) {
  Names files = {"assembly.json"};
  for (const auto& entry : fs::directory_iterator(dir / "parts"))
    files.insert("parts/" + entry.path().filename().string());
  return files;
}

nlohmann::json run_json(const std::string& arguments) {
  const CliRun r = run_cli(arguments + " --json --quiet");
  EXPECT_EQ(r.status, 0) << arguments << ": " << r.out;
  return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

nlohmann::json solve(const std::string& name, const std::string& motion) {
  const nlohmann::json j = run_json("solve " + manifest(name) + " --motion " + motion);
  EXPECT_EQ(j["contacts"]["notes"], nlohmann::json::array()) << name << ": the meshes needed repairs";
  return j;
}

// The contacts file of an example, written to a temporary file.
std::string contacts_file(const std::string& name) {
  const std::string path = ::testing::TempDir() + "examples_" + name + "_contacts.json";
  const CliRun r = run_cli("contacts " + manifest(name) + " --quiet");
  EXPECT_EQ(r.status, 0) << r.out;
  std::ofstream(path) << r.out;
  return path;
}

// `partition --method METHOD` on the example's contacts, its fixed parts
// glued into one body (the ground is then the body that stays).
std::string method_result(const std::string& name, const std::string& motion, const std::string& method) {
  const nlohmann::json assembly = nlohmann::json::parse(read_file(manifest(name)));
  std::string glue;
  if (assembly.contains("fixed")) {
    glue = " --group ";
    for (const auto& part : assembly["fixed"]) glue += part.get<std::string>() + ",";
    glue.pop_back();
  }
  return run_json("partition " + contacts_file(name) + glue + " --method " + method + " --motion " + motion)["result"];
}

Names names(const nlohmann::json& list) {
  Names out;
  for (const auto& n : list) out.insert(n.get<std::string>());
  return out;
}

// The separation moves `subset` by `twist` relative to the rest, reported
// either so or as the rest (`complement`) moving by -twist: without a ground
// both are the same motion. Twists are primitive integer vectors, so the
// comparison is exact.
void expect_moves(const nlohmann::json& answer, const Names& subset, const Names& complement,
                  std::vector<std::string> twist) {
  ASSERT_EQ(answer["result"], "separable") << answer.dump();
  const Names moved = names(answer["subset"]);
  if (moved != subset) {
    EXPECT_EQ(moved, complement) << answer.dump();
    for (std::string& t : twist)
      if (t != "0") t = t[0] == '-' ? t.substr(1) : "-" + t;
  }
  EXPECT_EQ(answer["twist"], nlohmann::json(twist)) << answer.dump();
}

// The twist's component `axis` if it is the only nonzero one, else "".
std::string only_component(const nlohmann::json& twist, std::size_t axis) {
  for (std::size_t i = 0; i < twist.size(); ++i)
    if ((twist[i] == "0") != (i != axis)) return "";
  return twist[axis];
}

// Runs a program of the build (not the CLI) and returns its exit status.
int run_program(const std::string& command, std::string& output) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buffer[256];
  while (fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int raw = pclose(pipe);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(Examples, RegeneratingGivesTheCommittedFiles) {
  const fs::path root = fs::path(::testing::TempDir()) / "regenerated_examples";
  fs::remove_all(root);
  fs::create_directories(root);
  std::string output;
  ASSERT_EQ(run_program(std::string(INTERLOCK_MAKE_EXAMPLES) + " " + root.string(), output), 0) << output;
  std::size_t examples = 0;
  for (const auto& entry : fs::directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    ++examples;
    const Names files = generated_files(root / name);
    EXPECT_EQ(files, generated_files(example_dir(name)));
    for (const std::string& file : files)
      EXPECT_EQ(read_file(root / name / file), read_file(example_dir(name) / file)) << file;
  }
  EXPECT_EQ(examples, 8u);  // every example of the catalog
}

// The dovetail's tail slides out along the joint axis only.
TEST(Examples, Dovetail) {
  for (const char* motion : {"translation", "rigid"}) {
    const nlohmann::json answer = solve("dovetail", motion);
    EXPECT_EQ(names(answer["subset"]), Names{"tail"});
    EXPECT_EQ(answer["twist"][0], "0");
    EXPECT_EQ(answer["twist"][1], "0");
    EXPECT_EQ(method_result("dovetail", motion, "subsets"), "separable");
  }
}

// Figure 7: nothing translates; P2 alone turns about the z axis through the
// centre of P1's upper face, and only so (README: the pinwheel fixes the axis).
TEST(Examples, ThreePartRotation) {
  EXPECT_EQ(solve("three_part_rotation", "translation")["result"], "interlocked");
  expect_moves(solve("three_part_rotation", "rigid"), {"P2"}, {"P1", "P3"}, {"0", "0", "0", "0", "0", "1"});
  EXPECT_EQ(method_result("three_part_rotation", "translation", "subsets"), "interlocked");
  EXPECT_EQ(method_result("three_part_rotation", "rigid", "subsets"), "separable");
  EXPECT_EQ(method_result("three_part_rotation", "rigid", "sides"), "separable");
}

// Figure 4: P1 moves alone along +y; the rest is locked. Rigid: P1 again
// (the translation; it could also tip about its -y top edge).
TEST(Examples, SixPartPuzzle) {
  const Names rest = {"P2", "P3", "P4", "P5", "P6"};
  expect_moves(solve("six_part_puzzle", "translation"), {"P1"}, rest, {"0", "1", "0"});
  const nlohmann::json rigid = solve("six_part_puzzle", "rigid");
  ASSERT_EQ(rigid["result"], "separable");
  const Names moved = names(rigid["subset"]);
  EXPECT_TRUE(moved == Names{"P1"} || moved == rest) << rigid.dump();
  // The subsets method's rigid run takes about a minute: translation only.
  EXPECT_EQ(method_result("six_part_puzzle", "translation", "subsets"), "separable");
  EXPECT_EQ(method_result("six_part_puzzle", "rigid", "sides"), "separable");
}

// Several parts are free along the axis (the spinner forwards, the rear
// cover backwards); every separation is an axial translation.
TEST(Examples, Engine) {
  for (const char* motion : {"translation", "rigid"}) {
    SCOPED_TRACE(motion);
    const nlohmann::json answer = solve("engine", motion);
    ASSERT_EQ(answer["result"], "separable");
    const Names moved = names(answer["subset"]);
    EXPECT_TRUE(moved == Names{"spinner"} || moved == Names{"cover_rear"}) << answer.dump();
    EXPECT_EQ(only_component(answer["twist"], 2), moved.count("spinner") ? "1" : "-1") << answer.dump();
  }
  // The subsets method's rigid run takes more than ten minutes: translation only.
  EXPECT_EQ(method_result("engine", "translation", "subsets"), "separable");
  EXPECT_EQ(method_result("engine", "rigid", "sides"), "separable");
}

// The key slides out along its axis, either way; it is the part that moves.
TEST(Examples, Burr6) {
  const Names rest = {"x2", "y1", "y2", "z1", "z2"};
  for (const char* motion : {"translation", "rigid"}) {
    SCOPED_TRACE(motion);
    const nlohmann::json answer = solve("burr6", motion);
    ASSERT_EQ(answer["result"], "separable");
    const Names moved = names(answer["subset"]);
    EXPECT_TRUE(moved == Names{"key"} || moved == rest) << answer.dump();
    EXPECT_NE(only_component(answer["twist"], 0), "") << answer.dump();
    EXPECT_EQ(method_result("burr6", motion, "subsets"), "separable");
  }
}

// No tile or set of tiles moves in the fixed frame, even with rotation. The
// default method (sides within auto's first budget) and subsets decide the
// rigid case in under a second; mcc alone takes a minute (README).
TEST(Examples, TiPlate) {
  EXPECT_EQ(solve("ti_plate", "translation")["result"], "interlocked");
  EXPECT_EQ(method_result("ti_plate", "translation", "subsets"), "interlocked");
  EXPECT_EQ(solve("ti_plate", "rigid")["result"], "interlocked");
  EXPECT_EQ(method_result("ti_plate", "rigid", "subsets"), "interlocked");
  EXPECT_EQ(method_result("ti_plate", "rigid", "sides"), "interlocked");
}

}  // namespace
