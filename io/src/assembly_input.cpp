#include "interlock/io/assembly_input.h"

#include <filesystem>

#include "interlock/io/assembly_loader.h"
#include "interlock/io/puz_reader.h"

namespace interlock {
namespace {

bool is_voxel_puzzle(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  if (dot == std::string::npos) {
    // DESIA ships puzzles without an extension; a directory is a mesh folder.
    return std::filesystem::is_regular_file(path);
  }
  return name.substr(dot) == ".puz";
}

}  // namespace

Assembly read_assembly_file(const std::string& path) {
  Assembly out;
  if (is_voxel_puzzle(path)) {
    out.voxels = read_puz_file(path);
  } else {
    out = load_assembly(path);
  }
  out.source = path;
  return out;
}

}  // namespace interlock
