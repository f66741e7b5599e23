#include "interlock/pipeline/contacts.h"

#include <algorithm>
#include <stdexcept>

#include "interlock/contact/planar_contacts.h"
#include "interlock/contact/polyhedral_contacts.h"
#include "interlock/contact/voxel_contacts.h"
#include "interlock/io/input_error.h"

namespace interlock {
namespace {

// Coordinates a float export writes: more than four decimal digits (or
// binary places) after the point, in a tenth of the vertices or more.
bool looks_like_float_export(const std::vector<PartMesh>& parts) {
  std::size_t vertices = 0, fine = 0;
  for (const PartMesh& part : parts)
    for (const Vec3& v : part.vertices) {
      ++vertices;
      if (std::any_of(v.begin(), v.end(), [](const Rational& x) { return x.denominator() > Rational(10000); })) ++fine;
    }
  return vertices > 0 && 10 * fine >= vertices;
}

// Contact problems after snapping may come from the snap, and without it
// from the rounding of a float export: say so.
std::string contact_problem_hint(const Assembly& assembly) {
  if (assembly.tolerance)
    return " (after snapping with --tolerance " + assembly.tolerance->distance.to_string() +
           "; a tolerance well below the parts' sizes keeps their shapes)";
  if (looks_like_float_export(assembly.parts))
    return " (many vertices have coordinates with more than 4 decimal places, as float exports do: "
           "--tolerance EPS snaps faces within EPS to common planes, e.g. --tolerance 1e-5)";
  return "";
}

}  // namespace

void apply_tolerance(Assembly& assembly, const ToleranceOptions& options) {
  if (assembly.voxels) throw InputError(assembly.source, "", "--tolerance applies to meshes; voxel puzzles are exact");
  if (assembly.ambient == 2)
    throw InputError(assembly.source, "", "--tolerance applies to meshes; polygons are read exactly");
  ToleranceReport report;
  try {
    assembly.parts = snap_to_tolerance(assembly.parts, options, report);
  } catch (const std::invalid_argument& e) {
    throw InputError(assembly.source, "", std::string("--tolerance: ") + e.what());
  }
  assembly.tolerance = std::move(report);
}

ContactAnalysis analyse_contacts(const Assembly& assembly, ContactBound bound,
                                 const std::function<void(std::size_t, std::size_t)>& progress) {
  if (assembly.voxels) return voxel_analysis(*assembly.voxels, bound);
  PolyhedralContactOptions options;
  options.bound = bound;
  options.progress = progress;
  try {
    ContactAnalysis out = assembly.ambient == 2 ? planar_contacts(assembly.polygons, options)
                                                : polyhedral_contacts(assembly.parts, options);
    out.notes.insert(out.notes.begin(), assembly.notes.begin(), assembly.notes.end());
    out.tolerance = assembly.tolerance;
    return out;
  } catch (const ContactError& e) {
    throw InputError(assembly.source, "", e.what() + contact_problem_hint(assembly), e.point());
  }
}

std::vector<std::size_t> part_indices(const std::vector<std::string>& parts, const std::vector<std::string>& names,
                                      const std::string& source, const std::string& place) {
  std::vector<std::size_t> out;
  for (const std::string& name : names) {
    const auto it = std::find(parts.begin(), parts.end(), name);
    if (it == parts.end()) throw InputError(source, place, "unknown part \"" + name + "\"");
    out.push_back(static_cast<std::size_t>(it - parts.begin()));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void add_assembly_bodies(const Assembly& assembly, const std::vector<std::string>& parts, PartitionOptions& options) {
  for (const std::vector<std::string>& group : assembly.groups)
    options.groups.push_back(part_indices(parts, group, assembly.source, "groups"));
  if (options.stationary.empty() && !assembly.fixed.empty()) {
    options.stationary = part_indices(parts, assembly.fixed, assembly.source, "fixed");
    options.groups.push_back(options.stationary);
  }
}

}  // namespace interlock
