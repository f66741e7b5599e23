#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "interlock/io/writers.h"

namespace interlock {
namespace {

nlohmann::json exact_strings(const Vector& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const Rational& x : v) out.push_back(x.to_string());
  return out;
}

nlohmann::json point_plane(const Vector& point, const Vector& normal) {
  return {{"point", exact_strings(point)}, {"normal", exact_strings(normal)}};
}

nlohmann::json union_contact_json(const ContactSet& contacts, const UnionContact& u) {
  nlohmann::json any_of = nlohmann::json::array();
  for (const std::vector<PointPlane>& alternative : u.alternatives) {
    nlohmann::json all_of = nlohmann::json::array();
    for (const PointPlane& c : alternative) all_of.push_back(point_plane(c.point, c.normal));
    any_of.push_back(all_of);
  }
  return {{"moving", contacts.parts[u.moving]}, {"fixed", contacts.parts[u.fixed]}, {"any_of", any_of}};
}

}  // namespace

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(path, "", std::string("cannot write file: ") + std::strerror(errno));
}

std::string contacts_json(const ContactSet& contacts, const std::string& description) {
  nlohmann::json rows = nlohmann::json::array();
  for (const Contact& c : contacts.contacts) {
    nlohmann::json entry = point_plane(c.point, c.normal);
    entry["moving"] = contacts.parts[c.moving];
    entry["fixed"] = contacts.parts[c.fixed];
    rows.push_back(entry);
  }
  nlohmann::json out = {{"format", "interlock-contacts/1"}, {"parts", contacts.parts}, {"contacts", rows}};
  if (!description.empty()) out["description"] = description;
  if (!contacts.union_contacts.empty()) {
    nlohmann::json unions = nlohmann::json::array();
    for (const UnionContact& u : contacts.union_contacts) unions.push_back(union_contact_json(contacts, u));
    out["union_contacts"] = unions;
  }
  return out.dump(1) + "\n";
}

void write_contacts_file(const ContactSet& contacts, const std::string& path, const std::string& description) {
  write_text_file(path, contacts_json(contacts, description));
}

std::string manifest_json(const Manifest& manifest) {
  nlohmann::ordered_json out;
  out["format"] = "interlock-assembly/1";
  if (!manifest.description.empty()) out["description"] = manifest.description;
  out["parts"] = nlohmann::ordered_json::array();
  for (const ManifestPart& part : manifest.parts) out["parts"].push_back({{"name", part.name}, {"file", part.file}});
  if (!manifest.groups.empty()) out["groups"] = manifest.groups;
  if (!manifest.fixed.empty()) out["fixed"] = manifest.fixed;
  return out.dump(2) + "\n";
}

void write_manifest_file(const Manifest& manifest, const std::string& path) {
  write_text_file(path, manifest_json(manifest));
}

}  // namespace interlock
