// End-to-end: the interlock binary on files, its output and exit codes.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli.h"

namespace {

using interlock::testing::CliRun;
using interlock::testing::run_cli;

std::string example(const std::string& name) {
  return std::string(INTERLOCK_SOURCE_DIR) + "/examples/contacts/" + name;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Cli, PartitionTextAndJson) {
  CliRun r = run_cli("partition " + example("square_in_frame_2d.json"));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("INTERLOCKED"), std::string::npos) << r.out;
  r = run_cli("partition " + example("square_in_frame_2d.json") + " --motion rigid --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["result"], "separable");
  EXPECT_EQ(j["motion"], "rigid");
  EXPECT_EQ(j["twist"].size(), 3u);
  EXPECT_TRUE(j["stats"].contains("lps"));
}

// A shortcut is a sentence in the text and in JSON, and its kind in JSON.
TEST(Cli, ShortcutAsTextAndKind) {
  const std::string evidence = "every body is locked to its neighbours: no relative motion at all";
  CliRun r = run_cli("partition " + example("square_in_frame_2d.json"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\n  evidence: " + evidence + "\n"), std::string::npos) << r.out;
  r = run_cli("partition " + example("square_in_frame_2d.json") + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["shortcut"], evidence);
  EXPECT_EQ(j["shortcut_kind"], "every_body_locked");
  r = run_cli("partition " + example("square_in_frame_2d.json") + " --motion rigid --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(nlohmann::json::parse(r.out).contains("shortcut_kind")) << r.out;
}

TEST(Cli, PartitionMethodsAgreeOnExamples) {
  for (const char* name :
       {"block_on_table.json", "peg_in_hole.json", "drawer.json", "square_in_frame_2d.json", "corner_touch_2d.json"}) {
    for (const char* motion : {"translation", "rigid"}) {
      const CliRun mcc = run_cli(std::string("partition ") + example(name) + " --json --method mcc --motion " + motion);
      ASSERT_EQ(mcc.status, 0) << mcc.out;
      EXPECT_EQ(nlohmann::json::parse(mcc.out)["method"], "mcc");
      for (const std::string method : {"subsets", "sides", "auto"}) {
        const CliRun other =
            run_cli(std::string("partition ") + example(name) + " --json --method " + method + " --motion " + motion);
        ASSERT_EQ(other.status, 0) << other.out;
        const nlohmann::json j = nlohmann::json::parse(other.out);
        EXPECT_EQ(nlohmann::json::parse(mcc.out)["result"], j["result"]) << name << " " << method;
        // auto names the method that decided.
        EXPECT_EQ(j["method"], method == "auto" ? "sides" : method) << name << " " << method;
      }
    }
  }
}

TEST(Cli, DefaultMethodIsAuto) {
  const CliRun r = run_cli("partition " + example("peg_in_hole.json") + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "sides");  // auto starts with sides; small: its first budget suffices
  EXPECT_EQ(j["stats"]["abandoned_attempts"], 0);
}

TEST(Cli, SolveTakesTheMethod) {
  const CliRun r = run_cli("solve " + example("../voxels/burr3.puz") + " --method sides --motion rigid");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("INTERLOCKED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("every assignment of the bodies to two sides ruled out"), std::string::npos) << r.out;
  EXPECT_EQ(run_cli("solve " + example("../voxels/burr3.puz") + " --method simplex").status, 2);
}

TEST(Cli, VerifyAcceptsAndRejects) {
  CliRun r = run_cli("verify " + example("peg_in_hole.json") + " --motion translation --subset peg --twist 0,0,1");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("VALID"), std::string::npos) << r.out;
  r = run_cli("verify " + example("peg_in_hole.json") + " --motion translation --subset peg --twist 1,0,1/2 --json");
  EXPECT_EQ(r.status, 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["valid"]);
  EXPECT_FALSE(j["violated_contacts"].empty());
  r = run_cli("verify " + example("peg_in_hole.json") + " --motion translation --subset 0 --twist 0,0,0");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("zero"), std::string::npos);
}

TEST(Cli, UsageAndInputErrorsExitWithTwo) {
  const std::string peg = example("peg_in_hole.json");
  const char* bad[] = {
      "",
      "partition",
      "partition /nonexistent/file.json",
      "partition PEG --motion sideways",
      "partition PEG --group peg,nobody",
      "verify PEG --motion translation --subset peg --twist 0,0",
      "verify PEG --motion translation --subset peg,block --twist 0,0,1",
      "verify PEG --motion translation --subset \"\" --twist 0,0,1",
      "verify PEG --motion translation --subset peg --twist 0,0,1.2.3",
      "cells /nonexistent.json",
  };
  for (std::string args : bad) {
    const std::size_t at = args.find("PEG");
    if (at != std::string::npos) args.replace(at, 3, peg);
    const CliRun r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_FALSE(r.out.empty()) << args;
  }
}

TEST(Cli, InputErrorNamesFileAndPlace) {
  const std::string path = write_temp("zero_normal.json", R"({"format": "interlock-contacts/1", "parts": ["A", "B"],
    "contacts": [{"moving": "A", "fixed": "B", "point": ["0","0","0"], "normal": ["0","0","0"]}]})");
  const CliRun r = run_cli("partition " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("zero_normal.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("/contacts/0/normal"), std::string::npos) << r.out;
}

TEST(Cli, HugeExactNumbersWork) {
  // The block-on-table contacts scaled by 10^400 and with a 500-digit normal
  // length: the same answer, exactly, with every certificate checked.
  const std::string big(500, '7');
  std::string contacts;
  for (const char* corner : {R"("0", "0")", R"("1e400", "0")", R"("1e400", "1e400")", R"("0", "1e400")"})
    contacts += std::string(contacts.empty() ? "" : ",") + R"({"moving": "A", "fixed": "B", "point": [)" + corner +
                R"(, "-1/3"], "normal": ["0", "0", ")" + big + R"("]})";
  const std::string path = write_temp("huge.json", R"({"format": "interlock-contacts/1", "parts": ["A", "B"],
    "contacts": [)" + contacts + "]}");
  for (const char* motion : {"translation", "rigid"}) {
    const CliRun r = run_cli("partition " + path + " --check --json --motion " + motion);
    ASSERT_EQ(r.status, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["result"], "separable");
    const CliRun v = run_cli("verify " + path + " --motion " + motion + " --subset " +
                             j["subset"][0].get<std::string>() + " --twist " + [&] {
                               std::string t;
                               for (const auto& x : j["twist"]) t += (t.empty() ? "" : ",") + x.get<std::string>();
                               return t;
                             }());
    EXPECT_NE(v.out.find("VALID"), std::string::npos) << v.out;
    EXPECT_EQ(v.out.find("INVALID"), std::string::npos) << v.out;
  }
}

TEST(Cli, SinglePartIsAnInputError) {
  const std::string path =
      write_temp("single.json", R"({"format": "interlock-contacts/1", "parts": ["A"], "contacts": []})");
  const CliRun r = run_cli("partition " + path);
  EXPECT_EQ(r.status, 2) << r.out;
}

// DESIA's Cube_4x4x4_origin.puz is one part: a clear refusal, not "fewer
// than two bodies".
TEST(Cli, OnePartPuzzleIsRefusedByName) {
  const CliRun r = run_cli("solve " + std::string(INTERLOCK_TEST_DATA_DIR) + "/datasets/desia/Cube_4x4x4_origin.puz");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("Cube_4x4x4_origin.puz: only one part (\"1\"); there is nothing to separate"), std::string::npos)
      << r.out;
}

// --dot-twist without --dot was ignored, and the zero twist drew an empty graph.
TEST(Cli, DotTwistNeedsDotAndAMotion) {
  CliRun r = run_cli("partition " + example("peg_in_hole.json") + " --dot-twist 0,0,1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--dot-twist: needs --dot FILE"), std::string::npos) << r.out;
  r = run_cli("partition " + example("peg_in_hole.json") + " --dot " + ::testing::TempDir() +
              "zero.dot --dot-twist 0,0/1,0.0");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--dot-twist: the zero twist moves nothing"), std::string::npos) << r.out;
}

// A newline in a file name broke the one-line error.
TEST(Cli, FileNameWithANewlineStaysOnOneLine) {
  const std::string path =
      write_temp("two\nlines.json", R"({"format": "interlock-contacts/1", "parts": ["A"], "contacts": []})");
  const CliRun r = run_cli("partition '" + path + "'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << r.out;
  EXPECT_NE(r.out.find("two\\nlines.json: only one part"), std::string::npos) << r.out;
}

// Inputs from a pipe, whatever their kind.
TEST(Cli, StandardInputIsAnInput) {
  CliRun r = run_cli("partition /dev/stdin < " + example("peg_in_hole.json"));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("SEPARABLE: {peg} moves with twist (0, 0, 1)"), std::string::npos) << r.out;
  r = run_cli("solve /dev/stdin --quiet < " + std::string(INTERLOCK_TEST_DATA_DIR) +
              "/datasets/desia/Cube_4x4x4_K9.puz");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("SEPARABLE: {1} moves"), std::string::npos) << r.out;
  const std::string stack = std::string(INTERLOCK_SOURCE_DIR) + "/examples/meshes/stack";
  r = run_cli("solve /dev/stdin --quiet < " + stack + "/base.off");  // a mesh: read, and one part
  EXPECT_NE(r.out.find("/dev/stdin: only one part (\"stdin\")"), std::string::npos) << r.out;
  r = run_cli("solve /dev/stdin --quiet < " + stack + "/assembly.json");  // a manifest; its files are relative
  EXPECT_NE(r.out.find("base.off"), std::string::npos) << r.out;
  r = run_cli("solve /dev/stdin < /dev/null");  // was read as an OBJ: "no faces (no "f" statement)"
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("/dev/stdin: the input is empty; expected an assembly"), std::string::npos) << r.out;
}

