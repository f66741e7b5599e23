// Loading JSON text without ever passing a number through a double.
//
// The text is parsed with nlohmann's SAX interface into an nlohmann::json
// DOM in which every JSON number literal is stored as a JSON *string* holding
// its exact text ("0.1", "12345678901234567890123", "1e400"), so that readers
// take every number from text with interlock::parse_number. Because a file
// may legitimately write a number either way, the document also records
// which values were number literals: readers that must tell them apart (a
// part given by name "0" versus by index 0, a name that must be a string)
// ask `is_number_literal`.
//
// nlohmann's parser itself converts number literals (to 64-bit integers or
// doubles) and rejects those beyond the double range (1e400, 500-digit
// integers). So each literal is first masked in a copy of the text (replaced
// by "0" and spaces, keeping every byte offset) and its original text is put
// back by the SAX handler; see exact_json.cpp.
//
// Beyond plain JSON well-formedness this loader rejects duplicate keys in an
// object (a silent "last one wins" would hide typos), NUL bytes, and nesting
// deeper than kMaxJsonDepth (fuzzed input must not exhaust the stack of
// later recursive code). Every problem is an InputError; syntax errors read
//   "SOURCE: invalid JSON at line L, column C: <what nlohmann says>"
// with the same location and explanation nlohmann gives for the unmasked
// text (tests/io/fuzz_readers_test.cpp checks this).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "interlock/io/message_text.h"

namespace interlock {

inline constexpr std::size_t kMaxJsonDepth = 1000;

// Move-only: it remembers the number literals by the address of their DOM
// nodes, which stay put when the document is moved but not when copied.
class ExactJson {
 public:
  ExactJson() = default;
  ExactJson(ExactJson&&) = default;
  ExactJson& operator=(ExactJson&&) = default;
  ExactJson(const ExactJson&) = delete;
  ExactJson& operator=(const ExactJson&) = delete;

  nlohmann::json root;

  // Whether `value`, a node of `root`, was written as a number literal; its
  // DOM value is then a string holding the literal's text.
  bool is_number_literal(const nlohmann::json& value) const;

 private:
  friend ExactJson parse_exact_json(const std::string& text, const std::string& source);
  std::vector<const nlohmann::json*> literals_;  // sorted; the root is not among them
  bool root_is_literal_ = false;
};

// Throws InputError naming `source` for any problem.
ExactJson parse_exact_json(const std::string& text, const std::string& source);

// Input files beyond this size are refused (reading /dev/zero must end).
inline constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;

// The whole file as bytes; InputError "PATH: cannot read file: REASON".
std::string read_text_file(const std::string& path);

// RFC 6901 helpers: the pointer of member `key` / element `index` of the
// value at `parent`.
std::string json_pointer_child(const std::string& parent, std::string_view key);
std::string json_pointer_child(const std::string& parent, std::size_t index);

// A JSON pointer for messages: the root ("") is shown as "/".
std::string display_pointer(const std::string& pointer);

}  // namespace interlock
