// STL, ASCII and binary, with exactly equal vertices merged (mesh_readers.h).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "exact_json.h"
#include "mesh_format_readers.h"

namespace interlock::mesh_reading {
namespace {

constexpr std::size_t kBinaryHeaderBytes = 80;
constexpr std::size_t kBinaryPrefixBytes = kBinaryHeaderBytes + 4;  // header and triangle count
constexpr std::size_t kBinaryTriangleBytes = 50;

std::uint32_t little_endian_u32(const std::string& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  for (std::size_t k = 0; k < 4; ++k)
    value |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[offset + k])) << (8 * k);
  return value;
}

struct Vec3Hash {
  std::size_t operator()(const Vec3& v) const {
    std::size_t h = 0;
    for (const Rational& x : v) h = h * 1000003u ^ x.hash();
    return h;
  }
};

// The triangles of an ASCII STL file, tokens checked one by one.
class AsciiStlParser {
 public:
  AsciiStlParser(const std::string& bytes, const std::string& source) : words_(TextLines(bytes)), source_(source) {}

  // One part per solid; a lone solid is named `stem`, several by their
  // solid names (`stem`_K, K from 1, for a solid without a name).
  std::vector<PartMesh> parse(const std::string& stem) {
    std::vector<Solid> solids;
    std::string_view word;
    expect("solid");
    for (;;) {
      solids.push_back({words_.line(), read_solid_name(), {}});
      index_.clear();
      for (;;) {
        if (!words_.next(word)) fail("the file ends inside a solid; expected \"facet\" or \"endsolid\"");
        if (equals_ignoring_case(word, "endsolid")) break;
        if (!equals_ignoring_case(word, "facet"))
          fail("expected \"facet\" or \"endsolid\", found " + in_quotes(word, 40));
        read_facet(solids.back().mesh);
      }
      words_.skip_rest_of_line();
      if (solids.back().mesh.faces.empty()) fail("no faces (no facet in the solid)");
      if (!words_.next(word)) break;
      if (!equals_ignoring_case(word, "solid"))
        fail("expected \"solid\" or the end of the file after \"endsolid\", found " + in_quotes(word, 40));
    }
    return name_solids(std::move(solids), stem);
  }

 private:
  struct Solid {
    std::size_t line;  // of its "solid" statement
    std::string name;  // as written, blanks collapsed; may be empty
    PartMesh mesh;
  };

  // The rest of the "solid" line, its words joined by one space.
  std::string read_solid_name() {
    std::string name;
    std::string_view word;
    while (words_.more_on_line() && words_.next(word)) (name += name.empty() ? "" : " ") += word;
    return name;
  }

  std::vector<PartMesh> name_solids(std::vector<Solid> solids, const std::string& stem) const {
    std::unordered_map<std::string, std::size_t> line_of;
    std::vector<PartMesh> parts;
    for (std::size_t k = 0; k < solids.size(); ++k) {
      Solid& solid = solids[k];
      const bool alone = solids.size() == 1;
      std::string name = alone ? stem : solid.name.empty() ? stem + "_" + std::to_string(k + 1) : solid.name;
      const auto [it, inserted] = line_of.emplace(name, solid.line);
      if (!inserted)
        fail_at_line(source_, solid.line,
                     "solid name " + in_quotes(name, 60) + " used twice (lines " + std::to_string(it->second) +
                         " and " + std::to_string(solid.line) + "); give each solid its own name");
      solid.mesh.source = alone ? source_ : source_ + " (solid " + printable(name, 200) + ")";
      solid.mesh.name = std::move(name);
      parts.push_back(std::move(solid.mesh));
    }
    return parts;
  }

  [[noreturn]] void fail(const std::string& problem) const { fail_at_line(source_, words_.line(), problem); }

  std::string_view next_word(const char* expected) {
    std::string_view word;
    if (!words_.next(word)) fail(std::string("the file ends where ") + expected + " should be");
    return word;
  }

  void expect(const char* keyword) {
    const std::string_view word = next_word((std::string("\"") + keyword + "\"").c_str());
    if (!equals_ignoring_case(word, keyword))
      fail(std::string("expected \"") + keyword + "\", found " + in_quotes(word, 40));
  }

