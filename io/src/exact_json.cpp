#include "exact_json.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <utility>

#include "interlock/io/input_error.h"

namespace interlock {
namespace {

using json = nlohmann::json;
constexpr std::size_t npos = std::string::npos;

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

// The characters nlohmann's parser reads in one pass: `prefix`, then the
// text from `start` on. `taken` counts them (the handler learns from it
// where a bracket stands, which the SAX events do not say).
class PassInput {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  PassInput(const std::string& prefix, const std::string& text, std::size_t start, std::size_t* taken)
      : at_(prefix.empty() ? text.data() + start : prefix.data()),
        prefix_end_(prefix.data() + prefix.size()),
        rest_(text.data() + start),
        taken_(taken) {}
  static PassInput end(const std::string& text) { return PassInput(text.data() + text.size()); }

  reference operator*() const { return *at_; }
  PassInput& operator++() {
    if (++at_ == prefix_end_) at_ = rest_;
    ++*taken_;
    return *this;
  }
  bool operator==(const PassInput& other) const { return at_ == other.at_; }
  bool operator!=(const PassInput& other) const { return at_ != other.at_; }

 private:
  explicit PassInput(const char* at) : at_(at) {}
  const char* at_;
  const char* prefix_end_ = nullptr;
  const char* rest_ = nullptr;
  std::size_t* taken_ = nullptr;
};

// nlohmann writes the locale's decimal point into a number's text.
std::string with_decimal_point(std::string text) {
  for (char& c : text)
    if (!(c >= '0' && c <= '9') && c != '-' && c != '+' && c != 'e' && c != 'E') c = '.';
  return text;
}

json literal(const std::string& text) { return json::binary(json::binary_t::container_type(text.begin(), text.end())); }

// Builds the DOM from nlohmann's SAX events, number literals as their text.
//
// A literal beyond the double range (1e400, -2e999) is valid JSON, but
// nlohmann's parser reports it as a number overflow (error 406) and stops.
// The builder keeps its text and the parse goes on in a new pass from the
// byte after it, the parser put back into the state it had by a prefix
// that reopens the containers around the literal and puts a stand-in in its
// place; the builder ignores the events of that prefix. The stand-in is
// "0e0": like the literal, no character that could follow the literal
// extends it, and nlohmann's "last read" begins with it as it would with
// the literal (which the message then shows instead).
class DomBuilder : public nlohmann::json_sax<json> {
 public:
  enum class Failure { none, syntax, too_deep, duplicate_key };

  DomBuilder(json& root, const JsonStream* stream, const std::size_t& taken)
      : root_(root), stream_(stream), taken_(taken) {
    if (stream_ == nullptr) return;
    for (const std::string& pointer : stream_->arrays)
      stream_depth_ = std::max<std::size_t>(stream_depth_, std::count(pointer.begin(), pointer.end(), '/'));
  }

  // A pass reading `prefix` (resume_prefix() or nothing), then the text from `start`.
  void begin_pass(std::size_t start, const std::string& prefix) {
    pass_start_ = start;
    prefix_size_ = prefix.size();
    replay_ = 0;
    if (!prefix.empty()) {
      for (const Level& level : levels_) replay_ += level.array ? 1 : 2;  // start_*, and key
      ++replay_;                                                          // the stand-in
    }
    overflow_end_ = npos;
    token_read_ = false;
  }
  std::string resume_prefix() const {
    std::string out;
    for (const Level& level : levels_) out += level.array ? "[" : "{\"\":";
    return out + kStandIn;
  }
  // After a failed pass: where the overflowing literal ended, or npos.
  std::size_t overflow_end() const { return overflow_end_; }

  bool null() override { return replaying() || add(nullptr); }
  bool boolean(bool value) override { return replaying() || add(value); }
  // nlohmann calls this for literals with a minus sign only, so 0 is "-0".
  bool number_integer(number_integer_t value) override {
    return replaying() || add_token(literal(value == 0 ? "-0" : std::to_string(value)));
  }
  bool number_unsigned(number_unsigned_t value) override {
    return replaying() || add_token(literal(std::to_string(value)));
  }
  bool number_float(number_float_t, const string_t& text) override {
    return replaying() || add_token(literal(with_decimal_point(text)));
  }
  bool string(string_t& value) override { return replaying() || add_token(std::move(value)); }
  bool binary(binary_t&) override { throw std::logic_error("exact_json: binary value in JSON text"); }

  bool start_object(std::size_t) override { return replaying() || open(json::object()); }
  bool start_array(std::size_t) override { return replaying() || open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& key) override {
    if (replaying()) return true;
    token_read_ = true;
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
    if (ex.id == 406) {  // number overflow: last_token is the literal
      overflowed_ = last_token;
      add(literal(last_token));
      overflow_end_ = original(position);
      return false;
    }
    failure_ = Failure::syntax;
    failure_offset_ = position == 0 ? 0 : original(position) - 1;  // position counts the offending byte
    failure_text_ = ex.what();
    // nlohmann's token text runs from its last string or number token on.
    const std::string stand_in = std::string("last read: '") + kStandIn;
    if (prefix_size_ > 0 && !token_read_ && last_token.rfind(kStandIn, 0) == 0) {
      if (const std::size_t at = failure_text_.find(stand_in); at != npos)
        failure_text_.replace(at, stand_in.size(), "last read: '" + overflowed_);
    }
    return false;
  }

  Failure failure() const { return failure_; }
  // Byte of the text where a syntax error or too deep a nesting was seen.
  std::size_t failure_offset() const { return failure_offset_; }
  const std::string& failure_text() const { return failure_text_; }
  const std::string& failure_pointer() const { return failure_pointer_; }

