#include "exact_json.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "interlock/io/input_error.h"

namespace interlock {
namespace {

using json = nlohmann::json;
constexpr std::size_t npos = std::string::npos;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Length of the JSON number literal starting at text[i] (RFC 8259 grammar,
// exactly the tokens nlohmann's lexer accepts), or 0 if there is none.
std::size_t json_number_length(const std::string& text, std::size_t i) {
  const std::size_t n = text.size();
  std::size_t j = i;
  if (j < n && text[j] == '-') ++j;
  if (j < n && text[j] == '0') {
    ++j;
  } else if (j < n && text[j] >= '1' && text[j] <= '9') {
    while (j < n && is_digit(text[j])) ++j;
  } else {
    return 0;
  }
  if (j < n && text[j] == '.') {
    ++j;
    if (j >= n || !is_digit(text[j])) return 0;
    while (j < n && is_digit(text[j])) ++j;
  }
  if (j < n && (text[j] == 'e' || text[j] == 'E')) {
    ++j;
    if (j < n && (text[j] == '+' || text[j] == '-')) ++j;
    if (j >= n || !is_digit(text[j])) return 0;
    while (j < n && is_digit(text[j])) ++j;
  }
  return j - i;
}

// nlohmann's parser turns every number literal into a double or a 64-bit
// integer, and rejects literals beyond the double range ("1e400", a 500-digit
// integer) as overflow. So before parsing, every number literal outside
// strings is masked: replaced by "0" plus spaces (same length, so error
// positions stay right), its original text recorded in order. The SAX
// handler then receives the n-th number event for the n-th literal.
//
// The scan recognizes strings and numbers exactly as nlohmann's lexer does
// as long as the text is valid; after the first place where nlohmann reports
// an error, nothing the scan did matters any more. A masked literal splits
// from its neighbours exactly as the original did: the character after it
// could not extend it, and the one before it is a token boundary. The scan
// stops at a malformed number (where nlohmann stops too), since masking a
// later literal could extend the malformed prefix into a valid one.
struct MaskedText {
  std::string text;
  std::vector<std::pair<std::size_t, std::size_t>> numbers;  // offset, length in the original
  std::size_t too_deep_at = npos;                            // first bracket beyond kMaxJsonDepth
};

MaskedText mask_numbers(const std::string& text) {
  MaskedText out;
  out.text = text;
  const std::size_t n = text.size();
  std::size_t depth = 0;
  bool in_string = false;
  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        i += 2;
        continue;
      }
      if (c == '"') in_string = false;
      ++i;
      continue;
    }
    switch (c) {
      case '"':
        in_string = true;
        break;
      case '[':
      case '{':
        if (++depth > kMaxJsonDepth && out.too_deep_at == npos) out.too_deep_at = i;
        break;
      case ']':
      case '}':
        if (depth > 0) --depth;
        break;
      default:
        if (c == '-' || is_digit(c)) {
          const std::size_t length = json_number_length(text, i);
          if (length == 0) {
            // nlohmann's lexer fails on this token, so parsing ends here;
            // masking on could glue a later "0" onto this prefix ("--1").
            return out;
          }
          out.numbers.emplace_back(i, length);
          out.text[i] = '0';
          for (std::size_t k = i + 1; k < i + length; ++k) out.text[k] = ' ';
          i += length;
          continue;
        }
        break;
    }
    ++i;
  }
  return out;
}

void append_pointer_token(std::string& pointer, std::string_view token) {
  pointer += '/';
  for (const char c : token) {
    if (c == '~') {
      pointer += "~0";
    } else if (c == '/') {
      pointer += "~1";
    } else {
      pointer += c;
    }
  }
}

// Builds the DOM; see MaskedText for how numbers arrive.
class DomBuilder : public nlohmann::json_sax<json> {
 public:
  enum class Failure { none, syntax, too_deep, duplicate_key };

