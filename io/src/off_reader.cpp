// OFF: [header] counts, vertex lines, face lines (mesh_readers.h).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "exact_json.h"
#include "mesh_format_readers.h"

namespace interlock::mesh_reading {
namespace {

using Words = std::vector<std::string_view>;

// The non-blank lines of an OFF file as words, comments (from '#') removed.
class OffLines {
 public:
  explicit OffLines(std::string_view bytes) : lines_(bytes) {}

  bool next(Words& words) {
    std::string_view line;
    while (lines_.next(line)) {
      words = split_words(line.substr(0, line.find('#')));
      if (!words.empty()) return true;
    }
    return false;
  }
  std::size_t line() const { return lines_.number(); }

 private:
  TextLines lines_;
};

class OffParser {
 public:
  OffParser(const std::string& bytes, const std::string& source, const std::string& stem)
      : bytes_(bytes), lines_(bytes), source_(source), stem_(stem) {}

  std::vector<PartMesh> parse() {
    Words words;
    if (!lines_.next(words)) fail("empty file; expected an OFF header or the counts \"V F E\"");
    if (is_header(words[0])) {
      check_variant(words[0]);
      words.erase(words.begin());
      if (!words.empty() && words[0] == "BINARY") fail("binary OFF is not supported (only text OFF is read)");
      if (words.empty() && !lines_.next(words)) fail("the file ends after the header; expected the counts \"V F E\"");
    }
    read_counts(words);
    read_vertices();
    read_faces();
    if (lines_.next(words))
      fail("unexpected data after the last of the " + std::to_string(face_count_) +
           " faces the counts declare: " + in_quotes(words[0], 40));
    return {PartCompactor(vertices_).part(stem_, source_, std::move(faces_))};
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { fail_at_line(source_, lines_.line(), problem); }

  static bool is_header(std::string_view word) { return word.size() >= 3 && word.substr(word.size() - 3) == "OFF"; }

  // [ST][C][N]OFF; the 4-D and n-D variants are recognised to say so.
  void check_variant(std::string_view word) const {
    std::string_view prefix = word.substr(0, word.size() - 3);
    for (const std::string_view flag : {"ST", "C", "N"})
      if (prefix.substr(0, flag.size()) == flag) prefix.remove_prefix(flag.size());
    if (prefix.empty()) return;
    if (prefix == "4" || prefix == "n" || prefix == "4n")
      fail("unsupported OFF variant " + in_quotes(word, 20) + ": only 3-D OFF is read");
    fail("unknown OFF header " + in_quotes(word, 20) + " (expected OFF, optionally prefixed by ST, C, N)");
  }

  void read_counts(const Words& words) {
    if (words.size() < 2 || words.size() > 3)
      fail("expected the counts \"V F E\" (vertices, faces, edges), found " + std::to_string(words.size()) + " word" +
           (words.size() == 1 ? "" : "s"));
    std::uint64_t counts[2] = {0, 0};
    for (std::size_t k = 0; k < words.size(); ++k) {
      const std::optional<std::uint64_t> count = parse_digits(words[k]);
      if (!count) fail("expected the counts \"V F E\" (nonnegative integers), found " + in_quotes(words[k], 40));
      // Each vertex and face takes at least a byte: larger counts are wrong, and must not size allocations.
      if (k < 2 && *count > bytes_.size())
        fail(std::string(k == 0 ? "vertex" : "face") + " count " + in_quotes(words[k], 40) +
             " is more than a file of " + std::to_string(bytes_.size()) + " bytes can hold");
      if (k < 2) counts[k] = *count;
    }
    if (counts[1] == 0) fail("no faces (the counts declare 0 faces)");
    vertex_count_ = counts[0];
    face_count_ = counts[1];
  }

  void read_vertices() {
    // A vertex line has at least 6 bytes ("0 0 0\n"), a face line 8 ("3 0 1 2\n").
    vertices_.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(vertex_count_, bytes_.size() / 6)));
    Words words;
    for (std::uint64_t i = 0; i < vertex_count_; ++i) {
      if (!lines_.next(words))
        fail("the file ends after " + std::to_string(i) + " of the " + std::to_string(vertex_count_) + " vertices");
      if (words.size() < 3)
        fail("vertex with " + std::to_string(words.size()) + " coordinate" + (words.size() == 1 ? "" : "s") +
             " (expected x y z)");
      Vec3 point;
      for (std::size_t k = 0; k < 3; ++k) point[k] = number_at_line(words[k], source_, lines_.line());
      vertices_.push_back(std::move(point));
    }
  }

  void read_faces() {
    faces_.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(face_count_, bytes_.size() / 8)));
    Words words;
    for (std::uint64_t i = 0; i < face_count_; ++i) {
      if (!lines_.next(words))
        fail("the file ends after " + std::to_string(i) + " of the " + std::to_string(face_count_) + " faces");
      const std::optional<std::uint64_t> size = parse_digits(words[0]);
      if (!size) fail("expected a face \"n i_1 ... i_n\", found " + in_quotes(words[0], 40) + " where n should be");
      if (*size < 3) fail("face with " + std::to_string(*size) + " vertices (at least 3 needed)");
      if (*size > words.size() - 1)
        fail("face of " + std::to_string(*size) + " vertices lists only " + std::to_string(words.size() - 1) +
             " indices");
      std::vector<std::size_t> face;
      face.reserve(static_cast<std::size_t>(*size));
      for (std::size_t k = 1; k <= *size; ++k) {
        const std::optional<std::uint64_t> index = parse_digits(words[k]);
        if (!index) fail("malformed vertex index " + in_quotes(words[k], 40) + " (a nonnegative integer)");
        if (*index >= vertex_count_)
          fail("vertex index " + printable(words[k], 40) + " out of range (" + std::to_string(vertex_count_) +
               " vertices, indices from 0)");
        face.push_back(static_cast<std::size_t>(*index));
      }
      faces_.push_back(std::move(face));
    }
  }

  const std::string& bytes_;
  OffLines lines_;
  const std::string& source_;
  const std::string& stem_;
  std::uint64_t vertex_count_ = 0;
  std::uint64_t face_count_ = 0;
  std::vector<Vec3> vertices_;
  std::vector<std::vector<std::size_t>> faces_;
};

}  // namespace

std::vector<PartMesh> parse_off(const std::string& bytes, const std::string& source, const std::string& stem) {
  return OffParser(bytes, source, stem).parse();
}

}  // namespace interlock::mesh_reading
