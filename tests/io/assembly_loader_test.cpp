// load_assembly and parse_assembly_json: every input kind, exact values, one
// precise InputError per problem, and mutation fuzzing of the JSON formats.
#include "interlock/io/assembly_loader.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "interlock/io/mesh_readers.h"
#include "support/input_errors.h"

namespace interlock {
namespace {

const std::string kSource = "in.json";
const std::string kData = std::string(INTERLOCK_SOURCE_DIR) + "/tests/io/data/assemblies";

std::string data_path(const std::string& name) { return kData + "/" + name; }

using testing::error_of;

std::string json_error(const std::string& text) {
  return error_of([&] { parse_assembly_json(text, kSource, kData); });
}

// The message is "in.json: POINTER: ..." and contains `phrase`.
void expect_json_error(const std::string& text, const std::string& pointer, const std::string& phrase) {
  const std::string message = json_error(text);
  EXPECT_EQ(message.rfind(kSource + ": " + pointer + ": ", 0), 0u) << message << "\ninput: " << text;
  EXPECT_NE(message.find(phrase), std::string::npos) << message << "\nexpected phrase: " << phrase;
}

Vector point(std::initializer_list<Rational> xs) { return Vector(xs); }

// Six times the signed volume (divergence theorem over fan triangles):
// positive iff faces are counter-clockwise seen from outside.
Rational six_volume(const PartMesh& mesh) {
  Rational sum;
  for (const auto& face : mesh.faces) {
    for (std::size_t i = 1; i + 1 < face.size(); ++i)
      sum += dot(mesh.vertices[face[0]], cross(mesh.vertices[face[i]], mesh.vertices[face[i + 1]]));
  }
  return sum;
}

// ---------------------------------------------------------------- COMPAS

TEST(AssemblyLoaderCompas, NewerLayoutInKeyOrderWithSupports) {
  const Assembly a = load_assembly(data_path("compas_blocks.json"));
  EXPECT_EQ(a.ambient, 3);
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "2");  // numeric order of node keys, not byte order
  EXPECT_EQ(a.parts[1].name, "10");
  EXPECT_EQ(a.parts[0].source, data_path("compas_blocks.json") + " (node 2)");
  EXPECT_EQ(a.fixed, std::vector<std::string>{"10"});
  EXPECT_EQ(a.notes, (std::vector<Note>{Note::on_names(Note::Kind::compas_supports, {"10"}),
                                        Note::on_names(Note::Kind::compas_skipped_nodes, {"7"})}));

  const PartMesh& top = a.parts[0];
  ASSERT_EQ(top.vertices.size(), 8u);
  EXPECT_EQ(top.vertices[6], (Vec3{1, 1, Rational(5, 2)}));  // 2.5 read exactly
  EXPECT_EQ(top.vertices[7], (Vec3{0, 1, Rational(5, 2)}));  // vertex key "10" after "6", not after "1"
  EXPECT_EQ(top.faces[1], (std::vector<std::size_t>{4, 5, 6, 7}));
  EXPECT_EQ(a.parts[1].vertices.size(), 8u);  // its vertex "8" is on no face
  ASSERT_EQ(top.faces.size(), 6u);
  EXPECT_EQ(top.faces[5], (std::vector<std::size_t>{1, 2, 6, 5}));  // face "10" comes last
  // [0, 1]^2 x [1, 5/2] has volume 3/2; positive: COMPAS faces are counter-clockwise from outside.
  EXPECT_EQ(six_volume(top), Rational(9));
  EXPECT_EQ(six_volume(a.parts[1]), Rational(6));
}

TEST(AssemblyLoaderCompas, OlderLayoutWithDefaultAttributes) {
  const Assembly a = load_assembly(data_path("compas_network.json"));
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "0");
  // Node 0 has no "is_support": the network default (dna) says true; node 1 says false.
  EXPECT_EQ(a.fixed, std::vector<std::string>{"0"});
  // Vertex 0 has no "z": the mesh default (dva) 0 applies. 0.25 is exactly 1/4.
  EXPECT_EQ(a.parts[0].vertices[0], (Vec3{0, Rational(-1, 4), 0}));
  EXPECT_EQ(a.parts[1].vertices[4], (Vec3{0, Rational(-1, 4), Rational(1, 2)}));
  // The wall data set's brick, [0, 1] x [-1/4, 1/4] x [0, 1/4]: volume 1/8, faces outward.
  EXPECT_EQ(six_volume(a.parts[0]), Rational(3, 4));
  EXPECT_EQ(six_volume(a.parts[1]), Rational(3, 4));
}

// An older-layout document with one node whose block mesh is `mesh`.
std::string network_with_mesh(const std::string& mesh, const std::string& node_extra = "") {
  return R"({"node": {"0": {)" + node_extra + R"("block": {"value": )" + mesh + "}}}}";
}
const std::string kTriangleVertices = R"("vertex": {"0": {"x": 0, "y": 0, "z": 0}, "1": {"x": 1, "y": 0, "z": 0},
                                                   "2": {"x": 0, "y": 1, "z": 0}})";