  DomBuilder(const std::string& original, const MaskedText& masked, json& root)
      : original_(original), masked_(masked), root_(root) {}

  bool null() override { return add(nullptr) != nullptr; }
  bool boolean(bool value) override { return add(value) != nullptr; }
  bool number_integer(number_integer_t) override { return unmasked_number(); }
  bool number_unsigned(number_unsigned_t value) override {
    if (value != 0) return unmasked_number();
    if (next_number_ >= masked_.numbers.size())
      throw std::logic_error("exact_json: more number events than number literals");
    const auto [offset, length] = masked_.numbers[next_number_++];
    add(original_.substr(offset, length));
    // Remember where the literal went, by addresses that stay valid while
    // the DOM grows: the heap array of an array (elements move), the member
    // node of an object (map nodes do not move).
    if (levels_.empty()) {
      root_is_literal_ = true;
    } else if (json* container = levels_.back().container; container->is_array()) {
      array_literals_.emplace_back(container->get_ptr<json::array_t*>(), container->size() - 1);
    } else {
      member_literals_.push_back(levels_.back().member);
    }
    return true;
  }
  bool number_float(number_float_t, const string_t&) override { return unmasked_number(); }
  bool string(string_t& value) override { return add(std::move(value)) != nullptr; }
  bool binary(binary_t&) override { throw std::logic_error("exact_json: binary value in JSON text"); }

  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& key) override {
    Level& level = levels_.back();
    auto [it, inserted] = level.container->emplace(key, nullptr);
    if (!inserted) {
      failure_ = Failure::duplicate_key;
      failure_pointer_ = pointer(levels_.size() - 1);
      append_pointer_token(failure_pointer_, key);
      failure_text_ = key;
      return false;
    }
    level.key = std::move(key);
    level.member = &it.value();
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    failure_ = Failure::syntax;
    failure_position_ = position;
    failure_token_ = last_token;
    failure_text_ = ex.what();
    return false;
  }

  Failure failure() const { return failure_; }
  std::size_t failure_position() const { return failure_position_; }
  const std::string& failure_text() const { return failure_text_; }
  const std::string& failure_pointer() const { return failure_pointer_; }
  const std::string& failure_token() const { return failure_token_; }

  // Once the DOM is complete: the addresses of the literal nodes, sorted.
  std::vector<const json*> literal_nodes() const {
    std::vector<const json*> out(member_literals_.begin(), member_literals_.end());
    out.reserve(member_literals_.size() + array_literals_.size());
    for (const auto& [array, index] : array_literals_) out.push_back(&(*array)[index]);
    std::sort(out.begin(), out.end());
    return out;
  }
  bool root_is_literal() const { return root_is_literal_; }

 private:
  struct Level {
    json* container;
    std::string key;         // objects: the member being read
    json* member = nullptr;  // objects: where its value goes
  };

  // Stores a value at the current place; returns where it went.
  template <typename Value>
  json* add(Value&& value) {
    if (levels_.empty()) {
      root_ = json(std::forward<Value>(value));
      return &root_;
    }
    Level& level = levels_.back();
    if (level.container->is_array()) {
      level.container->emplace_back(std::forward<Value>(value));
      return &level.container->back();
    }
    *level.member = json(std::forward<Value>(value));
    return level.member;
  }

  bool open(json&& empty) {
    if (levels_.size() >= kMaxJsonDepth) {
      failure_ = Failure::too_deep;
      return false;
    }
    json* where = add(std::move(empty));
    levels_.push_back(Level{where, {}, nullptr});
    return true;
  }

  bool close() {
    levels_.pop_back();
    return true;
  }

  // Pointer of the value currently being filled in levels_[count - 1]
  // (the last element of an array, the current member of an object);
  // count 0 is the root.
  std::string pointer(std::size_t count) const {
    std::string out;
    for (std::size_t l = 0; l < count; ++l) {
      const Level& level = levels_[l];
      if (level.container->is_array()) {
        append_pointer_token(out, std::to_string(level.container->size() - 1));
      } else {
        append_pointer_token(out, level.key);
      }
    }
    return out;
  }

  [[noreturn]] bool unmasked_number() {
    throw std::logic_error("exact_json: number literal missed by the masking scan");
  }

  const std::string& original_;
  const MaskedText& masked_;
  json& root_;
  std::vector<Level> levels_;
  std::vector<std::pair<const json::array_t*, std::size_t>> array_literals_;
  std::vector<const json*> member_literals_;
  bool root_is_literal_ = false;
  std::size_t next_number_ = 0;

  Failure failure_ = Failure::none;
  std::size_t failure_position_ = 0;
  std::string failure_text_;
  std::string failure_pointer_;
  std::string failure_token_;
};

