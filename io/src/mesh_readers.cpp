#include "interlock/io/mesh_readers.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>
#include <utility>

#include "exact_json.h"
#include "interlock/kernel/parse_number.h"
#include "mesh_format_readers.h"

namespace interlock {

namespace mesh_reading {

void fail_at_line(const std::string& source, std::size_t line, const std::string& problem) {
  throw InputError::at_line(printable(source, 1000), line, problem);
}

void fail_at_byte(const std::string& source, std::size_t offset, const std::string& problem) {
  throw InputError(printable(source, 1000), "byte " + std::to_string(offset), problem);
}

namespace {

// "nan", "-inf", "Infinity": what some writers print for non-finite values.
bool spells_non_finite(std::string_view word) {
  if (!word.empty() && (word[0] == '+' || word[0] == '-')) word.remove_prefix(1);
  return equals_ignoring_case(word, "nan") || equals_ignoring_case(word, "inf") ||
         equals_ignoring_case(word, "infinity");
}

}  // namespace

Rational number_at_line(std::string_view word, const std::string& source, std::size_t line) {
  try {
    return parse_number(word);
  } catch (const NumberSyntaxError& error) {
    // parse_number says 'malformed number "WORD": WHY' with WORD as is; keep
    // WHY and quote the word shortened and escaped, for one bounded line.
    const std::string what = error.what();
    const std::string prefix = "malformed number \"" + std::string(word) + "\": ";
    std::string why = what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what;
    if (spells_non_finite(word)) why = "not a finite number";
    fail_at_line(source, line, "malformed number " + in_quotes(word, 60) + ": " + printable(why, 100));
  }
}

std::optional<std::uint64_t> parse_digits(std::string_view word) {
  if (word.empty()) return std::nullopt;
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t value = 0;
  for (const char c : word) {
    if (c < '0' || c > '9') return std::nullopt;
    const auto digit = static_cast<std::uint64_t>(c - '0');
    value = value > (kMax - digit) / 10 ? kMax : value * 10 + digit;
  }
  return value;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](unsigned char x, unsigned char y) {
           return std::tolower(x) == std::tolower(y);
         });
}

PartMesh PartCompactor::part(std::string name, std::string source, std::vector<std::vector<std::size_t>> faces) {
  PartMesh mesh;
  mesh.name = std::move(name);
  mesh.source = std::move(source);
  std::vector<std::size_t> used;  // original indices, in first-use order
  for (std::vector<std::size_t>& face : faces) {
    for (std::size_t& index : face) {
      if (new_index_[index] == kUnused) {
        new_index_[index] = used.size();
        used.push_back(index);
      }
      index = new_index_[index];
    }
  }
  mesh.faces = std::move(faces);
  mesh.vertices.reserve(used.size());
  for (const std::size_t index : used) {
    mesh.vertices.push_back(vertices_[index]);
    // Reset only what this part touched: many parts over one long vertex
    // list must not cost parts x vertices.
    new_index_[index] = kUnused;
  }
  return mesh;
}

}  // namespace mesh_reading

std::optional<MeshFormat> mesh_format_of(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension == ".off") return MeshFormat::off;
  if (extension == ".obj") return MeshFormat::obj;
  if (extension == ".stl") return MeshFormat::stl;
  if (extension == ".ply") return MeshFormat::ply;
  return std::nullopt;
}

std::vector<PartMesh> parse_mesh(const std::string& bytes, MeshFormat format, const std::string& source,
                                 const std::string& stem) {
  switch (format) {
    case MeshFormat::off:
      return mesh_reading::parse_off(bytes, source, stem);
    case MeshFormat::obj:
      return mesh_reading::parse_obj(bytes, source, stem);
    case MeshFormat::stl:
      return mesh_reading::parse_stl(bytes, source, stem);
    case MeshFormat::ply:
      return mesh_reading::parse_ply(bytes, source, stem);
  }
  throw InputError(printable(source, 1000), "", "unknown mesh format");
}

std::vector<PartMesh> read_mesh_file(const std::string& path) {
  const std::optional<MeshFormat> format = mesh_format_of(path);
  if (!format)
    throw InputError(printable(path, 1000), "",
                     "not a mesh file: the extension must be .off, .obj, .stl or .ply (any case)");
  return parse_mesh(read_text_file(path), *format, path, std::filesystem::path(path).stem().string());
}

}  // namespace interlock
