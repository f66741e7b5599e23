// PLY: ASCII and binary (both byte orders), vertex and face elements
// (mesh_readers.h).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "exact_json.h"
#include "mesh_format_readers.h"

namespace interlock::mesh_reading {
namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<PlyType> ply_type(std::string_view name) {
  struct Spelling {
    const char* name;
    PlyType type;
  };
  static constexpr Spelling kSpellings[] = {
      {"char", PlyType::int8},      {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},    {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16},  {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},    {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32},  {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const Spelling& spelling : kSpellings)
    if (name == spelling.name) return spelling.type;
  return std::nullopt;
}

std::size_t size_of(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 8;
}

bool is_integer(PlyType type) { return type != PlyType::float32 && type != PlyType::float64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::int8;        // for a list, the item type
  std::optional<PlyType> length_type;  // set for list properties
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;  // of its header line
  std::vector<PlyProperty> properties;
};

enum class PlyEncoding { ascii, binary_little_endian, binary_big_endian };

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t end_line = 0;  // of end_header
};

// The header lines, from "ply" to "end_header"; `lines` is left just after it.
PlyHeader read_header(TextLines& lines, const std::string& source) {
  const auto fail = [&](const std::string& problem) { fail_at_line(source, lines.number(), problem); };
  std::string_view line;
  if (!lines.next(line) || split_words(line) != std::vector<std::string_view>{"ply"})
    fail("missing header: a PLY file begins with the line \"ply\"");
  PlyHeader header;
  bool has_format = false;
  for (;;) {
    if (!lines.next(line)) fail("the file ends inside the header (no \"end_header\")");
    const std::vector<std::string_view> words = split_words(line);
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
    const std::string_view keyword = words[0];
    if (keyword == "end_header") {
      if (!has_format) fail("missing \"format\" line in the header");
      header.end_line = lines.number();
      return header;
    }
    if (keyword == "format") {
      if (has_format) fail("second \"format\" line");
      if (words.size() != 3) fail("expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      if (words[1] == "ascii") {
        header.encoding = PlyEncoding::ascii;
      } else if (words[1] == "binary_little_endian") {
        header.encoding = PlyEncoding::binary_little_endian;
      } else if (words[1] == "binary_big_endian") {
        header.encoding = PlyEncoding::binary_big_endian;
      } else {
        fail("unsupported PLY format " + in_quotes(words[1], 40) + " (ascii, binary_little_endian, binary_big_endian)");
      }
      if (words[2] != "1.0") fail("unsupported PLY format version " + in_quotes(words[2], 40) + " (only 1.0)");
      has_format = true;
    } else if (keyword == "element") {
      if (words.size() != 3) fail("expected \"element NAME COUNT\"");
      const std::optional<std::uint64_t> count = parse_digits(words[2]);
      if (!count) fail("element count " + in_quotes(words[2], 40) + " is not a nonnegative integer");
      for (const PlyElement& other : header.elements)
        if (other.name == words[1])
          fail("second element " + in_quotes(words[1], 40) + " (also line " + std::to_string(other.line) + ")");
      header.elements.push_back({std::string(words[1]), *count, lines.number(), {}});
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("property before any element");
      const bool list = words.size() > 1 && words[1] == "list";
      if (words.size() != (list ? 5u : 3u))
        fail(list ? "expected \"property list LENGTH_TYPE ITEM_TYPE NAME\"" : "expected \"property TYPE NAME\"");
      PlyProperty property;
      property.name = std::string(words.back());
      for (std::size_t k = list ? 2 : 1; k + 1 < words.size(); ++k)
        if (!ply_type(words[k])) fail("unknown property type " + in_quotes(words[k], 40));
      property.type = *ply_type(words[words.size() - 2]);
      if (list) {
        property.length_type = ply_type(words[2]);
        if (!is_integer(*property.length_type))
          fail("list length type " + in_quotes(words[2], 40) + " is not an integer type");
      }
      PlyElement& element = header.elements.back();
      for (const PlyProperty& other : element.properties)
        if (other.name == property.name)
          fail("second property " + in_quotes(property.name, 40) + " in element " + in_quotes(element.name, 40));
      element.properties.push_back(std::move(property));
    } else {
      fail("unknown header line " + in_quotes(line, 60));
    }
  }
}

// What the reader takes from the elements: the position of x, y, z in the
// vertex element, the vertex index list in the face element.
struct PlyLayout {
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  std::size_t coordinate[3] = {0, 0, 0};
  std::size_t index_list = 0;
};

PlyLayout layout_of(const PlyHeader& header, const std::string& source) {
  PlyLayout layout;
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex") layout.vertex = &element;
    if (element.name == "face") layout.face = &element;
  }
  if (!layout.face) fail_at_line(source, header.end_line, "no faces (the header declares no element \"face\")");
  if (layout.face->count == 0) fail_at_line(source, layout.face->line, "no faces (element \"face\" has count 0)");
  if (!layout.vertex) fail_at_line(source, header.end_line, "the header declares no element \"vertex\"");
  const auto find = [](const PlyElement& element, std::string_view name) -> std::optional<std::size_t> {
    for (std::size_t k = 0; k < element.properties.size(); ++k)
      if (element.properties[k].name == name) return k;
    return std::nullopt;
  };
  for (std::size_t k = 0; k < 3; ++k) {
    const char name[2] = {"xyz"[k], '\0'};
    const std::optional<std::size_t> position = find(*layout.vertex, name);
    if (!position)
      fail_at_line(source, layout.vertex->line, std::string("element \"vertex\" has no property \"") + name + "\"");
    if (layout.vertex->properties[*position].length_type)
      fail_at_line(source, layout.vertex->line, std::string("vertex property \"") + name + "\" is a list");
    layout.coordinate[k] = *position;
  }
  std::optional<std::size_t> list = find(*layout.face, "vertex_indices");
  if (!list) list = find(*layout.face, "vertex_index");
  if (!list)
    fail_at_line(source, layout.face->line,
                 "element \"face\" has no list property \"vertex_indices\" (or \"vertex_index\")");
  const PlyProperty& property = layout.face->properties[*list];
  if (!property.length_type)
    fail_at_line(source, layout.face->line, "face property " + in_quotes(property.name) + " is not a list");
  if (!is_integer(property.type))
    fail_at_line(source, layout.face->line,
                 "face property " + in_quotes(property.name) + " has a non-integer index type");
  layout.index_list = *list;
  return layout;
}

