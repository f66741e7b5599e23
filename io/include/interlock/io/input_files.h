// Readers for interlock's JSON input formats (docs/formats.md). Numbers are
// read exactly from their text, whether written as JSON strings ("1/3") or
// as JSON number literals (0.1 is 1/10); never through a double.
// Every problem raises InputError naming the file, the JSON pointer and what
// is wrong.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "interlock/arrangement/covered_cells.h"
#include "interlock/io/input_error.h"
#include "interlock/model/contact_analysis.h"
#include "interlock/model/contact_set.h"

namespace interlock {

// The optional members of a contacts file that say what to decide, not what
// touches: what `interlock contacts` carries over from the assembly.
struct ContactsFileSettings {
  std::vector<std::vector<std::size_t>> groups;  // "groups": part indices glued into one body each
  std::vector<std::size_t> fixed;                // "fixed": part indices of the ground, sorted
  // "bound": the bound of the segment union contacts the file holds (only
  // written when it has some); nullopt without the member.
  std::optional<ContactBound> bound;
};

// "interlock-contacts/1". `source` names the input in error messages.
// `settings`, if given, receives the members above.
ContactSet parse_contacts(const std::string& text, const std::string& source, ContactsFileSettings* settings = nullptr);
ContactSet read_contacts_file(const std::string& path, ContactsFileSettings* settings = nullptr);

struct PolytopesFile {
  CoveredCellsProblem problem;
  std::vector<std::string> names;  // one per polytope
};

// "interlock-polytopes/1".
PolytopesFile parse_polytopes(const std::string& text, const std::string& source);
PolytopesFile read_polytopes_file(const std::string& path);

}  // namespace interlock