TEST(AssemblyLoaderCompas, Errors) {
  const std::string m = "/node/0/block/value";
  expect_json_error(R"({"dtype": "compas_assembly.datastructures/Assembly", "data": {}})", "/data",
                    "missing key \"graph\"");
  expect_json_error(
      R"({"dtype": "compas_assembly.datastructures/Assembly", "data": {"graph": {"data": {"node": []}}}})",
      "/data/graph/data/node", "expected an object");
  expect_json_error(R"({"node": {"0": {"block": {"mesh": {}}}}})", "/node/0/block",
                    "missing key \"data\" (the block's mesh; older files call it \"value\")");
  expect_json_error(R"({"node": {"0": {"block": 3}}})", "/node/0/block", "expected a block (an object) or null");
  expect_json_error(R"({"node": {"0": {"block": null}, "1": {}}})", "/node", "no node has a block");
  expect_json_error(network_with_mesh(R"({"face": {"0": [0, 1, 2]}})"), m, "missing key \"vertex\"");
  expect_json_error(network_with_mesh(R"({"vertex": {"a": {"x": 0, "y": 0, "z": 0}}, "face": {}})"), m + "/vertex/a",
                    "vertex key \"a\" is not an integer");
  expect_json_error(network_with_mesh(R"({"vertex": {"0": {"x": 0, "y": 0}}, "face": {}})"), m + "/vertex/0",
                    "missing coordinate \"z\" (and no default vertex attribute)");
  expect_json_error(network_with_mesh(R"({"vertex": {"0": {"x": null, "y": 0, "z": 0}}, "face": {}})"),
                    m + "/vertex/0/x", "expected a number");
  expect_json_error(network_with_mesh(R"({"vertex": {"0": {"x": "1/0", "y": 0, "z": 0}}, "face": {}})"),
                    m + "/vertex/0/x", "zero denominator");
  expect_json_error(network_with_mesh("{" + kTriangleVertices + R"(, "face": {}})"), m + "/face", "no faces");
  expect_json_error(network_with_mesh("{" + kTriangleVertices + R"(, "face": {"0": [0, 1]}})"), m + "/face/0",
                    "2 vertices; a face needs at least 3");
  expect_json_error(network_with_mesh("{" + kTriangleVertices + R"(, "face": {"0": [0, 1, 9]}})"), m + "/face/0/2",
                    "unknown vertex 9");
  expect_json_error(network_with_mesh("{" + kTriangleVertices + R"(, "face": {"0": [0, "a", 2]}})"), m + "/face/0/1",
                    "expected a vertex key (an integer), got the string \"a\"");
  expect_json_error(
      network_with_mesh("{" + kTriangleVertices + R"(, "face": {"0": [0, 1, 2]}})", R"("is_support": 1, )"),
      "/node/0/is_support", "expected true or false, got the number 1");
}

// ---------------------------------------------------------------- polygons

TEST(AssemblyLoaderPolygons, FileWithRepeatsAndClockwiseReversed) {
  const Assembly a = load_assembly(data_path("polygons.json"));
  EXPECT_EQ(a.ambient, 2);
  EXPECT_TRUE(a.parts.empty());
  ASSERT_EQ(a.polygons.size(), 2u);
  const PolygonPart& square = a.polygons[0];
  EXPECT_EQ(square.name, "square");
  // The repeated (0, 0) is dropped and the clockwise order reversed.
  EXPECT_EQ(square.boundary, (std::vector<Vector>{point({1, 0}), point({1, 1}), point({0, 1}), point({0, 0})}));
  EXPECT_EQ(a.polygons[1].boundary,
            (std::vector<Vector>{point({0, 1}), point({1, 1}), point({Rational(1, 2), Rational(3, 2)})}));
  // Nothing about the counter-clockwise roof.
  EXPECT_EQ(a.notes, (std::vector<Note>{Note::on_part(Note::Kind::repeated_points, "square", 1),
                                        Note::on_part(Note::Kind::clockwise_polygon, "square")}));
  EXPECT_EQ(a.fixed, std::vector<std::string>{"square"});
}

std::string polygons_doc(const std::string& parts, const std::string& extra = "") {
  return R"({"format": "interlock-polygons/1", "parts": )" + parts + extra + "}";
}
std::string one_polygon(const std::string& points) {
  return polygons_doc(R"([{"name": "a", "polygon": )" + points + "}]");
}

