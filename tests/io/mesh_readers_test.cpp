// The mesh readers (OFF, OBJ, STL, PLY): exact values, the structure of the
// parts, one precise InputError per kind of problem, mutation fuzzing, and the
// mesh files of the data sets, if any are copied into tests/data.
#include "interlock/io/mesh_readers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "interlock/kernel/parse_number.h"

#ifndef INTERLOCK_TEST_DATA_DIR
#error "INTERLOCK_TEST_DATA_DIR must point at the tests' data folder"
#endif

namespace interlock {
namespace {

std::string source_of(MeshFormat format) {
  switch (format) {
    case MeshFormat::off:
      return "in.off";
    case MeshFormat::obj:
      return "in.obj";
    case MeshFormat::stl:
      return "in.stl";
    case MeshFormat::ply:
      return "in.ply";
  }
  return "";
}

std::vector<PartMesh> parse(const std::string& bytes, MeshFormat format) {
  return parse_mesh(bytes, format, source_of(format), "stem");
}

PartMesh parse_one(const std::string& bytes, MeshFormat format) {
  std::vector<PartMesh> parts = parse(bytes, format);
  EXPECT_EQ(parts.size(), 1u);
  return parts.empty() ? PartMesh{} : parts[0];
}

std::string mesh_error(const std::string& bytes, MeshFormat format) {
  try {
    parse(bytes, format);
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    return message;
  }
  ADD_FAILURE() << "no InputError for:\n" << bytes;
  return "";
}

Vec3 point(const char* x, const char* y, const char* z) { return {parse_number(x), parse_number(y), parse_number(z)}; }
Vec3 point(double x, double y, double z) {
  return {Rational::from_double(x), Rational::from_double(y), Rational::from_double(z)};
}

using Faces = std::vector<std::vector<std::size_t>>;

// Little- or big-endian binary data, built value by value.
class Bytes {
 public:
  explicit Bytes(bool big_endian = false) : big_endian_(big_endian) {}
  Bytes& text(const std::string& s) {
    data += s;
    return *this;
  }
  Bytes& bits(std::uint64_t value, std::size_t size) {
    for (std::size_t k = 0; k < size; ++k)
      data += static_cast<char>((value >> (8 * (big_endian_ ? size - 1 - k : k))) & 0xFF);
    return *this;
  }
  Bytes& u8(std::uint8_t v) { return bits(v, 1); }
  Bytes& i16(std::int16_t v) { return bits(static_cast<std::uint16_t>(v), 2); }
  Bytes& u16(std::uint16_t v) { return bits(v, 2); }
  Bytes& i32(std::int32_t v) { return bits(static_cast<std::uint32_t>(v), 4); }
  Bytes& u32(std::uint32_t v) { return bits(v, 4); }
  Bytes& f32(float v) {
    std::uint32_t b = 0;
    std::memcpy(&b, &v, 4);
    return bits(b, 4);
  }
  Bytes& f64(double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, 8);
    return bits(b, 8);
  }
  std::string data;

 private:
  bool big_endian_;
};

// A binary STL: the header padded to 80 bytes, 9 floats per triangle.
std::string binary_stl(const std::string& header, const std::vector<std::array<float, 9>>& triangles) {
  Bytes b;
  b.text(header).text(std::string(80 - header.size(), ' ')).u32(static_cast<std::uint32_t>(triangles.size()));
  for (const auto& t : triangles) {
    b.f32(0).f32(0).f32(1);  // a normal the reader ignores
    for (const float x : t) b.f32(x);
    b.u16(0);
  }
  return b.data;
}

// ---- OFF ----

TEST(MeshReaderOff, ExactVerticesFacesInFirstUseOrder) {
  const PartMesh m = parse_one(
      "OFF\n"
      "# a comment\n"
      "5 2 0\n"
      "0 0 0\n"
      "1.0e+00 0 0   # trailing comment\n"
      "0.1 1 0\n"
      "-3/7 0 1e-3\n"
      "9 9 9\n"
      "\n"
      "3 2 1 0\n"
      "4 0 1 3 2 255 0 0\n",
      MeshFormat::off);
  EXPECT_EQ(m.name, "stem");
  EXPECT_EQ(m.source, "in.off");
  // Vertex 4 is unused and dropped; the rest renumbered as the faces meet them.
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[0], point("1/10", "1", "0"));
  EXPECT_EQ(m.vertices[1], point("1", "0", "0"));
  EXPECT_EQ(m.vertices[2], point("0", "0", "0"));
  EXPECT_EQ(m.vertices[3], (Vec3{Rational(-3, 7), Rational(0), Rational(1, 1000)}));
  EXPECT_EQ(m.faces, (Faces{{0, 1, 2}, {2, 1, 3, 0}}));
}

