// The readers behind load_assembly (assembly_loader.h), one per format, and
// the JSON checks they share.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "exact_json.h"
#include "interlock/contact/mesh.h"
#include "interlock/kernel/rational.h"

namespace interlock {

inline constexpr const char* kManifestFormat = "interlock-assembly/1";
inline constexpr const char* kPolygonsFormat = "interlock-polygons/1";

// One parsed JSON document and its name; every failure is the InputError
// "SOURCE: POINTER: PROBLEM".
class AssemblyDocument {
 public:
  AssemblyDocument(ExactJson doc, const std::string& source);

  const nlohmann::json& root() const { return doc_.root; }
  // The source as given (for PartMesh::source), and shortened for messages.
  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const;

  // A JSON string written as a string, not as a number literal.
  bool is_text(const nlohmann::json& value) const;
  // "the string "x"", "the number 3", "an array", ... for messages.
  std::string describe(const nlohmann::json& value) const;

  void check_keys(const nlohmann::json& object, const std::string& pointer, std::initializer_list<const char*> allowed,
                  const std::string& what) const;
  const nlohmann::json& require_object(const nlohmann::json& value, const std::string& pointer,
                                       const std::string& what) const;
  const nlohmann::json& require_array(const nlohmann::json& value, const std::string& pointer,
                                      const std::string& what) const;
  const nlohmann::json& require_key(const nlohmann::json& object, const std::string& pointer, const char* key,
                                    const std::string& what) const;
  const std::string& require_text(const nlohmann::json& value, const std::string& pointer,
                                  const std::string& what) const;
  // A number written as a JSON number literal or as a string ("1/3").
  Rational number(const nlohmann::json& value, const std::string& pointer) const;

 private:
  ExactJson doc_;
  std::string source_;
  std::string where_;
};

// The pointers of the parts of a manifest or polygons file, by part name.
using PartPointers = std::map<std::string, std::string>;

// /parts/i/name: a nonempty string not used by an earlier part; records it.
std::string read_part_name(const AssemblyDocument& doc, const nlohmann::json& part, const std::string& pointer,
                           PartPointers& parts);
// The optional top-level "groups" and "fixed", naming parts in `parts`.
void read_groups_and_fixed(const AssemblyDocument& doc, const PartPointers& parts, MeshAssembly& out);

// "a, b, c" with at most `cap` items, then "and N more".
std::string capped_list(const std::vector<std::string>& items, std::size_t cap = 10);

// The formats: the document's "format" (or COMPAS shape) is already known.
MeshAssembly read_manifest(const AssemblyDocument& doc, const std::string& base_directory);
MeshAssembly read_polygons(const AssemblyDocument& doc);
MeshAssembly read_compas(const AssemblyDocument& doc);

}  // namespace interlock
