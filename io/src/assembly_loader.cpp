// load_assembly: which reader a path goes to, the directory and single-file
// mesh inputs, and the JSON checks that the JSON readers share.
#include "interlock/io/assembly_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "assembly_formats.h"
#include "interlock/io/mesh_readers.h"
#include "interlock/kernel/parse_number.h"

namespace interlock {

using json = nlohmann::json;

std::string read_part_name(const JsonDocument& doc, const json& part, const std::string& pointer, PartPointers& parts) {
  const std::string name_pointer = json_pointer_child(pointer, "name");
  const std::string& name =
      doc.require_text(doc.require_key(part, pointer, "name", "the part's name"), name_pointer, "a part name");
  if (name.empty()) doc.fail(name_pointer, "empty part name");
  const auto [it, inserted] = parts.emplace(name, pointer);
  if (!inserted) doc.fail(name_pointer, "duplicate part name " + in_quotes(name) + " (also " + it->second + ")");
  return name;
}

void read_groups_and_fixed(const JsonDocument& doc, const PartPointers& parts, Assembly& out) {
  const auto part_name = [&](const json& value, const std::string& pointer) -> const std::string& {
    const std::string& name = doc.require_text(value, pointer, "a part name");
    if (parts.count(name) == 0) doc.fail(pointer, "unknown part " + in_quotes(name) + " (not a part in /parts)");
    return name;
  };
  const json& root = doc.root();
  if (const auto it = root.find("groups"); it != root.end()) {
    const json& groups = doc.require_array(*it, "/groups", "an array of groups (arrays of part names)");
    std::map<std::string, std::string> grouped_at;  // part name -> where it was put in a group
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const std::string pointer = json_pointer_child("/groups", i);
      const json& group = doc.require_array(groups[i], pointer, "a group (an array of part names)");
      if (group.empty()) doc.fail(pointer, "empty group; a group needs at least one part");
      std::vector<std::string> names;
      for (std::size_t k = 0; k < group.size(); ++k) {
        const std::string member_pointer = json_pointer_child(pointer, k);
        const std::string& name = part_name(group[k], member_pointer);
        const auto [at, inserted] = grouped_at.emplace(name, member_pointer);
        if (!inserted)
          doc.fail(member_pointer, "part " + in_quotes(name) + " is already in a group (at " + at->second +
                                       "); a part may be in at most one group");
        names.push_back(name);
      }
      out.groups.push_back(std::move(names));
    }
  }
  if (const auto it = root.find("fixed"); it != root.end()) {
    const json& fixed = doc.require_array(*it, "/fixed", "an array of part names");
    std::map<std::string, std::string> listed_at;
    for (std::size_t i = 0; i < fixed.size(); ++i) {
      const std::string pointer = json_pointer_child("/fixed", i);
      const std::string& name = part_name(fixed[i], pointer);
      const auto [at, inserted] = listed_at.emplace(name, pointer);
      if (!inserted) doc.fail(pointer, "part " + in_quotes(name) + " is listed twice (also " + at->second + ")");
      out.fixed.push_back(name);
    }
  }
}

std::string capped_list(const std::vector<std::string>& items, std::size_t cap) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < cap; ++i) out += (i == 0 ? "" : ", ") + items[i];
  if (items.size() > cap) out += " and " + std::to_string(items.size() - cap) + " more";
  return out;
}

std::string ignored_files_text(const std::vector<std::string>& names) {
  std::vector<std::string> shown;
  for (const std::string& name : names) shown.push_back(printable(name, 80));
  return std::to_string(names.size()) + (names.size() == 1 ? " file" : " files") +
         " without a mesh extension: " + capped_list(shown);
}

