#include "interlock/check/certificate_check.h"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "interlock/blocking/multi_hand.h"
#include "interlock/io/input_error.h"
#include "support/assemblies.h"
#include "support/certificates.h"

namespace interlock {
namespace {

using json = nlohmann::json;
using testing::add_contact;
using testing::ints;

json certificate_of(const ContactSet& assembly, const PartitionOptions& options = {}) {
  return json::parse(testing::certificate_text(assembly, options));
}

// Rows of A against B1 and B2, of B1 against B2: the leaves see rows of
// several pairs, and some contacts lie within one side.
json interlocked_frame() { return certificate_of(testing::rotation_only_planar()); }

// The channel (support/assemblies.h): a proof with a choice.
json channel() { return certificate_of(testing::channel_with_union()); }

// A hand-written proof with a spans leaf (interlock writes zero leaves): A
// held by rows (1, 0), (-1, 1), (0, -1), which positively span the plane.
json spans_certificate() {
  json c = json::parse(R"({"format": "interlock-certificate/1", "claim": "interlocked", "motion": "translation",
    "hands": "two", "bodies": [["B"], ["A"]], "fixed": [],
    "contacts": {"format": "interlock-contacts/1", "parts": ["A", "B"], "contacts": [
      {"moving": "A", "fixed": "B", "point": ["0", "0"], "normal": ["1", "0"]},
      {"moving": "A", "fixed": "B", "point": ["2", "0"], "normal": ["-1", "1"]},
      {"moving": "A", "fixed": "B", "point": ["1", "1"], "normal": ["0", "-1"]}]},
    "tree": {"split": 1, "stays": {"no_mover": true}, "moves": {"spans": [
      {"rows": [{"contact": 0}], "weights": ["1"]},
      {"rows": [{"contact": 1}, {"contact": 2}], "weights": ["1", "1"]},
      {"rows": [{"contact": 1}, {"contact": 0}], "weights": ["1", "1"]},
      {"rows": [{"contact": 2}], "weights": ["1"]}]}}})");
  return c;
}

json with_span_weight_doubled(json c) {
  c["tree"]["moves"]["spans"][1]["weights"][0] = "2";
  return c;
}

// The frame's multi-handed answers: locked (translation), mobile (rigid).
json multi_handed(MotionKind motion) {
  PartitionOptions options;
  options.motion = motion;
  const ContactSet frame = testing::rotation_only_planar();
  return json::parse(certificate_json(multi_hand(frame, options).certificate, frame));
}

struct ZeroLeaf {
  json* node;
  std::vector<int> side;  // per body: 1 moves, -1 stays, 0 undecided
};

void zero_leaves(json& node, std::vector<int>& side, std::vector<ZeroLeaf>& out) {
  if (node.contains("zero")) out.push_back({&node, side});
  if (node.contains("split")) {
    const std::size_t b = node["split"].get<std::size_t>();
    for (const char* branch : {"moves", "stays"}) {
      side[b] = std::string(branch) == "moves" ? 1 : -1;
      zero_leaves(node[branch], side, out);
    }
    side[b] = 0;
  }
  if (node.contains("options"))
    for (json& option : node["options"]) zero_leaves(option, side, out);
}

std::vector<ZeroLeaf> zero_leaves(json& certificate) {
  std::vector<int> side(certificate["bodies"].size(), 0);
  side[0] = -1;  // no fixed parts in these certificates: bodies[0] stays
  std::vector<ZeroLeaf> out;
  zero_leaves(certificate["tree"], side, out);
  return out;
}

std::size_t body_of(const json& certificate, const std::string& part) {
  for (std::size_t b = 0; b < certificate["bodies"].size(); ++b)
    for (const json& p : certificate["bodies"][b])
      if (p == part) return b;
  return static_cast<std::size_t>(-1);
}

TEST(CertificateCheck, TheUnmutatedCertificatesAreValid) {
  testing::expect_valid_certificate("frame", interlocked_frame().dump());
  testing::expect_valid_certificate("channel", channel().dump());
  testing::expect_valid_certificate("spans", spans_certificate().dump());
  testing::expect_valid_certificate("multi_handed_locked", multi_handed(MotionKind::translation).dump());
  testing::expect_valid_certificate("multi_handed_mobile", multi_handed(MotionKind::rigid).dump());
}

// A mobile certificate whose moving part translates instead (the frame forbids it).
json with_field_translating() {
  json c = multi_handed(MotionKind::rigid);
  for (auto& twist : c["motion_field"]) twist = {"1", "0", "0"};
  return c;
}

json with_first_weight_zero(json c) {
  c["tree"]["zero"]["weights"][0] = "0";
  return c;
}

json with_choice_removed(json c) {
  std::function<json*(json&)> find_choose = [&](json& node) -> json* {
    if (node.contains("choose")) return &node;
    for (const char* branch : {"moves", "stays"})
      if (node.contains(branch))
        if (json* found = find_choose(node[branch])) return found;
    return nullptr;
  };
  json* choose = find_choose(c["tree"]);
  if (choose) (*choose)["options"].erase((*choose)["options"].size() - 1);
  return c;
}

json with_weight(json c, const char* weight) {
  (*zero_leaves(c).front().node)["zero"]["weights"][0] = weight;
  return c;
}

// A row outside the basis of some leaf dropped (the positions stay in range).
json with_row_dropped(json c) {
  for (const ZeroLeaf& leaf : zero_leaves(c)) {
    json& zero = (*leaf.node)["zero"];
    for (std::size_t i = zero["rows"].size(); i-- > 0;) {
      if (std::find(zero["basis"].begin(), zero["basis"].end(), i) != zero["basis"].end()) continue;
      zero["rows"].erase(i);
      zero["weights"].erase(i);
      for (json& b : zero["basis"])
        if (b.get<std::size_t>() > i) b = b.get<std::size_t>() - 1;
      return c;
    }
  }
  ADD_FAILURE() << "no leaf with a row outside its basis";
  return c;
}

json with_row_within_one_side(json c) {
  const json contacts = c["contacts"]["contacts"];
  for (const ZeroLeaf& leaf : zero_leaves(c)) {
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      const int a = leaf.side[body_of(c, contacts[k]["moving"])], b = leaf.side[body_of(c, contacts[k]["fixed"])];
      if (a == 0 || a != b) continue;
      (*leaf.node)["zero"]["rows"][0] = {{"contact", k}};
      return c;
    }
  }
  ADD_FAILURE() << "no leaf with a contact within one side";
  return c;
}