TEST(AssemblyLoaderPolygons, GroupsAndCollinearCorners) {
  const Assembly a = parse_assembly_json(polygons_doc(R"([{"name": "a", "polygon": [[0, 0], [1, 0], [2, 0], [2, 1]]},
                        {"name": "b", "polygon": [[3, 0], [4, 0], [4, 1]]},
                        {"name": "c", "polygon": [[5, 0], [6, 0], [6, 1]]}])",
                                                      R"(, "groups": [["a", "c"]], "fixed": ["b"])"),
                                         kSource, "");
  ASSERT_EQ(a.polygons.size(), 3u);
  EXPECT_EQ(a.polygons[0].boundary.size(), 4u);  // (1, 0) on a straight edge is kept
  EXPECT_EQ(a.groups, (std::vector<std::vector<std::string>>{{"a", "c"}}));
  EXPECT_EQ(a.fixed, std::vector<std::string>{"b"});
  EXPECT_TRUE(a.notes.empty());
}

TEST(AssemblyLoaderPolygons, NotSimple) {
  expect_json_error(one_polygon(R"([[1, 0], ["1/2", -1], ["1/2", 1], [0, 0]])"), "/parts/0/polygon",
                    "not simple: edges 1 and 3 cross at (1/2, 0)");
  expect_json_error(one_polygon("[[0, 0], [4, 0], [0, 2], [4, 4], [0, 4]]"), "/parts/0/polygon",
                    "not simple: edges 1 and 4 touch at (0, 2)");
  expect_json_error(one_polygon("[[0, 0], [2, 0], [2, -1], [4, -1], [3, 0], [1, 0], [1, 1], [0, 1]]"),
                    "/parts/0/polygon", "not simple: edges 0 and 4 overlap from (1, 0) to (2, 0)");
  // Zero area: the boundary runs back along itself.
  expect_json_error(one_polygon("[[0, 0], [1, 0], [2, 0]]"), "/parts/0/polygon",
                    "not simple: edges 1 and 2 overlap (the boundary turns back at (2, 0))");
  // A repeated corner that is not consecutive is a touching point; edge
  // numbers are the file's even after a dropped repeat.
  expect_json_error(one_polygon("[[0, 0], [0, 0], [2, 0], [1, 1], [2, 2], [0, 2], [1, 1]]"), "/parts/0/polygon",
                    "not simple: edges 2 and 5 touch at (1, 1)");
}

TEST(AssemblyLoaderPolygons, Errors) {
  expect_json_error(one_polygon("[[0, 0], [1, 0]]"), "/parts/0/polygon", "2 points; a polygon needs at least 3");
  expect_json_error(one_polygon("[[0, 0], [1, 0], [1, 0], [0, 0]]"), "/parts/0/polygon",
                    "only 2 distinct points once consecutive repeats are dropped");
  expect_json_error(one_polygon("[[0, 0], [1, 0, 0], [1, 1]]"), "/parts/0/polygon/1",
                    "3 coordinates; a planar point has 2");
  expect_json_error(one_polygon(R"([[0, 0], [1, "x"], [1, 1]])"), "/parts/0/polygon/1/1", "malformed number \"x\"");
  expect_json_error(one_polygon("{}"), "/parts/0/polygon", "expected an array of points [x, y], got an object");
  expect_json_error(polygons_doc(R"([{"name": "a", "points": []}])"), "/parts/0/points",
                    "unknown key \"points\" in a part (allowed keys: name, polygon)");
  expect_json_error(polygons_doc(R"([{"name": "a"}])"), "/parts/0", "missing key \"polygon\"");
  expect_json_error(polygons_doc("[]"), "/parts", "no parts");
  expect_json_error(polygons_doc(R"([{"name": "a", "polygon": [[0, 0], [1, 0], [0, 1]]},
                                     {"name": "a", "polygon": [[0, 0], [1, 0], [0, 1]]}])"),
                    "/parts/1/name", "duplicate part name \"a\" (also /parts/0)");
  expect_json_error(polygons_doc(R"([{"name": "a", "polygon": [[0, 0], [1, 0], [0, 1]]}])", R"(, "dimension": 2)"),
                    "/dimension", "unknown key \"dimension\" in an interlock-polygons/1 file");
}

// ------------------------------------------------- manifest, groups, fixed

std::string manifest(const std::string& parts, const std::string& extra = "") {
  return R"({"format": "interlock-assembly/1", "parts": )" + parts + extra + "}";
}
std::string cube_part(const std::string& name, const std::string& members = "") {
  return R"({"name": ")" + name + R"(", "file": "dir_blocks/a.off")" + members + "}";
}
const std::string kTwoCubes = "[" + cube_part("a") + ", " + cube_part("b") + "]";

std::vector<Vec3> cube_vertices() { return read_mesh_file(data_path("dir_blocks/a.off")).at(0).vertices; }