// The place being read, for messages: "face 3: ".
struct Instance {
  const PlyElement* element = nullptr;
  std::uint64_t number = 0;
  std::string describe() const {
    return element ? printable(element->name, 40) + " " + std::to_string(number) + ": " : std::string();
  }
};

// ASCII data: whitespace-separated words.
class AsciiData {
 public:
  AsciiData(TextLines lines, std::size_t bytes, const std::string& source)
      : words_(lines), bytes_(bytes), source_(source) {}

  void begin_element(const PlyElement&) {}
  std::size_t reservable(const PlyElement& element) const {
    // Each value takes at least 2 bytes (itself and a separator).
    const std::uint64_t most = bytes_ / (2 * element.properties.size());
    return static_cast<std::size_t>(std::min(element.count, most));
  }
  void at(const Instance& instance) { instance_ = instance; }

  Rational coordinate(PlyType) { return number_at_line(word(), source_, words_.line()); }

  // A list length or index: a nonnegative integer.
  std::uint64_t natural(PlyType, const char* what) {
    const std::string_view text = word();
    const std::optional<std::uint64_t> value = parse_digits(text);
    if (value) return *value;
    if (text.size() > 1 && text[0] == '-' && parse_digits(text.substr(1)))
      fail(std::string("negative ") + what + " " + printable(text, 40));
    fail(std::string("malformed ") + what + " " + in_quotes(text, 40) + " (expected a nonnegative integer)");
  }