// Progress used to show on a terminal only, so logs of long runs had none.
TEST(Cli, ProgressForcedWhenStderrIsNotATerminal) {
  // "2>&1 >/dev/null | cat": stderr alone, through a pipe (not a terminal).
  CliRun r = run_cli("partition " + example("peg_in_hole.json") + " --method mcc --progress 2>&1 >/dev/null | cat");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out,
            "reading the contacts file\npreparing the pair cones of 2 parts\n"
            "mcc: chart 3 of 3, 2 candidates, 2 LPs, 1 covering set\n");
  // auto names its round, the method running and the round's work budget.
  r = run_cli("partition " + example("peg_in_hole.json") + " --motion rigid --progress 2>&1 >/dev/null | cat");
  EXPECT_NE(r.out.find("\nauto round 1 (sides, work 3 of 2000): 1 candidate, 3 LPs, 0 covering sets\n"),
            std::string::npos)
      << r.out;
  r = run_cli("partition " + example("peg_in_hole.json") + " --method mcc 2>&1 >/dev/null | cat");
  EXPECT_EQ(r.out, "");  // not a terminal, not asked
  r = run_cli("cells " + std::string(INTERLOCK_SOURCE_DIR) +
              "/examples/polytopes/three_squares.json --progress 2>&1 >/dev/null | cat");
  EXPECT_EQ(r.out.rfind("cells: 1 covering set found\n", 0), 0u) << r.out;
  r = run_cli("partition " + example("peg_in_hole.json") + " --progress --quiet");
  EXPECT_EQ(r.status, 2) << r.out;  // they contradict each other
}