// "line L, column C" of byte `offset` (1-based; columns count bytes).
std::string location(const std::string& text, std::size_t offset) {
  if (offset > text.size()) offset = text.size();
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(offset - line_start + 1);
}

// nlohmann's what() without "[json.exception.parse_error.101] parse error
// at line 1, column 2: " (the location is given in our own terms).
std::string nlohmann_reason(const std::string& what) {
  std::string reason = what;
  if (!reason.empty() && reason[0] == '[') {
    const std::size_t close = reason.find("] ");
    if (close != npos) reason.erase(0, close + 2);
  }
  if (reason.rfind("parse error", 0) == 0) {
    const std::size_t colon = reason.find(": ");
    if (colon != npos) reason.erase(0, colon + 2);
  }
  return reason;
}

// nlohmann's rendering of raw token bytes in messages.
std::string escape_byte_like_nlohmann(unsigned char c) {
  if (c > 0x1F) return std::string(1, static_cast<char>(c));
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "<U+%.4X>", c);
  return buffer;
}

std::string nlohmann_escape(std::string_view raw) {
  std::string out;
  for (const char c : raw) out += escape_byte_like_nlohmann(static_cast<unsigned char>(c));
  return out;
}

// Where the raw bytes of `token` (as nlohmann renders them) begin, given
// that they end at `end` in `text`; npos if they do not match.
std::size_t token_start(const std::string& text, std::size_t end, const std::string& token) {
  std::size_t rest = token.size();
  std::size_t begin = end;
  while (rest > 0) {
    if (begin == 0) return npos;
    const std::string piece = escape_byte_like_nlohmann(static_cast<unsigned char>(text[begin - 1]));
    if (piece.size() > rest || token.compare(rest - piece.size(), piece.size(), piece) != 0) return npos;
    rest -= piece.size();
    --begin;
  }
  return begin;
}

std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  // Overlong, surrogate and beyond-U+10FFFF forms.
  if (lead == 0xE0 && byte(i + 1) < 0xA0) return 0;
  if (lead == 0xED && byte(i + 1) > 0x9F) return 0;
  if (lead == 0xF0 && byte(i + 1) < 0x90) return 0;
  if (lead == 0xF4 && byte(i + 1) > 0x8F) return 0;
  return length;
}

}  // namespace

bool ExactJson::is_number_literal(const nlohmann::json& value) const {
  if (&value == &root) return root_is_literal_;
  return std::binary_search(literals_.begin(), literals_.end(), &value);
}

std::string printable(std::string_view text, std::size_t max_bytes) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    std::string piece;
    std::size_t consumed = 1;
    if (c == '\n') {
      piece = "\\n";
    } else if (c == '\r') {
      piece = "\\r";
    } else if (c == '\t') {
      piece = "\\t";
    } else if (c < 0x20 || c == 0x7F) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04X", c);
      piece = buffer;
    } else if (c < 0x80) {
      piece = std::string(1, static_cast<char>(c));
    } else if (const std::size_t length = utf8_sequence_length(text, i); length > 0) {
      piece = std::string(text.substr(i, length));
      consumed = length;
    } else {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02X", c);
      piece = buffer;
    }
    if (out.size() + piece.size() > max_bytes) {
      out += "...";
      return out;
    }
    out += piece;
    i += consumed;
  }
  return out;
}

