// Any assembly input: voxel puzzles (.puz, or DESIA's files without an
// extension) or what load_assembly reads (mesh directories and files,
// manifests, COMPAS JSON, planar polygons).
#pragma once

#include <optional>
#include <string>

#include "interlock/io/input_error.h"
#include "interlock/io/input_files.h"
#include "interlock/model/assembly.h"

namespace interlock {

// The assembly at `path` (Assembly::source is `path`); every problem
// raises InputError.
Assembly read_assembly_file(const std::string& path);

// What `verify` reads: an interlock-contacts/1 file or any assembly, told
// apart by content and read once (a pipe such as /dev/stdin works).
struct ContactsOrAssembly {
  std::optional<ContactSet> contacts;  // a contacts file, with its settings
  ContactsFileSettings settings;
  Assembly assembly;  // otherwise
};
ContactsOrAssembly read_contacts_or_assembly(const std::string& path);

}  // namespace interlock
