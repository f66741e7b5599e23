// Writers for the formats the readers read: meshes (OFF, OBJ, ASCII STL,
// ASCII PLY), contacts files (interlock-contacts/1) and manifests
// (interlock-assembly/1). Every number is written exactly as the readers
// spell it (an integer, or a fraction such as 1/3, which interlock reads but
// other programs may not), so reading a written file gives back exactly
// what was written: for meshes, when the vertices are in the order the
// faces first use them (as the readers return them) and, for STL, every
// face is a triangle and no two vertices are equal.
#pragma once

#include <string>
#include <vector>

#include "interlock/io/mesh_readers.h"
#include "interlock/model/contact_set.h"

namespace interlock {

// OFF (with `comment` as a comment line after the header, if not empty),
// PLY (ASCII, `comment` as its comment) or STL (ASCII, the part's name as
// the solid's name) text for one part.
std::string off_text(const PartMesh& mesh, const std::string& comment = "");
std::string ply_text(const PartMesh& mesh, const std::string& comment = "");
// Throws std::invalid_argument for a face that is not a triangle.
std::string stl_text(const PartMesh& mesh);
// OBJ text with one object (`o NAME`) per part.
std::string obj_text(const std::vector<PartMesh>& parts);

// The file in the format of its extension (mesh_format_of), one part per
// file except for OBJ. InputError if the file cannot be written or the
// extension is not a mesh format.
void write_mesh_file(const std::vector<PartMesh>& parts, const std::string& path);

// An interlock-contacts/1 document (exact numbers as strings).
std::string contacts_json(const ContactSet& contacts, const std::string& description = "");
void write_contacts_file(const ContactSet& contacts, const std::string& path, const std::string& description = "");

// An interlock-assembly/1 manifest: parts by name and file (relative to the
// manifest's directory), groups and ground.
struct ManifestPart {
  std::string name;
  std::string file;
};

struct Manifest {
  std::string description;
  std::vector<ManifestPart> parts;
  std::vector<std::vector<std::string>> groups;
  std::vector<std::string> fixed;
};

std::string manifest_json(const Manifest& manifest);
void write_manifest_file(const Manifest& manifest, const std::string& path);

// `text` as the whole file; InputError "PATH: cannot write file: REASON".
void write_text_file(const std::string& path, const std::string& text);

}  // namespace interlock
