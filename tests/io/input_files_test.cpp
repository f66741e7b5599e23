// The JSON readers: exact numbers, and one precise InputError per problem.
#include "interlock/io/input_files.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../../io/src/exact_json.h"
#include "interlock/kernel/parse_number.h"
#include "support/input_errors.h"

namespace interlock {
namespace {

const std::string kSource = "in.json";

std::string data_path(const std::string& name) {
  std::string here = __FILE__;
  return here.substr(0, here.find_last_of('/')) + "/data/" + name;
}

using testing::error_of;

std::string contacts_error(const std::string& text) {
  return error_of([&] { parse_contacts(text, kSource); });
}
std::string polytopes_error(const std::string& text) {
  return error_of([&] { parse_polytopes(text, kSource); });
}

struct ErrorCase {
  std::string text;
  std::string pointer;  // "" for JSON syntax errors
  std::string phrase;
};

void expect_error(const std::string& message, const ErrorCase& c) {
  const std::string prefix = kSource + ": " + (c.pointer.empty() ? std::string("invalid JSON at ") : c.pointer + ": ");
  EXPECT_EQ(message.rfind(prefix, 0), 0u)
      << "message: " << message << "\nexpected prefix: " << prefix << "\ninput: " << c.text;
  EXPECT_NE(message.find(c.phrase), std::string::npos)
      << "message: " << message << "\nexpected phrase: " << c.phrase << "\ninput: " << c.text;
}

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

const std::string k500Digits = repeat("1234567890", 50);

// A contacts document with the given "contacts" array text.
std::string contacts_doc(const std::string& contacts, const std::string& parts = R"(["A", "B", "C"])") {
  return R"({"format": "interlock-contacts/1", "parts": )" + parts + R"(, "contacts": )" + contacts + "}";
}
// A contacts document with one contact of the given members.
std::string one_contact(const std::string& members) { return contacts_doc("[{" + members + "}]"); }

const std::string kMembers = R"("moving": "A", "fixed": "B")";
const std::string kPoint = R"("point": ["1", "1/2", "0"])";
const std::string kNormal = R"("normal": ["0", "0", "1"])";
std::string contact_with(const std::string& point, const std::string& normal) {
  return one_contact(kMembers + ", " + point + ", " + normal);
}

// ---------------------------------------------------------------- contacts

TEST(ParseContacts, ReadsNamesIndicesAndExactNumbers) {
  const ContactSet a = parse_contacts(contacts_doc(R"([
      {"moving": "A", "fixed": "B", "point": ["1", "1/2", "0"], "normal": ["0", "0", "1"]},
      {"moving": 2, "fixed": "A", "point": [0.1, "-3/6", "1e400"], "normal": ["+2", "1E-3", ".5"]},
      {"moving": "B", "fixed": 0, "point": [12345678901234567890123, ")" +
                                                   k500Digits + R"(", )" + k500Digits + R"(],
       "normal": [1e400, -0, "-0.25"]}])"),
                                      kSource);
  EXPECT_EQ(a.ambient, 3);
  ASSERT_EQ(a.parts, (std::vector<std::string>{"A", "B", "C"}));
  ASSERT_EQ(a.contacts.size(), 3u);
  const Contact& c0 = a.contacts[0];
  EXPECT_EQ(c0.moving, 0u);
  EXPECT_EQ(c0.fixed, 1u);
  EXPECT_EQ(c0.point, (Vector{1, Rational(1, 2), 0}));
  EXPECT_EQ(c0.normal, (Vector{0, 0, 1}));

  const Contact& c1 = a.contacts[1];
  EXPECT_EQ(c1.moving, 2u);
  EXPECT_EQ(c1.fixed, 0u);
  EXPECT_EQ(c1.point[0], Rational(1, 10));  // the JSON number literal 0.1, not the double
  EXPECT_EQ(c1.point[1], Rational(-1, 2));
  EXPECT_EQ(c1.point[2], Rational::power_of_ten(400));
  EXPECT_EQ(c1.normal, (Vector{2, Rational(1, 1000), Rational(1, 2)}));

  const Contact& c2 = a.contacts[2];
  EXPECT_EQ(c2.moving, 1u);
  EXPECT_EQ(c2.fixed, 0u);
  EXPECT_EQ(c2.point[0], Rational::from_canonical_string("12345678901234567890123"));
  EXPECT_EQ(c2.point[1], Rational::from_canonical_string(k500Digits));
  EXPECT_EQ(c2.point[2], Rational::from_canonical_string(k500Digits));  // as a number literal
  EXPECT_EQ(c2.point[2].to_string(), k500Digits);
  EXPECT_EQ(c2.normal, (Vector{Rational::power_of_ten(400), 0, Rational(-1, 4)}));
}

TEST(ParseContacts, PlanarContacts) {
  const ContactSet a = parse_contacts(contacts_doc(R"([
      {"moving": 0, "fixed": 1, "point": [0, 0], "normal": [1, 0]},
      {"moving": 1, "fixed": 0, "point": ["1/3", "2"], "normal": ["-1", "1"]}])",
                                                   R"(["A", "B"])"),
                                      kSource);
  EXPECT_EQ(a.ambient, 2);
  ASSERT_EQ(a.contacts.size(), 2u);
  EXPECT_EQ(a.contacts[1].point, (Vector{Rational(1, 3), 2}));
  EXPECT_EQ(a.contacts[1].normal, (Vector{-1, 1}));
}

TEST(ParseContacts, NoContactsIsValidAndSpatial) {
  const ContactSet a = parse_contacts(contacts_doc("[]", R"(["only"])"), kSource);
  EXPECT_EQ(a.ambient, 3);
  EXPECT_EQ(a.parts, std::vector<std::string>{"only"});
  EXPECT_TRUE(a.contacts.empty());
}

