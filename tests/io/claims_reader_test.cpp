// The interlock-claims/1 reader: exact numbers, and one precise InputError
// per problem (file, JSON pointer, what is wrong).
#include "interlock/io/claims_reader.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/input_errors.h"

namespace interlock {
namespace {

using testing::error_of;

const std::string kSource = "claims.json";
const std::vector<std::string> kParts = {"A", "B1", "B2"};

// Planar claims about the parts A, B1, B2.
ClaimsFile claims(const std::string& list) {
  return parse_claims(R"({"format": "interlock-claims/1", "claims": [)" + list + "]}", kSource, kParts, 2);
}

std::string claims_error(const std::string& list) {
  return error_of([&] { claims(list); });
}

// The message begins with FILE: POINTER: and holds the phrase.
void expect_error(const std::string& message, const std::string& prefix, const std::string& phrase) {
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
  EXPECT_NE(message.find(phrase), std::string::npos) << message;
}

// A small contacts document between A and B1 with the normal given.
std::string contacts_document(const std::string& normal) {
  return R"({"format": "interlock-contacts/1", "parts": ["A", "B1", "B2"], "contacts": [)"
         R"({"moving": "A", "fixed": "B1", "point": [0, 0], "normal": )" +
         normal + "}]}";
}

std::string certificate_document(const std::string& contacts) {
  return R"({"format": "interlock-certificate/1", "claim": "interlocked", "motion": "translation", "hands": "two", )"
         R"("contacts": )" +
         contacts + R"(, "bodies": [["A"], ["B1", "B2"]], "fixed": [], "tree": {"no_mover": true}})";
}

TEST(ClaimsReader, ReadsEveryKindWithExactDecimals) {
  const ClaimsFile file = claims(
      R"({"claim": "separable", "motion": "rigid", "subset": ["A"], "twist": ["0", 0.1, "1/3"]},)"
      R"({"claim": "interlocked", "motion": "translation", "group": ["B2", "B1"]},)"
      R"({"claim": "mobile", "motion": "translation", "fixed": ["B2", "B1"], "motion_field": {"A": ["0.1", 1e-3]}},)"
      R"({"claim": "locked", "motion": "rigid", "group": [["A", "B1"], ["B2"]]})");
  ASSERT_EQ(file.claims.size(), 4u);
  const Claim& separable = file.claims[0];
  EXPECT_EQ(separable.kind, ClaimKind::separable);
  EXPECT_EQ(separable.motion, MotionKind::rigid);
  EXPECT_EQ(separable.place, "/claims/0");
  EXPECT_EQ(separable.subset, std::vector<std::size_t>{0});
  EXPECT_EQ(separable.twist, (Vector{Rational(0), Rational(1, 10), Rational(1, 3)}));
  EXPECT_FALSE(separable.fixed.has_value());
  EXPECT_EQ(file.claims[1].groups, (std::vector<std::vector<std::size_t>>{{1, 2}}));
  const Claim& mobile = file.claims[2];
  EXPECT_EQ(mobile.fixed, (std::vector<std::size_t>{1, 2}));
  ASSERT_EQ(mobile.motion_field.size(), 3u);  // every part, the missing ones staying
  EXPECT_EQ(mobile.motion_field[0], (Vector{Rational(1, 10), Rational(1, 1000)}));
  EXPECT_EQ(mobile.motion_field[1], (Vector{Rational(0), Rational(0)}));
  EXPECT_EQ(file.claims[3].groups, (std::vector<std::vector<std::size_t>>{{0, 1}, {2}}));
  EXPECT_FALSE(file.claims[3].certificate.has_value());
}

TEST(ClaimsReader, ReadsAnEmbeddedCertificateWithItsNumberLiterals) {
  const ClaimsFile file = claims(R"({"claim": "interlocked", "motion": "translation", "certificate": )" +
                                 certificate_document(contacts_document("[0.1, -1]")) + "}");
  const ClaimCertificate& c = *file.claims[0].certificate;
  EXPECT_EQ(c.source, "claims.json#/claims/0/certificate");
  EXPECT_EQ(c.contacts.contacts.at(0).normal, (Vector{Rational(1, 10), Rational(-1)}));
  EXPECT_EQ(c.bodies, (std::vector<std::vector<std::size_t>>{{0}, {1, 2}}));
  EXPECT_NE(c.text.find("[0.1,-1]"), std::string::npos) << c.text;  // the literal as written, for the checker
  // Certificates may name parts by index.
  std::string by_index = certificate_document(contacts_document("[0, 1]"));
  by_index.replace(by_index.find(R"([["A"], ["B1", "B2"]])"), 21, "[[0], [2, 1]]");
  const ClaimsFile indexed =
      claims(R"({"claim": "interlocked", "motion": "translation", "certificate": )" + by_index + "}");
  EXPECT_EQ(indexed.claims[0].certificate->bodies, (std::vector<std::vector<std::size_t>>{{0}, {1, 2}}));
  by_index.replace(by_index.find("[2, 1]"), 6, "[3, 1]");
  expect_error(claims_error(R"({"claim": "interlocked", "motion": "translation", "certificate": )" + by_index + "}"),
               "claims.json: /claims/0/certificate/bodies/1/0: ", "part index 3 out of range");
}

TEST(ClaimsReader, ReadsACertificateFileRelativeToTheClaims) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "interlock_claims_reader";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cert.json") << certificate_document(contacts_document("[0, 1]"));
  std::ofstream(dir / "claims.json")
      << R"({"format": "interlock-claims/1", "claims": [{"claim": "interlocked", "motion": "translation", )"
         R"("certificate": "cert.json"}]})";
  const ClaimsFile file = read_claims_file((dir / "claims.json").string(), kParts, 2);
  EXPECT_EQ(file.claims[0].certificate->source, (dir / "cert.json").string());
  EXPECT_EQ(file.claims[0].certificate->claim, ClaimKind::interlocked);
  // A path that does not exist is named.
  std::ofstream(dir / "claims.json")
      << R"({"format": "interlock-claims/1", "claims": [{"claim": "locked", "motion": "rigid", )"
         R"("certificate": "missing.json"}]})";
  expect_error(error_of([&] { read_claims_file((dir / "claims.json").string(), kParts, 2); }),
               (dir / "missing.json").string() + ": ", "cannot read");
}

TEST(ClaimsReader, MalformedFilesNameFilePlaceAndProblem) {
  expect_error(error_of([&] { parse_claims("{", kSource, kParts, 2); }), "claims.json: invalid JSON", "line 1");
  expect_error(error_of([&] { parse_claims(R"({"format": "interlock-contacts/1"})", kSource, kParts, 2); }),
               "claims.json: /format: ", "interlock-claims/1");
  expect_error(error_of([&] { parse_claims(R"({"format": "interlock-claims/1"})", kSource, kParts, 2); }),
               "claims.json: /: ", "missing key \"claims\"");
  expect_error(claims_error(R"({"claim": "stuck", "motion": "rigid"})"),
               "claims.json: /claims/0/claim: ", "unknown claim \"stuck\"");
  expect_error(claims_error(R"({"claim": "locked"})"), "claims.json: /claims/0: ", "missing key \"motion\"");
  expect_error(claims_error(R"({"claim": "locked", "motion": "screw"})"),
               "claims.json: /claims/0/motion: ", "unknown motion");
  expect_error(claims_error(R"({"claim": "locked", "motion": "rigid", "twist": [1, 0, 0]})"),
               "claims.json: /claims/0/twist: ", "unknown key");
  expect_error(claims_error(R"({"claim": "separable", "motion": "rigid", "subset": ["A"], "twist": ["x", 0, 0]})"),
               "claims.json: /claims/0/twist/0: ", "malformed number");
}

TEST(ClaimsReader, UnknownPartsAndWrongComponentCountsAreInputErrors) {
  expect_error(claims_error(R"({"claim": "separable", "motion": "rigid", "subset": ["C"], "twist": [0, 0, 1]})"),
               "claims.json: /claims/0/subset/0: ", "unknown part \"C\"");
  expect_error(claims_error(R"({"claim": "mobile", "motion": "translation", "motion_field": {"Z": [0, 1]}})"),
               "claims.json: /claims/0/motion_field/Z: ", "unknown part \"Z\"");
  expect_error(claims_error(R"({"claim": "locked", "motion": "rigid", "fixed": ["B1", "B1"]})"),
               "claims.json: /claims/0/fixed/1: ", "listed twice");
  expect_error(claims_error(R"({"claim": "interlocked", "motion": "rigid", "group": [["A"], "B1"]})"),
               "claims.json: /claims/0/group/1: ", "a group");
  // Planar rigid twists have 3 components, planar translations 2.
  expect_error(claims_error(R"({"claim": "separable", "motion": "rigid", "subset": ["A"], "twist": [0, 1]})"),
               "claims.json: /claims/0/twist: ", "2 components, but a twist of rigid motion in 2-D has 3");
  expect_error(claims_error(R"({"claim": "mobile", "motion": "translation", "motion_field": {"A": [0, 1, 0]}})"),
               "claims.json: /claims/0/motion_field/A: ", "has 2");
  expect_error(claims_error(R"({"claim": "separable", "motion": "rigid", "subset": [], "twist": [0, 0, 1]})"),
               "claims.json: /claims/0/subset: ", "empty");
  expect_error(
      claims_error(R"({"claim": "separable", "motion": "rigid", "subset": ["A", "B1", "B2"], "twist": [0, 0, 1]})"),
      "claims.json: /claims/0/subset: ", "every part");
}

TEST(ClaimsReader, BadEmbeddedCertificatesAndContactsAreInputErrors) {
  const std::string claim = R"({"claim": "interlocked", "motion": "translation", "certificate": )";
  expect_error(claims_error(claim + R"({"format": "interlock-claims/1"}})"),
               "claims.json: /claims/0/certificate/format: ", "interlock-certificate/1");
  expect_error(claims_error(claim + certificate_document(contacts_document("[\"1/0\", 1]")) + "}"),
               "claims.json: /claims/0/certificate/contacts/contacts/0/normal/0: ", "malformed number");
  expect_error(claims_error(claim + certificate_document(contacts_document("[0, 0]")) + "}"),
               "claims.json: /claims/0/certificate/contacts/contacts/0/normal: ", "zero normal");
  std::string unknown_body = certificate_document(contacts_document("[0, 1]"));
  unknown_body.replace(unknown_body.find("[\"B1\", \"B2\"]"), 12, "[\"B1\", \"Q\"]");
  expect_error(claims_error(claim + unknown_body + "}"),
               "claims.json: /claims/0/certificate/bodies/1/1: ", "unknown part \"Q\"");
  expect_error(claims_error(claim + "17}"), "claims.json: /claims/0/certificate: ", "a path relative");
}

}  // namespace
}  // namespace interlock
