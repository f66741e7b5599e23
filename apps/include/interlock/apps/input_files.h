// Readers for interlock's JSON input formats (docs/formats.md). Numbers are
// read exactly from their text, whether written as JSON strings ("1/3") or
// as JSON number literals (0.1 is 1/10); never through a double.
// Every problem raises InputError naming the file, the JSON pointer and what
// is wrong.
#pragma once

#include <string>
#include <vector>

#include "interlock/apps/input_error.h"
#include "interlock/arrangement/covered_cells.h"
#include "interlock/blocking/assembly.h"

namespace interlock {

// "interlock-contacts/1". `source` names the input in error messages.
ContactSet parse_contacts(const std::string& text, const std::string& source);
ContactSet read_contacts_file(const std::string& path);

struct PolytopesFile {
  CoveredCellsProblem problem;
  std::vector<std::string> names;  // one per polytope
};

// "interlock-polytopes/1".
PolytopesFile parse_polytopes(const std::string& text, const std::string& source);
PolytopesFile read_polytopes_file(const std::string& path);

}  // namespace interlock