TEST(ParseContacts, PartNamedLikeANumberIsAName) {
  // "1" (a string) names part "1"; 1 (a number) is the index of part "0".
  const ContactSet a = parse_contacts(
      contacts_doc(R"([{"moving": "1", "fixed": 1, "point": [0, 0], "normal": [0, 1]}])", R"(["1", "0"])"), kSource);
  EXPECT_EQ(a.contacts[0].moving, 0u);
  EXPECT_EQ(a.contacts[0].fixed, 1u);
}

TEST(ParseContacts, OptionalDescription) {
  const ContactSet a = parse_contacts(
      R"({"format": "interlock-contacts/1", "description": "two blocks", "parts": ["A", "B"], "contacts": []})",
      kSource);
  EXPECT_EQ(a.parts.size(), 2u);
}

TEST(ParseContacts, KeyOrderAndWhitespaceDoNotMatter) {
  const ContactSet a = parse_contacts(
      "\xEF\xBB\xBF\r\n{ \"contacts\" : [ { \"normal\":[0,0,1],\"point\":[0,0,0],\"fixed\":\"B\",\"moving\":\"A\" } ] "
      ",\n"
      "\t\"parts\":[\"A\",\"B\"], \"format\":\"interlock-contacts/1\" }\n",
      kSource);
  EXPECT_EQ(a.contacts.size(), 1u);
}

// /contacts is read while the text is parsed; the file says the same in
// any member order, and a problem waits for those that come before it.
TEST(ParseContacts, ReadWhileParsedInAnyOrder) {
  const std::string contacts = R"([{"moving": "A", "fixed": "B", "point": [0, 0, 1e400], "normal": [0, 0, 1]},
                                   {"moving": 1, "fixed": "C", "point": [1, 2, 3], "normal": [0, 1, 0]}])";
  const ContactSet first = parse_contacts(contacts_doc(contacts), kSource);
  const ContactSet last = parse_contacts(
      R"({"contacts": )" + contacts + R"(, "parts": ["A", "B", "C"], "format": "interlock-contacts/1"})", kSource);
  for (const ContactSet* set : {&first, &last}) {
    ASSERT_EQ(set->contacts.size(), 2u);
    EXPECT_EQ(set->contacts[0].point[2], parse_number("1e400"));
    EXPECT_EQ(set->contacts[1].moving, 1u);
    EXPECT_EQ(set->contacts[1].fixed, 2u);
  }

  const std::string bad_contact = R"([{"moving": "A", "fixed": "A", "point": [0, 0, 0], "normal": [0, 0, 1]}])";
  const std::string contact_problem = "in.json: /contacts/0: contact of part \"A\" with itself";
  EXPECT_EQ(contacts_error(contacts_doc(bad_contact)).rfind(contact_problem, 0), 0u);
  // The syntax of the whole text comes first ...
  EXPECT_EQ(contacts_error(contacts_doc(bad_contact) + ",").rfind("in.json: invalid JSON at line 1", 0), 0u);
  // ... then the format, the keys and the parts, wherever they stand.
  EXPECT_EQ(contacts_error(R"({"parts": ["A"], "contacts": )" + bad_contact + R"(, "format": "x"})")
                .rfind("in.json: /format: unsupported format \"x\"", 0),
            0u);
  EXPECT_EQ(contacts_error(R"({"format": "interlock-contacts/1", "parts": ["A"], "contacts": )" + bad_contact +
                           R"(, "extra": 1})")
                .rfind("in.json: /extra: unknown key", 0),
            0u);
  EXPECT_EQ(
      contacts_error(contacts_doc(bad_contact, R"(["A", "A"])")).rfind("in.json: /parts/1: duplicate part name", 0),
      0u);
  EXPECT_EQ(contacts_error(R"({"format": "interlock-contacts/1", "contacts": )" + bad_contact + "}")
                .rfind("in.json: /: missing key \"parts\"", 0),
            0u);
  // The first bad contact is the one reported, streamed or waiting.
  const std::string two_bad = R"([{"moving": "A", "fixed": "Z", "point": [0, 0, 0], "normal": [0, 0, 1]},
                                  {"moving": "A", "fixed": "A", "point": [0, 0, 0], "normal": [0, 0, 1]}])";
  EXPECT_EQ(contacts_error(contacts_doc(two_bad)).rfind("in.json: /contacts/0/fixed: unknown part \"Z\"", 0), 0u);
  EXPECT_EQ(contacts_error(R"({"contacts": )" + two_bad + R"(, "parts": ["A"], "format": "interlock-contacts/1"})")
                .rfind("in.json: /contacts/0/fixed: unknown part \"Z\"", 0),
            0u);
}

TEST(ParseContacts, FileErrors) {
  const std::string missing = "/nonexistent/dir/contacts.json";
  std::string m = error_of([&] { read_contacts_file(missing); });
  EXPECT_EQ(m.rfind(missing + ": cannot read file: ", 0), 0u) << m;
  EXPECT_NE(m.find("No such file"), std::string::npos) << m;

  const std::string directory = data_path("");
  m = error_of([&] { read_contacts_file(directory); });
  EXPECT_EQ(m.rfind(directory + ": cannot read file: ", 0), 0u) << m;
}

TEST(ParseContacts, ReadsAFile) {
  const ContactSet a = read_contacts_file(data_path("stacked_blocks.json"));
  EXPECT_EQ(a.parts.size(), 3u);
  ASSERT_EQ(a.contacts.size(), 4u);
  EXPECT_EQ(a.contacts[3].moving, 2u);
  EXPECT_EQ(a.contacts[3].point, (Vector{Rational(1, 2), Rational(1, 3), 1}));

  const std::string path = data_path("two_squares.json");
  const std::string m = error_of([&] { read_contacts_file(path); });
  EXPECT_EQ(m.rfind(path + ": /format: unsupported format", 0), 0u) << m;
}

