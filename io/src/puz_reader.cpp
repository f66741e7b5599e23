#include "interlock/io/puz_reader.h"
#include "text_words.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "exact_json.h"

namespace interlock {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool all_digits(std::string_view s) { return !s.empty() && std::all_of(s.begin(), s.end(), is_digit); }

class PuzParser {
 public:
  PuzParser(const std::string& text, const std::string& source)
      : words_(text_input::TextLines(text)), text_size_(text.size()) {
    where_ = printable(source, 1000);
  }

  [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
    throw InputError::at_line(where_, line, problem);
  }

  VoxelGrid parse() {
    VoxelGrid grid;
    std::string_view token;
    if (!words_.next(token)) fail(words_.line(), "empty file; expected the header line \"X Y Z\"");
    const std::size_t header_line = words_.line();
    std::size_t dims[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      if (k > 0 && (!words_.more_on_line() || !words_.next(token)))
        fail(header_line, "the header must be three positive integers \"X Y Z\" on one line, found " +
                              std::to_string(k) + " number" + (k == 1 ? "" : "s"));
      dims[k] = dimension(token, "XYZ"[k], header_line);
    }
    if (words_.more_on_line())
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

    // Parts by number (canonical digits); each keeps the id as first written,
    // which is its name.
    std::unordered_map<std::string, std::size_t> index;  // canonical id -> first-appearance number (1-based)
    std::vector<WrittenId> by_appearance;
    std::string_view previous;  // the last nonzero token and its number: files repeat ids
    std::size_t previous_number = 0;
    bool any_part = false;
    while (words_.next(token)) {
      const std::size_t line = words_.line();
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
      if (inserted) by_appearance.push_back({id, std::string(token), line});
      const WrittenId& first = by_appearance[it->second - 1];
      if (first.written != token) fail_respelled(token, first, line);
      grid.cells.push_back(it->second);
      previous = token;
      previous_number = it->second;
    }
    if (grid.cells.size() < total)
      fail(words_.line(), "too few numbers: expected " + std::to_string(total) + " (" + std::to_string(dims[0]) +
                              " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) +
                              ") after the header, found " + std::to_string(grid.cells.size()));
    if (!any_part) fail(header_line, "no part: every cell is 0");

    // Number the parts by increasing id (as numbers: "9" before "010").
    std::vector<std::size_t> order(by_appearance.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const std::string& x = by_appearance[a].canonical;
      const std::string& y = by_appearance[b].canonical;
      return x.size() != y.size() ? x.size() < y.size() : x < y;
    });
    std::vector<std::size_t> renumber(order.size() + 1, 0);
    for (std::size_t rank = 0; rank < order.size(); ++rank) {
      renumber[order[rank] + 1] = rank + 1;
      grid.ids.push_back(by_appearance[order[rank]].written);
    }
    for (std::size_t& cell : grid.cells) cell = renumber[cell];
    return grid;
  }

 private:
  // A part's id: its number (canonical digits) and how the file first wrote it.
  struct WrittenId {
    std::string canonical;
    std::string written;
    std::size_t line = 0;
  };

  // Names are ids as written, so "01" after "1" would be one part with two
  // names, or two parts with one number: the file is ambiguous.
  [[noreturn]] void fail_respelled(std::string_view token, const WrittenId& first, std::size_t line) const {
    fail(line, "part id " + in_quotes(token, 40) + " is the number of part " + in_quotes(first.written, 40) +
                   " (line " + std::to_string(first.line) +
                   ") written differently; parts are named by their ids as written, so write each id one way");
  }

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

  text_input::TextWords words_;
  std::size_t text_size_ = 0;
  std::string where_;
};

}  // namespace

VoxelGrid parse_puz(const std::string& text, const std::string& source) { return PuzParser(text, source).parse(); }

VoxelGrid read_puz_file(const std::string& path) { return parse_puz(read_text_file(path), path); }

}  // namespace interlock