TEST(MeshReaderOff, HeaderVariants) {
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const PartMesh plain = parse_one("OFF\n3 1 0\n" + body, MeshFormat::off);
  for (const std::string& text : std::vector<std::string>{
           "3 1 0\n" + body, "OFF 3 1 0\n" + body, "OFF\r\n3 1\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n",
           "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n",
           "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2 0.5 0.5 0.5\n",
           "STCNOFF\n3 1 0\n0 0 0 0 0 1 1 1 1 1 0 0\n1 0 0 0 0 1 1 1 1 1 0 0\n0 1 0 0 0 1 1 1 1 1 0 0\n3 0 1 2\n",
           "\xEF\xBB\xBF# leading comment\n\nOFF\n3 1 0\n" + body + "# trailing comment\n\n"}) {
    const PartMesh m = parse_one(text, MeshFormat::off);
    EXPECT_EQ(m.vertices, plain.vertices) << text;
    EXPECT_EQ(m.faces, plain.faces) << text;
  }
}

TEST(MeshReaderOff, Errors) {
  const auto off = [](const std::string& text) { return mesh_error(text, MeshFormat::off); };
  EXPECT_EQ(off(""), "in.off:1: empty file; expected an OFF header or the counts \"V F E\"");
  EXPECT_EQ(off("4OFF\n"), "in.off:1: unsupported OFF variant \"4OFF\": only 3-D OFF is read");
  EXPECT_EQ(off("OFF BINARY\n"), "in.off:1: binary OFF is not supported (only text OFF is read)");
  EXPECT_EQ(off("OFF\n3 x 0\n"), "in.off:2: expected the counts \"V F E\" (nonnegative integers), found \"x\"");
  EXPECT_EQ(off("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "in.off:2: no faces (the counts declare 0 faces)");
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1 0\n"), "in.off:4: vertex with 2 coordinates (expected x y z)");
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1,5 0 0\n"), "in.off:4: malformed number \"1,5\": unexpected character ','");
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1 nan 0\n"), "in.off:4: malformed number \"nan\": not a finite number");
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
            "in.off:6: vertex index 3 out of range (3 vertices, indices from 0)");
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), "in.off:6: face with 2 vertices (at least 3 needed)");
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"), "in.off:6: face of 4 vertices lists only 3 indices");
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
            "in.off:6: malformed vertex index \"-1\" (a nonnegative integer)");
  // Count mismatches: too few vertices or faces, data after the faces.
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1 0 0\n"), "in.off:4: the file ends after 2 of the 3 vertices");
  EXPECT_EQ(off("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "in.off:6: the file ends after 1 of the 2 faces");
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n"),
            "in.off:7: unexpected data after the last of the 1 faces the counts declare: \"3\"");
  // Quoted text is escaped and shortened: one bounded line.
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n1\x01 0 0\n"),
            "in.off:4: malformed number \"1\\u0001\": unexpected character '\\u0001'");
  const std::string long_word = "1" + std::string(500, '9') + "x";
  EXPECT_EQ(off("OFF\n3 1 0\n0 0 0\n" + long_word + " 0 0\n"),
            "in.off:4: malformed number \"" + long_word.substr(0, 60) + "...\": unexpected character 'x'");
  // Counts beyond what the file can hold fail before anything is allocated for them.
  EXPECT_EQ(off("OFF\n999999999999999999999 1 0\n0 0 0\n"),
            "in.off:2: vertex count \"999999999999999999999\" is more than a file of 36 bytes can hold");
  EXPECT_EQ(off("OFF\n3 1000000 0\n0 0 0\n"),
            "in.off:2: face count \"1000000\" is more than a file of 22 bytes can hold");
}

// ---- OBJ ----

TEST(MeshReaderObj, ExactVerticesAndEverySlashForm) {
  const PartMesh m = parse_one(
      "# comment\n"
      "mtllib x.mtl\n"
      "v 0.1 0 0\n"
      "v 1.0e+00 0 0 1.0\n"
      "v 0 3/7 -2.5E-1\n"
      "v 0 0 1 0.5 0.5 0.5\n"
      "vt 0 0\n"
      "vn 0 0 1\n"
      "usemtl red\n"
      "s off\n"
      "f 1 2 3\n"
      "f 1/1 2/1 4/1\n"
      "f 1//1 3//1 4//1\n"
      "f 2/1/1 3/1/1 4/1/1   # comment\n"
      "l 1 2\n"
      "p 3\n",
      MeshFormat::obj);
  EXPECT_EQ(m.name, "stem");
  EXPECT_EQ(m.source, "in.obj");
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[0], (Vec3{Rational(1, 10), Rational(0), Rational(0)}));
  EXPECT_EQ(m.vertices[1], point("1", "0", "0"));
  EXPECT_EQ(m.vertices[2], (Vec3{Rational(0), Rational(3, 7), Rational(-1, 4)}));
  EXPECT_EQ(m.vertices[3], point("0", "0", "1"));
  EXPECT_EQ(m.faces, (Faces{{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}));
}

TEST(MeshReaderObj, RelativeAndForwardIndicesAndContinuation) {
  const PartMesh m = parse_one(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "f -3 -2 -1\n"
      "f 1 5 4\n"  // vertices 4 and 5 come later
      "v 0 0 1\n"
      "v 1 1 1\n"
      "f -1/1/1 \\\n"
      "  -2//1 \\\n"
      "  1\n",
      MeshFormat::obj);
  ASSERT_EQ(m.vertices.size(), 5u);
  EXPECT_EQ(m.vertices[3], point("1", "1", "1"));
  EXPECT_EQ(m.faces, (Faces{{0, 1, 2}, {0, 3, 4}, {3, 4, 0}}));
}