  void read_facet(PartMesh& mesh) {
    expect("normal");
    for (int k = 0; k < 3; ++k) next_word("a normal component");  // not read: see mesh_readers.h
    expect("outer");
    expect("loop");
    std::vector<std::size_t> face;
    for (int corner = 0; corner < 3; ++corner) {
      expect("vertex");
      Vec3 point;
      for (Rational& x : point) x = number_at_line(next_word("a vertex coordinate"), source_, words_.line());
      const auto [it, inserted] = index_.try_emplace(point, mesh.vertices.size());
      if (inserted) mesh.vertices.push_back(std::move(point));
      face.push_back(it->second);
    }
    expect("endloop");
    expect("endfacet");
    mesh.faces.push_back(std::move(face));
  }

  TextWords words_;
  const std::string& source_;
  std::unordered_map<Vec3, std::size_t, Vec3Hash> index_;  // the current solid's vertices
};

struct FloatTripleHash {
  std::size_t operator()(const std::array<std::uint32_t, 3>& bits) const {
    return (static_cast<std::size_t>(bits[0]) * 1000003u ^ bits[1]) * 1000003u ^ bits[2];
  }
};

PartMesh parse_binary_stl(const std::string& bytes, std::uint32_t count, const std::string& source,
                          const std::string& stem) {
  if (count == 0) fail_at_byte(source, kBinaryHeaderBytes, "no faces (the binary STL's triangle count is 0)");
  PartMesh mesh;
  mesh.name = stem;
  mesh.source = source;
  mesh.faces.reserve(count);
  // Vertices merge by their float bits, -0 made +0: equal bits, equal values.
  std::unordered_map<std::array<std::uint32_t, 3>, std::size_t, FloatTripleHash> index;
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::size_t triangle_start = kBinaryPrefixBytes + std::size_t{t} * kBinaryTriangleBytes;
    std::vector<std::size_t> face;
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const std::size_t vertex_start = triangle_start + 12 * (corner + 1);  // after the normal
      std::array<std::uint32_t, 3> bits{};
      for (std::size_t k = 0; k < 3; ++k) {
        bits[k] = little_endian_u32(bytes, vertex_start + 4 * k);
        float value = 0;
        std::memcpy(&value, &bits[k], sizeof value);
        if (!std::isfinite(value))
          fail_at_byte(source, vertex_start + 4 * k,
                       "triangle " + std::to_string(t) + ": vertex " + std::to_string(corner) + " has coordinate " +
                           "xyz"[k] + " = " + (std::isnan(value) ? "nan" : "infinity"));
        if (value == 0) bits[k] = 0;
      }
      const auto [it, inserted] = index.try_emplace(bits, mesh.vertices.size());
      if (inserted) {
        Vec3 point;
        for (std::size_t k = 0; k < 3; ++k) {
          float value = 0;
          std::memcpy(&value, &bits[k], sizeof value);
          point[k] = Rational::from_double(value);
        }
        mesh.vertices.push_back(std::move(point));
      }
      face.push_back(it->second);
    }
    mesh.faces.push_back(std::move(face));
  }
  return mesh;
}

bool begins_with_solid(const std::string& bytes) {
  std::string_view text(bytes);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  while (!text.empty() && (is_blank(text[0]) || text[0] == '\n')) text.remove_prefix(1);
  return equals_ignoring_case(text.substr(0, 5), "solid");
}

}  // namespace

std::vector<PartMesh> parse_stl(const std::string& bytes, const std::string& source, const std::string& stem) {
  if (bytes.size() >= kBinaryPrefixBytes) {
    const std::uint32_t count = little_endian_u32(bytes, kBinaryHeaderBytes);
    // The size test decides: binary files often begin with "solid" too.
    if ((bytes.size() - kBinaryPrefixBytes) % kBinaryTriangleBytes == 0 &&
        (bytes.size() - kBinaryPrefixBytes) / kBinaryTriangleBytes == count)
      return {parse_binary_stl(bytes, count, source, stem)};
    if (!begins_with_solid(bytes))
      fail_at_byte(source, kBinaryHeaderBytes,
                   "neither ASCII STL (which begins with \"solid\") nor binary STL: the triangle count " +
                       std::to_string(count) + " needs " +
                       std::to_string(kBinaryPrefixBytes + std::uint64_t{count} * kBinaryTriangleBytes) +
                       " bytes, the file has " + std::to_string(bytes.size()));
  } else if (!begins_with_solid(bytes)) {
    fail_at_line(source, 1,
                 "not STL: ASCII STL begins with \"solid\", binary STL has at least " +
                     std::to_string(kBinaryPrefixBytes) + " bytes (this file " + std::to_string(bytes.size()) + ")");
  }
  return AsciiStlParser(bytes, source).parse(stem);
}

}  // namespace interlock::mesh_reading