TEST(AssemblyLoaderManifest, RationalTransformAppliedExactly) {
  const Assembly a = parse_assembly_json(
      manifest("[" + cube_part("box", R"(, "transform": [[1, 0, 0, "1/3"], [0, "2", 0, 0], [0, 0, 1, -0.5]])") + "]"),
      kSource, kData);
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_EQ(a.parts[0].name, "box");
  const std::vector<Vec3> original = cube_vertices();
  ASSERT_EQ(a.parts[0].vertices.size(), original.size());
  for (std::size_t i = 0; i < original.size(); ++i) {
    const Vec3& x = original[i];
    EXPECT_EQ(a.parts[0].vertices[i], (Vec3{x[0] + Rational(1, 3), 2 * x[1], x[2] - Rational(1, 2)}));
  }
  EXPECT_EQ(six_volume(a.parts[0]), Rational(12));  // det R = 2
  EXPECT_TRUE(a.notes.empty());
}

TEST(AssemblyLoaderManifest, ReflectionReversesFaces) {
  const Assembly plain = parse_assembly_json(manifest("[" + cube_part("box") + "]"), kSource, kData);
  const Assembly a = parse_assembly_json(
      manifest("[" + cube_part("box", R"(, "transform": [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])") + "]"), kSource,
      kData);
  const PartMesh& mirrored = a.parts.at(0);
  ASSERT_EQ(mirrored.vertices.size(), plain.parts[0].vertices.size());
  for (std::size_t i = 0; i < mirrored.vertices.size(); ++i) {
    const Vec3& x = plain.parts[0].vertices[i];
    EXPECT_EQ(mirrored.vertices[i], (Vec3{-x[0], x[1], x[2]}));
  }
  ASSERT_EQ(mirrored.faces.size(), plain.parts[0].faces.size());
  for (std::size_t f = 0; f < mirrored.faces.size(); ++f)
    EXPECT_EQ(mirrored.faces[f],
              std::vector<std::size_t>(plain.parts[0].faces[f].rbegin(), plain.parts[0].faces[f].rend()));
  EXPECT_EQ(six_volume(mirrored), Rational(6));  // still outward
  ASSERT_EQ(a.notes.size(), 1u);
  EXPECT_EQ(a.notes[0].kind, Note::Kind::reflecting_transform);
  EXPECT_EQ(a.notes[0].part, "box");
  EXPECT_EQ(a.notes[0].value, Rational(-1));
}

TEST(AssemblyLoaderManifest, FourByFourTransformAndObjectSelection) {
  const Assembly a = parse_assembly_json(manifest(R"([{"name": "p", "file": "dir_blocks/c.obj", "object": "peg",
                    "transform": [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 5], ["0", "0", "0", "1"]]}])"),
                                         kSource, kData);
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_EQ(a.parts[0].name, "p");
  // peg's corners (2, 0, 0) and (2, 0, 1/2) rotated a quarter turn about z and lifted by 5.
  const std::vector<Vec3>& v = a.parts[0].vertices;
  EXPECT_NE(std::find(v.begin(), v.end(), (Vec3{0, 2, 5})), v.end());
  EXPECT_NE(std::find(v.begin(), v.end(), (Vec3{0, 2, Rational(11, 2)})), v.end());
  EXPECT_EQ(six_volume(a.parts[0]), Rational(1, 2));
}

TEST(AssemblyLoaderManifest, FileRelativeToManifestWithGroupsAndFixed) {
  const Assembly a = load_assembly(data_path("manifest.json"));
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "box");
  EXPECT_EQ(a.parts[1].name, "cap");
  EXPECT_EQ(six_volume(a.parts[1]), Rational(1));
  EXPECT_EQ(a.fixed, std::vector<std::string>{"box"});

  const Assembly g =
      parse_assembly_json(manifest("[" + cube_part("a") + ", " + cube_part("b") + ", " + cube_part("c") + "]",
                                   R"(, "groups": [["a", "b"], ["c"]], "fixed": ["c", "a"])"),
                          kSource, kData);
  EXPECT_EQ(g.groups, (std::vector<std::vector<std::string>>{{"a", "b"}, {"c"}}));
  EXPECT_EQ(g.fixed, (std::vector<std::string>{"c", "a"}));
}

