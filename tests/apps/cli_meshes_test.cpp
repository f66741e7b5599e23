// End-to-end on assemblies of meshes and polygons: the bundled examples'
// answers (known by reasoning), the contacts file round trip, and errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "interlock/io/writers.h"
#include "support/cli.h"
#include "support/float_exports.h"
#include "support/meshes.h"

namespace {

using interlock::testing::CliRun;
using interlock::testing::run_cli;

std::string example(const std::string& name) { return std::string(INTERLOCK_SOURCE_DIR) + "/examples/" + name; }

nlohmann::json solve_json(const std::string& input, const std::string& motion) {
  const CliRun r = run_cli("solve " + input + " --json --motion " + motion);
  EXPECT_EQ(r.status, 0) << r.out;
  return nlohmann::json::parse(r.out);
}

TEST(CliMeshes, ExamplesGiveTheirKnownAnswers) {
  struct Case {
    const char* file;
    const char* translation;
    const char* rigid;
  };
  for (const Case& c : {Case{"meshes/stack/assembly.json", "separable", "separable"},
                        Case{"dovetail/assembly.json", "separable", "separable"},
                        Case{"meshes/peg_in_hole/peg_in_hole.obj", "separable", "separable"},
                        Case{"polygons/pinwheel.json", "interlocked", "separable"},
                        Case{"meshes/pinwheel/assembly.json", "interlocked", "separable"},
                        Case{"voxels/burr3.puz", "interlocked", "interlocked"}}) {
    SCOPED_TRACE(c.file);
    EXPECT_EQ(solve_json(example(c.file), "translation")["result"], c.translation);
    EXPECT_EQ(solve_json(example(c.file), "rigid")["result"], c.rigid);
  }
  // The dovetail's tail slides out only along its axis; the pinwheel's
  // square turns counter-clockwise about the origin.
  const nlohmann::json dovetail = solve_json(example("dovetail/assembly.json"), "translation");
  EXPECT_EQ(dovetail["subset"], nlohmann::json::array({"tail"}));
  EXPECT_EQ(dovetail["twist"][0], "0");
  EXPECT_EQ(dovetail["twist"][1], "0");
  const nlohmann::json pinwheel = solve_json(example("polygons/pinwheel.json"), "rigid");
  EXPECT_EQ(pinwheel["subset"], nlohmann::json::array({"A"}));
  EXPECT_EQ(pinwheel["twist"], nlohmann::json::array({"0", "0", "1"}));
  const nlohmann::json solid = solve_json(example("meshes/pinwheel/assembly.json"), "rigid");
  EXPECT_EQ(solid["subset"], nlohmann::json::array({"block"}));
  EXPECT_EQ(solid["twist"], nlohmann::json::array({"0", "0", "0", "0", "0", "1"}));
}

TEST(CliMeshes, ContactsFileFeedsPartition) {
  const CliRun contacts = run_cli("contacts " + example("dovetail/assembly.json") + " --quiet");
  ASSERT_EQ(contacts.status, 0) << contacts.out;
  const nlohmann::json file = nlohmann::json::parse(contacts.out);
  EXPECT_EQ(file["format"], "interlock-contacts/1");
  ASSERT_EQ(file["analysis"]["pairs"].size(), 1u);
  EXPECT_EQ(file["analysis"]["pairs"][0]["moving"], "tail");
  const std::string path = ::testing::TempDir() + "dovetail_contacts.json";
  std::ofstream(path) << contacts.out;
  const CliRun partition = run_cli("partition " + path + " --json");
  ASSERT_EQ(partition.status, 0) << partition.out;
  EXPECT_EQ(nlohmann::json::parse(partition.out)["result"], "separable");
  const CliRun summary = run_cli("contacts " + example("dovetail/assembly.json") + " --summary");
  ASSERT_EQ(summary.status, 0) << summary.out;
  EXPECT_NE(summary.out.find("tail / socket"), std::string::npos) << summary.out;
}

// Union contacts: their lines as the CLI always printed them, and in JSON
// the same line with its data.
TEST(CliMeshes, UnionContactOriginsAsLinesAndData) {
  const CliRun summary = run_cli("contacts " + example("dovetail/assembly.json") + " --summary");
  ASSERT_EQ(summary.status, 0) << summary.out;
  const std::string line =
      "\"tail\" / \"socket\": segment (-1, 0, 0)-(-1, 0, 4), 2 separating planes, outer bound at (-1, 0, 0)";
  EXPECT_NE(summary.out.find("\n  union: " + line + "\n"), std::string::npos) << summary.out;
  const CliRun contacts = run_cli("contacts " + example("dovetail/assembly.json") + " --quiet");
  ASSERT_EQ(contacts.status, 0) << contacts.out;
  const nlohmann::json unions = nlohmann::json::parse(contacts.out)["analysis"]["union_contacts"];
  ASSERT_EQ(unions.size(), 4u);
  nlohmann::json expected = nlohmann::json::parse(R"({"from_segment": true, "source": "meshes", "moving": "tail",
      "fixed": "socket", "planes": 2, "places": [{"kind": "segment", "point": ["-1", "0", "0"],
      "end": ["-1", "0", "4"], "bound": "outer", "outer_at": ["-1", "0", "0"]}]})");
  expected["description"] = line;
  EXPECT_EQ(unions[0], expected);
}

