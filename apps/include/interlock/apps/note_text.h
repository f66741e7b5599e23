// The sentences for the library's notes: what loading and contact analysis
// changed or assumed, where union contacts come from, and how an answer came
// without search. Shared by the CLI and the Python module (which links only
// this, not the CLI's other renderings), so both print the same lines.
#pragma once

#include <string>
#include <vector>

#include "interlock/blocking/partition.h"
#include "interlock/model/contact_analysis.h"
#include "interlock/model/note.h"

namespace interlock {

// One line, e.g. `part "top": merged 4 duplicated vertex(es) (equal coordinates)`.
std::string note_text(const Note& note);
std::vector<std::string> note_lines(const std::vector<Note>& notes);

// One line naming the parts (`parts`: the contact set's names) and the
// geometry, e.g. `"a" / "b": segment (0, 0, 0)-(1, 0, 0), 2 separating
// planes, outer bound at (0, 0, 0)`.
std::string union_note_text(const UnionContactNote& note, const std::vector<std::string>& parts);

// "disconnected contact graph"; empty for Shortcut::none.
std::string shortcut_text(Shortcut shortcut);

}  // namespace interlock
