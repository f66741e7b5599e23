// What reading an assembly or analysing its contacts changed or assumed:
// data for a renderer (the CLI phrases it; apps/include/interlock/apps/note_text.h).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "interlock/kernel/rational.h"

namespace interlock {

struct Note {
  enum class Kind {
    directory_manifest,    // `file`: the manifest read in place of the directory's meshes
    stl_solids,            // `file` held several solids `names`, read as one part each
    ignored_files,         // `names`: directory entries without a mesh extension
    disconnected_shells,   // `part`'s surface has `count` connected shells; they move as one part
    reflecting_transform,  // `part`'s manifest transform has det R = `value` < 0; its faces were reversed
    compas_supports,       // `names`: the COMPAS is_support nodes, fixed
    compas_skipped_nodes,  // `names`: COMPAS nodes without a block, skipped
    repeated_points,       // `part`'s polygon: `count` repeated consecutive points dropped
    clockwise_polygon,     // `part`'s polygon was clockwise: reversed
    flipped_faces,         // `part`'s faces were oriented inward: all flipped
    merged_vertices,       // `part`: `count` vertices with equal coordinates merged
    zero_area_faces,       // `part`: `count` faces of zero area ignored
  };
  Kind kind = Kind::directory_manifest;
  std::string part;  // the part's name, for the kinds about one part
  std::size_t count = 0;
  std::vector<std::string> names;  // parts, files or nodes, for the kinds that list them
  std::string file;                // the file, for the kinds about one file
  Rational value;
  // A note of a kind about one part, one list of names, or one file.
  static Note on_part(Kind kind, std::string part, std::size_t count = 0) {
    Note note;
    note.kind = kind;
    note.part = std::move(part);
    note.count = count;
    return note;
  }
  static Note on_names(Kind kind, std::vector<std::string> names, std::string file = "") {
    Note note;
    note.kind = kind;
    note.names = std::move(names);
    note.file = std::move(file);
    return note;
  }
  static Note on_file(Kind kind, std::string file) { return on_names(kind, {}, std::move(file)); }
  friend bool operator==(const Note& a, const Note& b) {
    return a.kind == b.kind && a.part == b.part && a.file == b.file && a.names == b.names && a.count == b.count &&
           a.value == b.value;
  }
};

// The kind's name, as in JSON: "merged_vertices".
const char* to_string(Note::Kind kind);

}  // namespace interlock
