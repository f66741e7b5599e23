// `interlock verify` on assemblies and `verify --claims`: the real binary on
// the bundled examples, text and --json, exit statuses 0 / 1 / 2; and
// --certificate on an undecided answer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli.h"

namespace interlock {
namespace {

using testing::CliRun;
using testing::run_cli;

std::string example(const std::string& name) { return std::string(INTERLOCK_SOURCE_DIR) + "/examples/" + name; }

const std::string kSquare = example("contacts/square_in_frame_2d.json");

std::filesystem::path scratch() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "interlock_verify_claims";
  std::filesystem::create_directories(dir);
  return dir;
}

// An interlock-claims/1 file in the scratch directory holding `claims`.
std::string claims_file(const std::string& name, const std::string& claims) {
  const std::filesystem::path path = scratch() / name;
  std::ofstream(path) << R"({"format": "interlock-claims/1", "claims": [)" + claims + "]}";
  return path.string();
}

const char* const kSquareClaims =
    R"({"claim": "separable", "motion": "rigid", "subset": ["A"], "twist": ["0", "0", "0.1"]},
       {"claim": "separable", "motion": "rigid", "subset": ["A"], "twist": [0.1, 0, 0]},
       {"claim": "interlocked", "motion": "translation"},
       {"claim": "interlocked", "motion": "rigid"},
       {"claim": "mobile", "motion": "rigid", "fixed": ["B1"], "motion_field": {"A": ["0", "0", "1"]}},
       {"claim": "locked", "motion": "rigid", "fixed": ["B1"]})";

TEST(VerifyClaims, TextHasOneVerdictLinePerClaimAndExitOneWhenSomeAreInvalid) {
  const CliRun r = run_cli("verify " + kSquare + " --claims " + claims_file("square.json", kSquareClaims));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.out,
            "claim 0 (separable, rigid): VALID\n"
            "claim 1 (separable, rigid): INVALID: violated contacts 0\n"
            "claim 2 (interlocked, translation): VALID\n"
            "claim 3 (interlocked, rigid): INVALID: {A} moves with twist (0, 0, 1) while the rest stays\n"
            "claim 4 (mobile, rigid): VALID\n"
            "claim 5 (locked, rigid): INVALID: mobile: A (0, 0, 1)\n");
}

TEST(VerifyClaims, JsonHasTheFixedKeysAndTheCounterexamples) {
  const CliRun r = run_cli("verify " + kSquare + " --json --claims " + claims_file("square.json", kSquareClaims));
  EXPECT_EQ(r.status, 1) << r.out;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  ASSERT_EQ(out.size(), 1u);
  const nlohmann::json& v = out.at("verdicts");
  ASSERT_EQ(v.size(), 6u);
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(v[i]["index"], i);
    EXPECT_EQ(v[i].size(), 5u) << v[i];  // index, claim, verdict, violated, counterexample
  }
  EXPECT_EQ(v[0]["verdict"], "valid");
  EXPECT_EQ(v[0]["counterexample"], nullptr);
  EXPECT_EQ(v[1]["claim"], "separable");
  EXPECT_EQ(v[1]["verdict"], "invalid");
  EXPECT_EQ(v[1]["violated"], nlohmann::json::array({0}));
  EXPECT_EQ(v[3]["counterexample"], nlohmann::json::parse(R"({"subset": ["A"], "twist": ["0", "0", "1"]})"));
  EXPECT_EQ(v[5]["counterexample"], nlohmann::json::parse(R"({"motion_field": {"A": ["0", "0", "1"]}})"));
  // The counterexample is a separation `verify` accepts.
  const CliRun check = run_cli("verify " + kSquare + " --motion rigid --subset A --twist 0,0,1");
  EXPECT_EQ(check.out.rfind("VALID", 0), 0u) << check.out;
}

TEST(VerifyClaims, AllValidIsExitZero) {
  const CliRun r = run_cli("verify " + kSquare + " --claims " +
                           claims_file("valid.json", R"({"claim": "interlocked", "motion": "translation"})"));
  EXPECT_EQ(r.status, 0) << r.out;
}

