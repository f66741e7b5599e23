// Internals of the mesh readers (interlock/io/mesh_readers.h): one parse
// function per format, and the pieces they share (mesh_readers.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interlock/kernel/rational.h"
#include "interlock/kernel/vec3.h"
#include "interlock/model/mesh.h"
#include "text_words.h"

namespace interlock::mesh_reading {

// The per-format halves of parse_mesh, same contract.
std::vector<PartMesh> parse_off(const std::string& bytes, const std::string& source, const std::string& stem);
std::vector<PartMesh> parse_obj(const std::string& bytes, const std::string& source, const std::string& stem);
std::vector<PartMesh> parse_stl(const std::string& bytes, const std::string& source, const std::string& stem);
std::vector<PartMesh> parse_ply(const std::string& bytes, const std::string& source, const std::string& stem);

// InputError "SOURCE:LINE: PROBLEM" and "SOURCE: byte OFFSET: PROBLEM".
[[noreturn]] void fail_at_line(const std::string& source, std::size_t line, const std::string& problem);
[[noreturn]] void fail_at_byte(const std::string& source, std::size_t offset, const std::string& problem);

// The exact value of a number word at `line`, or the InputError
// 'malformed number "WORD": WHY'.
Rational number_at_line(std::string_view word, const std::string& source, std::size_t line);

// A word of decimal digits as an integer; values beyond 2^64 - 1 saturate
// there (they are out of every range anyway). nullopt if not all digits.
std::optional<std::uint64_t> parse_digits(std::string_view word);

// ASCII case-insensitive equality (STL keywords).
bool equals_ignoring_case(std::string_view a, std::string_view b);

// Builds parts from faces over one shared vertex list: each part keeps only
// the vertices its faces use, renumbered in first-use order.
class PartCompactor {
 public:
  explicit PartCompactor(const std::vector<Vec3>& vertices)
      : vertices_(vertices), new_index_(vertices.size(), kUnused) {}
  // `faces` index `vertices`; they are renumbered in place.
  PartMesh part(std::string name, std::string source, std::vector<std::vector<std::size_t>> faces);

 private:
  static constexpr std::size_t kUnused = static_cast<std::size_t>(-1);
  const std::vector<Vec3>& vertices_;
  std::vector<std::size_t> new_index_;  // kUnused except during part()
};

}  // namespace interlock::mesh_reading
