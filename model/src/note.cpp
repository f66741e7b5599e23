#include "interlock/model/note.h"

namespace interlock {

const char* to_string(Note::Kind kind) {
  switch (kind) {
    case Note::Kind::directory_manifest:
      return "directory_manifest";
    case Note::Kind::stl_solids:
      return "stl_solids";
    case Note::Kind::ignored_files:
      return "ignored_files";
    case Note::Kind::disconnected_shells:
      return "disconnected_shells";
    case Note::Kind::reflecting_transform:
      return "reflecting_transform";
    case Note::Kind::compas_supports:
      return "compas_supports";
    case Note::Kind::compas_skipped_nodes:
      return "compas_skipped_nodes";
    case Note::Kind::repeated_points:
      return "repeated_points";
    case Note::Kind::clockwise_polygon:
      return "clockwise_polygon";
    case Note::Kind::flipped_faces:
      return "flipped_faces";
    case Note::Kind::merged_vertices:
      return "merged_vertices";
    case Note::Kind::zero_area_faces:
      return "zero_area_faces";
  }
  return "unknown";
}

}  // namespace interlock