namespace {

namespace fs = std::filesystem;

const char* const kSupportedJson =
    "expected \"format\": \"interlock-assembly/1\" (a manifest of mesh files) or \"interlock-polygons/1\", or a "
    "COMPAS assembly (\"dtype\": \"compas_assembly...\", or an older file with a top-level \"node\" object)";
const char* const kSupportedInputs =
    "expected a directory of mesh files, a mesh file (.off, .obj, .stl, .ply), or a .json assembly "
    "(interlock-assembly/1 manifest, interlock-polygons/1, COMPAS assembly)";

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

void check_distinct_names(const std::vector<PartMesh>& parts, const std::string& where) {
  std::map<std::string, const PartMesh*> seen;
  for (const PartMesh& part : parts) {
    const auto [it, inserted] = seen.emplace(part.name, &part);
    if (!inserted)
      throw InputError(where, "",
                       "duplicate part name " + in_quotes(part.name) + " (from " + printable(it->second->source, 200) +
                           " and " + printable(part.source, 200) + ")");
  }
}

// A mesh file of a directory that cannot be read as one: a dangling
// symbolic link, a loop of links, or not a regular file. Never skipped.
[[noreturn]] void fail_unreadable_entry(const fs::path& entry, const std::error_code& error) {
  const std::string where = printable(entry.string(), 1000);
  std::error_code link_error;
  if (fs::is_symlink(fs::symlink_status(entry, link_error))) {
    const std::string target = printable(fs::read_symlink(entry, link_error).string(), 200);
    if (error == std::errc::too_many_symbolic_link_levels)
      throw InputError(where, "", "symbolic link loop (the link to " + target + " never reaches a file)");
    if (error == std::errc::no_such_file_or_directory)
      throw InputError(where, "", "dangling symbolic link (its target " + target + " does not exist)");
  }
  throw InputError(where, "", "cannot read file: " + (error ? error.message() : "not a regular file"));
}

// The parts of one mesh file; a note when an STL file holds several solids.
std::vector<PartMesh> read_mesh_parts(const std::string& path, std::vector<Note>& notes) {
  std::vector<PartMesh> parts = read_mesh_file(path);
  if (parts.size() > 1 && mesh_format_of(path) == MeshFormat::stl) {
    std::vector<std::string> names;
    for (const PartMesh& part : parts) names.push_back(part.name);
    notes.push_back(Note::on_names(Note::Kind::stl_solids, std::move(names), path));
  }
  return parts;
}

// The connected pieces of a part's surface: faces are joined where they
// share a vertex (equal coordinates, whatever their indices).
std::size_t shell_count(const PartMesh& part) {
  std::vector<std::size_t> parent(part.vertices.size());
  for (std::size_t v = 0; v < parent.size(); ++v) parent[v] = v;
  const auto root = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  const auto join = [&](std::size_t a, std::size_t b) { parent[root(a)] = root(b); };
  std::map<Vec3, std::size_t> at_point;
  for (std::size_t v = 0; v < part.vertices.size(); ++v) {
    const auto [it, inserted] = at_point.emplace(part.vertices[v], v);
    if (!inserted) join(v, it->second);
  }
  for (const std::vector<std::size_t>& face : part.faces)
    for (std::size_t k = 1; k < face.size(); ++k) join(face[0], face[k]);
  std::size_t shells = 0;
  for (std::size_t v = 0; v < parent.size(); ++v) shells += root(v) == v ? 1 : 0;
  return shells;
}

void add_shell_notes(Assembly& assembly) {
  for (const PartMesh& part : assembly.parts)
    if (const std::size_t shells = shell_count(part); shells > 1)
      assembly.notes.push_back(Note::on_part(Note::Kind::disconnected_shells, part.name, shells));
}

Assembly read_mesh_directory(const std::string& path) {
  const std::string where = printable(path, 1000);
  std::vector<std::string> names;
  std::error_code error;
  for (auto it = fs::directory_iterator(path, error); !error && it != fs::directory_iterator(); it.increment(error))
    names.push_back(it->path().filename().string());
  if (error) throw InputError(where, "", "cannot read directory: " + error.message());
  std::sort(names.begin(), names.end());  // byte order: the same parts in the same order everywhere

  Assembly out;
  std::vector<std::string> ignored;
  for (const std::string& name : names) {
    const fs::path entry = fs::path(path) / name;
    std::error_code status_error;
    const fs::file_status status = fs::status(entry, status_error);
    if (fs::is_directory(status)) continue;  // subdirectories are not parts
    if (!mesh_format_of(name)) {
      ignored.push_back(name);
      continue;
    }
    if (status_error || !fs::is_regular_file(status)) fail_unreadable_entry(entry, status_error);
    for (PartMesh& part : read_mesh_parts(entry.string(), out.notes)) out.parts.push_back(std::move(part));
  }
  if (out.parts.empty())
    throw InputError(where, "",
                     "no mesh files (.off, .obj, .stl, .ply) in the directory" +
                         (ignored.empty() ? "" : " (" + ignored_files_text(ignored) + ")"));
  if (!ignored.empty()) out.notes.push_back(Note::on_names(Note::Kind::ignored_files, std::move(ignored)));
  check_distinct_names(out.parts, where);
  return out;
}

Assembly read_single_mesh(const std::string& path) {
  Assembly out;
  out.parts = read_mesh_parts(path, out.notes);
  check_distinct_names(out.parts, printable(path, 1000));
  return out;
}

std::string format_hint(const std::string& format) {
  if (format == "interlock-contacts/1") return " (interlock-contacts/1 files are read by `interlock partition`)";
  if (format == "interlock-polytopes/1") return " (interlock-polytopes/1 files are read by `interlock cells`)";
  return "";
}

}  // namespace