TEST(MeshReaderObj, ObjectsAreParts) {
  const std::vector<PartMesh> parts = parse(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "f 1 2 3\n"  // before any o: the part named "stem"
      "o lid\n"
      "g ignored because there are objects\n"
      "f 4 3 2\n"
      "o empty\n"
      "o base  plate\n"
      "f 2 3 4\n"
      "f 1 2 4\n",
      MeshFormat::obj);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0].name, "stem");
  EXPECT_EQ(parts[0].source, "in.obj");
  EXPECT_EQ(parts[0].faces, (Faces{{0, 1, 2}}));
  EXPECT_EQ(parts[1].name, "lid");
  EXPECT_EQ(parts[1].source, "in.obj (object lid)");
  // Each part holds only its vertices, in first-use order: 4 3 2 1.
  EXPECT_EQ(parts[1].faces, (Faces{{0, 1, 2}}));
  EXPECT_EQ(parts[1].vertices, (std::vector<Vec3>{point("0", "0", "1"), point("0", "1", "0"), point("1", "0", "0")}));
  EXPECT_EQ(parts[2].name, "base plate");
  EXPECT_EQ(parts[2].source, "in.obj (object base plate)");
  // Each part holds only its vertices, in first-use order: 2 3 4 1.
  EXPECT_EQ(parts[2].faces, (Faces{{0, 1, 2}, {3, 0, 2}}));
  EXPECT_EQ(parts[2].vertices.size(), 4u);
}

// Two objects named A used to be merged into one part without a word.
TEST(MeshReaderObj, TwoObjectsNamedAAreAnError) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(mesh_error(tri + "o A\nf 1 2 3\no B\nf 1 3 2\no A\nf 3 2 1\n", MeshFormat::obj),
            "in.obj:8: object name \"A\" used twice (line 4 and line 8); give each object its own name");
  // An object named like the faces before the first object (the stem).
  EXPECT_EQ(mesh_error(tri + "f 1 2 3\no stem\nf 1 3 2\n", MeshFormat::obj),
            "in.obj:5: object name \"stem\" used twice (the faces before the first object and line 5); give each "
            "object its own name");
  // Naming an object again before its first face is one object, not two.
  EXPECT_EQ(parse(tri + "o A\no A\nf 1 2 3\n", MeshFormat::obj).size(), 1u);
}

TEST(MeshReaderObj, GroupsArePartsWithoutObjects) {
  const std::vector<PartMesh> parts = parse(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
      "g left  side\n"
      "f 1 2 3\n"
      "g\n"  // back to the unnamed part
      "f 1 3 4\n"
      "g left side\n"
      "f 2 3 4\n",
      MeshFormat::obj);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "left side");
  EXPECT_EQ(parts[0].faces, (Faces{{0, 1, 2}, {1, 2, 3}}));
  EXPECT_EQ(parts[1].name, "stem");
  EXPECT_EQ(parts[1].source, "in.obj");
}

// The style of the TopoLite pieces (Rhino export and a home-made writer).
TEST(MeshReaderObj, DataSetStyle) {
  const PartMesh rhino = parse_one(
      "# Rhino\n\nmtllib piece0.mtl\nusemtl diffuse_0_0_0_255\n"
      "v -0.033212310223865289 -0.1316085523176696 0.029768682672881977\n"
      "v -0.033212310223865289 -0.1316085523176696 0.07976868267288198\n"
      "v 0.016787689776134714 -0.1316085523176696 0.029768682672881977\n"
      "v 0.016787689776134714 -0.1316085523176696 0.07976868267288198\n"
      "vn 0 -1 0\nvn 0 -1 0\nvn 0 -1 0\nvn 0 -1 0\n"
      "f 2//2 1//1 3//3 4//4\n",
      MeshFormat::obj);
  EXPECT_EQ(rhino.vertices[0][2], parse_number("0.07976868267288198"));
  EXPECT_EQ(rhino.faces, (Faces{{0, 1, 2, 3}}));
  const PartMesh home = parse_one(
      "# OBJ file forrMeshat with ext .obj\nvertex count = 3\nface count = 1\n"
      "v -0.300 -0.500 0.500\nv -0.300 -0.300 0.500\nv -0.300 -0.300 0.300\nf 1 2 3\n",
      MeshFormat::obj);
  EXPECT_EQ(home.vertices[0], (Vec3{Rational(-3, 10), Rational(-1, 2), Rational(1, 2)}));
}