// The contacts of an assembly, written to a file for `partition`.
std::string contacts_file(const std::string& assembly, const std::string& name) {
  const CliRun contacts = run_cli("contacts " + example(assembly) + " --quiet");
  EXPECT_EQ(contacts.status, 0) << contacts.out;
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << contacts.out;
  return path;
}

// `contacts` used to drop the manifest's ground, so that `partition` let the
// ground move away from the pinwheel's block.
TEST(CliMeshes, ContactsFileKeepsTheGroundAndGroups) {
  const std::string path = contacts_file("meshes/pinwheel/assembly.json", "pinwheel_contacts.json");
  std::ifstream in(path);
  const nlohmann::json file = nlohmann::json::parse(in);
  EXPECT_EQ(file["fixed"], nlohmann::json::parse(R"(["right", "top", "left", "bottom", "floor", "lid"])"));
  EXPECT_FALSE(file.contains("groups"));
  EXPECT_FALSE(file.contains("bound"));  // no segment contacts: the bound does not matter
  const CliRun partition = run_cli("partition " + path + " --json");
  ASSERT_EQ(partition.status, 0) << partition.out;
  EXPECT_EQ(nlohmann::json::parse(partition.out)["result"], "interlocked") << partition.out;
  // --fixed and --group add to the file's: the block joins the ground.
  const CliRun glued = run_cli("partition " + path + " --group block,lid --json");
  ASSERT_EQ(glued.status, 2) << glued.out;
  EXPECT_NE(glued.out.find("fewer than two bodies"), std::string::npos) << glued.out;
}

// The ridge's contacts hold the outer bound of a segment contact: `partition`
// used to call the turn it allows SEPARABLE, where `solve` says UNDECIDED.
TEST(CliMeshes, OuterBoundContactsFileIsUndecidedWithATurn) {
  const std::string path = contacts_file("meshes/ridge/assembly.json", "ridge_contacts.json");
  std::ifstream in(path);
  EXPECT_EQ(nlohmann::json::parse(in)["bound"], "outer");
  const CliRun json = run_cli("partition " + path + " --motion rigid --json");
  ASSERT_EQ(json.status, 0) << json.out;
  const nlohmann::json rigid = nlohmann::json::parse(json.out);
  EXPECT_EQ(rigid["result"], "undecided");
  EXPECT_EQ(rigid["bound"], "outer");
  EXPECT_FALSE(rigid.contains("subset"));
  EXPECT_EQ(rigid["tried"]["subset"], nlohmann::json::array({"block"}));
  const CliRun text = run_cli("partition " + path + " --motion rigid");
  EXPECT_EQ(text.out.rfind("UNDECIDED under infinitesimal rigid motion: separable with a turn, but the file holds "
                           "the outer bound",
                           0),
            0u)
      << text.out;
  EXPECT_EQ(text.out.find("SEPARABLE"), std::string::npos) << text.out;
  // Under translation the bounds agree: the answer is exact.
  const CliRun translation = run_cli("partition " + path + " --json");
  EXPECT_NE(nlohmann::json::parse(translation.out)["result"], "undecided") << translation.out;
}