TEST(AssemblyLoaderManifest, EntryErrors) {
  expect_json_error(manifest(kTwoCubes, R"(, "extra": 1)"), "/extra",
                    "unknown key \"extra\" in an interlock-assembly/1 file (allowed keys: format, description, parts, "
                    "groups, fixed)");
  expect_json_error(manifest("[" + cube_part("a", R"(, "transfrom": [])") + "]"), "/parts/0/transfrom",
                    "unknown key \"transfrom\" in a part (allowed keys: name, file, object, transform)");
  expect_json_error(manifest("[]"), "/parts", "no parts");
  expect_json_error(manifest("{}"), "/parts", "expected an array of parts");
  expect_json_error(manifest(R"([{"file": "dir_blocks/a.off"}])"), "/parts/0", "missing key \"name\"");
  expect_json_error(manifest(R"([{"name": "", "file": "dir_blocks/a.off"}])"), "/parts/0/name", "empty part name");
  expect_json_error(manifest(R"([{"name": 3, "file": "dir_blocks/a.off"}])"), "/parts/0/name",
                    "expected a part name (a string), got the number 3");
  expect_json_error(manifest(kTwoCubes.substr(0, kTwoCubes.size() - 1) + ", " + cube_part("a") + "]"), "/parts/2/name",
                    "duplicate part name \"a\" (also /parts/0)");
  expect_json_error(manifest(R"([{"name": "a"}])"), "/parts/0", "missing key \"file\"");
  expect_json_error(manifest(R"([{"name": "a", "file": "dir_blocks/readme.txt"}])"), "/parts/0/file",
                    "\"dir_blocks/readme.txt\" has no mesh extension");
  expect_json_error(manifest(R"([{"name": "a", "file": "missing.off"}])"), "/parts/0/file", kData + "/missing.off: ");
  expect_json_error(manifest(R"([{"name": "a", "file": "dir_blocks/c.obj"}])"), "/parts/0/file",
                    "has 2 objects (\"lid\", \"peg\"); select one with \"object\"");
  expect_json_error(manifest(R"([{"name": "a", "file": "dir_blocks/c.obj", "object": "cap"}])"), "/parts/0/object",
                    "no object \"cap\" in " + kData + "/dir_blocks/c.obj (objects: \"lid\", \"peg\")");
}

TEST(AssemblyLoaderManifest, TransformErrors) {
  const auto with = [](const std::string& transform) {
    return manifest("[" + cube_part("a", R"(, "transform": )" + transform) + "]");
  };
  expect_json_error(with("[[1, 0, 0, 0], [0, 1, 0, 0]]"), "/parts/0/transform", "2 rows; expected a transform");
  expect_json_error(with("[[1, 0, 0, 0], [0, 1, 0], [0, 0, 1, 0]]"), "/parts/0/transform/1",
                    "3 numbers; a transform row has 4");
  expect_json_error(with(R"([[1, 0, 0, "1/0"], [0, 1, 0, 0], [0, 0, 1, 0]])"), "/parts/0/transform/0/3",
                    "malformed number \"1/0\"");
  expect_json_error(with("[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]]"), "/parts/0/transform/3",
                    "the last row of a 4x4 transform must be [0, 0, 0, 1]");
  expect_json_error(with(R"([[1, 2, 3, 0], [2, 4, 6, 0], [0, 0, "1/7", 0]])"), "/parts/0/transform",
                    "singular linear part (det R = 0)");
  expect_json_error(with("{}"), "/parts/0/transform", "expected a transform");
}

TEST(AssemblyLoaderManifest, GroupAndFixedErrors) {
  expect_json_error(manifest(kTwoCubes, R"(, "groups": [["a", "zz"]])"), "/groups/0/1",
                    "unknown part \"zz\" (not a part in /parts)");
  expect_json_error(manifest(kTwoCubes, R"(, "groups": [["a"], ["b", "a"]])"), "/groups/1/1",
                    "part \"a\" is already in a group (at /groups/0/0); a part may be in at most one group");
  expect_json_error(manifest(kTwoCubes, R"(, "groups": [["a", "a"]])"), "/groups/0/1", "already in a group");
  expect_json_error(manifest(kTwoCubes, R"(, "groups": [[]])"), "/groups/0", "empty group");
  expect_json_error(manifest(kTwoCubes, R"(, "groups": ["a"])"), "/groups/0", "expected a group");
  expect_json_error(manifest(kTwoCubes, R"(, "fixed": ["b", "q"])"), "/fixed/1", "unknown part \"q\"");
  expect_json_error(manifest(kTwoCubes, R"(, "fixed": ["b", "b"])"), "/fixed/1",
                    "part \"b\" is listed twice (also /fixed/0)");
  expect_json_error(manifest(kTwoCubes, R"(, "fixed": "b")"), "/fixed", "expected an array of part names");
}

// ---------------------------------------------------------------- dispatch

TEST(AssemblyLoaderDispatch, JsonKinds) {
  expect_json_error("[1]", "/", "expected an assembly (a JSON object), got an array");
  expect_json_error(R"({"format": 1})", "/format", "expected a format name (a string), got the number 1");
  expect_json_error(R"({"format": "interlock-contacts/1"})", "/format",
                    "unsupported format \"interlock-contacts/1\" (interlock-contacts/1 files are read by `interlock "
                    "partition`); expected \"format\": \"interlock-assembly/1\"");
  expect_json_error(R"({"dtype": "compas.datastructures/Mesh"})", "/dtype",
                    "unsupported COMPAS data type the string \"compas.datastructures/Mesh\"");
  expect_json_error(R"({"parts": []})", "/", "not an assembly: no \"format\", \"dtype\" or \"node\" key");
  EXPECT_EQ(json_error("{").rfind(kSource + ": invalid JSON at line 1, column 2", 0), 0u);
}