 private:
  struct Level {
    json* container;
    bool array;
    const std::string* streamed = nullptr;  // an array of JsonStream::arrays: its pointer
    std::size_t count = 0;                  // arrays: elements so far
    std::string key;                        // objects: the member being read
    json* member = nullptr;                 // objects: where its value goes
  };

  static constexpr const char* kStandIn = "0e0";

  bool add_token(json&& value) {
    token_read_ = true;
    return add(std::move(value));
  }

  bool replaying() {
    if (replay_ == 0) return false;
    --replay_;
    return true;
  }

  // Byte of the text at `position` characters of the current pass.
  std::size_t original(std::size_t position) const { return pass_start_ + position - prefix_size_; }

  // Stores a value at the current place.
  json& place(json&& value) {
    if (levels_.empty()) {
      root_ = std::move(value);
      return root_;
    }
    Level& level = levels_.back();
    if (level.array) {
      ++level.count;
      return level.container->emplace_back(std::move(value));
    }
    return *level.member = std::move(value);
  }

  bool add(json&& value) {
    place(std::move(value));
    completed();
    return true;
  }

  bool open(json&& empty) {
    if (levels_.size() >= kMaxJsonDepth) {
      failure_ = Failure::too_deep;
      failure_offset_ = original(taken_) - 1;  // the bracket was the last byte read
      return false;
    }
    const std::string* streamed = empty.is_array() ? streamed_array() : nullptr;
    json& where = place(std::move(empty));
    levels_.push_back(Level{&where, where.is_array(), streamed, 0, {}, nullptr});
    return true;
  }

  bool close() {
    levels_.pop_back();
    completed();
    return true;
  }

  // A value just completed at the current place: hand it to the stream.
  void completed() {
    if (stream_ == nullptr || levels_.empty()) return;
    Level& level = levels_.back();
    if (level.streamed) {
      json element = std::move(level.container->back());
      level.container->get_ref<json::array_t&>().pop_back();
      stream_->element(*level.streamed, level.count - 1, std::move(element));
    } else if (levels_.size() == 1 && !level.array && stream_->member) {
      stream_->member(level.key, *level.member);
    }
  }

  // Whether the array opened now is one of JsonStream::arrays (its
  // pointer is only worked out where one could be).
  const std::string* streamed_array() const {
    if (stream_ == nullptr || levels_.size() > stream_depth_) return nullptr;
    const std::string here = pointer(levels_.size());
    const auto it = std::find(stream_->arrays.begin(), stream_->arrays.end(), here);
    return it == stream_->arrays.end() ? nullptr : &*it;
  }

  // Pointer of the value currently being filled in levels_[count - 1]
  // (the last element of an array, the current member of an object);
  // count 0 is the root.
  std::string pointer(std::size_t count) const {
    std::string out;
    for (std::size_t l = 0; l < count; ++l) {
      const Level& level = levels_[l];
      if (level.array) {
        append_pointer_token(out, std::to_string(level.count - 1));
      } else {
        append_pointer_token(out, level.key);
      }
    }
    return out;
  }

  json& root_;
  const JsonStream* stream_;
  std::size_t stream_depth_ = 0;  // the most tokens of a pointer in JsonStream::arrays
  const std::size_t& taken_;
  std::vector<Level> levels_;
  std::size_t pass_start_ = 0;
  std::size_t prefix_size_ = 0;
  std::size_t replay_ = 0;
  std::size_t overflow_end_ = npos;
  std::string overflowed_;   // the last literal beyond the double range
  bool token_read_ = false;  // a string or number read in this pass (after any stand-in)

  Failure failure_ = Failure::none;
  std::size_t failure_offset_ = 0;
  std::string failure_text_;
  std::string failure_pointer_;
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

json parse_exact_json(const std::string& text, const std::string& source, const JsonStream* stream) {
  const std::string where = printable(source, 1000);
  const auto invalid = [&](std::size_t offset, const std::string& reason) {
    return InputError(where, "", "invalid JSON at " + location(text, offset) + ": " + reason);
  };

  // nlohmann treats a NUL byte as the end of the input.
  if (const std::size_t nul = text.find('\0'); nul != npos) throw invalid(nul, "NUL byte in the text");

  json root;
  std::size_t taken = 0;
  DomBuilder builder(root, stream, taken);
  std::string prefix;
  std::size_t start = 0;
  for (;;) {
    builder.begin_pass(start, prefix);
    taken = 0;
    if (json::sax_parse(PassInput(prefix, text, start, &taken), PassInput::end(text), &builder,
                        json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/false))
      return root;
    if (builder.overflow_end() == npos) break;
    start = builder.overflow_end();
    prefix = builder.resume_prefix();
  }
  switch (builder.failure()) {
    case DomBuilder::Failure::too_deep:
      throw invalid(builder.failure_offset(),
                    "arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    case DomBuilder::Failure::duplicate_key:
      throw InputError(where, display_pointer(builder.failure_pointer()),
                       "duplicate key " + in_quotes(builder.failure_text()));
    case DomBuilder::Failure::syntax:
      throw invalid(builder.failure_offset(), printable(nlohmann_reason(builder.failure_text()), 400));
    case DomBuilder::Failure::none:
      break;
  }
  throw std::logic_error("exact_json: parse failed without a reason");
}

std::string literal_text(const json& literal) {
  const json::binary_t& bytes = literal.get_binary();
  return std::string(bytes.begin(), bytes.end());
}

std::optional<std::string> text_of(const json& value) {
  if (is_number_literal(value)) return literal_text(value);
  if (value.is_string()) return value.get<std::string>();
  return std::nullopt;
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