TEST(ParseContacts, Errors) {
  const std::vector<ErrorCase> cases = {
      // JSON syntax
      {"", "", "line 1, column 1"},
      {R"({"format": "interlock-contacts/1",)", "", "unexpected end of input"},
      {contacts_doc("[]") + " x", "", "expected end of input"},
      {contacts_doc("[]") + std::string(1, '\0'), "", "NUL byte"},
      {"{\"format\": \"interlock-contacts/1\",\n \"parts\": [\"A\"],\n \"contacts\": [1,,]}", "", "line 3, column 17"},
      // top level
      {"[1, 2]", "/", "expected a JSON object"},
      {R"({"parts": ["A"], "contacts": []})", "/",
       "missing key \"format\"; expected \"format\": \"interlock-contacts/1\""},
      {R"({"format": "interlock-contacts/2", "parts": ["A"], "contacts": []})", "/format",
       "unsupported format \"interlock-contacts/2\"; this reader accepts only \"interlock-contacts/1\""},
      {R"({"format": "interlock-polytopes/1", "dimension": 1})", "/format", "`interlock cells`"},
      {R"({"format": 1, "parts": ["A"], "contacts": []})", "/format", "expected the string \"interlock-contacts/1\""},
      {R"({"format": "interlock-contacts/1", "parts": ["A"], "contact": []})", "/contact",
       "unknown key \"contact\" in an interlock-contacts/1 file"},
      {R"({"format": "interlock-contacts/1", "description": 5, "parts": ["A"], "contacts": []})", "/description",
       "expected a description (a string), got the number 5"},
      {R"({"format": "interlock-contacts/1", "parts": ["A"], "contacts": [], "parts": ["B"]})", "/parts",
       "duplicate key \"parts\""},
      // parts
      {R"({"format": "interlock-contacts/1", "contacts": []})", "/", "missing key \"parts\""},
      {contacts_doc("[]", R"({"A": 1})"), "/parts", "expected an array of part names"},
      {contacts_doc("[]", "[]"), "/parts", "no parts"},
      {contacts_doc("[]", R"(["A", 7])"), "/parts/1", "expected a part name (a string), got the number 7"},
      {contacts_doc("[]", R"(["A", null])"), "/parts/1", "expected a part name"},
      {contacts_doc("[]", R"(["A", ""])"), "/parts/1", "empty part name"},
      {contacts_doc("[]", R"(["A", "B", "A"])"), "/parts/2", "duplicate part name \"A\" (also /parts/0)"},
      // contacts
      {R"({"format": "interlock-contacts/1", "parts": ["A"]})", "/", "missing key \"contacts\""},
      {contacts_doc(R"({"moving": "A"})"), "/contacts", "expected an array of contacts"},
      {contacts_doc(R"([[1, 2]])"), "/contacts/0", "expected a contact"},
      {one_contact(kMembers + ", " + kPoint + ", " + kNormal + R"(, "normals": [1])"), "/contacts/0/normals",
       "unknown key \"normals\" in a contact"},
      {one_contact(kMembers + ", " + kPoint + ", " + kNormal + ", " + kPoint), "/contacts/0/point",
       "duplicate key \"point\""},
      {one_contact(R"("fixed": "B", )" + kPoint + ", " + kNormal), "/contacts/0", "missing key \"moving\""},
      {one_contact(R"("moving": "B", )" + kPoint + ", " + kNormal), "/contacts/0", "missing key \"fixed\""},
      {one_contact(R"("moving": "A", "fixed": "D", )" + kPoint + ", " + kNormal), "/contacts/0/fixed",
       "unknown part \"D\""},
      {one_contact(R"("moving": 3, "fixed": "B", )" + kPoint + ", " + kNormal), "/contacts/0/moving",
       "part index 3 out of range (3 parts, indices 0 to 2)"},
      {one_contact(R"("moving": 1e400, "fixed": "B", )" + kPoint + ", " + kNormal), "/contacts/0/moving",
       "written with digits only, got 1e400"},
      {one_contact(R"("moving": -1, "fixed": "B", )" + kPoint + ", " + kNormal), "/contacts/0/moving",
       "a part index must be a nonnegative integer written with digits only, got -1"},
      {one_contact(R"("moving": 1.5, "fixed": "B", )" + kPoint + ", " + kNormal), "/contacts/0/moving",
       "nonnegative integer"},
      {one_contact(R"("moving": "A", "fixed": null, )" + kPoint + ", " + kNormal), "/contacts/0/fixed",
       "expected a part name (string) or a 0-based part index (integer), got null"},
      {one_contact(R"("moving": ["A"], "fixed": "B", )" + kPoint + ", " + kNormal), "/contacts/0/moving",
       "got an array"},
      {one_contact(R"("moving": "A", "fixed": 0, )" + kPoint + ", " + kNormal), "/contacts/0",
       "contact of part \"A\" with itself"},
      // point and normal
      {one_contact(kMembers + ", " + kNormal), "/contacts/0", "missing key \"point\""},
      {one_contact(kMembers + ", " + kPoint), "/contacts/0", "missing key \"normal\""},
      {contact_with(R"("point": "1,2,3")", kNormal), "/contacts/0/point", "expected an array of 2 or 3 numbers"},
      {contact_with(kPoint, R"("normal": {"z": 1})"), "/contacts/0/normal", "expected an array of 2 or 3 numbers"},
      {contact_with(R"("point": [1, 2, 3, 4])", kNormal), "/contacts/0/point", "4 components"},
      {contact_with(R"("point": [1])", kNormal), "/contacts/0/point", "1 components"},
      {contact_with(R"("point": [])", R"("normal": [])"), "/contacts/0/point", "0 components"},
      {contact_with(kPoint, R"("normal": [0, 1])"), "/contacts/0/normal", "2 components, but the point has 3"},
      {contacts_doc(R"([{"moving": "A", "fixed": "B", "point": [0, 0, 0], "normal": [0, 0, 1]},
                        {"moving": "A", "fixed": "C", "point": [0, 0, 0], "normal": [0, 0, 1]},
                        {"moving": "B", "fixed": "C", "point": [0, 0], "normal": [0, 1]}])"),
       "/contacts/2/point", "2-D contact, but the earlier contacts are 3-D (from /contacts/0)"},
      {contact_with(kPoint, R"("normal": ["0", "0/5", 0.0])"), "/contacts/0/normal", "zero normal"},
      {contact_with(R"("point": ["1.2.3", 0, 0])", kNormal), "/contacts/0/point/0",
       "malformed number \"1.2.3\": unexpected character '.'"},
      {contact_with(R"("point": [0, "1/0", 0])", kNormal), "/contacts/0/point/1",
       "malformed number \"1/0\": zero denominator"},
      {contact_with(R"("point": [0, 0, ""])", kNormal), "/contacts/0/point/2", "malformed number \"\": empty"},
      {contact_with(kPoint, R"("normal": ["nan", 0, 1])"), "/contacts/0/normal/0", "malformed number \"nan\""},
      {contact_with(kPoint, R"("normal": [" 1", 0, 1])"), "/contacts/0/normal/0", "malformed number \" 1\""},
      {contact_with(kPoint, R"("normal": ["1e100001", 0, 1])"), "/contacts/0/normal/0", "exponent beyond"},
      {contact_with(kPoint, R"("normal": [0, true, 1])"), "/contacts/0/normal/1",
       "expected a number (a JSON number or a string such as \"1/3\"), got true"},
      {contact_with(kPoint, R"("normal": [0, [1], 1])"), "/contacts/0/normal/1", "expected a number"},
      {contact_with(kPoint, R"("normal": [0, "line\nbreak", 1])"), "/contacts/0/normal/1",
       "malformed number \"line\\nbreak\""},
      {contact_with(R"("point": [")" + k500Digits + R"(x", 0, 0])", kNormal), "/contacts/0/point/0",
       "(501 characters): unexpected character 'x'"},
  };
  for (const ErrorCase& c : cases) expect_error(contacts_error(c.text), c);
}

