// Deterministic mutation fuzzing of the JSON readers: whatever the bytes,
// a reader either returns a consistent result or throws InputError with a
// one-line message naming the source; no other exception, no crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "../../io/src/exact_json.h"
#include "interlock/io/input_files.h"
#include "interlock/kernel/parse_number.h"

namespace interlock {
namespace {

const std::string kSource = "fuzz.json";

const std::vector<std::string> kContactSeeds = {
    R"({"format": "interlock-contacts/1", "parts": ["A", "B", "C"], "contacts": [
  {"moving": "A", "fixed": "B", "point": ["1", "1/2", "0"], "normal": ["0", "0", "1"]},
  {"moving": "C", "fixed": "A", "point": [0.5, -2, 1e3], "normal": ["-1/3", "0.25", "1E-2"]},
  {"moving": 1, "fixed": 2, "point": [0, 0, 0], "normal": [1, 0, 0]}]})",
    R"({"format":"interlock-contacts/1","parts":["left","right"],"contacts":[{"moving":0,"fixed":1,"point":[0,1],"normal":[1,0]},{"moving":"right","fixed":"left","point":["3/4","-1"],"normal":["0",".5"]}]})",
    R"({"contacts": [], "parts": ["only"], "format": "interlock-contacts/1"})",
    R"({"format": "interlock-contacts/1", "parts": ["A", "B"], "contacts": [], "union_contacts": [
  {"moving": "B", "fixed": 0, "any_of": [[{"point": ["1", "1"], "normal": ["1", "0"]}],
                                         [{"point": [1, 1], "normal": [0, 1]}, {"point": [1, 2], "normal": [0, 1]}]]}]})",
};

const std::vector<std::string> kPolytopeSeeds = {
    R"({"format": "interlock-polytopes/1", "dimension": 2,
  "domain": [{"a": ["1", "0"], "b": "1"}, {"a": ["-1", "0"], "b": "1"}, {"a": [0, 1], "b": 1}, {"a": [0, -1], "b": 1}],
  "polytopes": [
    {"name": "first", "halfspaces": [{"a": ["1", "1"], "b": "1/2"}, {"a": [-1, 0], "b": 0.25}]},
    {"halfspaces": [{"a": [0, 0], "b": 1}]},
    {"name": "Q", "halfspaces": []}]})",
    R"({"format":"interlock-polytopes/1","dimension":"1","domain":[{"a":[1],"b":2},{"a":[-1],"b":"2"}],"polytopes":[{"name":"I","halfspaces":[{"a":["2"],"b":"1e2"}]}]})",
    R"({"format": "interlock-polytopes/1", "dimension": 3, "domain": [{"a": [1, 1, 1], "b": 1}, {"a": [-1, 0, 0], "b": 0},
  {"a": [0, -1, 0], "b": 0}, {"a": [0, 0, -1], "b": 0}], "polytopes": []})",
};

// Snippets that steer mutations towards the interesting corners.
const std::vector<std::string> kTokens = {"{",
                                          "}",
                                          "[",
                                          "]",
                                          ",",
                                          ":",
                                          "\"",
                                          "0",
                                          "1",
                                          "-",
                                          "/",
                                          "e",
                                          "E",
                                          ".",
                                          "+",
                                          "\\",
                                          " ",
                                          "\n",
                                          "null",
                                          "true",
                                          "false",
                                          "[]",
                                          "{}",
                                          "\"\"",
                                          "\"A\"",
                                          "\"1/0\"",
                                          "\"1e400\"",
                                          "1e400",
                                          "-1",
                                          "1.5",
                                          "3",
                                          "\"moving\":",
                                          "\"point\":",
                                          "\"a\":",
                                          "\"name\":",
                                          "\"x\":",
                                          "99999999999999999999999",
                                          "\"\\u0000\"",
                                          "\"\\ud800\"",
                                          "\xFF",
                                          "\xC3\xA9",
                                          "\"interlock-contacts/1\"",
                                          "\"interlock-polytopes/1\"",
                                          "1e99999"};

