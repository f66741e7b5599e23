#include "interlock/apps/puz_reader.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "exact_json.h"

namespace interlock {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool all_digits(std::string_view s) { return !s.empty() && std::all_of(s.begin(), s.end(), is_digit); }

// Whitespace-separated tokens with their line numbers.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
  }

  // The next token, or false at the end; `line` is its line (1-based).
  bool next(std::string_view& token, std::size_t& line) {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    token = text_.substr(start, pos_ - start);
    line = line_;
    return true;
  }

  // The line of the end of the text: the last line that has any byte.
  std::size_t last_line() const {
    const std::size_t newlines = static_cast<std::size_t>(std::count(text_.begin(), text_.end(), '\n'));
    return (!text_.empty() && text_.back() == '\n') ? std::max<std::size_t>(newlines, 1) : newlines + 1;
  }

  // Whether another token follows on the current line.
  bool more_on_line() const {
    for (std::size_t i = pos_; i < text_.size() && text_[i] != '\n'; ++i)
      if (!is_space(text_[i])) return true;
    return false;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

class PuzParser {
 public:
  PuzParser(const std::string& text, const std::string& source) : tokens_(text), text_size_(text.size()) {
    where_ = printable(source, 1000);
  }

  [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
    throw InputError(where_ + ":" + std::to_string(line) + ": " + problem);
  }

  VoxelGrid parse() {
    VoxelGrid grid;
    std::string_view token;
    std::size_t line = 1;
    if (!tokens_.next(token, line)) fail(tokens_.last_line(), "empty file; expected the header line \"X Y Z\"");
    const std::size_t header_line = line;
    std::size_t dims[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      if (k > 0) {
        std::size_t next_line = line;
        if (!tokens_.next(token, next_line) || next_line != header_line)
          fail(header_line, "the header must be three positive integers \"X Y Z\" on one line, found " +
                                std::to_string(k) + " number" + (k == 1 ? "" : "s"));
        line = next_line;
      }
      dims[k] = dimension(token, "XYZ"[k], header_line);
    }
    if (tokens_.more_on_line())
      fail(header_line, "the header must be exactly three positive integers \"X Y Z\" on one line (more found)");
    if (dims[0] * dims[1] > kMaxPuzCells || dims[0] * dims[1] * dims[2] > kMaxPuzCells)
      fail(header_line, "dimensions " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                            std::to_string(dims[2]) + " too large (more than " + std::to_string(kMaxPuzCells) +
                            " cells)");
    grid.nx = dims[0];
    grid.ny = dims[1];
    grid.nz = dims[2];
    const std::size_t total = dims[0] * dims[1] * dims[2];
    // A header cannot make us allocate more than the text could hold.
    grid.cells.reserve(std::min(total, text_size_ / 2 + 1));

    std::unordered_map<std::string, std::size_t> index;  // canonical id -> first-appearance number (1-based)
    std::vector<std::string> by_appearance;
    std::string_view previous;  // the last nonzero token and its number: files repeat ids
    std::size_t previous_number = 0;
    bool any_part = false;
    while (tokens_.next(token, line)) {
      if (grid.cells.size() == total)
        fail(line, "too many numbers: expected " + std::to_string(total) + " (" + std::to_string(dims[0]) + " x " +
                       std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + ") after the header, found " +
                       in_quotes(token, 40) + " after them");
      if (token == "0") {
        grid.cells.push_back(0);
        continue;
      }
      if (previous_number != 0 && token == previous) {
        grid.cells.push_back(previous_number);
        continue;
      }
      const std::string id = part_id(token, line);
      if (id == "0") {
        grid.cells.push_back(0);
        continue;
      }
      any_part = true;
      auto [it, inserted] = index.try_emplace(id, by_appearance.size() + 1);
      if (inserted) by_appearance.push_back(id);
      grid.cells.push_back(it->second);
      previous = token;
      previous_number = it->second;
    }
    if (grid.cells.size() < total)
      fail(tokens_.last_line(), "too few numbers: expected " + std::to_string(total) + " (" + std::to_string(dims[0]) +
                                    " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
                                    ") after the header, found " + std::to_string(grid.cells.size()));
    if (!any_part) fail(header_line, "no part: every cell is 0");

    // Number the parts by increasing id.
    std::vector<std::size_t> order(by_appearance.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const std::string& x = by_appearance[a];
      const std::string& y = by_appearance[b];
      return x.size() != y.size() ? x.size() < y.size() : x < y;
    });
    std::vector<std::size_t> renumber(order.size() + 1, 0);
    for (std::size_t rank = 0; rank < order.size(); ++rank) {
      renumber[order[rank] + 1] = rank + 1;
      grid.ids.push_back(by_appearance[order[rank]]);
    }
    for (std::size_t& cell : grid.cells) cell = renumber[cell];
    return grid;
  }

 private:
  // Digits without leading zeros ("0" for zero).
  static std::string canonical(std::string_view digits) {
    const std::size_t first = digits.find_first_not_of('0');
    return first == std::string_view::npos ? "0" : std::string(digits.substr(first));
  }

  std::size_t dimension(std::string_view token, char name, std::size_t line) const {
    if (!all_digits(token))
      fail(line, std::string("the header must be three positive integers \"X Y Z\"; ") + name + " is " +
                     in_quotes(token, 40));
    const std::string digits = canonical(token);
    if (digits == "0") fail(line, std::string("dimension ") + name + " must be positive, got 0");
    if (digits.size() > 9 || std::stoul(digits) > kMaxPuzCells)
      fail(line, std::string("dimension ") + name + " = " + printable(digits, 40) + " too large (more than " +
                     std::to_string(kMaxPuzCells) + " cells)");
    return static_cast<std::size_t>(std::stoul(digits));
  }

  std::string part_id(std::string_view token, std::size_t line) const {
    if (all_digits(token)) return canonical(token);
    if (token.size() > 1 && token[0] == '-' && all_digits(token.substr(1))) {
      if (canonical(token.substr(1)) == "0") return "0";
      fail(line, "negative part id " + printable(token, 40) + " (ids are nonnegative integers, 0 = empty)");
    }
    fail(line, "expected a part id (a nonnegative integer, 0 = empty), got " + in_quotes(token, 40));
  }

  Tokens tokens_;
  std::size_t text_size_ = 0;
  std::string where_;
};

}  // namespace

VoxelGrid parse_puz(const std::string& text, const std::string& source) { return PuzParser(text, source).parse(); }

VoxelGrid read_puz_file(const std::string& path) { return parse_puz(read_text_file(path), path); }

}  // namespace interlock