// A contacts document with the given "union_contacts" array text.
std::string unions_doc(const std::string& unions) {
  return R"({"format": "interlock-contacts/1", "parts": ["A", "B"], "contacts": [], "union_contacts": )" + unions + "}";
}

TEST(ParseContacts, UnionContacts) {
  const ContactSet a = parse_contacts(unions_doc(R"([{"moving": "B", "fixed": 0, "any_of": [
      [{"point": ["1", "1"], "normal": ["1", "0"]}],
      [{"point": ["1", "1"], "normal": ["0", "1"]}, {"point": ["1", "2"], "normal": ["0", "1/2"]}]]}])"),
                                      kSource);
  EXPECT_EQ(a.ambient, 2);
  ASSERT_EQ(a.union_contacts.size(), 1u);
  const UnionContact& u = a.union_contacts[0];
  EXPECT_EQ(u.moving, 1u);
  EXPECT_EQ(u.fixed, 0u);
  ASSERT_EQ(u.alternatives.size(), 2u);
  EXPECT_EQ(u.alternatives[1].size(), 2u);
  EXPECT_EQ(u.alternatives[1][1].normal[1], Rational(1, 2));

  const std::vector<ErrorCase> cases = {
      {unions_doc("{}"), "/union_contacts", "expected an array of union contacts"},
      {unions_doc(R"([{"moving": "A", "fixed": "B"}])"), "/union_contacts/0", "missing key \"any_of\""},
      {unions_doc(R"([{"moving": "A", "fixed": "B", "any_of": []}])"), "/union_contacts/0/any_of", "no alternatives"},
      {unions_doc(R"([{"moving": "A", "fixed": "B", "any_of": [[]]}])"), "/union_contacts/0/any_of/0",
       "empty alternative"},
      {unions_doc(R"([{"moving": "A", "fixed": "A", "any_of": [[{"point": [0, 0], "normal": [1, 0]}]]}])"),
       "/union_contacts/0", "with itself"},
      {unions_doc(R"([{"moving": "A", "fixed": "B", "any_of": [[{"point": [0, 0], "normal": [0, 0]}]]}])"),
       "/union_contacts/0/any_of/0/0/normal", "zero normal"},
      {unions_doc(R"([{"moving": "A", "fixed": "B", "any_of": [[{"point": [0, 0], "normal": [1, 0], "x": 1}]]}])"),
       "/union_contacts/0/any_of/0/0/x", "unknown key \"x\""},
      {unions_doc(R"([{"moving": "A", "fixed": "B", "any_of": [[{"point": [0, 0], "normal": [1, 0]}],
                                                             [{"point": [0, 0, 0], "normal": [1, 0, 0]}]]}])"),
       "/union_contacts/0/any_of/1/0/point", "2-D and 3-D contacts cannot be mixed"},
  };
  for (const ErrorCase& c : cases) expect_error(contacts_error(c.text), c);
}

// A contacts document with no contacts and the given extra members.
std::string settings_doc(const std::string& members) {
  return R"({"format": "interlock-contacts/1", "parts": ["A", "B", "C", "D"], "contacts": [], )" + members + "}";
}

