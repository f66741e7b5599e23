// One parsed JSON input document and the checks every JSON reader shares
// (internal). Every failure is the InputError "SOURCE: POINTER: PROBLEM",
// POINTER an RFC 6901 pointer (docs/formats.md).
#pragma once

#include <initializer_list>
#include <string>

#include "exact_json.h"
#include "interlock/kernel/linear_algebra.h"

namespace interlock {

class JsonDocument {
 public:
  // A document still to be read with parse() (so that a JsonStream's
  // callbacks can use the checks below while it is read).
  explicit JsonDocument(const std::string& source);
  JsonDocument(const std::string& text, const std::string& source);
  void parse(const std::string& text, const JsonStream* stream = nullptr);

  const nlohmann::json& root() const { return root_; }
  // The source as given (for PartMesh::source and messages).
  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const;

  // A JSON string (not a number literal).
  bool is_text(const nlohmann::json& value) const { return value.is_string(); }
  // "the string "x"", "the number 3", "an array", ... for messages.
  std::string describe(const nlohmann::json& value) const;

  // The root is an object whose "format" is `expected`; `other` (with its
  // use) gets a hint when given instead.
  void check_format(const char* expected, const char* other, const char* other_use) const;
  // The optional free-text "description" at the top level.
  void check_description() const;
  void check_keys(const nlohmann::json& object, const std::string& pointer, std::initializer_list<const char*> allowed,
                  const std::string& what) const;
  const nlohmann::json& require_object(const nlohmann::json& value, const std::string& pointer,
                                       const std::string& what) const;
  const nlohmann::json& require_array(const nlohmann::json& value, const std::string& pointer,
                                      const std::string& what) const;
  const nlohmann::json& require_key(const nlohmann::json& object, const std::string& pointer, const char* key,
                                    const std::string& what) const;
  const std::string& require_text(const nlohmann::json& value, const std::string& pointer,
                                  const std::string& what) const;
  // A number written as a JSON number literal or as a string ("1/3").
  Rational number(const nlohmann::json& value, const std::string& pointer) const;
  Vector numbers(const nlohmann::json& array, const std::string& pointer) const;
  // A nonnegative integer given as a number literal (or its value).
  Rational integer_literal(const nlohmann::json& value, const std::string& pointer, const std::string& what) const;

 private:
  nlohmann::json root_;
  std::string source_;
  std::string where_;
};

}  // namespace interlock
