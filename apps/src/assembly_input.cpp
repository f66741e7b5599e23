#include "interlock/apps/assembly_input.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include "interlock/apps/assembly_loader.h"
#include "exact_json.h"
#include "interlock/apps/input_error.h"
#include "interlock/apps/puz_reader.h"
#include "interlock/contact/planar_contacts.h"
#include "interlock/contact/polyhedral_contacts.h"
#include "interlock/contact/tolerance.h"
#include "interlock/contact/voxel_contacts.h"

namespace interlock {
namespace {

bool has_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return name.find_last_of('.') != std::string::npos;
}

bool is_puz_file(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  return dot != std::string::npos && name.substr(dot) == ".puz";
}

// Coordinates a float export writes: more than four decimal digits (or
// binary places) after the point, in a tenth of the vertices or more.
bool looks_like_float_export(const std::vector<PartMesh>& parts) {
  std::size_t vertices = 0, fine = 0;
  for (const PartMesh& part : parts)
    for (const Vector& v : part.vertices) {
      ++vertices;
      if (std::any_of(v.begin(), v.end(), [](const Rational& x) { return x.denominator() > Rational(10000); })) ++fine;
    }
  return vertices > 0 && 10 * fine >= vertices;
}

AssemblyInput voxel_input(VoxelGrid grid, const std::string& path, const ToleranceOptions* tolerance) {
  if (tolerance) throw InputError(path + ": --tolerance applies to meshes; voxel puzzles are exact");
  AssemblyInput input;
  auto shared = std::make_shared<VoxelGrid>(std::move(grid));
  input.parts = shared->ids;
  input.analyse = [shared](ContactBound bound) { return voxel_analysis(*shared, bound); };
  return input;
}

AssemblyInput mesh_input(std::shared_ptr<MeshAssembly> assembly, const std::string& path,
                         std::function<void(std::size_t, std::size_t)> progress, const ToleranceOptions* tolerance);

// A file without an extension (DESIA's puzzles, a pipe such as /dev/stdin),
// read once: a puzzle if it begins with a digit (its "X Y Z" line), else a
// JSON or mesh input by its content.
AssemblyInput open_by_content(const std::string& path, std::function<void(std::size_t, std::size_t)> progress,
                              const ToleranceOptions* tolerance) {
  const std::string bytes = read_text_file(path);
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  if (start != std::string::npos && bytes[start] >= '0' && bytes[start] <= '9')
    return voxel_input(parse_puz(bytes, path), path, tolerance);
  return mesh_input(std::make_shared<MeshAssembly>(parse_assembly_bytes(bytes, path)), path, progress, tolerance);
}

}  // namespace

AssemblyInput open_assembly(const std::string& path, std::function<void(std::size_t, std::size_t)> progress,
                            const ToleranceOptions* tolerance) {
  if (is_puz_file(path)) return voxel_input(read_puz_file(path), path, tolerance);
  // A directory is a mesh folder, whatever its name.
  if (!has_extension(path) && std::filesystem::exists(path) && !std::filesystem::is_directory(path))
    return open_by_content(path, progress, tolerance);
  return mesh_input(std::make_shared<MeshAssembly>(load_assembly(path)), path, progress, tolerance);
}

namespace {

AssemblyInput mesh_input(std::shared_ptr<MeshAssembly> assembly, const std::string& path,
                         std::function<void(std::size_t, std::size_t)> progress, const ToleranceOptions* tolerance) {
  AssemblyInput input;
  auto snapped = std::make_shared<std::vector<std::string>>();
  if (tolerance) {
    if (assembly->ambient == 2) throw InputError(path + ": --tolerance applies to meshes; polygons are read exactly");
    ToleranceReport report;
    try {
      assembly->parts = snap_to_tolerance(assembly->parts, *tolerance, report);
    } catch (const std::invalid_argument& e) {
      throw InputError(path + ": --tolerance: " + e.what());
    }
    *snapped = std::move(report.lines);
  }
  if (assembly->ambient == 2) {
    for (const PolygonPart& p : assembly->polygons) input.parts.push_back(p.name);
  } else {
    for (const PartMesh& p : assembly->parts) input.parts.push_back(p.name);
  }
  input.groups = assembly->groups;
  input.fixed = assembly->fixed;
  input.notes = assembly->notes;
  // Contact problems after snapping may come from the snap, and without it
  // from the rounding of a float export: say so.
  std::string snapping;
  if (tolerance)
    snapping = " (after snapping with --tolerance " + tolerance->distance.to_string() +
               "; a tolerance well below the parts' sizes keeps their shapes)";
  else if (looks_like_float_export(assembly->parts))
    snapping = " (many vertices have coordinates with more than 4 decimal places, as float exports do: "
               "--tolerance EPS snaps faces within EPS to common planes, e.g. --tolerance 1e-5)";
  input.analyse = [assembly, snapped, path, progress, snapping](ContactBound bound) {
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
      throw InputError(path + ": " + e.what() + snapping);
    }
  };
  return input;
}

}  // namespace
}  // namespace interlock
