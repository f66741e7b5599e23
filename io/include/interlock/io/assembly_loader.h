// Loading assemblies of polyhedral (or planar polygonal) parts into a
// Assembly, from any of these inputs:
//
// 1. A directory of mesh files. Every regular file in it whose extension is a
//    mesh format (.off, .obj, .stl, .ply, any case) is read, in byte order of
//    the file names; each is one part named by the file stem, except that an
//    OBJ file with several objects gives one part per object, named by the
//    object (read_mesh_file in mesh_readers.h). Other files are ignored and
//    listed in a note; subdirectories are skipped. No mesh file, or two parts
//    with the same name, is an error.
//
// 2. A manifest, `interlock-assembly/1`:
//
//      {"format": "interlock-assembly/1",
//       "description": "optional free text",
//       "parts": [{"name": "lid", "file": "lid.obj"},
//                 {"name": "box", "file": "parts.obj", "object": "box",
//                  "transform": [[1, 0, 0, "1/2"], [0, 1, 0, 0], [0, 0, 1, 0]]}],
//       "groups": [["lid", "box"]],
//       "fixed": ["box"]}
//
//    Keys as in docs/formats.md: unknown keys are errors; numbers are exact
//    (JSON numbers or strings such as "1/3"). Each part has exactly the keys
//    `name` (a nonempty string, unique in the file), `file` (a mesh file,
//    relative to the manifest's directory unless absolute) and optionally
//    `object` and `transform`. The file must hold exactly one part; `object`
//    selects one object of a multi-object OBJ file by name. `transform` is
//    3 rows [r_i0, r_i1, r_i2, t_i], or 4 rows whose last is exactly
//    [0, 0, 0, 1]; every vertex x becomes R x + t, exactly. R must be
//    nonsingular; if det R < 0 (a reflection) the vertex order of every face
//    is reversed so that faces stay counter-clockwise seen from outside, and a
//    note says so. `groups` (optional) is an array of nonempty arrays of part
//    names, each part in at most one group: each group moves as one body.
//    `fixed` (optional) is an array of distinct part names: the ground.
//
// 3. A COMPAS assembly (compas_assembly's JSON export), in either layout:
//    newer `{"dtype": "compas_assembly.datastructures/Assembly", "data":
//    {"graph": {"data": {"node": NODES}}}}` with each block's mesh under
//    "block"/"data", or older (a bare COMPAS network) `{"node": NODES, ...}`
//    with the mesh under "block"/"value". NODES maps node keys to nodes; each
//    node with a non-null "block" is one part named by its key; the block's
//    mesh has "vertex": {KEY: {"x", "y", "z"}} (integer keys; a missing
//    coordinate takes the mesh's default vertex attribute) and "face": {KEY:
//    [vertex keys]}. Parts, vertices and faces are taken in key order
//    (integer keys numerically, before any other keys in byte order).
//    Vertices that no face uses are dropped, as the mesh readers do.
//    Nodes with "is_support": true (or, without the key, the graph's default
//    node attribute) are the `fixed` parts; a note lists them. COMPAS faces
//    are counter-clockwise seen from outside (every block of the COMPAS
//    example data sets has positive signed volume), as Assembly wants,
//    so they are kept as they are. Coordinates are the exact decimals
//    written in the file. Other keys are ignored; missing or malformed
//    structure that a part needs is an error.
//
// 4. Planar polygons, `interlock-polygons/1` (ambient dimension 2):
//
//      {"format": "interlock-polygons/1",
//       "description": "optional free text",
//       "parts": [{"name": "a", "polygon": [[0, 0], [1, 0], ["1/2", 1]]}],
//       "groups": [...], "fixed": [...]}
//
//    Keys, names, groups and fixed as in the manifest; each part has exactly
//    `name` and `polygon` (points [x, y]). Consecutive repeated points
//    (also the last repeating the first) are dropped with a note. Then the
//    polygon needs at least 3 points and must be simple, decided exactly: no
//    two non-adjacent edges meet, and no two adjacent edges overlap (the
//    boundary does not double back). Edge k runs from point k of the file to
//    the next one kept. A clockwise polygon is reversed, with a note.
//
// 5. A single mesh file: its parts as in 1.
//
// load_assembly decides by the path: a directory is 1; a .json file is
// dispatched on its content ("format" interlock-assembly/1 or
// interlock-polygons/1, a "dtype" starting with "compas_assembly", or a
// top-level "node" object); a mesh extension is 5. Voxel puzzles (.puz) are
// not read here (see puz_reader.h).
//
// Every problem raises InputError with a one-line message
// "FILE: POINTER: PROBLEM" for JSON files (POINTER an RFC 6901 pointer into
// the file, as in docs/formats.md), e.g.
//   m.json: /parts/1/transform: singular linear part (det R = 0)
//   p.json: /parts/2/polygon: not simple: edges 1 and 3 cross at (1/2, 0)
//   wall.json: /node/3/block/value/face/2/1: unknown vertex 17
// and "PATH: PROBLEM" for directories and mesh files. Errors inside a mesh
// file named by a manifest are prefixed by the manifest and the entry:
//   m.json: /parts/0/file: lid.obj:12: ...
#pragma once

#include <string>

#include "interlock/io/input_error.h"
#include "interlock/model/assembly.h"

namespace interlock {

Assembly load_assembly(const std::string& path);

// The JSON inputs (2, 3, 4) from their text. `source` names the input in
// messages; a manifest's relative file paths are taken relative to
// `base_directory` (the current directory if empty).
Assembly parse_assembly_json(const std::string& text, const std::string& source, const std::string& base_directory);

}  // namespace interlock
