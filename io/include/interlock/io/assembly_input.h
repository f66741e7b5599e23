// Any assembly input, ready for contact analysis: voxel puzzles (.puz, or
// DESIA's files without an extension) or what load_assembly reads (mesh
// directories and files, manifests, COMPAS JSON, planar polygons).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "interlock/model/contact_analysis.h"

namespace interlock {

struct AssemblyInput {
  std::vector<std::string> parts;                // names, in the analysis' order
  std::vector<std::vector<std::string>> groups;  // glued bodies the file asks for
  std::vector<std::string> fixed;                // the ground the file asks for (empty: none)
  std::vector<std::string> notes;                // what loading changed or assumed
  // The contact analysis with the given bound for segment unions; contact
  // problems (overlapping parts, broken meshes) raise InputError.
  std::function<ContactAnalysis(ContactBound)> analyse;
};

struct ToleranceOptions;

// `progress(done, total)` is called during the analysis of meshes. With
// `tolerance`, meshes are first snapped (contact/tolerance.h) and the
// analysis reports what that did; planar polygons and voxel puzzles are
// exact by construction and refuse it (InputError).
AssemblyInput open_assembly(const std::string& path, std::function<void(std::size_t, std::size_t)> progress = {},
                            const ToleranceOptions* tolerance = nullptr);

}  // namespace interlock