TEST(Cli, CellsOnAPolytopeFile) {
  const std::string path = write_temp("squares.json", R"({"format": "interlock-polytopes/1", "dimension": 2,
    "domain": [{"a": ["1","0"], "b": "4"}, {"a": ["-1","0"], "b": "0"}, {"a": ["0","1"], "b": "4"}, {"a": ["0","-1"], "b": "0"}],
    "polytopes": [
      {"name": "P1", "halfspaces": [{"a": ["1","0"], "b": "2"}, {"a": ["-1","0"], "b": "0"}, {"a": ["0","1"], "b": "2"}, {"a": ["0","-1"], "b": "0"}]},
      {"name": "P2", "halfspaces": [{"a": ["1","0"], "b": "3"}, {"a": ["-1","0"], "b": "-1"}, {"a": ["0","1"], "b": "3"}, {"a": ["0","-1"], "b": "-1"}]},
      {"name": "P3", "halfspaces": [{"a": ["1","0"], "b": "4"}, {"a": ["-1","0"], "b": "-7/2"}, {"a": ["0","1"], "b": "4"}, {"a": ["0","-1"], "b": "-7/2"}]}]})");
  const CliRun r = run_cli("cells " + path + " --json --check");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cells"].size(), 2u) << r.out;
  EXPECT_EQ(j["cells"][0]["cover"], nlohmann::json({"P1", "P2"}));
  EXPECT_EQ(j["cells"][1]["cover"], nlohmann::json({"P3"}));
}