json with_branch_removed(json c) {
  c["tree"].erase("stays");
  return c;
}

// The normal of a contact a leaf uses, its coordinates swapped.
json with_normal_changed(json c) {
  const std::size_t k = (*zero_leaves(c).front().node)["zero"]["rows"][0]["contact"].get<std::size_t>();
  json& normal = c["contacts"]["contacts"][k]["normal"];
  normal = {normal[1], normal[0]};
  return c;
}

json with_part_missing(json c) {
  c["bodies"][1].erase(0);
  return c;
}

struct Mutation {
  std::string name;
  json certificate;
  std::string reason;  // what both checkers must say
};

std::vector<Mutation> mutations() {
  return {
      {"weight_zero", with_weight(interlocked_frame(), "0"), "weight 0 is 0, not positive"},
      {"weight_negative", with_weight(interlocked_frame(), "-1"), "weight 0 is -1, not positive"},
      {"row_dropped", with_row_dropped(interlocked_frame()), "do not sum to zero"},
      {"row_within_one_side", with_row_within_one_side(interlocked_frame()), "not between bodies on opposite sides"},
      {"split_branch_missing", with_branch_removed(interlocked_frame()), "no \"stays\" branch"},
      {"union_option_left_out", with_choice_removed(channel()), "has 2 alternatives but 1 options"},
      {"normal_changed", with_normal_changed(interlocked_frame()), "do not sum to zero"},
      {"part_missing", with_part_missing(interlocked_frame()), "is in no body"},
      {"span_weight_changed", with_span_weight_doubled(spans_certificate()), "combination 1 is not its unit vector"},
      {"multi_handed_weight_zero", with_first_weight_zero(multi_handed(MotionKind::translation)), "not positive"},
      {"motion_field_violates", with_field_translating(), "the motion field violates contact"}};
}