std::string in_quotes(std::string_view text, std::size_t max_bytes) { return "\"" + printable(text, max_bytes) + "\""; }

std::string display_pointer(const std::string& pointer) {
  return pointer.empty() ? std::string("/") : printable(pointer, 400);
}

std::string json_pointer_child(const std::string& parent, std::string_view key) {
  std::string out = parent;
  append_pointer_token(out, key);
  return out;
}

std::string json_pointer_child(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

ExactJson parse_exact_json(const std::string& text, const std::string& source) {
  const std::string where = printable(source, 1000);
  const auto invalid = [&](std::size_t offset, const std::string& reason) {
    return InputError(where, "", "invalid JSON at " + location(text, offset) + ": " + reason);
  };

  // nlohmann treats a NUL byte as the end of the input.
  if (const std::size_t nul = text.find('\0'); nul != npos) throw invalid(nul, "NUL byte in the text");

  const MaskedText masked = mask_numbers(text);
  ExactJson doc;
  DomBuilder builder(text, masked, doc.root);
  const bool ok = json::sax_parse(masked.text, &builder, json::input_format_t::json,
                                  /*strict=*/true, /*ignore_comments=*/false);
  if (ok) {
    doc.literals_ = builder.literal_nodes();
    doc.root_is_literal_ = builder.root_is_literal();
    return doc;
  }
  switch (builder.failure()) {
    case DomBuilder::Failure::too_deep:
      throw invalid(masked.too_deep_at,
                    "arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    case DomBuilder::Failure::duplicate_key:
      throw InputError(where, display_pointer(builder.failure_pointer()),
                       "duplicate key " + in_quotes(builder.failure_text()));
    case DomBuilder::Failure::syntax: {
      // position counts the bytes read, the offending one included.
      const std::size_t read = std::min(builder.failure_position(), text.size());
      std::size_t offset = builder.failure_position() == 0 ? 0 : builder.failure_position() - 1;
      const std::string& token = builder.failure_token();
      const auto& numbers = masked.numbers;
      const auto it = std::lower_bound(numbers.begin(), numbers.end(), std::make_pair(offset, std::size_t{0}));
      // An unexpected number literal: nlohmann, seeing only the masking "0",
      // points at its first byte; unmasked it would point at the last.
      if (token == "0" && it != numbers.end() && it->first == offset) offset += it->second - 1;
      std::string reason = nlohmann_reason(builder.failure_text());
      // "last read: '...'" quotes the masked text; quote the original.
      const std::string shown = "last read: '" + token + "'";
      if (const std::size_t at = reason.find(shown); at != npos) {
        if (const std::size_t begin = token_start(masked.text, read, token); begin != npos)
          reason.replace(at, shown.size(), "last read: '" + nlohmann_escape(text.substr(begin, read - begin)) + "'");
      }
      throw invalid(offset, printable(reason, 400));
    }
    case DomBuilder::Failure::none:
      break;
  }
  throw std::logic_error("exact_json: parse failed without a reason");
}

std::string read_text_file(const std::string& path) {
  const std::string where = printable(path, 1000);
  errno = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw InputError(where, "", std::string("cannot read file: ") + std::strerror(errno));
  std::string data;
  char buffer[1 << 16];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
    data.append(buffer, count);
    if (data.size() > kMaxInputBytes)
      throw InputError(where, "", "cannot read file: larger than " + std::to_string(kMaxInputBytes >> 30) + " GiB");
  }
  if (std::ferror(file.get())) {
    const int error = errno;
    throw InputError(where, "", std::string("cannot read file: ") + (error != 0 ? std::strerror(error) : "read error"));
  }
  return data;
}

}  // namespace interlock
