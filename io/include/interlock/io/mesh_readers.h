// Readers for polygon mesh files: OFF, OBJ, STL (ASCII and binary) and PLY
// (ASCII and binary, both byte orders), each giving exact PartMeshes.
//
// Exactness. A coordinate written as text is the exact number its text
// spells, read by interlock::parse_number: "0.1" is 1/10, "1.0e+00" is 1,
// "3/7" is 3/7 (the grammar is in interlock/kernel/parse_number.h and
// docs/formats.md). "nan", "inf" and hexadecimal are errors. A binary float32
// or float64 is its exact binary value: the float 0.1f is
// 13421773/134217728, not 1/10. A non-finite binary value is an error.
//
// What every reader returns. Each PartMesh holds only the vertices its faces
// use, renumbered 0, 1, ... in the order the faces first use them, and the
// faces in file order with their vertex order as written (the orientation
// the file gives). Every face has at least 3 vertices. No geometric repair
// is made: coincident vertices stay distinct vertices (except in STL, see
// below), and faces repeating an index or degenerate faces are kept as given.
// A file without any face is an error ("no faces").
//
// OFF. An optional header word OFF, also with the prefixes ST (texture
// coordinates), C (colours) and N (normals) in this order (COFF, NOFF,
// STCNOFF, ...); 4OFF, nOFF and binary OFF are not read. Then the counts
// "V F [E]" (the edge count is ignored; the counts may follow the header word
// on its line), V vertex lines "x y z [extras]" and F face lines
// "n i_1 ... i_n [colour]", indices from 0. One vertex or face per line;
// whatever follows x y z or the n indices (normals, colours, texture
// coordinates) is ignored. `#` starts a comment, blank lines are skipped.
// Anything but comments after the F faces is an error.
//
// OBJ. Statements, one per line; a line ending in a backslash continues on
// the next one, `#` starts a comment. Read:
//   v x y z [w]      a vertex; w, if given, must be 1 (homogeneous
//                    coordinates are not supported); "v x y z r g b" (vertex
//                    colours) is accepted, the colour ignored
//   f v_1 v_2 ...    a face of at least 3 vertices; each v_k is i, i/t,
//                    i//n or i/t/n; i counts from 1 (the vertex may be
//                    defined after the face), or, negative, backwards from
//                    the last vertex defined before the face (-1 is the
//                    latest); t and n must be integers, they are not used
//   o NAME, g NAME   object and group names (the rest of the line, blanks
//                    between words collapsed to one space: "g a  b" is "a b")
// Ignored: vt, vn, vp, l, p, s, usemtl, mtllib, free-form geometry (cstype,
// curv, surf, ...) and every other statement. If the file has an `o`
// statement, each object is a part named by its object name and `g` is
// ignored; otherwise each group (`g`) is a part. Faces before the first
// o (or g) statement, or after an `o`/`g` without a name, form the part named
// `stem`. Parts come in the order of their first face; objects without faces
// are skipped. Two `o` statements with faces after them may not give one
// name (also not `stem` when faces precede the first `o`): an error naming
// both lines, not a merge. A group reopened by a later `g` of its name
// takes its faces (OBJ's group semantics). The source of a named part is
// "SOURCE (object NAME)".
//
// STL. ASCII: "solid [name]", facets "facet normal nx ny nz / outer loop /
// vertex x y z (3 times) / endloop / endfacet", then "endsolid [name]";
// keywords in any case. A file with one solid is one part named `stem`; a
// file with several gives one part per solid, named by the solid's name
// (blanks collapsed) or, without one, `stem`_K (K from 1, its place), with
// source "SOURCE (solid NAME)"; two solids of one name are an error. Binary: an
// 80-byte header, a little-endian uint32 triangle count and 50 bytes per
// triangle (normal, 3 vertices as little-endian float32, uint16 attribute).
// A file is binary if its size is exactly 84 + 50 * count, even if it starts
// with "solid" (many binary files do); otherwise it must be ASCII. STL lists
// every triangle's vertices separately: vertices with exactly equal
// coordinates are merged into one (-0 equals 0), within a solid. The stored normals are not
// read (not even checked: they are often wrong or "nan"); orientation comes
// from the vertex order, counter-clockwise seen from outside.
//
// PLY. Header "ply", "format ascii|binary_little_endian|binary_big_endian
// 1.0", "comment ..." and "obj_info ..." lines, "element NAME COUNT",
// "property TYPE NAME" and "property list COUNT_TYPE ITEM_TYPE NAME",
// "end_header". Types: char uchar short ushort int uint float double and
// int8 uint8 int16 uint16 int32 uint32 float32 float64. Element `vertex` must
// have scalar properties x, y, z (any type); element `face` a list property
// vertex_indices (or vertex_index) with integer count and index types;
// indices count from 0. All other properties and elements (edge, material,
// ...) are skipped. Elements may come in any order. ASCII data is read as
// whitespace-separated words (how they are broken into lines does not
// matter); skipped ASCII values are not checked. Data beyond the declared
// elements is an error.
//
// Errors. Every problem raises InputError, one line:
//   "SOURCE:LINE: PROBLEM"          text formats (LINE from 1), e.g.
//       a.off:6: vertex index 3 out of range (3 vertices, indices from 0)
//       a.obj:4: face with 2 vertices (at least 3 needed)
//       a.ply:12: malformed number "1,5": unexpected character ','
//   "SOURCE: byte OFFSET: PROBLEM"  binary formats (OFFSET from 0), e.g.
//       a.stl: byte 162: triangle 1: vertex 1 has coordinate y = infinity
//       a.ply: byte 184: element "vertex" declares 1152921504606846976
//           instances of at least 12 bytes each, but only 10 bytes remain
// Element numbers in messages (triangle 1, face 3) count from 0, like PLY
// and OFF indices. Text quoted from the file is shortened and escaped.
// Counts in headers never make a reader allocate or loop beyond what the
// file's size can hold.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "interlock/io/input_error.h"
#include "interlock/model/mesh.h"

namespace interlock {

enum class MeshFormat { off, obj, stl, ply };

// The format named by the file extension, case-insensitive (.off .obj .stl
// .ply); nullopt for any other extension or none.
std::optional<MeshFormat> mesh_format_of(const std::string& path);

// Parses the bytes of a mesh file. `source` names the input in messages and
// in PartMesh::source; `stem` is the name of a part not named by the file
// (every part but those of OBJ objects and groups).
std::vector<PartMesh> parse_mesh(const std::string& bytes, MeshFormat format, const std::string& source,
                                 const std::string& stem);

// Reads the file (at most kMaxInputBytes) and parses it in the format of its
// extension, with stem = the file name without directory and extension.
// Unreadable files and unknown extensions raise InputError too.
std::vector<PartMesh> read_mesh_file(const std::string& path);

}  // namespace interlock