TEST(AssemblyLoaderDispatch, PathKinds) {
  EXPECT_EQ(error_of([] { load_assembly("puzzle.PUZ"); }),
            "puzzle.PUZ: a voxel puzzle; .puz files are read by the voxel reader (`interlock solve`), not as a mesh "
            "assembly");
  const std::string readme = data_path("dir_blocks/readme.txt");
  EXPECT_EQ(error_of([&] { load_assembly(readme); }),
            readme +
                ": unsupported input; expected a directory of mesh files, a mesh file (.off, .obj, .stl, .ply), "
                "or a .json assembly (interlock-assembly/1 manifest, interlock-polygons/1, COMPAS assembly)");
  EXPECT_EQ(error_of([] { load_assembly("no/such/thing"); }), "no/such/thing: no such file or directory");
  EXPECT_EQ(error_of([] { load_assembly("no/such/file.json"); }).rfind("no/such/file.json: cannot read file", 0), 0u);
}

// ------------------------------------------------- directories, mesh files

TEST(AssemblyLoaderDirectory, MeshFilesInByteOrder) {
  const Assembly a = load_assembly(data_path("dir_blocks"));
  ASSERT_EQ(a.parts.size(), 4u);
  // "B.OFF" < "a.off" < "c.obj" in byte order; c.obj has two objects.
  EXPECT_EQ(a.parts[0].name, "B");
  EXPECT_EQ(a.parts[1].name, "a");
  EXPECT_EQ(a.parts[2].name, "lid");
  EXPECT_EQ(a.parts[3].name, "peg");
  EXPECT_EQ(a.parts[0].vertices[3], (Vec3{0, 0, Rational(-1, 2)}));
  EXPECT_EQ(six_volume(a.parts[0]), Rational(1, 2));
  EXPECT_EQ(a.parts[1].vertices.size(), 8u);
  EXPECT_EQ(a.parts[1].faces.size(), 6u);
  EXPECT_EQ(a.notes, std::vector<Note>{Note::on_names(Note::Kind::ignored_files, {"c.mtl", "readme.txt"})});
}

TEST(AssemblyLoaderDirectory, Errors) {
  const std::string duplicate = data_path("dir_duplicate");
  const std::string message = error_of([&] { load_assembly(duplicate); });
  EXPECT_EQ(message.rfind(duplicate + ": duplicate part name \"a\" (from " + duplicate + "/a.obj", 0), 0u) << message;
  EXPECT_NE(message.find(" and " + duplicate + "/a.off"), std::string::npos) << message;

  const std::string empty = data_path("dir_no_meshes");
  EXPECT_EQ(error_of([&] { load_assembly(empty); }),
            empty +
                ": no mesh files (.off, .obj, .stl, .ply) in the directory (1 file without a mesh extension: "
                "notes.txt)");
}

// A fresh directory under the system's temporary one, removed at the end.
class ScratchDirectory {
 public:
  explicit ScratchDirectory(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("interlock_loader_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() { std::filesystem::remove_all(path_); }
  std::string path() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  void copy(const std::string& from, const std::string& name) const { std::filesystem::copy_file(from, path_ / name); }
  void link(const std::string& target, const std::string& name) const {
    std::filesystem::create_symlink(target, path_ / name);
  }

 private:
  std::filesystem::path path_;
};

// A dangling lid.off used to be skipped without a word (another answer).
TEST(AssemblyLoaderDirectory, DanglingSymlinkLidIsAnError) {
  const ScratchDirectory dir("dangling");
  dir.copy(data_path("dir_blocks/a.off"), "box.off");
  dir.link("missing.off", "lid.off");
  EXPECT_EQ(error_of([&] { load_assembly(dir.path()); }),
            dir.file("lid.off") + ": dangling symbolic link (its target missing.off does not exist)");
}

TEST(AssemblyLoaderDirectory, SymlinkLoopIsAnError) {
  const ScratchDirectory dir("loop");
  dir.copy(data_path("dir_blocks/a.off"), "box.off");
  dir.link("ring.obj", "ring.obj");
  EXPECT_EQ(error_of([&] { load_assembly(dir.path()); }),
            dir.file("ring.obj") + ": symbolic link loop (the link to ring.obj never reaches a file)");
}

TEST(AssemblyLoaderDirectory, LinksThatAreNotMeshesAreNotedAndGoodLinksRead) {
  const ScratchDirectory dir("links");
  dir.copy(data_path("dir_blocks/a.off"), "box.off");
  dir.link("box.off", "copy.off");
  dir.link("nowhere", "notes.txt");
  const Assembly a = load_assembly(dir.path());
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[1].name, "copy");
  EXPECT_EQ(a.notes, std::vector<Note>{Note::on_names(Note::Kind::ignored_files, {"notes.txt"})});
}

TEST(AssemblyLoaderMeshFile, TwoSolidsInOneStlAreTwoPartsWithANote) {
  const ScratchDirectory dir("solids");
  const std::string facet = "facet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 endloop endfacet\n";
  std::FILE* file = std::fopen(dir.file("pair.stl").c_str(), "w");
  ASSERT_NE(file, nullptr);
  std::fputs(("solid a\n" + facet + "endsolid\nsolid b\n" + facet + "endsolid\n").c_str(), file);
  std::fclose(file);
  const Assembly a = load_assembly(dir.file("pair.stl"));
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "a");
  EXPECT_EQ(a.parts[1].name, "b");
  EXPECT_EQ(a.notes, std::vector<Note>{Note::on_names(Note::Kind::stl_solids, {"a", "b"}, dir.file("pair.stl"))});
}