TEST(Cli, AFailedCertificateIsAnInternalError) {
  // The corruption moves each LP optimum off its certificate; --check must
  // catch it and the CLI must exit with status 1, not print an answer.
  const CliRun r = run_cli("cells " + example("../polytopes/three_squares.json") + " --check", true);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("internal error"), std::string::npos) << r.out;
  const CliRun p = run_cli("partition " + example("drawer.json") + " --method mcc --check", true);
  EXPECT_EQ(p.status, 1) << p.out;
}

std::string puzzle(const std::string& name) {
  return std::string(INTERLOCK_SOURCE_DIR) + "/tests/data/datasets/desia/" + name;
}

TEST(Cli, SolveAVoxelPuzzle) {
  for (const char* motion : {"translation", "rigid"}) {
    const CliRun r = run_cli("solve " + puzzle("Cube_4x4x4_K9.puz") + " --json --motion " + motion);
    ASSERT_EQ(r.status, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["result"], "separable");
    EXPECT_EQ(j["subset"], nlohmann::json({"1"}));
    EXPECT_EQ(j["contacts"]["parts"], 9);
  }
  const CliRun fixed = run_cli("solve " + puzzle("bunny_15x14x11_K80.puz") + " --fixed 1,2");
  EXPECT_EQ(fixed.status, 0);
  EXPECT_NE(fixed.out.find("INTERLOCKED"), std::string::npos) << fixed.out;
}

TEST(Cli, PuzPartsAreNamedByTheirIdsAsWritten) {
  // Two cubes side by side, ids "007" and "10": "007" is its name, so
  // --fixed 007 holds it (and 7 is no part: not a name, no index 7).
  const std::string path = write_temp("leading_zeros.puz", "2 1 1\n007 10\n");
  const CliRun r = run_cli("solve " + path + " --fixed 007 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["subset"], nlohmann::json({"10"}));
  EXPECT_EQ(run_cli("solve " + path + " --fixed 7").status, 2);
  const CliRun respelled = run_cli("solve " + write_temp("respelled.puz", "2 1 1\n1 01\n"));
  EXPECT_EQ(respelled.status, 2);
  EXPECT_NE(respelled.out.find("written differently"), std::string::npos) << respelled.out;
}

TEST(Cli, ContactsFileFeedsPartition) {
  const CliRun c = run_cli("contacts " + puzzle("Cube_Hollow_4x4x4_K7"));
  ASSERT_EQ(c.status, 0);
  const std::string path = write_temp("hollow_contacts.json", c.out);
  const CliRun p = run_cli("partition " + path + " --json");
  ASSERT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(nlohmann::json::parse(p.out)["subset"], nlohmann::json({"1"}));
  const CliRun summary = run_cli("contacts " + puzzle("Cube_Hollow_4x4x4_K7") + " --summary");
  EXPECT_EQ(summary.status, 0);
  EXPECT_NE(summary.out.find("7 parts"), std::string::npos) << summary.out;
}

TEST(Cli, BadAssembliesExitWithTwo) {
  EXPECT_EQ(run_cli("solve " + example("drawer.json")).status, 2);  // not an assembly format yet
  EXPECT_EQ(run_cli("solve " + write_temp("bad.puz", "2 2 x\n")).status, 2);
  EXPECT_EQ(run_cli("solve " + puzzle("Cube_4x4x4_K9.puz") + " --fixed 42").status, 2);
  EXPECT_EQ(run_cli("contacts /nonexistent.puz").status, 2);
}

TEST(Cli, VersionAndHelp) {
  const CliRun version = run_cli("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out, "interlock 0.2.0\n");
  for (const char* cmd :
       {"--help", "partition --help", "verify --help", "cells --help", "contacts --help", "solve --help"}) {
    const CliRun r = run_cli(cmd);
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
}

}  // namespace
