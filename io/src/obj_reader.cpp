// Wavefront OBJ: v, f, o and g statements (mesh_readers.h).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "exact_json.h"
#include "mesh_format_readers.h"

namespace interlock::mesh_reading {
namespace {

constexpr std::size_t kUnnamed = static_cast<std::size_t>(-1);

// Whole statements: physical lines joined where one ends in a backslash,
// comments (from '#') removed.
class ObjStatements {
 public:
  explicit ObjStatements(std::string_view bytes) : lines_(bytes) {}

  // The words of the next statement (possibly none); false at the end.
  bool next(std::vector<std::string_view>& words) {
    std::string_view line;
    if (!lines_.next(line)) return false;
    first_line_ = lines_.number();
    std::string_view statement = line;
    if (ends_in_backslash(line)) {
      // Each final backslash becomes a blank joining the next line.
      joined_.clear();
      while (ends_in_backslash(line)) {
        joined_.append(line.substr(0, line.size() - 1)) += ' ';
        if (!lines_.next(line)) line = {};
      }
      joined_.append(line);
      statement = joined_;
    }
    words = split_words(statement.substr(0, statement.find('#')));
    return true;
  }
  // Where the last statement began.
  std::size_t line() const { return first_line_; }
  std::size_t last_line() const { return lines_.number(); }

 private:
  static bool ends_in_backslash(std::string_view line) { return !line.empty() && line.back() == '\\'; }

  TextLines lines_;
  std::string joined_;
  std::size_t first_line_ = 1;
};

struct ObjFace {
  std::vector<std::size_t> vertices;  // into all vertices of the file
  std::size_t object = kUnnamed;      // name ids
  std::size_t group = kUnnamed;
  std::size_t object_line = 0;  // of the o statement naming it; 0: none
};

bool is_signed_integer(std::string_view word) {
  if (!word.empty() && word[0] == '-') word.remove_prefix(1);
  return parse_digits(word).has_value();
}

class ObjParser {
 public:
  ObjParser(const std::string& bytes, const std::string& source, const std::string& stem)
      : statements_(bytes), source_(source), stem_(stem) {}