// The dovetail's meshes, by directory and by manifest: contacts as `solve`
// finds them, the socket the ground.
TEST(VerifyClaims, AnAssemblyIsVerifiedOnItsContacts) {
  const std::string claims =
      claims_file("dovetail.json",
                  R"({"claim": "separable", "motion": "translation", "subset": ["tail"], "twist": ["0", "0", "1"]},
         {"claim": "interlocked", "motion": "rigid"})");
  for (const std::string input : {example("dovetail"), example("dovetail/assembly.json")}) {
    SCOPED_TRACE(input);
    const CliRun r = run_cli("verify " + input + " --json --claims " + claims);
    EXPECT_EQ(r.status, 1) << r.out;
    const nlohmann::json v = nlohmann::json::parse(r.out)["verdicts"];
    EXPECT_EQ(v[0]["verdict"], "valid");
    EXPECT_EQ(v[1]["counterexample"]["subset"], nlohmann::json::array({"tail"}));
  }
  const CliRun single = run_cli("verify " + example("dovetail") + " --motion rigid --subset tail --twist 0,0,1,0,0,0");
  EXPECT_EQ(single.status, 0) << single.out;
  EXPECT_EQ(single.out.rfind("VALID", 0), 0u) << single.out;
  const CliRun snapped =
      run_cli("verify " + example("dovetail") + " --tolerance 1/1000 --motion rigid --subset tail --twist 0,0,1,0,0,0");
  EXPECT_EQ(snapped.out.rfind("VALID", 0), 0u) << snapped.out;
}

// Read once, told apart by content: a contacts file or polygons on a pipe.
TEST(VerifyClaims, APipeHoldsContactsOrAnAssembly) {
  const CliRun contacts = run_cli("verify /dev/stdin --motion rigid --subset A --twist 0,0,1 < " + kSquare);
  EXPECT_EQ(contacts.out, "VALID (4 contacts between the subset and the rest checked)\n");
  const CliRun polygons =
      run_cli("verify /dev/stdin --motion rigid --subset A --twist 0,0,1 < " + example("polygons/pinwheel.json"));
  EXPECT_EQ(polygons.out, "VALID (8 contacts between the subset and the rest checked)\n");
}

TEST(VerifyClaims, TheEngineSpinnerComesOffAlongItsAxis) {
  const CliRun r = run_cli("verify " + example("engine") + " --claims " +
                           claims_file("engine.json", R"({"claim": "locked", "motion": "rigid", "fixed": ["shaft"]},
                                             {"claim": "separable", "motion": "translation", "subset": ["spinner"],
                                              "twist": [0, 0, 0.25]})"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("claim 0 (locked, rigid): INVALID: mobile: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("claim 1 (separable, translation): VALID\n"), std::string::npos) << r.out;
}

// A certificate by path (relative to the claims file), checked with `check`'s checker.
TEST(VerifyClaims, CertificatesAreCheckedAndMustBeAboutTheClaim) {
  const std::filesystem::path cert = scratch() / "square_cert.json";
  ASSERT_EQ(run_cli("partition " + kSquare + " --certificate " + cert.string()).status, 0);
  const std::string claims = claims_file(
      "certified.json", R"({"claim": "interlocked", "motion": "translation", "certificate": "square_cert.json"},
                                       {"claim": "interlocked", "motion": "rigid", "certificate": "square_cert.json"},
                                       {"claim": "locked", "motion": "translation", "certificate": "square_cert.json"})");
  const CliRun r = run_cli("verify " + kSquare + " --claims " + claims);
  EXPECT_EQ(r.out,
            "claim 0 (interlocked, translation): VALID\n"
            "claim 1 (interlocked, rigid): INVALID: the certificate proves another claim, motion or hands\n"
            "claim 2 (locked, translation): INVALID: the certificate proves another claim, motion or hands\n");
  // About other contacts: the same square with one contact more.
  const std::filesystem::path other = scratch() / "square_plus.json";
  {
    std::ifstream in(kSquare);
    nlohmann::json contacts = nlohmann::json::parse(in);
    contacts["contacts"].push_back(contacts["contacts"][0]);
    std::ofstream(other) << contacts.dump();
  }
  const CliRun moved = run_cli("verify " + other.string() + " --claims " + claims);
  EXPECT_NE(moved.out.find("claim 0 (interlocked, translation): INVALID: the certificate is about other contacts"),
            std::string::npos)
      << moved.out;
  // A weight made negative: the checker names the node.
  std::ifstream in(cert);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t weights = text.find("\"weights\":[\"");
  ASSERT_NE(weights, std::string::npos) << text;
  text.insert(weights + 12, "-");
  std::ofstream(scratch() / "square_cert.json") << text;
  const CliRun bad = run_cli("verify " + kSquare + " --claims " + claims);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("claim 0 (interlocked, translation): INVALID: the certificate is invalid at /tree"),
            std::string::npos)
      << bad.out;
}

