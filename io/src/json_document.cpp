#include "json_document.h"

#include <utility>

#include "interlock/io/input_error.h"
#include "interlock/kernel/parse_number.h"

namespace interlock {

using json = nlohmann::json;

JsonDocument::JsonDocument(const std::string& source) : source_(source), where_(printable(source, 1000)) {}

JsonDocument::JsonDocument(const std::string& text, const std::string& source) : JsonDocument(source) { parse(text); }

void JsonDocument::parse(const std::string& text, const JsonStream* stream) {
  root_ = parse_exact_json(text, source_, stream);
}

void JsonDocument::fail(const std::string& pointer, const std::string& problem) const {
  throw InputError(where_, display_pointer(pointer), problem);
}

std::string JsonDocument::describe(const json& value) const {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case json::value_t::string:
      return "the string " + in_quotes(value.get_ref<const std::string&>(), 40);
    case json::value_t::binary:
      return "the number " + printable(literal_text(value), 40);
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    default:
      return "a number";
  }
}

void JsonDocument::check_format(const char* expected, const char* other, const char* other_use) const {
  const json& root = root_;
  if (!root.is_object())
    fail("", std::string("expected a JSON object with \"format\": \"") + expected + "\", got " + describe(root));
  const auto it = root.find("format");
  if (it == root.end()) fail("", std::string("missing key \"format\"; expected \"format\": \"") + expected + "\"");
  if (!is_text(*it)) fail("/format", std::string("expected the string \"") + expected + "\", got " + describe(*it));
  const std::string& format = it->get_ref<const std::string&>();
  if (format == expected) return;
  std::string problem = "unsupported format " + in_quotes(format) + "; this reader accepts only \"" + expected + "\"";
  if (format == other) problem += std::string(" (") + other + " files are " + other_use + ")";
  fail("/format", problem);
}

void JsonDocument::check_description() const {
  const json& root = root_;
  if (const auto it = root.find("description"); it != root.end()) require_text(*it, "/description", "a description");
}

void JsonDocument::check_keys(const json& object, const std::string& pointer,
                              std::initializer_list<const char*> allowed, const std::string& what) const {
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool known = false;
    for (const char* key : allowed) known = known || it.key() == key;
    if (known) continue;
    std::string list;
    for (const char* key : allowed) list += std::string(list.empty() ? "" : ", ") + key;
    fail(json_pointer_child(pointer, it.key()),
         "unknown key " + in_quotes(it.key()) + " in " + what + " (allowed keys: " + list + ")");
  }
}

const json& JsonDocument::require_object(const json& value, const std::string& pointer, const std::string& what) const {
  if (!value.is_object()) fail(pointer, "expected " + what + ", got " + describe(value));
  return value;
}

const json& JsonDocument::require_array(const json& value, const std::string& pointer, const std::string& what) const {
  if (!value.is_array()) fail(pointer, "expected " + what + ", got " + describe(value));
  return value;
}

const json& JsonDocument::require_key(const json& object, const std::string& pointer, const char* key,
                                      const std::string& what) const {
  const auto it = object.find(key);
  if (it == object.end()) fail(pointer, std::string("missing key \"") + key + "\" (" + what + ")");
  return *it;
}

const std::string& JsonDocument::require_text(const json& value, const std::string& pointer,
                                              const std::string& what) const {
  if (!is_text(value)) fail(pointer, "expected " + what + " (a string), got " + describe(value));
  return value.get_ref<const std::string&>();
}

// A number written as a JSON number literal or as a string.

Rational JsonDocument::number(const json& value, const std::string& pointer) const {
  const std::optional<std::string> given = text_of(value);
  if (!given) fail(pointer, "expected a number (a JSON number or a string such as \"1/3\"), got " + describe(value));
  const std::string& text = *given;
  try {
    return parse_number(text);
  } catch (const NumberSyntaxError& e) {
    // parse_number says: malformed number "TEXT": WHY. Keep it one short line.
    const std::string what = e.what();
    const std::string prefix = "malformed number \"" + text + "\": ";
    if (text.size() > 60 && what.compare(0, prefix.size(), prefix) == 0)
      fail(pointer, "malformed number " + in_quotes(text, 60) + " (" + std::to_string(text.size()) +
                        " characters): " + what.substr(prefix.size()));
    fail(pointer, printable(what, 400));
  }
}

Vector JsonDocument::numbers(const json& array, const std::string& pointer) const {
  Vector out;
  out.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) out.push_back(number(array[i], json_pointer_child(pointer, i)));
  return out;
}

// A nonnegative integer given as a number literal (or its value).

Rational JsonDocument::integer_literal(const json& value, const std::string& pointer, const std::string& what) const {
  const Rational x = number(value, pointer);
  // Written as digits: 0.0 and 1e0 have integer values but are not indices.
  const std::string text = *text_of(value);  // number() took it
  if (!x.is_integer() || x.sign() < 0 || text.find_first_not_of("0123456789") != std::string::npos)
    fail(pointer, what + " must be a nonnegative integer written with digits only, got " + printable(text, 60));
  return x;
}

}  // namespace interlock