// A part made of two cubes used to be taken as one body without a word.
TEST(AssemblyLoaderMeshFile, TwoShellsInOnePartAreNoted) {
  const ScratchDirectory dir("shells");
  std::string off = "OFF\n16 12 0\n";
  for (const int x0 : {0, 2})
    for (const char* corner : {"0 0 0", "1 0 0", "1 1 0", "0 1 0", "0 0 1", "1 0 1", "1 1 1", "0 1 1"})
      off += std::to_string(x0 + (corner[0] - '0')) + std::string(corner + 1) + "\n";
  for (const int base : {0, 8})
    for (const std::array<int, 4>& q : std::vector<std::array<int, 4>>{
             {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}})
      off += "4 " + std::to_string(base + q[0]) + " " + std::to_string(base + q[1]) + " " +
             std::to_string(base + q[2]) + " " + std::to_string(base + q[3]) + "\n";
  std::FILE* file = std::fopen(dir.file("twins.off").c_str(), "w");
  ASSERT_NE(file, nullptr);
  std::fputs(off.c_str(), file);
  std::fclose(file);
  EXPECT_EQ(load_assembly(dir.file("twins.off")).notes,
            std::vector<Note>{Note::on_part(Note::Kind::disconnected_shells, "twins", 2)});
  // One cube is one shell.
  EXPECT_TRUE(load_assembly(data_path("dir_blocks/a.off")).notes.empty());
}

TEST(AssemblyLoaderDirectory, ADirectoryWithItsManifestIsReadAsTheManifest) {
  // The stack's unit cube is placed twice by transforms: read as loose
  // files, the directory would put it inside the base.
  const std::string directory = std::string(INTERLOCK_SOURCE_DIR) + "/examples/meshes/stack";
  const Assembly from_directory = load_assembly(directory);
  const Assembly from_manifest = load_assembly(directory + "/assembly.json");
  ASSERT_EQ(from_directory.parts.size(), from_manifest.parts.size());
  for (std::size_t i = 0; i < from_manifest.parts.size(); ++i) {
    EXPECT_EQ(from_directory.parts[i].name, from_manifest.parts[i].name);
    EXPECT_EQ(from_directory.parts[i].vertices, from_manifest.parts[i].vertices);
  }
  ASSERT_FALSE(from_directory.notes.empty());
  EXPECT_EQ(from_directory.notes.front(), Note::on_file(Note::Kind::directory_manifest, directory + "/assembly.json"));
}

TEST(AssemblyLoaderMeshFile, EachObjectAPart) {
  const Assembly a = load_assembly(data_path("dir_blocks/c.obj"));
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "lid");
  EXPECT_EQ(a.parts[1].name, "peg");
  EXPECT_EQ(six_volume(a.parts[0]), Rational(1));
  EXPECT_TRUE(a.notes.empty());
}

// ---------------------------------------------------------------- fuzzing

const std::string kManifestSeed = R"({"format": "interlock-assembly/1", "description": "seed",
  "parts": [{"name": "a", "file": "dir_blocks/a.off", "transform": [[1, 0, 0, "1/2"], [0, -1, 0, 0], [0, 0, 1, 2.5]]},
            {"name": "b", "file": "dir_blocks/c.obj", "object": "peg"},
            {"name": "c", "file": "dir_blocks/B.OFF", "transform": [[0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}],
  "groups": [["a", "b"]], "fixed": ["c"]})";
const std::string kPolygonsSeed = R"({"format": "interlock-polygons/1",
  "parts": [{"name": "a", "polygon": [[0, 0], [0, 1], [1, 1], [1, 0], [0, 0]]},
            {"name": "b", "polygon": [["1/2", 1], [2, 1], [2, "3/2"], [1, 2], ["1/2", "3/2"]]},
            {"name": "c", "polygon": [[3, 0], [4, 0], [4, 0.25]]}],
  "groups": [["a", "c"]], "fixed": ["b"]})";

// Seeded damage: bytes of the text, or values and keys of its DOM.
class Mutator {
 public:
  explicit Mutator(std::uint32_t seed) : rng_(seed) {}

  std::string mutate(const std::string& seed) {
    if (below(2) == 0) {
      std::string text = seed;
      for (std::size_t steps = 1 + below(3); steps > 0; --steps) damage_bytes(text);
      return text;
    }
    nlohmann::json doc = nlohmann::json::parse(seed);
    for (std::size_t steps = 1 + below(3); steps > 0; --steps) damage_dom(doc);
    return doc.dump();
  }