TEST(MeshReaderObj, Errors) {
  const auto obj = [](const std::string& text) { return mesh_error(text, MeshFormat::obj); };
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(obj(""), "in.obj:1: no faces (no \"f\" statement)");
  EXPECT_EQ(obj(tri + "l 1 2\n"), "in.obj:4: no faces (no \"f\" statement)");
  EXPECT_EQ(obj("v 0 0\n"), "in.obj:1: vertex with 2 numbers (expected x y z, x y z w or x y z r g b)");
  EXPECT_EQ(obj("v 0 0 0 2\n"), "in.obj:1: homogeneous vertex with w = 2: only w = 1 is supported");
  EXPECT_EQ(obj("v 0 0 0x1\n"), "in.obj:1: malformed number \"0x1\": unexpected character 'x'");
  EXPECT_EQ(obj("v 0 -inf 0\n"), "in.obj:1: malformed number \"-inf\": not a finite number");
  EXPECT_EQ(obj(tri + "f 1 2\n"), "in.obj:4: face with 2 vertices (at least 3 needed)");
  EXPECT_EQ(obj(tri + "f 1 2 0\n"), "in.obj:4: face vertex index 0 (indices count from 1, or backwards from -1)");
  EXPECT_EQ(obj(tri + "f 1 2 -4\n"),
            "in.obj:4: relative face vertex index -4 reaches before the first vertex (3 defined so far)");
  EXPECT_EQ(obj(tri + "f 1 2 3\nf 1 2 7\nv 1 1 1\n"),
            "in.obj:5: face vertex index 7 out of range (the file has 4 vertices)");
  for (const char* word : {"1/", "1//", "a", "1/2/3/4", "1/x", "/1", "+1"})
    EXPECT_EQ(obj(tri + "f 1 2 " + word + "\n"), std::string("in.obj:4: malformed face vertex \"") + word +
                                                     "\" (expected i, i/t, i//n or i/t/n; integers, i not 0)");
  // A continued statement is reported at its first line.
  EXPECT_EQ(obj(tri + "f 1 \\\n 2\n"), "in.obj:4: face with 2 vertices (at least 3 needed)");
}

// ---- STL ----

TEST(MeshReaderStl, AsciiMergesEqualVerticesOfASolid) {
  const PartMesh m = parse_one(
      "solid cube corner\n"
      "  facet normal 0 0 -1\n"
      "    outer loop\n"
      "      vertex 0 0 0\n"
      "      vertex 0.1 1 0\n"
      "      vertex 1 0 0\n"
      "    endloop\n"
      "  endfacet\n"
      "  FACET NORMAL nan nan nan\n"  // normals are not read
      "    OUTER LOOP\n"
      "      VERTEX 0.0 0 0\n"
      "      VERTEX 1.0e0 0 0\n"
      "      VERTEX 0 0 1/2\n"
      "    ENDLOOP\n"
      "  ENDFACET\n"
      "  facet normal 0 0 0 outer loop vertex 0 0 0 vertex 0 0 0.5 vertex 0.10 1 0 endloop endfacet\n"
      "endsolid cube corner\n",
      MeshFormat::stl);
  EXPECT_EQ(m.name, "stem");  // a lone solid is named by the file
  EXPECT_EQ(m.source, "in.stl");
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[1], (Vec3{Rational(1, 10), Rational(1), Rational(0)}));
  EXPECT_EQ(m.vertices[3], (Vec3{Rational(0), Rational(0), Rational(1, 2)}));
  EXPECT_EQ(m.faces, (Faces{{0, 1, 2}, {0, 2, 3}, {0, 3, 1}}));
}

// Two solid blocks used to be read as one part.
TEST(MeshReaderStl, TwoSolidsAreTwoParts) {
  const std::string facet = "facet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 endloop endfacet\n";
  const std::vector<PartMesh> parts =
      parse("solid lid  top\n" + facet + "endsolid lid top\nsolid\n" + facet + facet + "endsolid\n", MeshFormat::stl);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "lid top");
  EXPECT_EQ(parts[0].source, "in.stl (solid lid top)");
  EXPECT_EQ(parts[1].name, "stem_2");  // no name: the stem and its place
  EXPECT_EQ(parts[1].source, "in.stl (solid stem_2)");
  // Vertices merge within a solid, not across solids.
  EXPECT_EQ(parts[0].vertices.size(), 3u);
  EXPECT_EQ(parts[1].vertices.size(), 3u);
  EXPECT_EQ(parts[1].faces, (Faces{{0, 1, 2}, {0, 1, 2}}));
  EXPECT_EQ(mesh_error("solid a\n" + facet + "endsolid\nsolid a\n" + facet + "endsolid\n", MeshFormat::stl),
            "in.stl:4: solid name \"a\" used twice (lines 1 and 4); give each solid its own name");
}

TEST(MeshReaderStl, BinaryIsDecidedBySizeEvenAfterSolid) {
  const std::vector<std::array<float, 9>> triangles = {{0, 0, 0, 0.1f, 1, 0, 1, 0, 0},
                                                       {-0.0f, 0, 0, 1, 0, 0, 0, 0, 1e-30f}};
  for (const std::string header : {"binary file", "solid but binary, as many exporters write"}) {
    const PartMesh m = parse_one(binary_stl(header, triangles), MeshFormat::stl);
    ASSERT_EQ(m.vertices.size(), 4u) << header;  // -0 is 0: merged
    // The float 0.1f is its binary value, not 1/10.
    EXPECT_EQ(m.vertices[1], point(0.1f, 1.0f, 0.0f));
    EXPECT_NE(m.vertices[1][0], Rational(1, 10));
    EXPECT_EQ(m.vertices[3], point(0.0f, 0.0f, 1e-30f));
    EXPECT_EQ(m.faces, (Faces{{0, 1, 2}, {0, 2, 3}}));
  }
}