Assembly parse_assembly_json(const std::string& text, const std::string& source, const std::string& base_directory) {
  const JsonDocument doc(text, source);
  const json& root = doc.root();
  if (!root.is_object()) doc.fail("", "expected an assembly (a JSON object), got " + doc.describe(root));
  if (const auto it = root.find("format"); it != root.end()) {
    const std::string& format = doc.require_text(*it, "/format", "a format name");
    if (format == kManifestFormat) return read_manifest(doc, base_directory);
    if (format == kPolygonsFormat) return read_polygons(doc);
    doc.fail("/format", "unsupported format " + in_quotes(format) + format_hint(format) + "; " + kSupportedJson);
  }
  if (const auto it = root.find("dtype"); it != root.end()) {
    if (doc.is_text(*it) && it->get_ref<const std::string&>().rfind("compas_assembly", 0) == 0) return read_compas(doc);
    doc.fail("/dtype", "unsupported COMPAS data type " + doc.describe(*it) + "; " + kSupportedJson);
  }
  if (const auto it = root.find("node"); it != root.end() && it->is_object()) return read_compas(doc);
  doc.fail("", std::string("not an assembly: no \"format\", \"dtype\" or \"node\" key; ") + kSupportedJson);
}

namespace {

Assembly read_assembly_at(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::is_directory(status)) {
    // A directory that holds its manifest means the manifest (its meshes
    // are usually placed by transforms, not where they lie in the files).
    const fs::path manifest = fs::path(path) / kDirectoryManifest;
    if (!fs::is_regular_file(manifest, error)) return read_mesh_directory(path);
    Assembly out = read_assembly_at(manifest.string());
    out.notes.insert(out.notes.begin(), Note::on_file(Note::Kind::directory_manifest, manifest.string()));
    return out;
  }
  const std::string extension = lowercase(fs::path(path).extension().string());
  if (extension == ".json")
    return parse_assembly_json(read_text_file(path), path, fs::path(path).parent_path().string());
  const std::string where = printable(path, 1000);
  if (extension == ".puz")
    throw InputError(where, "",
                     "a voxel puzzle; .puz files are read by the voxel reader (`interlock solve`), "
                     "not as a mesh assembly");
  if (mesh_format_of(path)) return read_single_mesh(path);
  if (!fs::exists(status)) throw InputError(where, "", "no such file or directory");
  throw InputError(where, "", std::string("unsupported input; ") + kSupportedInputs);
}

// The mesh format a file's first word names (OFF and its prefixed forms,
// ply, solid, or the size of a binary STL); OBJ otherwise.
MeshFormat sniff_mesh_format(const std::string& bytes) {
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  const std::string word =
      start == std::string::npos ? "" : bytes.substr(start, bytes.find_first_of(" \t\r\n", start) - start);
  if (word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0) return MeshFormat::off;
  if (word == "ply") return MeshFormat::ply;
  if (lowercase(word) == "solid") return MeshFormat::stl;
  if (bytes.size() >= 84 && (bytes.size() - 84) % 50 == 0) return MeshFormat::stl;
  return MeshFormat::obj;
}

}  // namespace

Assembly load_assembly(const std::string& path) {
  Assembly out = read_assembly_at(path);
  add_shell_notes(out);
  return out;
}

Assembly parse_assembly_bytes(const std::string& bytes, const std::string& source) {
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  Assembly out;
  if (start != std::string::npos && bytes[start] == '{') {
    out = parse_assembly_json(bytes, source, "");
  } else {
    out.parts = parse_mesh(bytes, sniff_mesh_format(bytes), source, fs::path(source).stem().string());
    check_distinct_names(out.parts, printable(source, 1000));
  }
  add_shell_notes(out);
  return out;
}

}  // namespace interlock
