// COMPAS assemblies (compas_assembly's JSON export), in the newer layout
// (dtype + data/graph/data, compas 2) and the older one (a bare network,
// compas 1). A foreign format: keys this reader does not need are ignored.
#include <algorithm>
#include <array>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "assembly_formats.h"
#include "interlock/kernel/parse_number.h"

namespace interlock {
namespace {

using json = nlohmann::json;

// A value of the document and its JSON pointer.
struct Located {
  const json& value;
  std::string pointer;
};

Located object_member(const JsonDocument& doc, const Located& parent, const char* key, const std::string& what) {
  std::string pointer = json_pointer_child(parent.pointer, key);
  const json& value = doc.require_key(parent.value, parent.pointer, key, what);
  return {doc.require_object(value, pointer, "an object (" + what + ")"), std::move(pointer)};
}

// The first of the keys present with an object value (default attributes are
// "default_vertex_attributes" in compas 2, "dva" in compas 1).
std::optional<Located> optional_object(const Located& parent, std::initializer_list<const char*> keys) {
  for (const char* key : keys)
    if (const auto it = parent.value.find(key); it != parent.value.end() && it->is_object())
      return Located{*it, json_pointer_child(parent.pointer, key)};
  return std::nullopt;
}

// The value of a key written as a decimal integer (COMPAS writes str(int)).
std::optional<Rational> integer_key(const std::string& key) {
  const std::size_t digits = key.size() > 0 && key[0] == '-' ? 1 : 0;
  if (key.size() == digits || key.find_first_not_of("0123456789", digits) != std::string::npos) return std::nullopt;
  return parse_number(key);
}

// The members of an object in key order: integer keys numerically, then the
// others in byte order.
std::vector<json::const_iterator> in_key_order(const json& object) {
  struct Member {
    std::optional<Rational> number;
    json::const_iterator it;
  };
  std::vector<Member> members;
  for (auto it = object.begin(); it != object.end(); ++it) members.push_back({integer_key(it.key()), it});
  std::stable_sort(members.begin(), members.end(), [](const Member& a, const Member& b) {
    if (a.number && b.number) return *a.number < *b.number;
    return a.number.has_value() && !b.number.has_value();  // else byte order, kept by the stable sort
  });
  std::vector<json::const_iterator> out;
  for (const Member& m : members) out.push_back(m.it);
  return out;
}

// Keeps only the vertices some face uses, in their order, as the mesh
// readers do: a vertex on no face is no part of the boundary.
void drop_unused_vertices(PartMesh& mesh) {
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& face : mesh.faces)
    for (std::size_t v : face) used[v] = true;
  std::vector<std::size_t> new_index(mesh.vertices.size());
  std::vector<Vec3> kept;
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (!used[v]) continue;
    new_index[v] = kept.size();
    kept.push_back(std::move(mesh.vertices[v]));
  }
  for (auto& face : mesh.faces)
    for (std::size_t& v : face) v = new_index[v];
  mesh.vertices = std::move(kept);
}

PartMesh read_block_mesh(const JsonDocument& doc, const Located& mesh) {
  PartMesh out;
  const Located vertices = object_member(doc, mesh, "vertex", "the block's vertices {KEY: {\"x\", \"y\", \"z\"}}");
  const std::optional<Located> defaults = optional_object(mesh, {"default_vertex_attributes", "dva"});
  std::map<Rational, std::size_t> index_of;  // vertex key -> index in out.vertices
  for (const auto& it : in_key_order(vertices.value)) {
    const std::string pointer = json_pointer_child(vertices.pointer, it.key());
    const std::optional<Rational> key = integer_key(it.key());
    if (!key) doc.fail(pointer, "vertex key " + in_quotes(it.key()) + " is not an integer (faces list vertex keys)");
    if (!index_of.emplace(*key, out.vertices.size()).second)
      doc.fail(pointer, "vertex key " + in_quotes(it.key()) + " repeats the integer " + key->to_string());
    const json& vertex = doc.require_object(it.value(), pointer, "a vertex {\"x\", \"y\", \"z\"}");
    Vec3 point;
    for (std::size_t k = 0; k < 3; ++k) {
      const char* const axis = std::array{"x", "y", "z"}[k];
      if (const auto c = vertex.find(axis); c != vertex.end()) {
        point[k] = doc.number(*c, json_pointer_child(pointer, axis));
      } else if (defaults && defaults->value.contains(axis)) {
        point[k] = doc.number(defaults->value[axis], json_pointer_child(defaults->pointer, axis));
      } else {
        doc.fail(pointer, std::string("missing coordinate \"") + axis + "\" (and no default vertex attribute)");
      }
    }
    out.vertices.push_back(std::move(point));
  }

  const Located faces = object_member(doc, mesh, "face", "the block's faces {KEY: [vertex keys]}");
  if (faces.value.empty()) doc.fail(faces.pointer, "no faces");
  for (const auto& it : in_key_order(faces.value)) {
    const std::string pointer = json_pointer_child(faces.pointer, it.key());
    const json& list = doc.require_array(it.value(), pointer, "a face (an array of vertex keys)");
    if (list.size() < 3) doc.fail(pointer, std::to_string(list.size()) + " vertices; a face needs at least 3");
    std::vector<std::size_t> face;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string vertex_pointer = json_pointer_child(pointer, k);
      const std::optional<std::string> text = text_of(list[k]);
      const std::optional<Rational> key = text ? integer_key(*text) : std::nullopt;
      if (!key) doc.fail(vertex_pointer, "expected a vertex key (an integer), got " + doc.describe(list[k]));
      const auto found = index_of.find(*key);
      if (found == index_of.end()) doc.fail(vertex_pointer, "unknown vertex " + key->to_string());
      face.push_back(found->second);
    }
    out.faces.push_back(std::move(face));
  }
  drop_unused_vertices(out);
  return out;
}

