// The readers behind load_assembly (assembly_loader.h), one per format, and
// the JSON checks they share.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "interlock/io/message_text.h"
#include "interlock/kernel/rational.h"
#include "interlock/model/assembly.h"
#include "json_document.h"

namespace interlock {

inline constexpr const char* kManifestFormat = "interlock-assembly/1";
inline constexpr const char* kPolygonsFormat = "interlock-polygons/1";
// A directory holding a file of this name is read as that file.
inline constexpr const char* kDirectoryManifest = "assembly.json";

// The pointers of the parts of a manifest or polygons file, by part name.
using PartPointers = std::map<std::string, std::string>;

// /parts/i/name: a nonempty string not used by an earlier part; records it.
std::string read_part_name(const JsonDocument& doc, const nlohmann::json& part, const std::string& pointer,
                           PartPointers& parts);
// The optional top-level "groups" and "fixed", naming parts in `parts`.
void read_groups_and_fixed(const JsonDocument& doc, const PartPointers& parts, Assembly& out);

// The formats: the document's "format" (or COMPAS shape) is already known.
Assembly read_manifest(const JsonDocument& doc, const std::string& base_directory);
Assembly read_polygons(const JsonDocument& doc);
Assembly read_compas(const JsonDocument& doc);

}  // namespace interlock