TEST(MeshReaderStl, Errors) {
  const auto stl = [](const std::string& bytes) { return mesh_error(bytes, MeshFormat::stl); };
  EXPECT_EQ(stl("hello"),
            "in.stl:1: not STL: ASCII STL begins with \"solid\", binary STL has at least 84 bytes (this "
            "file 5)");
  std::string not_stl = binary_stl("header", {{0, 0, 0, 1, 0, 0, 0, 1, 0}});
  not_stl.pop_back();  // truncated: no longer binary, and not ASCII
  EXPECT_EQ(stl(not_stl),
            "in.stl: byte 80: neither ASCII STL (which begins with \"solid\") nor binary STL: the triangle count 1 "
            "needs 134 bytes, the file has 133");
  EXPECT_EQ(stl(binary_stl("header", {})), "in.stl: byte 80: no faces (the binary STL's triangle count is 0)");
  EXPECT_EQ(stl(binary_stl("header", {{0, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0}})),
            "in.stl: byte 124: triangle 0: vertex 2 has coordinate y = nan");
  EXPECT_EQ(stl(binary_stl(
                "h", {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, -std::numeric_limits<float>::infinity(), 0, 0, 1, 0}})),
            "in.stl: byte 162: triangle 1: vertex 1 has coordinate y = infinity");
  // A truncated binary file that begins with "solid" is read as ASCII.
  std::string solid_binary = binary_stl("solid x", {{0, 0, 0, 1, 0, 0, 0, 1, 0}});
  solid_binary.pop_back();
  EXPECT_EQ(stl(solid_binary), "in.stl:1: the file ends inside a solid; expected \"facet\" or \"endsolid\"");
  const std::string facet =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  EXPECT_EQ(stl("solid\nendsolid\n"), "in.stl:2: no faces (no facet in the solid)");
  EXPECT_EQ(stl("solid a\n" + facet), "in.stl:8: the file ends inside a solid; expected \"facet\" or \"endsolid\"");
  EXPECT_EQ(stl("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"),
            "in.stl:6: expected \"vertex\", found \"endloop\"");
  EXPECT_EQ(stl("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n"),
            "in.stl:5: the file ends where a vertex coordinate should be");
  EXPECT_EQ(stl("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 1..2\n"),
            "in.stl:5: malformed number \"1..2\": unexpected character '.'");
  EXPECT_EQ(stl("solid a\n" + facet + "endsolid a\ngarbage\n"),
            "in.stl:10: expected \"solid\" or the end of the file after \"endsolid\", found \"garbage\"");
}

// ---- PLY ----

TEST(MeshReaderPly, AsciiSkipsOtherPropertiesAndElements) {
  const PartMesh m = parse_one(
      "ply\n"
      "format ascii 1.0\n"
      "comment made by hand\n"
      "obj_info nothing\n"
      "element vertex 4\n"
      "property float x\n"
      "property uchar red\n"
      "property float y\n"
      "property double z\n"
      "element face 2\n"
      "property list uchar int vertex_index\n"
      "property list uchar float texcoord\n"
      "element edge 1\n"
      "property int vertex1\n"
      "property int vertex2\n"
      "end_header\n"
      "0 255 0 0\n"
      "1 0 0 0\n"
      "0 1 1.0e+00 0\n"
      "0.1 7 0 1e-3\n"
      "3 0 1 2 6 0 0 1 0 0 1\n"
      "4 3 2\n1 0 0\n"  // the line breaks do not matter
      "0 1\n",
      MeshFormat::ply);
  EXPECT_EQ(m.name, "stem");
  EXPECT_EQ(m.source, "in.ply");
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[0], point("0", "0", "0"));
  EXPECT_EQ(m.vertices[2], point("0", "1", "0"));
  EXPECT_EQ(m.vertices[3], (Vec3{Rational(1, 10), Rational(0), Rational(1, 1000)}));
  EXPECT_EQ(m.faces, (Faces{{0, 1, 2}, {3, 2, 1, 0}}));
}

