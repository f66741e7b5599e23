#include "interlock/io/writers.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "interlock/io/assembly_loader.h"
#include "interlock/io/input_files.h"
#include "interlock/io/mesh_readers.h"
#include "interlock/kernel/parse_number.h"

namespace interlock {
namespace {

Vec3 point(const char* x, const char* y, const char* z) { return {parse_number(x), parse_number(y), parse_number(z)}; }

// A tetrahedron with non-integer coordinates, its vertices in the order
// the faces first use them (as the readers return them).
PartMesh tetrahedron(const std::string& name, const char* shift) {
  PartMesh m;
  m.name = name;
  m.vertices = {point(shift, "0", "0"), point("1/3", "1", "0"), point("1", "0", "0"), point("0", "0", "-7/2")};
  m.faces = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  return m;
}

void expect_same_mesh(const PartMesh& read, const PartMesh& written) {
  EXPECT_EQ(read.vertices, written.vertices);
  EXPECT_EQ(read.faces, written.faces);
}

TEST(Writers, EveryMeshFormatReadsBackExactly) {
  const PartMesh m = tetrahedron("tet", "-1/10");
  for (const MeshFormat format : {MeshFormat::off, MeshFormat::ply, MeshFormat::stl}) {
    const std::string text = format == MeshFormat::off   ? off_text(m, "a comment")
                             : format == MeshFormat::ply ? ply_text(m, "a comment")
                                                         : stl_text(m);
    const std::vector<PartMesh> read = parse_mesh(text, format, "t", "tet");
    ASSERT_EQ(read.size(), 1u) << text;
    EXPECT_EQ(read[0].name, "tet");
    expect_same_mesh(read[0], m);
  }
}

TEST(Writers, ObjWritesOneObjectPerPart) {
  const std::vector<PartMesh> parts = {tetrahedron("a", "0"), tetrahedron("b b", "5")};
  const std::vector<PartMesh> read = parse_mesh(obj_text(parts), MeshFormat::obj, "t.obj", "t");
  ASSERT_EQ(read.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read[i].name, parts[i].name);
    expect_same_mesh(read[i], parts[i]);
  }
}

TEST(Writers, StlRefusesFacesThatAreNotTriangles) {
  PartMesh m = tetrahedron("q", "0");
  m.faces[0].push_back(3);
  EXPECT_THROW(stl_text(m), std::invalid_argument);
}

TEST(Writers, ContactsReadBackExactly) {
  ContactSet c;
  c.ambient = 2;
  c.parts = {"A", "B", "C"};
  c.contacts = {{0, 1, {parse_number("1/3"), parse_number("0")}, {parse_number("0"), parse_number("1")}},
                {1, 2, {parse_number("-2"), parse_number("5e-3")}, {parse_number("1"), parse_number("-1/7")}}};
  c.union_contacts = {{0,
                       2,
                       {{{{parse_number("1"), parse_number("1")}, {parse_number("1"), parse_number("0")}}},
                        {{{parse_number("1"), parse_number("1")}, {parse_number("0"), parse_number("1")}}}}}};
  const ContactSet read = parse_contacts(contacts_json(c, "round trip"), "c.json");
  EXPECT_EQ(read.ambient, 2);
  EXPECT_EQ(read.parts, c.parts);
  ASSERT_EQ(read.contacts.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read.contacts[i].moving, c.contacts[i].moving);
    EXPECT_EQ(read.contacts[i].fixed, c.contacts[i].fixed);
    EXPECT_EQ(read.contacts[i].point, c.contacts[i].point);
    EXPECT_EQ(read.contacts[i].normal, c.contacts[i].normal);
  }
  ASSERT_EQ(read.union_contacts.size(), 1u);
  ASSERT_EQ(read.union_contacts[0].alternatives.size(), 2u);
  EXPECT_EQ(read.union_contacts[0].fixed, 2u);
  EXPECT_EQ(read.union_contacts[0].alternatives[1][0].normal, c.union_contacts[0].alternatives[1][0].normal);
}

TEST(Writers, AManifestAndItsMeshFilesReadBackAsTheAssembly) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "interlock_writers_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "parts");
  const std::vector<PartMesh> parts = {tetrahedron("lid", "0"), tetrahedron("box", "3"), tetrahedron("floor", "6")};
  Manifest manifest{"three parts", {}, {{"lid", "box"}}, {"floor"}};
  for (const PartMesh& p : parts) {
    const std::string file = "parts/" + p.name + (p.name == "box" ? ".ply" : ".off");
    write_mesh_file({p}, (dir / file).string());
    manifest.parts.push_back({p.name, file});
  }
  write_manifest_file(manifest, (dir / "assembly.json").string());
  const Assembly read = load_assembly((dir / "assembly.json").string());
  ASSERT_EQ(read.parts.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(read.parts[i].name, parts[i].name);
    expect_same_mesh(read.parts[i], parts[i]);
  }
  EXPECT_EQ(read.groups, manifest.groups);
  EXPECT_EQ(read.fixed, manifest.fixed);
  std::filesystem::remove_all(dir);
}

TEST(Writers, AFileThatCannotBeWrittenIsAnInputErrorNamingIt) {
  const std::string path = "/nonexistent-directory/c.json";
  try {
    write_contacts_file(ContactSet{}, path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.place(), "");
    EXPECT_EQ(e.problem().rfind("cannot write file: ", 0), 0u) << e.problem();
  }
  EXPECT_THROW(write_mesh_file({tetrahedron("a", "0")}, "a.txt"), InputError);
}

}  // namespace
}  // namespace interlock