// `contacts` used to drop the manifest's ground and groups, so `partition`
// answered another question.
TEST(ParseContacts, FixedGroupsAndBound) {
  ContactsFileSettings settings;
  parse_contacts(settings_doc(R"("fixed": ["D", 0], "groups": [["B", "C"], [3]], "bound": "outer")"), kSource,
                 &settings);
  EXPECT_EQ(settings.fixed, (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(settings.groups, (std::vector<std::vector<std::size_t>>{{1, 2}, {3}}));
  EXPECT_EQ(settings.bound, ContactBound::outer);
  parse_contacts(contacts_doc("[]"), kSource, &settings);
  EXPECT_TRUE(settings.fixed.empty() && settings.groups.empty() && !settings.bound);

  const std::vector<ErrorCase> cases = {
      {settings_doc(R"("fixed": "A")"), "/fixed", "expected an array of parts"},
      {settings_doc(R"("fixed": ["E"])"), "/fixed/0", "unknown part \"E\""},
      {settings_doc(R"("fixed": ["A", 0])"), "/fixed/1", "part \"A\" is already listed (at /fixed/0)"},
      {settings_doc(R"("groups": [[]])"), "/groups/0", "empty group"},
      {settings_doc(R"("groups": [["A"], ["B", "A"]])"), "/groups/1/1",
       "part \"A\" is already in a group (at /groups/0/0)"},
      {settings_doc(R"("bound": "middle")"), "/bound", "unknown bound \"middle\"; expected \"outer\" or \"inner\""},
      {settings_doc(R"("bound": 1)"), "/bound", "expected \"outer\" or \"inner\""},
  };
  for (const ErrorCase& c : cases) expect_error(contacts_error(c.text), c);
}

// "moving": 0.0 and 1e0 were taken as part 0 and part 1.
TEST(ParseContacts, OnlyIntegerLiteralsAreIndices) {
  for (const std::string index : {"0.0", "1e0", "0e5", "1.00", "-0"})
    expect_error(contacts_error(one_contact(R"("moving": )" + index + R"(, "fixed": "B", )" + kPoint + ", " + kNormal)),
                 {"", "/contacts/0/moving",
                  "a part index must be a nonnegative integer written with digits only, got " + index});
  EXPECT_EQ(
      parse_contacts(one_contact(R"("moving": 0, "fixed": 1, )" + kPoint + ", " + kNormal), kSource).contacts[0].fixed,
      1u);
}

TEST(ParseContacts, TooDeep) {
  const std::string ok =
      contacts_doc(R"([{"moving": "A", "fixed": "B", "point": [0, 0, 0], "normal": [0, 0, 1], "x": )" +
                   repeat("[", 996) + repeat("]", 996) + "}]");
  // 996 + 3 enclosing levels = 999 <= 1000: valid JSON, so the unknown key is the problem.
  expect_error(contacts_error(ok), {ok, "/contacts/0/x", "unknown key \"x\""});
  const std::string deep = repeat("[", 1001) + repeat("]", 1001);
  expect_error(contacts_error(deep), {deep, "", "line 1, column 1001: arrays and objects nested deeper than 1000"});
  const std::string exact = repeat("[", 1000) + repeat("]", 1000);
  expect_error(contacts_error(exact), {exact, "/", "expected a JSON object"});
  // Unbalanced and deep: still the depth error, not a crash.
  const std::string unbalanced = "{\"a\":" + repeat("[{\"b\":", 100000);
  expect_error(contacts_error(unbalanced), {unbalanced, "", "nested deeper than 1000"});
}

TEST(ParseContacts, MessagesStayShortAndOnOneLine) {
  const std::string name(5000, 'n');
  const std::string m = contacts_error(contacts_doc("[]", "[\"" + name + "\", \"" + name + "\"]"));
  EXPECT_LT(m.size(), 300u) << m;
  EXPECT_NE(m.find("duplicate part name \"nnnn"), std::string::npos) << m;
  const std::string m2 =
      contacts_error(R"({"format": "interlock-contacts/1", "parts": ["A"], "contacts": [], "x\ny/~": 1})");
  EXPECT_NE(m2.find("/x\\ny~1~0: unknown key \"x\\ny/~\""), std::string::npos) << m2;
  const std::string m3 = contacts_error("{\"format\": \"\xFF\"}");  // invalid UTF-8 in a string
  EXPECT_NE(m3.find("invalid JSON"), std::string::npos) << m3;
}

// ---------------------------------------------------------------- polytopes

std::string polytopes_doc(const std::string& dimension, const std::string& domain, const std::string& polytopes) {
  return R"({"format": "interlock-polytopes/1", "dimension": )" + dimension + R"(, "domain": )" + domain +
         R"(, "polytopes": )" + polytopes + "}";
}
const std::string kSquare =
    R"([{"a": [1, 0], "b": 1}, {"a": [-1, 0], "b": 1}, {"a": [0, 1], "b": 1}, {"a": [0, -1], "b": 1}])";
std::string with_polytopes(const std::string& polytopes) { return polytopes_doc("2", kSquare, polytopes); }

TEST(ParsePolytopes, ReadsProblemNamesAndExactNumbers) {
  const PolytopesFile f = parse_polytopes(with_polytopes(R"([
      {"name": "first", "halfspaces": [{"a": ["1/3", 0.1], "b": "1e400"}, {"a": [-1, 0], "b": 0}]},
      {"halfspaces": [{"a": [0, 0], "b": -1}]},
      {"halfspaces": []},
      {"name": "last", "halfspaces": [{"a": [12345678901234567890123, 0], "b": ")" +
                                                         k500Digits + R"("}]}])"),
                                          kSource);
  EXPECT_EQ(f.problem.dimension, 2u);
  ASSERT_EQ(f.problem.domain.size(), 4u);
  EXPECT_EQ(f.problem.domain[1].a, (Vector{-1, 0}));
  EXPECT_EQ(f.problem.domain[1].b, Rational(1));
  EXPECT_EQ(f.names, (std::vector<std::string>{"first", "P1", "P2", "last"}));
  ASSERT_EQ(f.problem.polytopes.size(), 4u);
  const Halfspace& h = f.problem.polytopes[0][0];
  EXPECT_EQ(h.a, (Vector{Rational(1, 3), Rational(1, 10)}));
  EXPECT_EQ(h.b, Rational::power_of_ten(400));
  EXPECT_EQ(f.problem.polytopes[1][0].a, (Vector{0, 0}));  // a = 0 is allowed (here: empty polytope)
  EXPECT_EQ(f.problem.polytopes[1][0].b, Rational(-1));
  EXPECT_TRUE(f.problem.polytopes[2].empty());  // no halfspaces: the whole space
  EXPECT_EQ(f.problem.polytopes[3][0].a[0], Rational::from_canonical_string("12345678901234567890123"));
  EXPECT_EQ(f.problem.polytopes[3][0].b, Rational::from_canonical_string(k500Digits));
}

TEST(ParsePolytopes, DefaultNamesAreZeroBased) {
  const PolytopesFile f = parse_polytopes(
      with_polytopes(R"([{"halfspaces": []}, {"name": "x", "halfspaces": []}, {"halfspaces": []}])"), kSource);
  EXPECT_EQ(f.names, (std::vector<std::string>{"P0", "x", "P2"}));
}

TEST(ParsePolytopes, DimensionAsStringAndNoPolytopes) {
  const PolytopesFile f = parse_polytopes(
      R"({"format": "interlock-polytopes/1", "description": "an interval", "dimension": "1",
          "domain": [{"a": [1], "b": 1}, {"a": ["-1"], "b": "0"}], "polytopes": []})",
      kSource);
  EXPECT_EQ(f.problem.dimension, 1u);
  EXPECT_TRUE(f.problem.polytopes.empty());
  EXPECT_TRUE(f.names.empty());
}