// Mixed types, a list and extra elements before and after, in either byte order.
std::string binary_ply(bool big_endian) {
  Bytes b(big_endian);
  b.text(std::string("ply\r\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\r\n"
         "comment mixed types\n"
         "element material 1\n"
         "property uchar red\n"
         "property list uchar float weights\n"
         "element vertex 4\n"
         "property float x\n"
         "property float64 y\n"
         "property int16 z\n"
         "property list int uint8 tags\n"
         "property uchar confidence\n"
         "element face 2\n"
         "property uint8 flags\n"
         "property list uint16 uint32 vertex_indices\n"
         "property float quality\n"
         "element edge 1\n"
         "property int vertex1\n"
         "property int vertex2\n"
         "end_header\r\n");
  b.u8(7).u8(2).f32(1.5f).f32(2.5f);
  const auto vertex = [&](float x, double y, std::int16_t z) { b.f32(x).f64(y).i16(z).i32(1).u8(5).u8(9); };
  vertex(0.1f, 0.1, -3);
  vertex(1.0f, -2.5, 32767);
  vertex(-0.0f, 1e-300, 0);
  vertex(3e38f, 0.3, -32768);
  b.u8(1).u16(3).u32(2).u32(1).u32(3).f32(0.5f);
  b.u8(2).u16(4).u32(0).u32(1).u32(2).u32(3).f32(1.0f);
  b.i32(0).i32(1);
  return b.data;
}

TEST(MeshReaderPly, BinaryBothByteOrdersExactFloats) {
  for (const bool big_endian : {false, true}) {
    const PartMesh m = parse_one(binary_ply(big_endian), MeshFormat::ply);
    ASSERT_EQ(m.vertices.size(), 4u);
    // First-use order: old vertices 2, 1, 3, 0.
    EXPECT_EQ(m.vertices[0], (Vec3{Rational(0), Rational::from_double(1e-300), Rational(0)}));
    EXPECT_EQ(m.vertices[1], (Vec3{Rational(1), Rational(-5, 2), Rational(32767)}));
    EXPECT_EQ(m.vertices[2], (Vec3{Rational::from_double(3e38f), Rational::from_double(0.3), Rational(-32768)}));
    // x is a float, y a double: two different exact values, neither 1/10.
    EXPECT_EQ(m.vertices[3][0], Rational::from_double(0.1f));
    EXPECT_EQ(m.vertices[3][1], Rational::from_double(0.1));
    EXPECT_NE(m.vertices[3][0], m.vertices[3][1]);
    EXPECT_NE(m.vertices[3][1], Rational(1, 10));
    EXPECT_EQ(m.faces, (Faces{{0, 1, 2}, {3, 1, 0, 2}}));
  }
}

TEST(MeshReaderPly, Errors) {
  const auto ply = [](const std::string& bytes) { return mesh_error(bytes, MeshFormat::ply); };
  const std::string ascii_header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(ply("PLY\n"), "in.ply:1: missing header: a PLY file begins with the line \"ply\"");
  EXPECT_EQ(ply("ply\nformat ascii 2.0\n"), "in.ply:2: unsupported PLY format version \"2.0\" (only 1.0)");
  EXPECT_EQ(ply("ply\nformat binary 1.0\n"),
            "in.ply:2: unsupported PLY format \"binary\" (ascii, binary_little_endian, binary_big_endian)");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 3\n"),
            "in.ply:3: the file ends inside the header (no \"end_header\")");
  EXPECT_EQ(ply("ply\nelement vertex 0\nend_header\n"), "in.ply:3: missing \"format\" line in the header");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\n"),
            "in.ply:4: unknown property type \"float128\"");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\n"),
            "in.ply:4: list length type \"float\" is not an integer type");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nwhat is this\n"), "in.ply:3: unknown header line \"what is this\"");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nend_header\n"),
            "in.ply:6: no faces (the header declares no element \"face\")");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nelement face 1\n"
                "property list uchar int vertex_indices\nend_header\n"),
            "in.ply:3: element \"vertex\" has no property \"z\"");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty int vertex_indices\nend_header\n"),
            "in.ply:7: face property \"vertex_indices\" is not a list");
  EXPECT_EQ(ply(ascii_header + vertices + "3 0 1 3\n"),
            "in.ply:13: face 0: vertex index 3 out of range (3 vertices, indices from 0)");
  EXPECT_EQ(ply(ascii_header + vertices + "2 0 1\n"), "in.ply:13: face 0: 2 vertices (at least 3 needed)");
  EXPECT_EQ(ply(ascii_header + vertices + "3 0 -1 2\n"), "in.ply:13: face 0: negative vertex index -1");
  EXPECT_EQ(ply(ascii_header + "0 0 0\n1 0 0\n0 1e 0\n3 0 1 2\n"),
            "in.ply:12: malformed number \"1e\": exponent without digits");
  EXPECT_EQ(ply(ascii_header + vertices + "3 0 1\n"),
            "in.ply:13: face 0: the file ends here (element \"face\" declares 1)");
  EXPECT_EQ(ply(ascii_header + vertices + "3 0 1 2\n0\n"),
            "in.ply:14: more data than the header declares: \"0\" after the last element");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 0\nproperty list uchar int vertex_indices\nend_header\n"),
            "in.ply:7: no faces (element \"face\" has count 0)");

  // Binary: byte offsets.
  Bytes b;
  b.text(
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n");
  const std::size_t data = b.data.size();
  b.f32(0).f32(0).f32(0).f32(1).f32(0).f32(0).f32(0).f32(std::numeric_limits<float>::infinity()).f32(0);
  EXPECT_EQ(ply(b.data + std::string(13, '\0')),
            "in.ply: byte " + std::to_string(data + 28) + ": vertex 2: coordinate is infinite");
  Bytes good = b;
  good.data.resize(data + 28);
  good.f32(1).f32(0).u8(3).i32(0).i32(1);
  EXPECT_EQ(ply(good.data + std::string(1, '\0')), "in.ply: byte " + std::to_string(good.data.size()) +
                                                       ": face 0: the file ends inside this face (" +
                                                       std::to_string(good.data.size() + 1) + " bytes)");
  EXPECT_EQ(ply(good.data + std::string(4, '\0') + "xy"), "in.ply: byte " + std::to_string(good.data.size() + 4) +
                                                              ": 2 bytes after the last element the header declares");
  Bytes beyond = good;
  beyond.i32(3);
  EXPECT_EQ(ply(beyond.data), "in.ply: byte " + std::to_string(good.data.size()) +
                                  ": face 0: vertex index 3 out of range (3 vertices, indices from 0)");
  Bytes negative = good;
  negative.i32(-2);
  EXPECT_EQ(ply(negative.data),
            "in.ply: byte " + std::to_string(good.data.size()) + ": face 0: negative vertex index -2");
  // A header claiming 2^60 vertices over a few bytes fails before allocating.
  EXPECT_EQ(ply("ply\nformat binary_big_endian 1.0\nelement vertex 1152921504606846976\nproperty float x\n"
                "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                "end_header\n0123456789"),
            "in.ply: byte 184: element \"vertex\" declares 1152921504606846976 instances of at least 12 bytes each, "
            "but only 10 bytes remain");
  EXPECT_EQ(ply("ply\nformat ascii 1.0\nelement vertex 1152921504606846976\nproperty float x\nproperty float y\n"
                "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n"),
            "in.ply:10: vertex 1: the file ends here (element \"vertex\" declares 1152921504606846976)");
}

// ---- Files and formats ----

TEST(MeshReaderFiles, FormatFromExtension) {
  EXPECT_EQ(mesh_format_of("a.off"), MeshFormat::off);
  EXPECT_EQ(mesh_format_of("dir/a.b.OBJ"), MeshFormat::obj);
  EXPECT_EQ(mesh_format_of("x.Stl"), MeshFormat::stl);
  EXPECT_EQ(mesh_format_of("/p/q.ply"), MeshFormat::ply);
  EXPECT_EQ(mesh_format_of("a.json"), std::nullopt);
  EXPECT_EQ(mesh_format_of("obj"), std::nullopt);
  EXPECT_EQ(mesh_format_of("a.obj/b"), std::nullopt);
}

TEST(MeshReaderFiles, ReadsFileWithStemAsName) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "mesh_readers_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "Tetra.Part.OFF").string();
  std::ofstream(path, std::ios::binary)
      << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const std::vector<PartMesh> parts = read_mesh_file(path);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].name, "Tetra.Part");
  EXPECT_EQ(parts[0].source, path);
  EXPECT_EQ(parts[0].faces.size(), 4u);
  std::filesystem::remove(path);

  for (const std::string& bad : {std::string("/nonexistent/dir/x.obj"), std::string("model.txt")}) {
    try {
      read_mesh_file(bad);
      ADD_FAILURE() << "no InputError for " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(bad + ": ", 0), 0u) << e.what();
    }
  }
}

