#include <sstream>
#include <stdexcept>

#include "interlock/io/writers.h"

namespace interlock {
namespace {

void write_vertex(std::ostringstream& out, const Vec3& v) { out << v[0] << ' ' << v[1] << ' ' << v[2] << '\n'; }

// "n i_1 ... i_n" with indices from `base`.
void write_face(std::ostringstream& out, const std::vector<std::size_t>& face, std::size_t base, bool count) {
  if (count) out << face.size();
  for (std::size_t k = 0; k < face.size(); ++k) out << (k || count ? " " : "") << face[k] + base;
  out << '\n';
}

}  // namespace

std::string off_text(const PartMesh& mesh, const std::string& comment) {
  std::ostringstream out;
  out << "OFF\n";
  if (!comment.empty()) out << "# " << comment << '\n';
  out << mesh.vertices.size() << ' ' << mesh.faces.size() << " 0\n";
  for (const Vec3& v : mesh.vertices) write_vertex(out, v);
  for (const auto& face : mesh.faces) write_face(out, face, 0, true);
  return out.str();
}

std::string ply_text(const PartMesh& mesh, const std::string& comment) {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\n";
  if (!comment.empty()) out << "comment " << comment << '\n';
  out << "element vertex " << mesh.vertices.size() << "\nproperty double x\nproperty double y\nproperty double z\n";
  out << "element face " << mesh.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : mesh.vertices) write_vertex(out, v);
  for (const auto& face : mesh.faces) write_face(out, face, 0, true);
  return out.str();
}

std::string stl_text(const PartMesh& mesh) {
  std::ostringstream out;
  out << "solid " << mesh.name << '\n';
  for (const auto& face : mesh.faces) {
    if (face.size() != 3) throw std::invalid_argument("STL: part " + mesh.name + " has a face that is not a triangle");
    // Readers take the orientation from the vertex order, not the normal.
    out << "facet normal 0 0 0\nouter loop\n";
    for (std::size_t i : face) {
      out << "vertex ";
      write_vertex(out, mesh.vertices[i]);
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid " << mesh.name << '\n';
  return out.str();
}

std::string obj_text(const std::vector<PartMesh>& parts) {
  std::ostringstream out;
  std::size_t base = 1;  // OBJ counts vertices from 1 over the whole file
  for (const PartMesh& mesh : parts) {
    out << "o " << mesh.name << '\n';
    for (const Vec3& v : mesh.vertices) {
      out << "v ";
      write_vertex(out, v);
    }
    for (const auto& face : mesh.faces) {
      out << "f ";
      write_face(out, face, base, false);
    }
    base += mesh.vertices.size();
  }
  return out.str();
}

void write_mesh_file(const std::vector<PartMesh>& parts, const std::string& path) {
  const std::optional<MeshFormat> format = mesh_format_of(path);
  if (!format) throw InputError(path, "", "not a mesh file: the extension must be .off, .obj, .stl or .ply");
  if (*format != MeshFormat::obj && parts.size() != 1)
    throw InputError(path, "", "OFF, STL and PLY files hold one part, " + std::to_string(parts.size()) + " given");
  switch (*format) {
    case MeshFormat::off:
      return write_text_file(path, off_text(parts.front()));
    case MeshFormat::ply:
      return write_text_file(path, ply_text(parts.front()));
    case MeshFormat::stl:
      return write_text_file(path, stl_text(parts.front()));
    case MeshFormat::obj:
      return write_text_file(path, obj_text(parts));
  }
}

}  // namespace interlock