TEST(ParsePolytopes, ReadsAFile) {
  const PolytopesFile f = read_polytopes_file(data_path("two_squares.json"));
  EXPECT_EQ(f.names, (std::vector<std::string>{"left", "P1"}));
  EXPECT_EQ(f.problem.polytopes[0][0].b, Rational(1, 2));
  EXPECT_EQ(f.problem.polytopes[1][1].b, Rational(0));

  const std::string path = data_path("stacked_blocks.json");
  const std::string m = error_of([&] { read_polytopes_file(path); });
  EXPECT_EQ(m.rfind(path + ": /format: unsupported format \"interlock-contacts/1\"", 0), 0u) << m;
  EXPECT_NE(m.find("`interlock partition`"), std::string::npos) << m;

  const std::string missing = data_path("no_such_file.json");
  const std::string m2 = error_of([&] { read_polytopes_file(missing); });
  EXPECT_EQ(m2.rfind(missing + ": cannot read file: ", 0), 0u) << m2;
}

TEST(ParsePolytopes, Errors) {
  const std::string one_polytope = R"([{"name": "P", "halfspaces": [{"a": [1, 0], "b": 1}]}])";
  const std::vector<ErrorCase> cases = {
      {"{", "", "line 1, column 2"},
      {R"({"format": "interlock-polytopes/1", "dimension": 2,})", "", "invalid JSON"},
      {"\"interlock-polytopes/1\"", "/", "expected a JSON object"},
      {R"({"dimension": 2, "domain": [], "polytopes": []})", "/", "missing key \"format\""},
      {R"({"format": "interlock-polytopes/1", "description": ["x"], "dimension": 2, "domain": [], "polytopes": []})",
       "/description", "expected a description (a string), got an array"},
      {R"({"format": "interlock-contacts/1", "parts": ["A"], "contacts": []})", "/format",
       "this reader accepts only \"interlock-polytopes/1\""},
      {R"({"format": "interlock-polytopes/1", "dimension": 2, "domain": [], "polytopes": [], "comment": ""})",
       "/comment", "unknown key \"comment\" in an interlock-polytopes/1 file"},
      // dimension
      {R"({"format": "interlock-polytopes/1", "domain": [], "polytopes": []})", "/", "missing key \"dimension\""},
      {polytopes_doc("0", kSquare, "[]"), "/dimension", "must be a positive integer, got 0"},
      {polytopes_doc("-2", kSquare, "[]"), "/dimension", "must be a positive integer"},
      {polytopes_doc("1.5", kSquare, "[]"), "/dimension", "must be a positive integer, got 3/2"},
      {polytopes_doc("\"two\"", kSquare, "[]"), "/dimension", "malformed number \"two\""},
      {polytopes_doc("[2]", kSquare, "[]"), "/dimension", "expected a number"},
      {polytopes_doc("1e400", kSquare, "[]"), "/dimension", "is too large (at most 10000)"},
      // domain
      {R"({"format": "interlock-polytopes/1", "dimension": 2, "polytopes": []})", "/", "missing key \"domain\""},
      {polytopes_doc("2", "{}", "[]"), "/domain", "expected an array of halfspaces, got an object"},
      {polytopes_doc("2", "[]", "[]"), "/domain", "empty domain"},
      {polytopes_doc("2", "[[1, 0, 1]]", "[]"), "/domain/0", "expected a halfspace"},
      {polytopes_doc("2", R"([{"a": [1, 0], "b": 1, "c": 2}])", "[]"), "/domain/0/c",
       "unknown key \"c\" in a halfspace"},
      {polytopes_doc("2", R"([{"b": 1}])", "[]"), "/domain/0", "missing key \"a\""},
      {polytopes_doc("2", R"([{"a": [1, 0]}])", "[]"), "/domain/0", "missing key \"b\""},
      {polytopes_doc("2", R"([{"a": 1, "b": 1}])", "[]"), "/domain/0/a", "expected an array of 2 numbers"},
      {polytopes_doc("2", R"([{"a": [1, 0], "b": 1}, {"a": [1, 0, 0], "b": 1}])", "[]"), "/domain/1/a",
       "3 components, but the dimension is 2"},
      {polytopes_doc("2", R"([{"a": [1, "1/0"], "b": 1}])", "[]"), "/domain/0/a/1", "zero denominator"},
      {polytopes_doc("2", R"([{"a": [1, 0], "b": "1.2.3"}])", "[]"), "/domain/0/b", "malformed number \"1.2.3\""},
      {polytopes_doc("2", R"([{"a": [1, 0], "b": null}])", "[]"), "/domain/0/b", "expected a number"},
      // polytopes
      {R"({"format": "interlock-polytopes/1", "dimension": 2, "domain": [{"a": [1, 0], "b": 1}]})", "/",
       "missing key \"polytopes\""},
      {with_polytopes(R"({"P": []})"), "/polytopes", "expected an array of polytopes"},
      {with_polytopes("[[]]"), "/polytopes/0", "expected a polytope"},
      {with_polytopes(R"([{"name": "P", "halfspace": []}])"), "/polytopes/0/halfspace", "unknown key \"halfspace\""},
      {with_polytopes(R"([{"name": "P"}])"), "/polytopes/0", "missing key \"halfspaces\""},
      {with_polytopes(R"([{"name": "P", "halfspaces": {"a": [1, 0], "b": 1}}])"), "/polytopes/0/halfspaces",
       "expected an array of halfspaces"},
      {with_polytopes(R"([{"name": "", "halfspaces": []}])"), "/polytopes/0/name", "empty polytope name"},
      {with_polytopes(R"([{"name": 3, "halfspaces": []}])"), "/polytopes/0/name",
       "expected a polytope name (a string), got the number 3"},
      {with_polytopes(R"([{"name": "Q", "halfspaces": []}, {"name": "Q", "halfspaces": []}])"), "/polytopes/1/name",
       "duplicate polytope name \"Q\" (also /polytopes/0)"},
      {with_polytopes(R"([{"halfspaces": []}, {"name": "P0", "halfspaces": []}])"), "/polytopes/1/name",
       "duplicate polytope name \"P0\" (also the default name of /polytopes/0)"},
      {with_polytopes(R"([{"name": "P1", "halfspaces": []}, {"halfspaces": []}])"), "/polytopes/1",
       "duplicate polytope name \"P1\" (the default name of this unnamed polytope)"},
      {with_polytopes(R"([{"halfspaces": [{"a": [1, 0], "b": 1}, {"a": [1], "b": 1}]}])"),
       "/polytopes/0/halfspaces/1/a", "1 components, but the dimension is 2"},
      {with_polytopes(R"([{"halfspaces": [{"a": [1, 0], "b": "x"}]}])"), "/polytopes/0/halfspaces/0/b",
       "malformed number \"x\""},
      {with_polytopes(one_polytope + "]"), "", "invalid JSON"},
  };
  for (const ErrorCase& c : cases) expect_error(polytopes_error(c.text), c);
}

