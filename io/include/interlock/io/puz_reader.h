// Reader for `.puz` voxel puzzles (the format of DESIA and TopoLite):
//
//   X Y Z                      first non-blank line: three positive integers
//   X integers per row,        then Z layers, each of Y rows of X
//   Y rows per layer,          nonnegative integers: the part id of cell
//   Z layers                   (x, y, z), 0 = empty
//
// The body is read as one stream of whitespace-separated integers (spaces,
// tabs, CR, LF; blank lines between layers allowed; how rows are broken into
// lines does not matter): the n-th number, n = x + X * (y + Y * z), is cell
// (x, y, z), matching VoxelGrid::cells. Cell (x, y, z) is the unit cube
// [x, x+1] x [y, y+1] x [z, z+1].
//
// Checked against the data sets: the TopoLite meshes of
// Cube_4x4x4_K9 and bunny_15x14x11_K80 are these cubes (scaled) under the
// proper rotation (x, y, z) -> (x, z, Y - y), so the layout is a rigid image
// of the meshes and any answer about motions carries over.
//
// VoxelGrid::ids are the distinct nonzero ids AS WRITTEN (a part written
// "007" is named "007"), sorted numerically ("9" before "010"); ids may have
// any number of digits. One number written two ways ("1" and "01") is an
// error: it would be one part with two names or two parts with one number.
// Every spelling of zero ("0", "00", "-0") is an empty cell.
//
// Every problem raises InputError "SOURCE:LINE: PROBLEM" (one line): a
// missing or malformed header, a dimension that is not a positive integer,
// more than 10^8 cells, a token that is not a nonnegative integer, a negative
// id, an id written two ways, too few or too many numbers, no nonzero cell.
#pragma once

#include <cstddef>
#include <string>

#include "interlock/io/input_error.h"
#include "interlock/model/voxel_grid.h"

namespace interlock {

// Largest accepted X * Y * Z.
inline constexpr std::size_t kMaxPuzCells = 100000000;

// `source` names the input in error messages.
VoxelGrid parse_puz(const std::string& text, const std::string& source);
// The file's bytes through parse_puz; unreadable files raise InputError too.
VoxelGrid read_puz_file(const std::string& path);

}  // namespace interlock
