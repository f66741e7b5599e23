// interlock-assembly/1: named parts from mesh files, each optionally moved by
// an exact affine transform.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "assembly_formats.h"
#include "interlock/io/input_error.h"
#include "interlock/io/mesh_readers.h"
#include "interlock/kernel/linear_algebra.h"

namespace interlock {
namespace {

using json = nlohmann::json;

struct Affine {
  Matrix linear;  // R, 3 x 3
  Vec3 shift;     // t
};

Rational determinant(const Matrix& r) {
  return r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
         r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
}

Affine read_transform(const JsonDocument& doc, const json& value, const std::string& pointer) {
  const char* const shape = "a transform: 3 rows [r0, r1, r2, t], or 4 rows ending with [0, 0, 0, 1]";
  doc.require_array(value, pointer, shape);
  if (value.size() != 3 && value.size() != 4)
    doc.fail(pointer, std::to_string(value.size()) + " rows; expected " + shape);
  Matrix rows;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string row_pointer = json_pointer_child(pointer, i);
    const json& row = doc.require_array(value[i], row_pointer, "a row of 4 numbers");
    if (row.size() != 4) doc.fail(row_pointer, std::to_string(row.size()) + " numbers; a transform row has 4");
    Vector numbers;
    for (std::size_t k = 0; k < 4; ++k) numbers.push_back(doc.number(row[k], json_pointer_child(row_pointer, k)));
    rows.push_back(std::move(numbers));
  }
  if (rows.size() == 4 && rows[3] != Vector{0, 0, 0, 1})
    doc.fail(json_pointer_child(pointer, 3), "the last row of a 4x4 transform must be [0, 0, 0, 1] (an affine map)");
  Affine out;
  for (std::size_t i = 0; i < 3; ++i) {
    out.linear.push_back({rows[i][0], rows[i][1], rows[i][2]});
    out.shift[i] = rows[i][3];
  }
  return out;
}

// Moves the part by x -> R x + t; a reflection also reverses every face so
// that faces stay counter-clockwise seen from outside.
void apply(const Affine& transform, const Rational& det, PartMesh& part) {
  for (Vec3& x : part.vertices) {
    Vec3 moved = transform.shift;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t k = 0; k < 3; ++k) moved[i].add_product(transform.linear[i][k], x[k]);
    x = std::move(moved);
  }
  if (det.sign() < 0)
    for (auto& face : part.faces) std::reverse(face.begin(), face.end());
}

std::vector<std::string> names_of(const std::vector<PartMesh>& meshes) {
  std::vector<std::string> names;
  for (const PartMesh& mesh : meshes) names.push_back(in_quotes(mesh.name, 60));
  return names;
}

// The one part the entry takes from its file ("object" selects it by name).
PartMesh read_entry_mesh(const JsonDocument& doc, const json& part, const std::string& pointer,
                         const std::string& base_directory) {
  const std::string file_pointer = json_pointer_child(pointer, "file");
  const std::string& file =
      doc.require_text(doc.require_key(part, pointer, "file", "the part's mesh file"), file_pointer, "a file name");
  if (!mesh_format_of(file))
    doc.fail(file_pointer, in_quotes(file) + " has no mesh extension (.off, .obj, .stl, .ply)");
  std::filesystem::path path(file);
  if (path.is_relative() && !base_directory.empty()) path = std::filesystem::path(base_directory) / path;

  std::vector<PartMesh> meshes;
  try {
    meshes = read_mesh_file(path.string());
  } catch (const InputError& e) {  // say which entry named the file
    doc.fail(file_pointer, e.what());
  }
  const auto object = part.find("object");
  if (object == part.end()) {
    if (meshes.size() != 1)
      doc.fail(file_pointer, printable(path.string(), 200) + " has " + std::to_string(meshes.size()) + " objects (" +
                                 capped_list(names_of(meshes)) + "); select one with \"object\"");
    return std::move(meshes.front());
  }
  const std::string object_pointer = json_pointer_child(pointer, "object");
  const std::string& name = doc.require_text(*object, object_pointer, "an object name");
  // Names are unique within a file: the mesh readers refuse repeats.
  const auto found =
      std::find_if(meshes.begin(), meshes.end(), [&](const PartMesh& mesh) { return mesh.name == name; });
  if (found == meshes.end())
    doc.fail(object_pointer, "no object " + in_quotes(name) + " in " + printable(path.string(), 200) +
                                 " (objects: " + capped_list(names_of(meshes)) + ")");
  return std::move(*found);
}

}  // namespace

Assembly read_manifest(const JsonDocument& doc, const std::string& base_directory) {
  const json& root = doc.root();
  doc.check_keys(root, "", {"format", "description", "parts", "groups", "fixed"}, "an interlock-assembly/1 file");
  if (const auto it = root.find("description"); it != root.end())
    doc.require_text(*it, "/description", "a description");

  const json& parts = doc.require_array(doc.require_key(root, "", "parts", "the list of parts"), "/parts",
                                        "an array of parts {\"name\", \"file\"}");
  if (parts.empty()) doc.fail("/parts", "no parts; at least one part is needed");
  Assembly out;
  PartPointers pointers;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string pointer = json_pointer_child("/parts", i);
    const json& part = doc.require_object(parts[i], pointer, "a part {\"name\", \"file\"}");
    doc.check_keys(part, pointer, {"name", "file", "object", "transform"}, "a part");
    std::string name = read_part_name(doc, part, pointer, pointers);
    // The transform is checked before the file is read: its errors are cheaper to find.
    std::optional<Affine> transform;
    if (const auto it = part.find("transform"); it != part.end())
      transform = read_transform(doc, *it, json_pointer_child(pointer, "transform"));
    const Rational det = transform ? determinant(transform->linear) : Rational(1);
    if (det.is_zero())
      doc.fail(json_pointer_child(pointer, "transform"),
               "singular linear part (det R = 0); the transform must be invertible");

    PartMesh mesh = read_entry_mesh(doc, part, pointer, base_directory);
    mesh.name = std::move(name);
    if (transform) apply(*transform, det, mesh);
    if (det.sign() < 0) {
      out.notes.push_back(Note::on_part(Note::Kind::reflecting_transform, mesh.name));
      out.notes.back().value = det;
    }
    out.parts.push_back(std::move(mesh));
  }
  read_groups_and_fixed(doc, pointers, out);
  return out;
}

}  // namespace interlock