  void skip(const PlyProperty& property) {
    if (!property.length_type) {
      word();
      return;
    }
    // Bounded by the words in the file: each skipped value is one.
    for (std::uint64_t k = natural(*property.length_type, "list length"); k > 0; --k) word();
  }

  void check_end() {
    std::string_view extra;
    if (words_.next(extra))
      fail_at_line(source_, words_.line(),
                   "more data than the header declares: " + in_quotes(extra, 40) + " after the last element");
  }

  [[noreturn]] void fail(const std::string& problem) const {
    fail_at_line(source_, words_.line(), instance_.describe() + problem);
  }

 private:
  std::string_view word() {
    std::string_view text;
    if (!words_.next(text))
      fail("the file ends here (element " + in_quotes(instance_.element->name, 40) + " declares " +
           std::to_string(instance_.element->count) + ")");
    return text;
  }

  TextWords words_;
  std::size_t bytes_;
  const std::string& source_;
  Instance instance_;
};

// Binary data in either byte order.
class BinaryData {
 public:
  BinaryData(const std::string& bytes, std::size_t offset, bool big_endian, const std::string& source)
      : bytes_(bytes), offset_(offset), big_endian_(big_endian), source_(source) {}

  // A header cannot make the reader allocate or loop beyond what the bytes hold.
  void begin_element(const PlyElement& element) {
    std::size_t least = 0;  // bytes of one instance at least: lists may be empty
    for (const PlyProperty& property : element.properties)
      least += size_of(property.length_type ? *property.length_type : property.type);
    const std::size_t remaining = bytes_.size() - offset_;
    if (least > 0 && element.count > remaining / least)
      fail_at_byte(source_, offset_,
                   "element " + in_quotes(element.name, 40) + " declares " + std::to_string(element.count) +
                       " instances of at least " + std::to_string(least) + " bytes each, but only " +
                       std::to_string(remaining) + " bytes remain");
  }
  std::size_t reservable(const PlyElement& element) const { return static_cast<std::size_t>(element.count); }
  void at(const Instance& instance) { instance_ = instance; }

  Rational coordinate(PlyType type) {
    if (is_integer(type)) return Rational(static_cast<long>(integer(type)));
    const double value = real(type);
    if (!std::isfinite(value)) fail(std::string("coordinate is ") + (std::isnan(value) ? "nan" : "infinite"));
    return Rational::from_double(value);
  }

  std::uint64_t natural(PlyType type, const char* what) {
    const std::int64_t value = integer(type);
    if (value < 0) fail(std::string("negative ") + what + " " + std::to_string(value));
    return static_cast<std::uint64_t>(value);
  }

  void skip(const PlyProperty& property) {
    if (!property.length_type) {
      take(size_of(property.type));
      return;
    }
    // At most 2^32 - 1 items of at most 8 bytes: the product does not overflow.
    const std::uint64_t size = natural(*property.length_type, "list length") * size_of(property.type);
    take(size > bytes_.size() ? bytes_.size() + 1 : static_cast<std::size_t>(size));
  }

  void check_end() const {
    if (offset_ != bytes_.size())
      fail_at_byte(source_, offset_,
                   std::to_string(bytes_.size() - offset_) + " bytes after the last element the header declares");
  }

  // A problem with the value read last (or tried to read), at its offset.
  [[noreturn]] void fail(const std::string& problem) const {
    fail_at_byte(source_, value_start_, instance_.describe() + problem);
  }

 private:
  [[noreturn]] void truncated() const {
    fail("the file ends inside this " + printable(instance_.element->name, 40) + " (" + std::to_string(bytes_.size()) +
         " bytes)");
  }

  // The next `size` bytes, their offset.
  std::size_t take(std::size_t size) {
    value_start_ = offset_;
    if (size > bytes_.size() - offset_) truncated();
    offset_ += size;
    return value_start_;
  }

