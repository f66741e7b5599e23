#include "interlock/io/certificate_json.h"

#include <nlohmann/json.hpp>

#include "interlock/io/writers.h"

namespace interlock {
namespace {

using json = nlohmann::json;

json exact_strings(const Vector& v) {
  json out = json::array();
  for (const Rational& x : v) out.push_back(x.to_string());
  return out;
}

json part_names(const ContactSet& assembly, const std::vector<std::size_t>& parts) {
  json out = json::array();
  for (std::size_t p : parts) out.push_back(assembly.parts[p]);
  return out;
}

json row_json(const CertificateRow& row) {
  if (row.from_union) return {{"union", row.contact}, {"constraint", row.constraint}};
  return {{"contact", row.contact}};
}

json zero_json(const ZeroCombination& zero) {
  json rows = json::array();
  for (const CertificateRow& row : zero.rows) rows.push_back(row_json(row));
  return {{"rows", std::move(rows)}, {"weights", exact_strings(zero.weights)}, {"basis", zero.basis}};
}

json node_json(const CertificateNode& node) {
  switch (node.kind) {
    case CertificateNode::Kind::split:
      return {{"split", node.index}, {"moves", node_json(node.children[0])}, {"stays", node_json(node.children[1])}};
    case CertificateNode::Kind::choose: {
      json options = json::array();
      for (const CertificateNode& option : node.children) options.push_back(node_json(option));
      return {{"choose", node.index}, {"options", std::move(options)}};
    }
    case CertificateNode::Kind::zero:
      return {{"zero", zero_json(node.zero)}};
    case CertificateNode::Kind::no_mover:
      break;
  }
  return {{"no_mover", true}};
}

json motion_field_object(const std::vector<Vector>& field, const ContactSet& assembly) {
  json out = json::object();
  for (std::size_t p = 0; p < field.size(); ++p)
    if (!is_zero(field[p])) out[assembly.parts[p]] = exact_strings(field[p]);
  return out;
}

}  // namespace

std::string motion_field_json(const std::vector<Vector>& field, const ContactSet& assembly) {
  return motion_field_object(field, assembly).dump();
}

std::string certificate_json(const Certificate& certificate, const ContactSet& assembly) {
  json bodies = json::array();
  for (const std::vector<std::size_t>& body : certificate.bodies) bodies.push_back(part_names(assembly, body));
  json out = {{"format", "interlock-certificate/1"},
              {"claim", to_string(certificate.claim)},
              {"motion", to_string(certificate.motion)},
              {"hands", certificate.any_hands ? "any" : "two"},
              {"contacts", json::parse(contacts_json(assembly))},
              {"bodies", std::move(bodies)},
              {"fixed", part_names(assembly, certificate.fixed)}};
  if (certificate.claim == CertificateClaim::separable)
    out["separation"] = {{"subset", part_names(assembly, certificate.separation.subset)},
                         {"twist", exact_strings(certificate.separation.twist)}};
  else if (certificate.claim == CertificateClaim::mobile)
    out["motion_field"] = motion_field_object(certificate.motion_field, assembly);
  else
    out["tree"] = node_json(certificate.tree);
  return out.dump() + "\n";
}

}  // namespace interlock