// "4 point contacts on 1 planes" read badly.
TEST(CliMeshes, SummaryCountsAgreeWithTheirNouns) {
  const CliRun summary = run_cli("contacts " + example("meshes/stack/assembly.json") + " --summary");
  ASSERT_EQ(summary.status, 0) << summary.out;
  EXPECT_NE(summary.out.find(" on 1 plane, 0 union contacts"), std::string::npos) << summary.out;
  EXPECT_EQ(summary.out.find(" 1 planes"), std::string::npos) << summary.out;
}

// "encloses no volume" did not say that the snap made it so.
TEST(CliMeshes, AHugeToleranceIsNamedInTheError) {
  const CliRun r = run_cli("solve " + example("meshes/stack/assembly.json") + " --tolerance 1e9");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("(after snapping with --tolerance 1000000000;"), std::string::npos) << r.out;
}

// A float export's overlap was reported with a point of 750 characters and
// no word about --tolerance.
TEST(CliMeshes, FloatExportOverlapIsShortAndSuggestsATolerance) {
  const std::string betweenbars = std::string(INTERLOCK_TEST_DATA_DIR) + "/datasets/topolite/Ania_200127_betweenbars";
  if (!std::filesystem::exists(betweenbars)) GTEST_SKIP() << betweenbars << " is not there";
  const CliRun r = run_cli("solve " + betweenbars + " --quiet");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("overlap: the point (~-0.1927623, ~0.02388195, ~0.01101868) is inside both"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("as float exports do: --tolerance EPS snaps faces"), std::string::npos) << r.out;
  EXPECT_LT(r.out.size(), 500u) << r.out;
  // Exact inputs get no such advice.
  const CliRun exact = run_cli("solve " + example("meshes/stack/assembly.json") + " --tolerance 1e9");
  EXPECT_EQ(exact.out.find("float exports"), std::string::npos) << exact.out;
}

// Polygons are analysed as prisms; their overlaps were reported with the
// prism's 3-D point.
TEST(CliMeshes, PlanarOverlapIsReportedWithAPlanarPoint) {
  const std::string crossing = ::testing::TempDir() + "crossing_squares.json";
  std::ofstream(crossing) << R"({"format": "interlock-polygons/1", "parts": [
    {"name": "a", "polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]},
    {"name": "b", "polygon": [[1, 1], [3, 1], [3, 3], [1, 3]]}]})";
  CliRun r = run_cli("solve " + crossing);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("parts \"a\" / \"b\" overlap: the point (3/2, 3/2) is inside both"), std::string::npos) << r.out;
  const std::string nested = ::testing::TempDir() + "nested_squares.json";
  std::ofstream(nested) << R"({"format": "interlock-polygons/1", "parts": [
    {"name": "a", "polygon": [[0, 0], [4, 0], [4, 4], [0, 4]]},
    {"name": "b", "polygon": [[1, 1], [2, 1], [2, 2], [1, 2]]}]})";
  r = run_cli("solve " + nested);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("parts \"a\" / \"b\" overlap: the point (3/2, 3/2) is inside both"), std::string::npos) << r.out;
}

TEST(CliMeshes, OverlappingPartsAreAnInputError) {
  const std::string dir = ::testing::TempDir() + "overlapping_boxes";
  std::filesystem::create_directories(dir);
  const interlock::Rational half(1, 2), three_halves(3, 2);
  interlock::write_mesh_file({interlock::test::box_mesh("a", {0, 0, 0}, {1, 1, 1})}, dir + "/a.off");
  interlock::write_mesh_file(
      {interlock::test::box_mesh("b", {half, half, half}, {three_halves, three_halves, three_halves})}, dir + "/b.off");
  const CliRun r = run_cli("solve " + dir);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("\"a\" / \"b\" overlap"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("inside both"), std::string::npos) << r.out;
}

