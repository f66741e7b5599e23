// Lines and whitespace-separated words of a text file, with line numbers
// for messages (shared by the text readers: mesh formats, .puz).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace interlock::text_input {

// Blank characters inside a line.
bool is_blank(char c);
std::vector<std::string_view> split_words(std::string_view line);

// The lines of a text, without their "\n" or "\r\n"; a UTF-8 byte order mark
// at the start is skipped. A final line terminator does not start a line.
class TextLines {
 public:
  explicit TextLines(std::string_view text);
  // The next line; false after the last.
  bool next(std::string_view& line);
  // The number (from 1) of the line last returned; at the end, of the last
  // line (at least 1, also for an empty text).
  std::size_t number() const { return number_ == 0 ? 1 : number_; }
  // The offset just after the last line returned and its terminator.
  std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

// The words of a text across lines, each with its line number.
class TextWords {
 public:
  explicit TextWords(TextLines lines) : lines_(lines) {}
  // The next word; false at the end of the text.
  bool next(std::string_view& word);
  // The line of the word last returned (at the end, the last line).
  std::size_t line() const { return lines_.number(); }
  // Drops the remaining words of the current line.
  void skip_rest_of_line() { words_.clear(); }
  // Whether another word follows on the line of the word last returned.
  bool more_on_line() const { return next_word_ < words_.size(); }

 private:
  TextLines lines_;
  std::vector<std::string_view> words_;
  std::size_t next_word_ = 0;
};

}  // namespace interlock::text_input

namespace interlock::mesh_reading {
using text_input::is_blank;
using text_input::split_words;
using text_input::TextLines;
using text_input::TextWords;
}  // namespace interlock::mesh_reading