// Two kinds of mutants, alternating: byte-level damage of the seed text
// (mostly caught as invalid JSON), and structural edits of the seed's DOM
// (valid JSON that reaches the format checks), sometimes damaged further.
class Mutator {
 public:
  explicit Mutator(std::uint32_t seed) : rng_(seed) {}

  std::string mutate(const std::string& seed_text, std::size_t run) {
    std::string text;
    if (run % 2 == 0) {
      text = seed_text;
      const std::size_t steps = 1 + below(4);
      for (std::size_t s = 0; s < steps; ++s) mutate_bytes(text);
    } else {
      nlohmann::json doc = nlohmann::json::parse(seed_text);
      const std::size_t steps = 1 + below(3);
      for (std::size_t s = 0; s < steps; ++s) mutate_dom(doc);
      text = doc.dump(below(2) == 0 ? -1 : 1);
      if (below(4) == 0) mutate_bytes(text);
    }
    return text;
  }

 private:
  std::size_t below(std::size_t n) { return n == 0 ? 0 : rng_() % n; }

  void mutate_bytes(std::string& text) {
    const std::size_t n = text.size();
    const std::size_t at = below(n + 1);
    switch (below(8)) {
      case 0:  // flip bits of a byte
        if (n > 0) text[below(n)] ^= static_cast<char>(1u << below(8));
        break;
      case 1:  // replace a byte by any byte
        if (n > 0) text[below(n)] = static_cast<char>(below(256));
        break;
      case 2:  // delete a span
        text.erase(at, 1 + below(8));
        break;
      case 3:  // insert JSON punctuation, digits, '/', 'e', ...
      case 4:
        text.insert(at, kTokens[below(kTokens.size())]);
        break;
      case 5: {  // duplicate a span
        const std::size_t from = below(n + 1);
        const std::string span = text.substr(from, 1 + below(40));
        text.insert(below(text.size() + 1), span);
        break;
      }
      case 6:  // truncate
        text.resize(at);
        break;
      default: {  // replace the value after a ':' or ',' by a token
        const std::size_t colon = text.find_first_of(":,", at);
        if (colon == std::string::npos) break;
        const std::size_t end = text.find_first_of(",}]", colon + 1);
        if (end == std::string::npos) break;
        text.replace(colon + 1, end - colon - 1, kTokens[below(kTokens.size())]);
        break;
      }
    }
  }

