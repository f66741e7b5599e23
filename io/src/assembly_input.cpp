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
Assembly read_by_content(const std::string& path) {
  const std::string bytes = read_text_file(path);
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

}  // namespace interlock