// The ridge's contacts as `interlock contacts` writes them (the outer bound,
// "bound": "outer"): the turn that the meshes prove is only the bound's here.
TEST(VerifyClaims, AContactsFileWithOneBoundLeavesTurnsUndecided) {
  const std::filesystem::path contacts = scratch() / "ridge_outer.json";
  ASSERT_EQ(run_cli("contacts " + example("meshes/ridge/assembly.json") + " > " + contacts.string()).status, 0);
  const std::string claims = example("claims/ridge.json");
  const CliRun meshes = run_cli("verify " + example("meshes/ridge/assembly.json") + " --json --claims " + claims);
  const CliRun file = run_cli("verify " + contacts.string() + " --json --claims " + claims);
  const nlohmann::json exact = nlohmann::json::parse(meshes.out)["verdicts"];
  const nlohmann::json bound = nlohmann::json::parse(file.out)["verdicts"];
  EXPECT_EQ(exact[0]["verdict"], "valid");
  EXPECT_EQ(bound[0]["verdict"], "undecided");
  EXPECT_EQ(exact[1]["verdict"], "invalid");
  EXPECT_EQ(bound[1]["verdict"], "undecided");  // the outer bound allows the lifting turn
  EXPECT_EQ(exact[2]["verdict"], "valid");
  EXPECT_EQ(bound[2]["verdict"], "valid");  // translations: the bounds agree
  EXPECT_EQ(exact[3]["verdict"], "undecided");
  EXPECT_EQ(bound[3]["verdict"], "undecided");
}

TEST(VerifyClaims, BadClaimsFilesAreExitTwoWithFilePlaceAndProblem) {
  const std::string unknown =
      claims_file("unknown.json", R"({"claim": "separable", "motion": "rigid", "subset": ["Z"], "twist": [0, 0, 1]})");
  const CliRun r = run_cli("verify " + kSquare + " --claims " + unknown);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out,
            "interlock: error: " + unknown + ": /claims/0/subset/0: unknown part \"Z\" (not a part of the assembly)\n");
  const std::string count =
      claims_file("count.json", R"({"claim": "mobile", "motion": "translation", "motion_field": {"A": [0, 0, 1]}})");
  const CliRun c = run_cli("verify " + kSquare + " --claims " + count);
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.out.find(count + ": /claims/0/motion_field/A: 3 components"), std::string::npos) << c.out;
  EXPECT_EQ(run_cli("verify " + kSquare + " --claims " + unknown + " --subset A").status, 2);
  EXPECT_EQ(run_cli("verify " + kSquare + " --motion rigid").status, 2);
  const CliRun snap = run_cli("verify " + kSquare + " --tolerance 1/1000 --claims " + count);
  EXPECT_EQ(snap.status, 2);
  EXPECT_EQ(snap.out, "interlock: error: --tolerance: snaps the meshes of an assembly, not a contacts file\n");
}

// The ridge under its cap: UNDECIDED under rotation, so no certificate.
TEST(VerifyClaims, AnUndecidedAnswerWritesNoCertificateAndSaysSo) {
  const std::filesystem::path cert = scratch() / "ridge_cert.json";
  std::filesystem::remove(cert);
  const CliRun r =
      run_cli("solve " + example("meshes/ridge/assembly.json") + " --motion rigid --certificate " + cert.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("UNDECIDED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("interlock: note: no certificate written to " + cert.string() + ": the answer is undecided"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(std::filesystem::exists(cert));
  const CliRun decided = run_cli("solve " + example("meshes/ridge/assembly.json") + " --certificate " + cert.string());
  EXPECT_EQ(decided.out.find("note: no certificate"), std::string::npos) << decided.out;
  EXPECT_TRUE(std::filesystem::exists(cert));
  // The same from the outer bound's contacts file.
  const std::filesystem::path contacts = scratch() / "ridge_contacts.json";
  ASSERT_EQ(run_cli("contacts " + example("meshes/ridge/assembly.json") + " > " + contacts.string()).status, 0);
  std::filesystem::remove(cert);
  const CliRun partition = run_cli("partition " + contacts.string() + " --motion rigid --certificate " + cert.string());
  EXPECT_NE(partition.out.find("interlock: note: no certificate written to"), std::string::npos) << partition.out;
  EXPECT_FALSE(std::filesystem::exists(cert));
}

}  // namespace
}  // namespace interlock