// Invariants of every successful parse.
void expect_well_formed(const std::vector<PartMesh>& parts, const std::string& what) {
  ASSERT_FALSE(parts.empty()) << what;
  for (const PartMesh& part : parts) {
    ASSERT_FALSE(part.faces.empty()) << what;
    std::vector<bool> used(part.vertices.size(), false);
    std::size_t next_new = 0;  // first-use order
    for (const auto& face : part.faces) {
      ASSERT_GE(face.size(), 3u) << what;
      for (const std::size_t index : face) {
        ASSERT_LT(index, part.vertices.size()) << what;
        if (!used[index]) {
          ASSERT_EQ(index, next_new++) << what;
          used[index] = true;
        }
      }
    }
    ASSERT_EQ(next_new, part.vertices.size()) << what;
  }
}

// Whatever mesh files are copied into tests/data/datasets read cleanly.
TEST(MeshReaderFiles, DataSetMeshes) {
  const std::filesystem::path root = std::filesystem::path(INTERLOCK_TEST_DATA_DIR) / "datasets";
  std::size_t files = 0;
  if (std::filesystem::exists(root)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file() || !mesh_format_of(entry.path().string())) continue;
      ++files;
      expect_well_formed(read_mesh_file(entry.path().string()), entry.path().string());
    }
  }
  if (files == 0) GTEST_SKIP() << "no mesh files under " << root << " (the inline snippets cover the formats)";
}

// The TopoLite cube pieces are written with three decimals ("-0.300"): read
// exactly, every coordinate is an odd multiple of 1/10 in [-1/2, 1/2].
TEST(MeshReaderFiles, TopoLiteCubePiecesAreExact) {
  const std::string dir = std::string(INTERLOCK_TEST_DATA_DIR) + "/datasets/topolite/cube4x4x4_K9/";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is not there";
  const std::size_t face_counts[9] = {12, 14, 12, 14, 14, 14, 12, 16, 14};
  for (int k = 1; k <= 9; ++k) {
    const std::string name = "cube4x4x4_K9_part_" + std::to_string(k);
    const std::vector<PartMesh> parts = read_mesh_file(dir + name + ".obj");
    ASSERT_EQ(parts.size(), 1u) << name;
    EXPECT_EQ(parts[0].name, name);
    EXPECT_EQ(parts[0].source, dir + name + ".obj");
    EXPECT_EQ(parts[0].faces.size(), face_counts[k - 1]) << name;
    for (const Vec3& v : parts[0].vertices) {
      for (const Rational& c : v) {
        const Rational tenfold = c * Rational(10);
        EXPECT_TRUE(tenfold.is_integer() && !(tenfold / Rational(2)).is_integer() && c.abs() <= Rational(1, 2))
            << name << ": " << c;
      }
    }
  }
  const std::vector<PartMesh> first = read_mesh_file(dir + "cube4x4x4_K9_part_1.obj");
  const Vec3 first_vertex = {Rational(-3, 10), Rational(-1, 2), Rational(1, 2)};  // "v -0.300 -0.500 0.500"
  EXPECT_NE(std::find(first[0].vertices.begin(), first[0].vertices.end(), first_vertex), first[0].vertices.end());
}