// The sentence prints the point in decimals; --json carries it exactly.
TEST(CliMeshes, JsonErrorCarriesTheExactPoint) {
  const std::string dir = ::testing::TempDir() + "overlapping_thirds";
  std::filesystem::create_directories(dir);
  const interlock::Rational third(1, 3), four_thirds(4, 3);
  interlock::write_mesh_file({interlock::test::box_mesh("a", {0, 0, 0}, {1, 1, 1})}, dir + "/a.off");
  interlock::write_mesh_file(
      {interlock::test::box_mesh("b", {third, third, third}, {four_thirds, four_thirds, four_thirds})}, dir + "/b.off");
  EXPECT_EQ(run_cli("solve " + dir + " --json").status, 2);
  const CliRun r = run_cli("solve " + dir + " --json 2>/dev/null | cat");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["error"]["file"], dir);
  EXPECT_NE(j["error"]["problem"].get<std::string>().find("; they overlap ~0.667 deep there"), std::string::npos)
      << r.out;
  ASSERT_EQ(j["error"]["point"].size(), 3u) << r.out;
  for (const auto& x : j["error"]["point"]) {
    const std::string text = x.get<std::string>();
    EXPECT_NE(text.find('/'), std::string::npos) << r.out;  // a fraction, exactly
  }
  // Errors without a point have none.
  const CliRun missing = run_cli("solve " + dir + "/nothing.off --json 2>/dev/null | cat");
  EXPECT_FALSE(nlohmann::json::parse(missing.out)["error"].contains("point")) << missing.out;
}

// A CAD export end to end: a peg in a blind hole as binary STL files with
// float32 coordinates, each part placed by the same float32 rotation and
// offset, through the real binary. The answer is the exact example's, along
// the hole's axis, a small integer vector (in the snapped frame if rotated).
TEST(CliMeshes, BinaryFloat32StlExportGivesTheExactAnswer) {
  for (const bool rotated : {false, true}) {
    std::mt19937 rng(7);
    const interlock::test::Placement placement =
        rotated ? interlock::test::random_placement(rng, 10) : interlock::test::identity_placement(rng, 10);
    double noise = 0;
    const std::vector<interlock::PartMesh> parts = interlock::test::float_export(
        interlock::test::peg_in_blind_hole(), placement, interlock::test::ExportKind::float32, rng, noise);
    const std::string dir = ::testing::TempDir() + (rotated ? "rotated" : "unrotated") + "_peg_stl";
    std::filesystem::create_directories(dir);
    for (const interlock::PartMesh& part : parts)
      std::ofstream(dir + "/" + part.name + ".stl", std::ios::binary) << interlock::test::binary_stl(part);
    for (const char* eps : {"1e-5", "1e-3"}) {
      const CliRun r = run_cli("solve " + dir + " --fixed block --quiet --json --tolerance " + eps);
      ASSERT_EQ(r.status, 0) << eps << ": " << r.out;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["result"], "separable") << eps;
      EXPECT_EQ(j["subset"], nlohmann::json::array({"peg"})) << eps;
      EXPECT_EQ(j.contains("frame_twist"), rotated) << r.out;
      const nlohmann::json& along = rotated ? j["frame_twist"] : j["twist"];
      ASSERT_EQ(along.size(), 3u) << r.out;
      int entries = 0;  // one axis of the snapped frame, either way
      for (const auto& x : along) entries += x == "1" || x == "-1" ? 1 : x == "0" ? 0 : 10;
      EXPECT_EQ(entries, 1) << r.out;
      if (!rotated) {
        EXPECT_EQ(along, nlohmann::json::array({"0", "0", "1"})) << r.out;
      }
    }
  }
}

TEST(CliMeshes, DuplicatedVerticesAreMergedWithANote) {
  // "top" lists its bottom corners twice (8-11 repeat 0-3), as polygon
  // soups do; the output says that they were merged.
  const std::string dir = ::testing::TempDir() + "duplicated_vertices";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/bottom.off") << "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                                        "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  std::ofstream(dir + "/top.off") << "OFF\n12 6 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n0 0 2\n1 0 2\n0 1 2\n1 1 2\n"
                                     "0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                                     "4 8 10 11 9\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  const nlohmann::json j = solve_json(dir, "translation");
  EXPECT_EQ(j["contacts"]["notes"],
            nlohmann::json::array({"part \"top\": merged 4 duplicated vertex(es) (equal coordinates)"}));
  EXPECT_EQ(j["contacts"]["note_data"],
            nlohmann::json::parse(R"([{"kind": "merged_vertices", "part": "top", "count": 4}])"));
  const CliRun text = run_cli("solve " + dir);
  EXPECT_NE(text.out.find("note: part \"top\": merged 4 duplicated vertex(es)"), std::string::npos) << text.out;
}