  // The unsigned value of the next `size` bytes in the file's byte order.
  std::uint64_t raw(std::size_t size) {
    const std::size_t start = take(size);
    std::uint64_t value = 0;
    for (std::size_t k = 0; k < size; ++k) {
      const auto byte = static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[start + k]));
      value |= byte << (8 * (big_endian_ ? size - 1 - k : k));
    }
    return value;
  }

  std::int64_t integer(PlyType type) {
    const std::uint64_t bits = raw(size_of(type));
    switch (type) {
      case PlyType::int8:
        return static_cast<std::int8_t>(bits);
      case PlyType::int16:
        return static_cast<std::int16_t>(bits);
      case PlyType::int32:
        return static_cast<std::int32_t>(bits);
      default:
        return static_cast<std::int64_t>(bits);  // unsigned types, at most 32 bits
    }
  }

  double real(PlyType type) {
    if (type == PlyType::float32) {
      const auto bits = static_cast<std::uint32_t>(raw(4));
      float value = 0;
      std::memcpy(&value, &bits, sizeof value);
      return value;
    }
    const std::uint64_t bits = raw(8);
    double value = 0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }

  const std::string& bytes_;
  std::size_t offset_;
  std::size_t value_start_ = 0;
  bool big_endian_;
  const std::string& source_;
  Instance instance_;
};

template <class Data>
PartMesh read_body(Data& data, const PlyHeader& header, const PlyLayout& layout, const std::string& source,
                   const std::string& stem) {
  std::vector<Vec3> vertices;
  std::vector<std::vector<std::size_t>> faces;
  const std::uint64_t vertex_count = layout.vertex->count;
  for (const PlyElement& element : header.elements) {
    data.begin_element(element);
    if (element.properties.empty()) continue;  // nothing to read, however many
    const bool is_vertex = &element == layout.vertex;
    const bool is_face = &element == layout.face;
    if (is_vertex) vertices.reserve(data.reservable(element));
    if (is_face) faces.reserve(data.reservable(element));
    for (std::uint64_t number = 0; number < element.count; ++number) {
      data.at({&element, number});
      Vec3 point;
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& property = element.properties[k];
        if (is_vertex && (k == layout.coordinate[0] || k == layout.coordinate[1] || k == layout.coordinate[2])) {
          point[k == layout.coordinate[0] ? 0 : k == layout.coordinate[1] ? 1 : 2] = data.coordinate(property.type);
        } else if (is_face && k == layout.index_list) {
          const std::uint64_t length = data.natural(*property.length_type, "list length");
          if (length < 3) data.fail(std::to_string(length) + " vertices (at least 3 needed)");
          std::vector<std::size_t> face;
          for (std::uint64_t j = 0; j < length; ++j) {
            const std::uint64_t index = data.natural(property.type, "vertex index");
            if (index >= vertex_count)
              data.fail("vertex index " + std::to_string(index) + " out of range (" + std::to_string(vertex_count) +
                        " vertices, indices from 0)");
            face.push_back(static_cast<std::size_t>(index));
          }
          faces.push_back(std::move(face));
        } else {
          data.skip(property);
        }
      }
      if (is_vertex) vertices.push_back(std::move(point));
    }
  }
  data.check_end();
  return PartCompactor(vertices).part(stem, source, std::move(faces));
}

}  // namespace

std::vector<PartMesh> parse_ply(const std::string& bytes, const std::string& source, const std::string& stem) {
  TextLines lines(bytes);
  const PlyHeader header = read_header(lines, source);
  const PlyLayout layout = layout_of(header, source);
  if (header.encoding == PlyEncoding::ascii) {
    AsciiData data(lines, bytes.size(), source);
    return {read_body(data, header, layout, source, stem)};
  }
  BinaryData data(bytes, lines.offset(), header.encoding == PlyEncoding::binary_big_endian, source);
  return {read_body(data, header, layout, source, stem)};
}

}  // namespace interlock::mesh_reading