TEST(CertificateCheck, TheCheckerRejectsEveryMutation) {
  for (const Mutation& m : mutations()) {
    const CertificateVerdict verdict = check_certificate(m.certificate.dump(), m.name);
    EXPECT_FALSE(verdict.valid) << m.name;
    EXPECT_NE(verdict.reason.find(m.reason), std::string::npos) << m.name << ": " << verdict.reason;
    EXPECT_TRUE(verdict.path.rfind("/tree", 0) == 0 || verdict.path.rfind("/bodies", 0) == 0 ||
                verdict.path == "/motion_field")
        << verdict.path;
  }
}

// Each mutation fails the Python checker with the same reason (one run:
// it prints a line per file, exit status 1 for invalid ones).
TEST(CertificateCheck, ThePythonCheckerRejectsEveryMutation) {
  const std::vector<Mutation> all = mutations();
  std::vector<std::string> paths;
  for (const Mutation& m : all) paths.push_back(testing::write_certificate_file(m.name, m.certificate.dump(), true));
  const auto [status, out] = testing::run_python_checker(paths);
  EXPECT_EQ(status, 1) << out;
  std::istringstream lines(out);
  for (std::size_t i = 0; i < all.size(); ++i) {
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line.rfind(paths[i] + ": INVALID certificate: at /", 0), 0u) << all[i].name << ": " << line;
    EXPECT_NE(line.find(all[i].reason), std::string::npos) << all[i].name << ": " << line;
  }
}

// Malformed files: exit status 2 with the file and the problem, never a crash.
TEST(CertificateCheck, ThePythonCheckerReportsMalformedFiles) {
  json unknown = interlocked_frame();
  unknown["trees"] = 1;
  const std::string deep_text = "{\"format\": \"interlock-certificate/1\", \"tree\": " + std::string(100000, '[') +
                                std::string(100000, ']') + "}";
  const std::vector<std::string> paths = {testing::write_certificate_file("malformed_key", unknown.dump(), true),
                                          testing::write_certificate_file("malformed_deep", deep_text, true),
                                          std::string(INTERLOCK_CERTIFICATE_DIR) + "/mutated/missing.json"};
  const auto [status, out] = testing::run_python_checker(paths);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find(paths[0] + ": /: unknown key 'trees'"), std::string::npos) << out;
  EXPECT_NE(out.find(paths[1] + ": maximum recursion depth"), std::string::npos) << out;
  EXPECT_NE(out.find(paths[2] + ": [Errno 2]"), std::string::npos) << out;
}

TEST(CertificateCheck, MalformedDocumentsAreInputErrors) {
  const auto expect_input_error = [](const json& c, const std::string& problem) {
    try {
      check_certificate(c.dump(), "c.json");
      ADD_FAILURE() << "accepted: " << problem;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  };
  json unknown = interlocked_frame();
  unknown["trees"] = 1;
  expect_input_error(unknown, "c.json: /trees: unknown key");
  json part = interlocked_frame();
  part["bodies"][0][0] = "nobody";
  expect_input_error(part, "c.json: /bodies/0/0: unknown part");
  json components = interlocked_frame();
  components["contacts"]["contacts"][0]["normal"] = {"1"};
  expect_input_error(components, "c.json: /contacts/contacts/0/normal: normal has 1 components");
  json body = interlocked_frame();
  body["tree"]["split"] = 7;
  expect_input_error(body, "c.json: /tree/split: body index 7 out of range");
}

}  // namespace
}  // namespace interlock
