#include "interlock/io/assembly_input.h"

#include <filesystem>

#include "exact_json.h"
#include "interlock/io/assembly_loader.h"
#include "interlock/io/puz_reader.h"

namespace interlock {
namespace {

std::string file_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool has_extension(const std::string& path) { return file_name(path).find_last_of('.') != std::string::npos; }

bool is_puz_file(const std::string& path) {
  const std::string name = file_name(path);
  const std::size_t dot = name.find_last_of('.');
  return dot != std::string::npos && name.substr(dot) == ".puz";
}

// A file without an extension (DESIA's puzzles, a pipe such as /dev/stdin),
// read once: a puzzle if it begins with a digit (its "X Y Z" line), else a
// JSON or mesh input by its content.
Assembly assembly_from_bytes(const std::string& bytes, const std::string& path) {
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  if (start == std::string::npos)
    throw InputError(path, "", "the input is empty; expected an assembly: JSON, a mesh or a .puz puzzle");
  Assembly out;
  if (bytes[start] >= '0' && bytes[start] <= '9') {
    out.voxels = parse_puz(bytes, path);
  } else {
    out = parse_assembly_bytes(bytes, path);
  }
  return out;
}

Assembly read_by_content(const std::string& path) { return assembly_from_bytes(read_text_file(path), path); }

// Whether the bytes are a JSON object with "format": "interlock-contacts/1".
bool holds_contacts(const std::string& bytes, const std::string& path) {
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || bytes[start] != '{') return false;
  // The large arrays are passed over, not kept: only "format" matters here.
  JsonStream skip_arrays{{"/contacts", "/union_contacts", "/analysis/pairs", "/analysis/union_contacts"},
                         [](const std::string&, std::size_t, const nlohmann::json&) {},
                         {}};
  try {
    const nlohmann::json root = parse_exact_json(bytes, path, &skip_arrays);
    return root.is_object() && root.contains("format") && root["format"] == "interlock-contacts/1";
  } catch (const InputError&) {
    return false;  // the assembly readers say what is wrong
  }
}

Assembly read_any(const std::string& path) {
  if (is_puz_file(path)) {
    Assembly out;
    out.voxels = read_puz_file(path);
    return out;
  }
  // A directory is a mesh folder, whatever its name.
  if (!has_extension(path) && std::filesystem::exists(path) && !std::filesystem::is_directory(path))
    return read_by_content(path);
  return load_assembly(path);
}

}  // namespace

Assembly read_assembly_file(const std::string& path) {
  Assembly out = read_any(path);
  out.source = path;
  return out;
}

ContactsOrAssembly read_contacts_or_assembly(const std::string& path) {
  ContactsOrAssembly out;
  std::error_code error;
  if (std::filesystem::is_directory(path, error) || is_puz_file(path)) {
    out.assembly = read_assembly_file(path);
    return out;
  }
  const std::string bytes = read_text_file(path);
  if (holds_contacts(bytes, path)) {
    out.contacts = parse_contacts(bytes, path, &out.settings);
    return out;
  }
  out.assembly = has_extension(path) ? load_assembly(path) : assembly_from_bytes(bytes, path);
  out.assembly.source = path;
  return out;
}

}  // namespace interlock