TEST(CliMeshes, OpenMeshIsAnInputError) {
  const std::string dir = ::testing::TempDir() + "open_box";
  std::filesystem::create_directories(dir);
  interlock::PartMesh open = interlock::test::box_mesh("a", {0, 0, 0}, {1, 1, 1});
  open.faces.pop_back();
  interlock::write_mesh_file({open}, dir + "/a.off");
  const CliRun r = run_cli("contacts " + dir);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("not closed"), std::string::npos) << r.out;
}

}  // namespace

namespace {

TEST(CliMeshes, ToleranceModeReportsWhatItSnapped) {
  const std::string dir = std::string(INTERLOCK_TEST_DATA_DIR) + "/datasets/topolite/Ania_200127_betweenbars";
  CliRun r = run_cli("solve " + dir);
  EXPECT_EQ(r.status, 2) << r.out;  // exact mode: the float noise overlaps
  EXPECT_NE(r.out.find("overlap"), std::string::npos) << r.out;
  r = run_cli("solve " + dir + " --tolerance 1e-5 --fixed piece0,piece1,piece2,piece3 --motion rigid --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["result"], "separable");
  EXPECT_EQ(j["subset"], nlohmann::json::array({"piece4_tri"}));
  ASSERT_TRUE(j["contacts"].contains("tolerance"));
  EXPECT_TRUE(j["contacts"]["tolerance"]["largest_gap"].is_number());
  EXPECT_FALSE(j["contacts"]["tolerance"]["changes"].empty());
  r = run_cli("contacts " + dir + " --tolerance 1e-5 --summary");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("snapped: plane 1: normal"), std::string::npos) << r.out;
  for (const char* bad : {"--tolerance -1", "--tolerance 0", "--tolerance x", "--tolerance 1e-5 --angle 2"}) {
    r = run_cli("solve " + dir + " " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
  }
  r = run_cli("solve " + std::string(INTERLOCK_TEST_DATA_DIR) + "/datasets/desia/Cube_4x4x4_K9.puz --tolerance 1e-5");
  EXPECT_EQ(r.status, 2) << r.out;
}

}  // namespace

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(CliMeshes, DotWritesTheBlockingGraph) {
  const std::string dot = ::testing::TempDir() + "pinwheel.dot";
  CliRun r = run_cli("solve " + example("polygons/pinwheel.json") + " --motion rigid --dot " + dot);
  ASSERT_EQ(r.status, 0) << r.out;
  std::string text = read_file(dot);
  EXPECT_NE(text.find("digraph blocking_graph"), std::string::npos) << text;
  EXPECT_NE(text.find("b0 [label=\"A\", style=\"rounded,filled\""), std::string::npos) << text;  // the mover
  EXPECT_NE(text.find("b1 -> b0;"), std::string::npos) << text;  // the frame moving so would hit A
  EXPECT_EQ(text.find("b0 -> b1;"), std::string::npos) << text;  // A turning does not hit the frame
  // Interlocked: a twist must be chosen; at a translation +x both bodies block each other.
  r = run_cli("solve " + example("polygons/pinwheel.json") + " --dot " + dot);
  EXPECT_EQ(r.status, 2) << r.out;
  r = run_cli("solve " + example("polygons/pinwheel.json") + " --dot " + dot + " --dot-twist 1,0");
  ASSERT_EQ(r.status, 0) << r.out;
  text = read_file(dot);
  EXPECT_NE(text.find("b0 -> b1;"), std::string::npos) << text;
  EXPECT_NE(text.find("b1 -> b0;"), std::string::npos) << text;
  r = run_cli("solve " + example("polygons/pinwheel.json") + " --dot " + dot + " --dot-twist 1,0,0");
  EXPECT_EQ(r.status, 2) << r.out;  // 3 components for planar translation
}

}  // namespace

