// How names, paths and lists from files appear in one-line messages: the
// library's errors, and the notes the CLI renders.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace interlock {

// Text from a file made safe for a one-line message: control characters
// and backslashes escaped, at most `max_bytes` bytes kept (cut on a UTF-8
// character boundary, "..." appended when cut).
std::string printable(std::string_view text, std::size_t max_bytes = 200);
// printable(text) in double quotes (not named "quoted": ADL would find std::quoted).
std::string in_quotes(std::string_view text, std::size_t max_bytes = 80);

// "a, b, c" with at most `cap` items, then "and N more".
std::string capped_list(const std::vector<std::string>& items, std::size_t cap = 10);

// "2 files without a mesh extension: a.txt, b.mtl": the entries of a mesh
// directory that were not read (names as found, shown printable).
std::string ignored_files_text(const std::vector<std::string>& names);

}  // namespace interlock