// ---------------------------------------------------------------- exact_json

std::string text_at(const nlohmann::json& value) {
  EXPECT_TRUE(is_number_literal(value)) << value.dump();
  return is_number_literal(value) ? literal_text(value) : std::string();
}

TEST(ExactJson, NumberLiteralsBecomeTheirExactText) {
  const nlohmann::json root = parse_exact_json(
      R"({"i": -7, "u": 18446744073709551616, "f": 0.1, "e": 1E400, "s": "0.1", "a": [1, "2"]})", kSource);
  EXPECT_EQ(text_at(root.at("i")), "-7");
  EXPECT_EQ(text_at(root.at("u")), "18446744073709551616");
  EXPECT_EQ(text_at(root.at("f")), "0.1");
  EXPECT_EQ(text_at(root.at("e")), "1E400");
  EXPECT_EQ(root.at("s"), "0.1");
  EXPECT_FALSE(is_number_literal(root.at("s")));
  EXPECT_EQ(text_at(root.at("a").at(0)), "1");
  EXPECT_EQ(root.at("a").at(1), "2");
  EXPECT_FALSE(is_number_literal(root.at("a")));
  EXPECT_FALSE(is_number_literal(root));

  EXPECT_EQ(text_at(parse_exact_json(" 42 ", kSource)), "42");
  EXPECT_EQ(text_at(parse_exact_json("-0", kSource)), "-0");
  EXPECT_EQ(text_at(parse_exact_json("[-9223372036854775808]", kSource).at(0)), "-9223372036854775808");
  EXPECT_EQ(text_at(parse_exact_json("[-9223372036854775809]", kSource).at(0)), "-9223372036854775809");
}

// nlohmann stops at a literal beyond the double range (its error 406); the
// loader keeps the literal's text and reads on, at any depth, any number
// of times, and a malformed text after it is still reported where it is.
TEST(ExactJson, LiteralsBeyondTheDoubleRangeAreReadExactly) {
  const std::string huge(400, '9');
  const nlohmann::json root = parse_exact_json(
      "{\"a\": [1e400, -1e-400, -2.5E+999], \"b\": {\"c\": [[" + huge + ", 7]], \"d\": 1e309}, \"e\": [1e999]}",
      kSource);
  EXPECT_EQ(text_at(root.at("a").at(0)), "1e400");
  EXPECT_EQ(text_at(root.at("a").at(1)), "-1e-400");
  EXPECT_EQ(text_at(root.at("a").at(2)), "-2.5E+999");
  EXPECT_EQ(text_at(root.at("b").at("c").at(0).at(0)), huge);
  EXPECT_EQ(text_at(root.at("b").at("c").at(0).at(1)), "7");
  EXPECT_EQ(text_at(root.at("b").at("d")), "1e309");
  EXPECT_EQ(text_at(root.at("e").at(0)), "1e999");
  EXPECT_EQ(root.size(), 3u);
  EXPECT_EQ(text_at(parse_exact_json("-1e400", kSource)), "-1e400");
  EXPECT_EQ(parse_number(text_at(parse_exact_json("-1e-400", kSource))), parse_number("-1/1" + std::string(400, '0')));

  // After the literal, the text goes on as it was.
  EXPECT_EQ(error_of([] { parse_exact_json("[1e400 ]]", "f.json"); }),
            "f.json: invalid JSON at line 1, column 9: syntax error while parsing value - unexpected ']'; expected "
            "end of input");
  EXPECT_EQ(error_of([] { parse_exact_json("{\"a\": 1e400,\n \"a\": 1}", "f.json"); }),
            "f.json: /a: duplicate key \"a\"");
  EXPECT_EQ(
      error_of([] { parse_exact_json("[1e400.5]", "f.json"); }).rfind("f.json: invalid JSON at line 1, column 7: ", 0),
      0u);
  // Every message is the one for a literal in range in the same place.
  const std::vector<std::string> texts = {"{\"a\": [1e400,\n  x]}",
                                          "[1e400e5]",
                                          "[1e400 1]",
                                          "{\"a\": 1e400 \"b\"}",
                                          "[1e400, \"\\q\"]",
                                          "[1e400, 1e400,, ]",
                                          "[[1e400]",
                                          "{\"a\": {\"b\": [1e400]}, \"a\": 2}",
                                          "1e400 x",
                                          "[1e400 true",
                                          "[1e400, {\"k\" 1}]"};
  for (const std::string& text : texts) {
    std::string in_range = text;
    for (std::size_t at; (at = in_range.find("1e400")) != std::string::npos;) in_range.replace(at, 5, "1e300");
    std::string expected = error_of([&] { parse_exact_json(in_range, "f.json"); });
    for (std::size_t at; (at = expected.find("1e300")) != std::string::npos;) expected.replace(at, 5, "1e400");
    EXPECT_EQ(error_of([&] { parse_exact_json(text, "f.json"); }), expected) << text;
  }
}

