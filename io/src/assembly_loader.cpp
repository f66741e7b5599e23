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

std::string read_part_name(const JsonDocument& doc, const json& part, const std::string& pointer,
                           PartPointers& parts) {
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
      throw InputError(where, "", "duplicate part name " + in_quotes(part.name) + " (from " +
                       printable(it->second->source, 200) + " and " + printable(part.source, 200) + ")");
  }
}

Assembly read_mesh_directory(const std::string& path) {
  const std::string where = printable(path, 1000);
  std::vector<std::string> names;
  std::error_code error;
  for (auto it = fs::directory_iterator(path, error); !error && it != fs::directory_iterator(); it.increment(error))
    if (it->is_regular_file(error)) names.push_back(it->path().filename().string());
  if (error) throw InputError(where, "", "cannot read directory: " + error.message());
  std::sort(names.begin(), names.end());  // byte order: the same parts in the same order everywhere

  Assembly out;
  std::vector<std::string> ignored;
  for (const std::string& name : names) {
    if (!mesh_format_of(name)) {
      ignored.push_back(printable(name, 80));
      continue;
    }
    for (PartMesh& part : read_mesh_file((fs::path(path) / name).string())) out.parts.push_back(std::move(part));
  }
  const std::string ignored_text = std::to_string(ignored.size()) + (ignored.size() == 1 ? " file" : " files") +
                                   " without a mesh extension: " + capped_list(ignored);
  if (out.parts.empty())
    throw InputError(where, "", "no mesh files (.off, .obj, .stl, .ply) in the directory" +
                     (ignored.empty() ? "" : " (" + ignored_text + ")"));
  if (!ignored.empty()) out.notes.push_back("ignored " + ignored_text);
  check_distinct_names(out.parts, where);
  return out;
}

Assembly read_single_mesh(const std::string& path) {
  Assembly out;
  out.parts = read_mesh_file(path);
  check_distinct_names(out.parts, printable(path, 1000));
  return out;
}

std::string format_hint(const std::string& format) {
  if (format == "interlock-contacts/1") return " (interlock-contacts/1 files are read by `interlock partition`)";
  if (format == "interlock-polytopes/1") return " (interlock-polytopes/1 files are read by `interlock cells`)";
  return "";
}

}  // namespace

Assembly parse_assembly_json(const std::string& text, const std::string& source,
                                 const std::string& base_directory) {
  const JsonDocument doc(parse_exact_json(text, source), source);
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

Assembly load_assembly(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (fs::is_directory(status)) {
    // A directory that holds its manifest means the manifest (its meshes
    // are usually placed by transforms, not where they lie in the files).
    const fs::path manifest = fs::path(path) / kDirectoryManifest;
    if (!fs::is_regular_file(manifest, error)) return read_mesh_directory(path);
    Assembly out = load_assembly(manifest.string());
    out.notes.insert(out.notes.begin(), "read the directory's manifest " + printable(manifest.string(), 1000));
    return out;
  }
  const std::string extension = lowercase(fs::path(path).extension().string());
  if (extension == ".json")
    return parse_assembly_json(read_text_file(path), path, fs::path(path).parent_path().string());
  const std::string where = printable(path, 1000);
  if (extension == ".puz")
    throw InputError(where, "", "a voxel puzzle; .puz files are read by the voxel reader (`interlock solve`), "
                     "not as a mesh assembly");
  if (mesh_format_of(path)) return read_single_mesh(path);
  if (!fs::exists(status)) throw InputError(where, "", "no such file or directory");
  throw InputError(where, "", std::string("unsupported input; ") + kSupportedInputs);
}

}  // namespace interlock