 private:
  std::size_t below(std::size_t n) { return n == 0 ? 0 : rng_() % n; }

  void damage_bytes(std::string& text) {
    static const std::vector<std::string> tokens = {"{",  "}",   "[",    "]",     ",",      ":",     "\"",  "0",
                                                    "-1", "1/0", "null", "\"a\"", "[0, 0]", "1e400", "\xFF"};
    const std::size_t at = below(text.size() + 1);
    switch (below(4)) {
      case 0:
        if (!text.empty()) text[below(text.size())] = static_cast<char>(below(256));
        break;
      case 1:
        text.erase(at, 1 + below(6));
        break;
      case 2:
        text.insert(at, tokens[below(tokens.size())]);
        break;
      default:
        text.insert(below(text.size() + 1), text.substr(at, 1 + below(30)));
        break;
    }
  }

  nlohmann::json random_value() {
    static const std::vector<nlohmann::json> pool = {nullptr,
                                                     true,
                                                     0,
                                                     1,
                                                     -2,
                                                     0.5,
                                                     "1/3",
                                                     "1/0",
                                                     "",
                                                     "a",
                                                     "b",
                                                     "c",
                                                     "x",
                                                     "dir_blocks/a.off",
                                                     "dir_blocks/c.obj",
                                                     "lid",
                                                     "interlock-assembly/1",
                                                     "interlock-polygons/1",
                                                     nlohmann::json::array(),
                                                     nlohmann::json::object(),
                                                     {0, 0},
                                                     {1, 0, 0, 0},
                                                     {{0, 0}, {1, 0}, {0, 1}},
                                                     {{1, 0}, {0, 0}, {1, 1}, {0, 1}},
                                                     {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}},
                                                     {"a", "a"}};
    return pool[below(pool.size())];
  }

  void collect(nlohmann::json& node, std::vector<nlohmann::json*>& out) {
    out.push_back(&node);
    if (node.is_structured())
      for (auto& child : node) collect(child, out);
  }

  void damage_dom(nlohmann::json& doc) {
    static const std::vector<std::string> keys = {"format",    "parts",   "name",   "file",  "object",
                                                  "transform", "polygon", "groups", "fixed", "extra"};
    std::vector<nlohmann::json*> nodes;
    collect(doc, nodes);
    nlohmann::json& node = *nodes[below(nodes.size())];
    if (!node.is_structured() || node.empty() || below(3) == 0) {
      node = random_value();
    } else if (node.is_array()) {
      if (below(2) == 0) {
        node.erase(below(node.size()));
      } else {
        node.push_back(below(2) == 0 ? node[below(node.size())] : random_value());
      }
    } else {
      auto it = std::next(node.begin(), static_cast<std::ptrdiff_t>(below(node.size())));
      if (below(2) == 0) {
        node.erase(it);
      } else {
        node[keys[below(keys.size())]] = random_value();
      }
    }
  }

  std::mt19937 rng_;
};

struct Tally {
  std::size_t accepted = 0;
  std::size_t rejected = 0;
};

Tally fuzz(const std::string& seed, std::uint32_t rng_seed) {
  Mutator mutator(rng_seed);
  Tally tally;
  for (int i = 0; i < 1000; ++i) {
    const std::string input = mutator.mutate(seed);
    try {
      const Assembly a = parse_assembly_json(input, kSource, kData);
      EXPECT_FALSE(a.parts.empty() && a.polygons.empty()) << input;
      for (const PolygonPart& p : a.polygons) EXPECT_GE(p.boundary.size(), 3u) << input;
      ++tally.accepted;
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(kSource + ": ", 0), 0u) << message << "\ninput: " << input;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      ++tally.rejected;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what() << "\ninput: " << input;
      return tally;
    }
  }
  return tally;
}

TEST(AssemblyLoaderFuzz, SeedsAreValid) {
  EXPECT_EQ(parse_assembly_json(kManifestSeed, kSource, kData).parts.size(), 3u);
  EXPECT_EQ(parse_assembly_json(kPolygonsSeed, kSource, kData).polygons.size(), 3u);
}

TEST(AssemblyLoaderFuzz, ManifestMutants) {
  const Tally t = fuzz(kManifestSeed, 31u);
  EXPECT_GT(t.accepted, 0u);
  EXPECT_GT(t.rejected, 0u);
  std::printf("manifest: %zu accepted, %zu rejected\n", t.accepted, t.rejected);
}

TEST(AssemblyLoaderFuzz, PolygonMutants) {
  const Tally t = fuzz(kPolygonsSeed, 47u);
  EXPECT_GT(t.accepted, 0u);
  EXPECT_GT(t.rejected, 0u);
  std::printf("polygons: %zu accepted, %zu rejected\n", t.accepted, t.rejected);
}

}  // namespace
}  // namespace interlock