  std::vector<PartMesh> parse() {
    std::vector<std::string_view> words;
    while (statements_.next(words)) {
      if (words.empty()) continue;
      const std::string_view keyword = words[0];
      if (keyword == "v") {
        read_vertex(words);
      } else if (keyword == "f") {
        read_face(words);
      } else if (keyword == "o") {
        saw_object_ = true;
        object_ = name_id(words);
        object_line_ = statements_.line();
      } else if (keyword == "g") {
        group_ = name_id(words);
      }
    }
    if (faces_.empty()) fail_at_line(source_, statements_.last_line(), "no faces (no \"f\" statement)");
    if (forward_reference_ > vertices_.size())
      fail_at_line(source_, forward_reference_line_,
                   "face vertex index " + std::to_string(forward_reference_) + " out of range (the file has " +
                       std::to_string(vertices_.size()) + " vertices)");
    return parts();
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const { fail_at_line(source_, statements_.line(), problem); }

  void read_vertex(const std::vector<std::string_view>& words) {
    const std::size_t count = words.size() - 1;
    if (count != 3 && count != 4 && count != 6)
      fail("vertex with " + std::to_string(count) + " number" + (count == 1 ? "" : "s") +
           " (expected x y z, x y z w or x y z r g b)");
    Vec3 point;
    for (std::size_t k = 1; k <= count; ++k) {
      Rational value = number_at_line(words[k], source_, statements_.line());
      if (count == 4 && k == 4 && value != Rational(1))
        fail("homogeneous vertex with w = " + printable(words[k], 40) + ": only w = 1 is supported");
      if (k <= 3) point[k - 1] = std::move(value);
    }
    vertices_.push_back(std::move(point));
  }

  void read_face(const std::vector<std::string_view>& words) {
    if (words.size() < 4)
      fail("face with " + std::to_string(words.size() - 1) + " vert" + (words.size() == 2 ? "ex" : "ices") +
           " (at least 3 needed)");
    ObjFace face;
    face.object = object_;
    face.group = group_;
    face.object_line = object_line_;
    face.vertices.reserve(words.size() - 1);
    for (std::size_t k = 1; k < words.size(); ++k) face.vertices.push_back(vertex_of(words[k]));
    faces_.push_back(std::move(face));
  }

  // The vertex of a face word i, i/t, i//n or i/t/n.
  std::size_t vertex_of(std::string_view word) {
    const std::size_t slash = word.find('/');
    const std::string_view index_text = word.substr(0, slash);
    if (slash != std::string_view::npos) {
      const std::string_view rest = word.substr(slash + 1);
      const std::size_t second = rest.find('/');
      const bool well_formed = second == std::string_view::npos
                                   ? is_signed_integer(rest)
                                   : (second == 0 || is_signed_integer(rest.substr(0, second))) &&
                                         is_signed_integer(rest.substr(second + 1));
      if (!well_formed) fail(malformed(word));
    }
    const bool relative = !index_text.empty() && index_text[0] == '-';
    const std::optional<std::uint64_t> value = parse_digits(index_text.substr(relative ? 1 : 0));
    if (!value) fail(malformed(word));
    if (*value == 0) fail("face vertex index 0 (indices count from 1, or backwards from -1)");
    if (relative) {
      if (*value > vertices_.size())
        fail("relative face vertex index " + printable(index_text, 40) + " reaches before the first vertex (" +
             std::to_string(vertices_.size()) + " defined so far)");
      return vertices_.size() - static_cast<std::size_t>(*value);
    }
    // Vertices may be defined after the face using them: checked at the end.
    if (*value > vertices_.size() && *value > forward_reference_) {
      forward_reference_ = *value;
      forward_reference_line_ = statements_.line();
    }
    return static_cast<std::size_t>(*value - 1);
  }

  static std::string malformed(std::string_view word) {
    return "malformed face vertex " + in_quotes(word, 40) + " (expected i, i/t, i//n or i/t/n; integers, i not 0)";
  }

  // The id of the name of an o or g statement; kUnnamed for none.
  std::size_t name_id(const std::vector<std::string_view>& words) {
    if (words.size() == 1) return kUnnamed;
    std::string name(words[1]);
    for (std::size_t k = 2; k < words.size(); ++k) (name += ' ') += words[k];
    const auto [it, inserted] = name_ids_.try_emplace(name, names_.size());
    if (inserted) names_.push_back(std::move(name));
    return it->second;
  }

  // Two objects of one name would be merged into one part: an error naming
  // both o statements (line 0: the faces before the first, named `stem`).
  [[noreturn]] void fail_repeated_object(const std::string& name, std::size_t first, std::size_t again) const {
    const auto place = [](std::size_t line) {
      return line == 0 ? std::string("the faces before the first object") : "line " + std::to_string(line);
    };
    fail_at_line(source_, std::max(first, again),
                 "object name " + in_quotes(name, 60) + " used twice (" + place(std::min(first, again)) + " and " +
                     place(std::max(first, again)) + "); give each object its own name");
  }

  // One part per distinct name, in the order of their first faces.
  std::vector<PartMesh> parts() {
    struct Collected {
      std::string name;
      std::string source;
      std::size_t line;  // of the o statement that named it (0: none, or groups)
      std::vector<std::vector<std::size_t>> faces;
    };
    std::vector<Collected> collected;
    std::unordered_map<std::string, std::size_t> by_name;
    for (ObjFace& face : faces_) {
      const std::size_t id = saw_object_ ? face.object : face.group;
      const std::size_t line = saw_object_ ? face.object_line : 0;  // groups may be reopened
      const std::string& name = id == kUnnamed ? stem_ : names_[id];
      const auto [it, inserted] = by_name.try_emplace(name, collected.size());
      if (inserted)
        collected.push_back(
            {name, id == kUnnamed ? source_ : source_ + " (object " + printable(name, 200) + ")", line, {}});
      else if (collected[it->second].line != line)
        fail_repeated_object(name, collected[it->second].line, line);
      collected[it->second].faces.push_back(std::move(face.vertices));
    }
    PartCompactor compactor(vertices_);
    std::vector<PartMesh> parts;
    parts.reserve(collected.size());
    for (Collected& part : collected)
      parts.push_back(compactor.part(std::move(part.name), std::move(part.source), std::move(part.faces)));
    return parts;
  }

  ObjStatements statements_;
  const std::string& source_;
  const std::string& stem_;
  std::vector<Vec3> vertices_;
  std::vector<ObjFace> faces_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::size_t> name_ids_;
  bool saw_object_ = false;
  std::size_t object_ = kUnnamed;
  std::size_t group_ = kUnnamed;
  std::size_t object_line_ = 0;
  std::uint64_t forward_reference_ = 0;  // the largest index beyond the vertices defined before its face
  std::size_t forward_reference_line_ = 0;
};

}  // namespace

std::vector<PartMesh> parse_obj(const std::string& bytes, const std::string& source, const std::string& stem) {
  return ObjParser(bytes, source, stem).parse();
}

}  // namespace interlock::mesh_reading
