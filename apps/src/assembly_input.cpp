#include "interlock/apps/assembly_input.h"

#include <filesystem>
#include <memory>

#include "interlock/apps/assembly_loader.h"
#include "interlock/apps/input_error.h"
#include "interlock/apps/puz_reader.h"
#include "interlock/contact/planar_contacts.h"
#include "interlock/contact/polyhedral_contacts.h"
#include "interlock/contact/tolerance.h"
#include "interlock/contact/voxel_contacts.h"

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

AssemblyInput open_assembly(const std::string& path, std::function<void(std::size_t, std::size_t)> progress,
                            const ToleranceOptions* tolerance) {
  AssemblyInput input;
  if (is_voxel_puzzle(path)) {
    if (tolerance) throw InputError(path + ": --tolerance applies to meshes; voxel puzzles are exact");
    auto grid = std::make_shared<VoxelGrid>(read_puz_file(path));
    input.parts = grid->ids;
    input.analyse = [grid](ContactBound bound) { return voxel_analysis(*grid, bound); };
    return input;
  }
  auto assembly = std::make_shared<MeshAssembly>(load_assembly(path));
  auto snapped = std::make_shared<std::optional<ToleranceReport>>();
  if (tolerance) {
    if (assembly->ambient == 2) throw InputError(path + ": --tolerance applies to meshes; polygons are read exactly");
    snapped->emplace();
    try {
      assembly->parts = snap_to_tolerance(assembly->parts, *tolerance, **snapped);
    } catch (const std::invalid_argument& e) {
      throw InputError(path + ": --tolerance: " + e.what());
    }
  }
  if (assembly->ambient == 2) {
    for (const PolygonPart& p : assembly->polygons) input.parts.push_back(p.name);
  } else {
    for (const PartMesh& p : assembly->parts) input.parts.push_back(p.name);
  }
  input.groups = assembly->groups;
  input.fixed = assembly->fixed;
  input.notes = assembly->notes;
  input.analyse = [assembly, snapped, path, progress](ContactBound bound) {
    PolyhedralContactOptions options;
    options.bound = bound;
    options.progress = progress;
    try {
      ContactAnalysis out = assembly->ambient == 2 ? planar_contacts(assembly->polygons, options)
                                                   : polyhedral_contacts(assembly->parts, options);
      out.notes.insert(out.notes.begin(), assembly->notes.begin(), assembly->notes.end());
      out.tolerance = *snapped;
      return out;
    } catch (const ContactError& e) {
      throw InputError(path + ": " + e.what());
    }
  };
  return input;
}

}  // namespace interlock