// ---- Fuzzing ----

// Deterministic mutations of valid inputs: each parses (well-formed) or
// throws InputError, one line naming the source; nothing else.
void fuzz(MeshFormat format, const std::vector<std::string>& seeds, std::uint32_t seed) {
  const std::vector<std::string> tokens = {" ",
                                           "\n",
                                           "\r\n",
                                           "0",
                                           "1",
                                           "3",
                                           "-1",
                                           "-",
                                           "/",
                                           "//",
                                           "#",
                                           "\\\n",
                                           "1e400",
                                           "nan",
                                           "0.5",
                                           "99999999999999999999",
                                           "4294967295",
                                           "v",
                                           "f",
                                           "o x\n",
                                           "g",
                                           "OFF",
                                           "solid",
                                           "facet",
                                           "endsolid",
                                           "vertex",
                                           "element",
                                           "property list uchar int",
                                           "end_header\n",
                                           std::string(1, '\0'),
                                           std::string("\xFF\xFF\xFF\x7F", 4),
                                           std::string("\x00\x00\xC0\x7F", 4)};
  const std::string source = source_of(format);
  std::mt19937 rng(seed);
  std::size_t parsed = 0, rejected = 0;
  for (int iteration = 0; iteration < 2000; ++iteration) {
    std::string bytes = seeds[static_cast<std::size_t>(iteration) % seeds.size()];
    const int mutations = 1 + static_cast<int>(rng() % 3);
    for (int m = 0; m < mutations; ++m) {
      const std::size_t at = rng() % (bytes.size() + 1);
      switch (rng() % 6) {
        case 0:  // overwrite a byte (keeps the size: binary files stay binary)
        case 1:
          if (!bytes.empty()) bytes[std::min(at, bytes.size() - 1)] = static_cast<char>(rng() % 256);
          break;
        case 2:
          bytes.insert(at, tokens[rng() % tokens.size()]);
          break;
        case 3:
          bytes.erase(at, rng() % 8);
          break;
        case 4:
          bytes.insert(at, bytes.substr(at, rng() % 16));
          break;
        default:
          bytes.resize(at);
          break;
      }
    }
    try {
      expect_well_formed(parse_mesh(bytes, format, source, "stem"), "a fuzzed input");
      ++parsed;
    } catch (const InputError& e) {
      ++rejected;
      const std::string message = e.what();
      ASSERT_EQ(message.rfind(source + ":", 0), 0u) << message;
      ASSERT_EQ(message.find('\n'), std::string::npos) << message;
    } catch (const std::exception& e) {
      FAIL() << "unexpected exception " << e.what();
    }
  }
  EXPECT_GT(parsed, 50u);
  EXPECT_GT(rejected, 50u);
}

TEST(MeshReaderFuzz, Off) {
  fuzz(MeshFormat::off,
       {"OFF\n4 2 0\n0 0 0\n1 0 0\n0.5 1 0\n0 0 1\n3 0 1 2\n4 0 2 3 1 255 0 0\n",
        "COFF 3 1\n0 0 0 1 1 1 1\n1/2 0 0 1 1 1 1\n0 1e-2 0 1 1 1 1\n3 0 1 2\n"},
       11u);
}

TEST(MeshReaderFuzz, Obj) {
  fuzz(MeshFormat::obj,
       {"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\no a\nf 1 2 3\nf 1/1 2/1 4/1\no b\nf -1//2 -2//2 -3//2\ng c\nf 2/1/1 3 4\n",
        "# c\nv 0.1 0 0 1\nvn 0 0 1\ng x y\nf 1 2 \\\n3\nv 1 1 1\nv 0 1 0\nusemtl m\nf 1 2 3 4\n"},
       12u);
}

TEST(MeshReaderFuzz, Stl) {
  fuzz(MeshFormat::stl,
       {"solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
        "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid s\n",
        binary_stl("solid binary", {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 1, 0, 0.1f, 0, 1}}),
        binary_stl("plain", {{0, 0, 0, 1, 0, 0, 0, 1, 0}})},
       13u);
}

TEST(MeshReaderFuzz, Ply) {
  fuzz(MeshFormat::ply,
       {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nelement edge 1\nproperty list uchar int v\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n2 0 1\n",
        binary_ply(false), binary_ply(true)},
       14u);
}

}  // namespace
}  // namespace interlock