  nlohmann::json random_value() {
    static const std::vector<nlohmann::json> pool = {
        nullptr,
        true,
        false,
        0,
        1,
        2,
        3,
        -1,
        1.5,
        "0",
        "1/2",
        "-3/4",
        "1/0",
        "",
        "nan",
        "1e400",
        "1.2.3",
        "A",
        "B",
        "C",
        "P1",
        "first",
        "interlock-contacts/1",
        "interlock-polytopes/1",
        nlohmann::json::array(),
        nlohmann::json::object(),
        {0, 0, 1},
        {1, 0},
        {"0", "0"},
        {"1", "2", "3", "4"},
        {{"a", {1, 0}}, {"b", 1}},
        {{"name", "X"}, {"halfspaces", nlohmann::json::array()}},
        {{"moving", "A"}, {"fixed", "B"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}};
    return pool[below(pool.size())];
  }

  std::string random_key() {
    static const std::vector<std::string> keys = {"format", "parts",      "contacts",  "moving", "fixed",
                                                  "point",  "normal",     "dimension", "domain", "polytopes",
                                                  "name",   "halfspaces", "a",         "b",      "x"};
    return keys[below(keys.size())];
  }

  void collect(nlohmann::json& node, std::vector<nlohmann::json*>& out) {
    out.push_back(&node);
    if (node.is_structured())
      for (auto& child : node) collect(child, out);
  }

  void mutate_dom(nlohmann::json& doc) {
    std::vector<nlohmann::json*> nodes;
    collect(doc, nodes);
    nlohmann::json& node = *nodes[below(nodes.size())];
    const std::size_t op = below(4);
    if (op == 0 || !node.is_structured() || node.empty()) {
      node = random_value();
    } else if (node.is_array()) {
      const std::size_t i = below(node.size());
      if (op == 1) {
        node.erase(i);
      } else if (op == 2) {
        node.push_back(node[i]);
      } else {
        node.push_back(random_value());
      }
    } else {
      auto it = node.begin();
      std::advance(it, static_cast<std::ptrdiff_t>(below(node.size())));
      if (op == 1) {
        node.erase(it);
      } else if (op == 2) {
        nlohmann::json value = it.value();
        const std::string key = random_key();
        node.erase(it);
        node[key] = std::move(value);  // rename
      } else {
        node[random_key()] = random_value();
      }
    }
  }

  std::mt19937 rng_;
};

// Deterministic by default; INTERLOCK_FUZZ_RUNS and INTERLOCK_FUZZ_SEED allow
// longer explorations by hand.
std::size_t fuzz_runs() {
  const char* runs = std::getenv("INTERLOCK_FUZZ_RUNS");
  return runs != nullptr ? std::strtoul(runs, nullptr, 10) : 5000;
}
std::uint32_t fuzz_seed(std::uint32_t fallback) {
  const char* seed = std::getenv("INTERLOCK_FUZZ_SEED");
  return seed != nullptr ? static_cast<std::uint32_t>(std::strtoul(seed, nullptr, 10)) : fallback;
}

struct Tally {
  std::size_t accepted = 0;
  std::size_t rejected = 0;
  std::size_t invalid_json = 0;  // of the rejected: JSON syntax, depth, NUL
};

// Runs `parse` on `runs` mutants of the seeds; `check` validates a result.
Tally fuzz(const std::vector<std::string>& seeds, std::uint32_t seed, std::size_t runs,
           const std::function<void(const std::string&)>& parse) {
  Mutator mutator(seed);
  Tally tally;
  for (std::size_t i = 0; i < runs; ++i) {
    const std::string input = mutator.mutate(seeds[(i / 2) % seeds.size()], i);
    try {
      parse(input);
      ++tally.accepted;
    } catch (const InputError& e) {
      ++tally.rejected;
      const std::string message = e.what();
      if (message.rfind(kSource + ": invalid JSON", 0) == 0) ++tally.invalid_json;
      if (message.rfind(kSource + ": ", 0) != 0 || message.find('\n') != std::string::npos || message.size() > 2000) {
        ADD_FAILURE() << "bad message for input #" << i << ": " << message << "\ninput: " << input;
        return tally;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "input #" << i << " raised a non-InputError: " << e.what() << "\ninput: " << input;
      return tally;
    } catch (...) {
      ADD_FAILURE() << "input #" << i << " raised a non-standard exception\ninput: " << input;
      return tally;
    }
  }
  return tally;
}

TEST(FuzzReaders, SeedsAreValid) {
  for (const std::string& s : kContactSeeds) EXPECT_NO_THROW(parse_contacts(s, kSource));
  for (const std::string& s : kPolytopeSeeds) EXPECT_NO_THROW(parse_polytopes(s, kSource));
}

TEST(FuzzReaders, Contacts) {
  const std::size_t runs = fuzz_runs();
  const Tally t = fuzz(kContactSeeds, fuzz_seed(20240601u), runs, [](const std::string& text) {
    const ContactSet a = parse_contacts(text, kSource);
    ASSERT_FALSE(a.parts.empty());
    ASSERT_TRUE(a.ambient == 2 || a.ambient == 3);
    for (const Contact& c : a.contacts) {
      ASSERT_LT(c.moving, a.parts.size());
      ASSERT_LT(c.fixed, a.parts.size());
      ASSERT_NE(c.moving, c.fixed);
      ASSERT_EQ(c.point.size(), static_cast<std::size_t>(a.ambient));
      ASSERT_EQ(c.normal.size(), static_cast<std::size_t>(a.ambient));
      ASSERT_FALSE(is_zero(c.normal));
    }
    for (const UnionContact& u : a.union_contacts) {
      ASSERT_NE(u.moving, u.fixed);
      ASSERT_FALSE(u.alternatives.empty());
      for (const auto& alternative : u.alternatives) {
        ASSERT_FALSE(alternative.empty());
        for (const PointPlane& c : alternative) ASSERT_EQ(c.point.size(), static_cast<std::size_t>(a.ambient));
      }
    }
  });
  EXPECT_EQ(t.accepted + t.rejected, runs);
  EXPECT_GT(t.accepted, 0u);
  EXPECT_GT(t.invalid_json, 0u);
  EXPECT_GT(t.rejected - t.invalid_json, runs / 10);  // the mutants reach the format checks too
  std::printf("contacts: %zu accepted, %zu rejected (%zu as invalid JSON)\n", t.accepted, t.rejected, t.invalid_json);
}

TEST(FuzzReaders, Polytopes) {
  const std::size_t runs = fuzz_runs();
  const Tally t = fuzz(kPolytopeSeeds, fuzz_seed(77u), runs, [](const std::string& text) {
    const PolytopesFile f = parse_polytopes(text, kSource);
    ASSERT_GE(f.problem.dimension, 1u);
    ASSERT_FALSE(f.problem.domain.empty());
    ASSERT_EQ(f.names.size(), f.problem.polytopes.size());
    for (const Halfspace& h : f.problem.domain) ASSERT_EQ(h.a.size(), f.problem.dimension);
    for (const auto& p : f.problem.polytopes)
      for (const Halfspace& h : p) ASSERT_EQ(h.a.size(), f.problem.dimension);
  });
  EXPECT_EQ(t.accepted + t.rejected, runs);
  EXPECT_GT(t.accepted, 0u);
  EXPECT_GT(t.invalid_json, 0u);
  EXPECT_GT(t.rejected - t.invalid_json, runs / 10);  // the mutants reach the format checks too
  std::printf("polytopes: %zu accepted, %zu rejected (%zu as invalid JSON)\n", t.accepted, t.rejected, t.invalid_json);
}

// Random bytes and random token soup, for both readers.
TEST(FuzzReaders, Garbage) {
  std::mt19937 rng(5u);
  for (int i = 0; i < 2000; ++i) {
    std::string text;
    const std::size_t length = rng() % 200;
    for (std::size_t k = 0; k < length; ++k) {
      if (i % 2 == 0) {
        text += static_cast<char>(rng() % 256);
      } else {
        text += kTokens[rng() % kTokens.size()];
      }
    }
    for (int reader = 0; reader < 2; ++reader) {
      try {
        if (reader == 0) {
          parse_contacts(text, kSource);
        } else {
          parse_polytopes(text, kSource);
        }
      } catch (const InputError&) {
      } catch (const std::exception& e) {
        FAIL() << "non-InputError " << e.what() << " for input: " << text;
      }
    }
  }
}

// The exact loader against plain nlohmann::json::parse on the same mutants:
// same verdict, same error position, same values (numbers aside), except
// where the loader is deliberately stricter (duplicate keys, depth, NUL) or
// more capable (literals beyond the double range).
void compare_doms(const nlohmann::json& mine, const nlohmann::json& theirs, const std::string& pointer,
                  const std::string& input) {
  if (is_number_literal(mine)) {
    ASSERT_TRUE(theirs.is_number()) << pointer << " in " << input;
    if (theirs.is_number_integer()) {
      ASSERT_EQ(parse_number(literal_text(mine)), Rational::from_canonical_string(theirs.dump())) << input;
    }
    return;
  }
  ASSERT_EQ(mine.type(), theirs.type()) << pointer << " in " << input;
  if (mine.is_array()) {
    ASSERT_EQ(mine.size(), theirs.size());
    for (std::size_t i = 0; i < mine.size(); ++i)
      compare_doms(mine[i], theirs[i], json_pointer_child(pointer, i), input);
  } else if (mine.is_object()) {
    ASSERT_EQ(mine.size(), theirs.size());
    for (auto it = mine.begin(); it != mine.end(); ++it) {
      ASSERT_TRUE(theirs.contains(it.key())) << it.key() << " in " << input;
      compare_doms(it.value(), theirs.at(it.key()), json_pointer_child(pointer, it.key()), input);
    }
  } else {
    ASSERT_EQ(mine, theirs) << pointer << " in " << input;
  }
}

std::string line_column(const std::string& text, std::size_t offset) {
  std::size_t line = 1, start = 0;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i)
    if (text[i] == '\n') {
      ++line;
      start = i + 1;
    }
  return "line " + std::to_string(line) + ", column " + std::to_string(std::min(offset, text.size()) - start + 1);
}

TEST(FuzzReaders, ExactJsonAgreesWithNlohmann) {
  std::vector<std::string> seeds = kContactSeeds;
  seeds.insert(seeds.end(), kPolytopeSeeds.begin(), kPolytopeSeeds.end());
  Mutator mutator(fuzz_seed(4242u));
  const std::size_t runs = fuzz_runs();
  std::mt19937 soup(fuzz_seed(4242u));
  std::size_t both_accept = 0, both_reject = 0;
  for (std::size_t i = 0; i < runs; ++i) {
    std::string input;
    if (i % 5 == 4) {  // token soup: lexer corners ("fals1", "-", "1e", "\\u")
      for (std::size_t k = soup() % 12; k > 0; --k) input += kTokens[soup() % kTokens.size()];
    } else {
      input = mutator.mutate(seeds[(i / 2) % seeds.size()], i);
    }
    std::string my_error;
    nlohmann::json mine;
    try {
      mine = parse_exact_json(input, kSource);
    } catch (const InputError& e) {
      my_error = e.what();
    }
    nlohmann::json theirs;
    std::string their_error;
    std::size_t their_byte = 0;
    bool overflow = false;
    try {
      theirs = nlohmann::json::parse(input);
    } catch (const nlohmann::json::parse_error& e) {
      their_error = e.what();
      their_byte = e.byte;
    } catch (const nlohmann::json::out_of_range& e) {
      their_error = e.what();
      overflow = true;
    }
    const bool stricter = my_error.find("duplicate key") != std::string::npos ||
                          my_error.find("nested deeper") != std::string::npos ||
                          my_error.find("NUL byte") != std::string::npos;
    if (my_error.empty() && their_error.empty()) {
      ++both_accept;
      compare_doms(mine, theirs, "", input);
    } else if (!my_error.empty() && !their_error.empty()) {
      ++both_reject;
      if (!stricter && !overflow) {
        const std::string where = "invalid JSON at " + line_column(input, their_byte == 0 ? 0 : their_byte - 1) + ":";
        ASSERT_NE(my_error.find(where), std::string::npos) << my_error << " vs " << their_error << "\n" << input;
        // The same explanation, after the location.
        const std::string reason =
            printable(their_error.substr(their_error.find(": ", their_error.find("column")) + 2), 400);
        ASSERT_NE(my_error.find(": " + reason), std::string::npos) << my_error << " vs " << their_error << "\n"
                                                                   << input;
      }
    } else if (!my_error.empty()) {
      ASSERT_TRUE(stricter) << "only the exact loader rejects: " << my_error << "\n" << input;
    } else {
      ASSERT_TRUE(overflow) << "only nlohmann rejects: " << their_error << "\n" << input;
    }
  }
  EXPECT_GT(both_accept, runs / 5);
  EXPECT_GT(both_reject, runs / 4);
}

}  // namespace
}  // namespace interlock