bool is_support(const JsonDocument& doc, const Located& node, bool by_default) {
  const auto it = node.value.find("is_support");
  if (it == node.value.end()) return by_default;
  if (!it->is_boolean())
    doc.fail(json_pointer_child(node.pointer, "is_support"), "expected true or false, got " + doc.describe(*it));
  return it->get<bool>();
}

// The graph's data: the root in compas 1, nested under data/graph/data in compas 2.
Located graph_data(const JsonDocument& doc) {
  const Located root{doc.root(), ""};
  if (!root.value.contains("dtype")) return root;
  const Located data = object_member(doc, root, "data", "the assembly's data");
  return object_member(doc, object_member(doc, data, "graph", "the assembly's graph"), "data", "the graph's data");
}

}  // namespace

Assembly read_compas(const JsonDocument& doc) {
  const Located graph = graph_data(doc);
  bool support_by_default = false;
  if (const std::optional<Located> defaults = optional_object(graph, {"default_node_attributes", "dna"})) {
    const auto it = defaults->value.find("is_support");
    support_by_default = it != defaults->value.end() && it->is_boolean() && it->get<bool>();
  }

  const Located nodes = object_member(doc, graph, "node", "the assembly's blocks by node key");
  Assembly out;
  std::vector<std::string> supports, skipped;
  for (const auto& it : in_key_order(nodes.value)) {
    const Located node{it.value(), json_pointer_child(nodes.pointer, it.key())};
    doc.require_object(node.value, node.pointer, "a node (an object)");
    const auto block = node.value.find("block");
    if (block == node.value.end() || block->is_null()) {
      skipped.push_back(it.key());
      continue;
    }
    if (it.key().empty()) doc.fail(node.pointer, "empty node key; a part needs a name");
    const Located block_at{*block, json_pointer_child(node.pointer, "block")};
    doc.require_object(block_at.value, block_at.pointer, "a block (an object) or null");
    // compas 2 keeps a block's mesh under "data", compas 1 under "value".
    const char* mesh_key = block_at.value.contains("data") ? "data" : "value";
    if (!block_at.value.contains(mesh_key))
      doc.fail(block_at.pointer, "missing key \"data\" (the block's mesh; older files call it \"value\")");
    PartMesh part = read_block_mesh(doc, object_member(doc, block_at, mesh_key, "the block's mesh"));
    part.name = it.key();
    part.source = doc.source() + " (node " + it.key() + ")";
    if (is_support(doc, node, support_by_default)) {
      out.fixed.push_back(part.name);
      supports.push_back(part.name);
    }
    out.parts.push_back(std::move(part));
  }
  if (out.parts.empty()) doc.fail(nodes.pointer, "no node has a block; there are no parts");
  if (!supports.empty()) out.notes.push_back(Note::on_names(Note::Kind::compas_supports, std::move(supports)));
  if (!skipped.empty()) out.notes.push_back(Note::on_names(Note::Kind::compas_skipped_nodes, std::move(skipped)));
  return out;
}

}  // namespace interlock