namespace {

// examples/meshes/ridge: the block's roof ridge lies along the cap's lower
// edge; the bars and the floor leave the block only the turn about z
// (counter-clockwise) and lifting, and the ridge decides. At each end of the
// ridge the turn slides sideways (outer bound: allowed), but no one plane
// through the ridge allows it at both ends (inner bound: blocked).
TEST(CliMeshes, RidgeUnderTheCapIsUndecidedUnderRotation) {
  const std::string ridge = example("meshes/ridge/assembly.json");
  const nlohmann::json translation = solve_json(ridge, "translation");
  EXPECT_EQ(translation["result"], "interlocked");
  EXPECT_EQ(translation["bound"], "exact");

  const nlohmann::json rigid = solve_json(ridge, "rigid");
  ASSERT_EQ(rigid["result"], "undecided") << rigid.dump(1);
  EXPECT_EQ(rigid["bound"], "outer");
  EXPECT_FALSE(rigid.contains("subset"));
  // The separation tried: the block turns about the z axis (and may lift).
  EXPECT_EQ(rigid["tried"]["subset"], nlohmann::json::array({"block"}));
  const nlohmann::json& twist = rigid["tried"]["twist"];
  ASSERT_EQ(twist.size(), 6u);
  for (int k : {0, 1, 3, 4}) EXPECT_EQ(twist[k], "0") << twist;
  EXPECT_NE(twist[5], "0");
  EXPECT_NE(twist[5].get<std::string>().front(), '-') << twist;
  // Responsible: the ridge's inner bound, and nothing else.
  ASSERT_EQ(rigid["reasons"].size(), 1u) << rigid["reasons"];
  const std::string reason = rigid["reasons"][0];
  EXPECT_NE(reason.find("\"block\" / \"cap\": segment (-2, 0, 2)-(2, 0, 2)"), std::string::npos) << reason;
  EXPECT_NE(reason.find("inner bound"), std::string::npos) << reason;
  // All segment contacts between bodies: the outer bound at both ends.
  ASSERT_EQ(rigid["segment_contacts"].size(), 2u) << rigid["segment_contacts"];
  for (const auto& line : rigid["segment_contacts"])
    EXPECT_NE(line.get<std::string>().find("outer bound at"), std::string::npos) << line;

  const CliRun text = run_cli("solve " + ridge + " --motion rigid");
  ASSERT_EQ(text.status, 0) << text.out;
  EXPECT_NE(text.out.find("UNDECIDED"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("outer bound's separation: {block}"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("responsible: the 1 inner-bound contact it violates"), std::string::npos) << text.out;
}

// The kinds of contact per pair, in the contacts file's analysis and in
// solve's summary: the ridge is one collinear edge-edge, each bar and the
// floor one rectangle.
TEST(CliMeshes, ContactKindsPerPair) {
  const CliRun contacts = run_cli("contacts " + example("meshes/ridge/assembly.json") + " --quiet");
  ASSERT_EQ(contacts.status, 0) << contacts.out;
  const nlohmann::json pairs = nlohmann::json::parse(contacts.out)["analysis"]["pairs"];
  std::size_t seen = 0;
  for (const nlohmann::json& pair : pairs) {
    if (pair["moving"] != "block") continue;
    ++seen;
    const nlohmann::json& kinds = pair["kinds"];
    SCOPED_TRACE(pair["fixed"].get<std::string>());
    EXPECT_EQ(kinds["regions"], 1);
    if (pair["fixed"] == "cap") {
      EXPECT_EQ(kinds["collinear_edge_edge"], 1);
      EXPECT_EQ(kinds["face_face_polygons"], 0);
    } else {
      EXPECT_EQ(kinds["face_face_polygons"], 1);
      EXPECT_EQ(kinds["face_face_vertices"], 4);
      EXPECT_EQ(kinds["collinear_edge_edge"], 0);
    }
  }
  EXPECT_EQ(seen, 6u);  // the cap, four bars, the floor
  const CliRun summary = run_cli("contacts " + example("meshes/ridge/assembly.json") + " --summary");
  ASSERT_EQ(summary.status, 0) << summary.out;
  EXPECT_NE(summary.out.find("block / cap: 0 point contacts"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("1 region: 1 collinear edge-edge"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("1 region: 1 face-face polygon (4 vertices)"), std::string::npos) << summary.out;
  const nlohmann::json solved = solve_json(example("meshes/ridge/assembly.json"), "translation");
  bool cap_found = false;
  for (const nlohmann::json& pair : solved["contacts"]["pairs"])
    if (pair["fixed"] == "cap") cap_found = pair["kinds"]["collinear_edge_edge"] == 1;
  EXPECT_TRUE(cap_found) << solved["contacts"].dump(1);
  const CliRun solve_text = run_cli("solve " + example("meshes/ridge/assembly.json"));
  EXPECT_NE(solve_text.out.find("block / cap:"), std::string::npos) << solve_text.out;
}

}  // namespace