TEST(ExactJson, DeepNestingIsRefusedAtItsBracket) {
  const std::string deep = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(parse_exact_json(deep, kSource).is_array());
  const std::string deeper = "\n " + std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']');
  EXPECT_EQ(error_of([&] { parse_exact_json(deeper, "f.json"); }),
            "f.json: invalid JSON at line 2, column " + std::to_string(kMaxJsonDepth + 2) +
                ": arrays and objects nested deeper than 1000 levels");
  // Also after a literal beyond the double range (the resumed pass).
  const std::string late = "[1e400, " + std::string(kMaxJsonDepth, '[');
  EXPECT_EQ(error_of([&] { parse_exact_json(late, "f.json"); }),
            "f.json: invalid JSON at line 1, column " + std::to_string(8 + kMaxJsonDepth) +
                ": arrays and objects nested deeper than 1000 levels");
}

TEST(ExactJson, StreamedArraysComeElementByElement) {
  std::vector<std::string> seen;
  const JsonStream stream{
      {"/big", "/deep/big"},
      [&](const std::string& array, std::size_t index, nlohmann::json element) {
        seen.push_back(array + "/" + std::to_string(index) + "=" + element.dump());
      },
      [&](const std::string& key, const nlohmann::json& value) { seen.push_back(key + ":" + value.dump()); }};
  const nlohmann::json root = parse_exact_json(
      R"({"small": [1e400], "big": [{"x": "y"}, "s", [2e400]], "deep": {"big": [true]}, "big2": [null]})", kSource,
      &stream);
  const std::vector<std::string> expected = {
      "small:[" + nlohmann::json::binary({'1', 'e', '4', '0', '0'}).dump() + "]",
      "/big/0={\"x\":\"y\"}",
      "/big/1=\"s\"",
      "/big/2=[" + nlohmann::json::binary({'2', 'e', '4', '0', '0'}).dump() + "]",
      "big:[]",
      "/deep/big/0=true",
      "deep:{\"big\":[]}",
      "big2:[null]"};
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(root.at("big"), nlohmann::json::array());
  // Only arrays at those pointers are streamed.
  seen.clear();
  EXPECT_EQ(parse_exact_json(R"([{"big": [1]}])", kSource, &stream).at(0).at("big").size(), 1u);
  EXPECT_EQ(parse_exact_json(R"({"big": {"0": [1]}})", kSource, &stream).at("big").at("0").size(), 1u);
  EXPECT_EQ(seen, std::vector<std::string>{"big:{\"0\":[" + nlohmann::json::binary({'1'}).dump() + "]}"});
}

TEST(ExactJson, SyntaxErrorsGiveLineAndColumn) {
  const std::string m = error_of([] { parse_exact_json("{\n  \"a\": [1,\n  2,,]\n}", "f.json"); });
  EXPECT_EQ(m.rfind("f.json: invalid JSON at line 3, column 5: syntax error while parsing value", 0), 0u) << m;
  const std::string m2 = error_of([] { parse_exact_json("[1.]", "f.json"); });
  EXPECT_NE(m2.find("line 1, column 4"), std::string::npos) << m2;
  EXPECT_NE(m2.find("expected digit after '.'"), std::string::npos) << m2;
  const std::string m3 = error_of([] { parse_exact_json("[01]", "f.json"); });
  EXPECT_NE(m3.find("invalid JSON"), std::string::npos) << m3;
  const std::string m4 = error_of([] { parse_exact_json("[1] // comment", "f.json"); });
  EXPECT_NE(m4.find("invalid JSON"), std::string::npos) << m4;
  const std::string m5 = error_of([] { parse_exact_json("{\"a\": 1, \"a\": 2}", "f.json"); });
  EXPECT_EQ(m5, "f.json: /a: duplicate key \"a\"");
}

TEST(ExactJson, HelpersEscapeForOneLine) {
  EXPECT_EQ(printable("a\nb\t\x01"), "a\\nb\\t\\u0001");
  EXPECT_EQ(printable("\xC3\xA9\xFF"), "\xC3\xA9\\xFF");
  EXPECT_EQ(printable("abcdef", 3), "abc...");
  EXPECT_EQ(display_pointer(""), "/");
  EXPECT_EQ(json_pointer_child("/a", "b/c~"), "/a/b~1c~0");
  EXPECT_EQ(json_pointer_child("", std::size_t{3}), "/3");
}

}  // namespace
}  // namespace interlock
