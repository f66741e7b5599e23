// Loading JSON text without ever passing a number through a double.
//
// The text is read with nlohmann's SAX parser into an nlohmann::json DOM in
// which every JSON number literal is a *binary* value holding the literal's
// exact text ("0.1", "12345678901234567890123", "1e400"): JSON text has no
// binary values, so the type marks the literals, and readers take every
// number from text with interlock::parse_number. A file may write a number
// either way ("1/3" as a string); readers that must tell the two apart (a
// part given by name "0" versus by index 0) ask `is_number_literal`.
//
// Beyond plain JSON well-formedness this loader rejects duplicate keys in an
// object (a silent "last one wins" would hide typos), NUL bytes, and nesting
// deeper than kMaxJsonDepth (fuzzed input must not exhaust the stack of
// later recursive code). Every problem is an InputError; syntax errors read
//   "SOURCE: invalid JSON at line L, column C: <what nlohmann says>"
// (tests/io/fuzz_readers_test.cpp compares them with nlohmann's own).
#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interlock/io/message_text.h"

namespace interlock {

inline constexpr std::size_t kMaxJsonDepth = 1000;

inline bool is_number_literal(const nlohmann::json& value) { return value.is_binary(); }
// The text of a number literal (is_number_literal(literal)).
std::string literal_text(const nlohmann::json& literal);
// The text of a string or of a number literal; nullopt for other values.
std::optional<std::string> text_of(const nlohmann::json& value);

// Reading large arrays element by element: the elements of the arrays at
// the JSON pointers `arrays` ("/contacts") go, each once complete, to
// `element` (with the array's pointer and the element's index) and are not
// kept: the DOM holds those arrays empty. `member` is told of every member
// of the root object once it is complete (streamed arrays included).
struct JsonStream {
  std::vector<std::string> arrays;
  std::function<void(const std::string& array, std::size_t index, nlohmann::json element)> element;
  std::function<void(const std::string& key, const nlohmann::json& value)> member;
};

// Throws InputError naming `source` for any problem (also when a stream's
// callbacks have already seen part of the document).
nlohmann::json parse_exact_json(const std::string& text, const std::string& source, const JsonStream* stream = nullptr);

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
