// Any assembly input: voxel puzzles (.puz, or DESIA's files without an
// extension) or what load_assembly reads (mesh directories and files,
// manifests, COMPAS JSON, planar polygons).
#pragma once

#include <string>

#include "interlock/io/input_error.h"
#include "interlock/model/assembly.h"

namespace interlock {

// The assembly at `path` (Assembly::source is `path`); every problem
// raises InputError.
Assembly read_assembly_file(const std::string& path);

}  // namespace interlock
