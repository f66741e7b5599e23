#include "verify_commands.h"

#include <cctype>
#include <iostream>
#include <nlohmann/json.hpp>

#include "interlock/apps/report.h"
#include "interlock/io/assembly_input.h"
#include "interlock/io/input_files.h"
#include "interlock/pipeline/contacts.h"

namespace interlock {
namespace {

using json = nlohmann::ordered_json;

constexpr int kAllValid = 0;
constexpr int kNotAllValid = 1;

std::vector<std::string> names_of(const ContactSet& contacts, const std::vector<std::size_t>& parts) {
  std::vector<std::string> out;
  for (const std::size_t p : parts) out.push_back(contacts.parts[p]);
  return out;
}

std::vector<std::string> exact_texts(const Vector& v) {
  std::vector<std::string> out;
  for (const Rational& x : v) out.push_back(x.to_string());
  return out;
}

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

// At most `shown` items, then how many more (a verdict stays one readable line).
std::string capped(std::vector<std::string> items, const std::string& separator, std::size_t shown) {
  if (items.size() <= shown) return joined(items, separator);
  const std::size_t more = items.size() - shown;
  items.resize(shown);
  return joined(items, separator) + separator + "and " + std::to_string(more) + " more (see --json)";
}

std::string indices_text(const std::vector<std::size_t>& indices) {
  std::vector<std::string> items;
  for (const std::size_t i : indices) items.push_back(std::to_string(i));
  return capped(std::move(items), " ", 20);
}

// The moving parts' twists, by name.
json motion_field_object(const ContactSet& contacts, const std::vector<Vector>& field) {
  json out = json::object();
  for (std::size_t p = 0; p < field.size(); ++p)
    if (!is_zero(field[p])) out[contacts.parts[p]] = exact_texts(field[p]);
  return out;
}

json counterexample_json(const ContactSet& contacts, const ClaimVerdict& v) {
  if (v.separation)
    return {{"subset", names_of(contacts, v.separation->subset)}, {"twist", exact_texts(v.separation->twist)}};
  if (!v.motion_field.empty()) return {{"motion_field", motion_field_object(contacts, v.motion_field)}};
  return nullptr;
}

std::string claims_json(const ContactSet& contacts, const ClaimsFile& claims,
                        const std::vector<ClaimVerdict>& verdicts) {
  json list = json::array();
  for (std::size_t i = 0; i < verdicts.size(); ++i)
    list.push_back({{"index", i},
                    {"claim", to_string(claims.claims[i].kind)},
                    {"verdict", to_string(verdicts[i].verdict)},
                    {"violated", verdicts[i].violated},
                    {"counterexample", counterexample_json(contacts, verdicts[i])}});
  return json{{"verdicts", std::move(list)}}.dump(2) + "\n";
}

std::string violations_text(const ClaimVerdict& v) {
  std::string out;
  if (!v.violated.empty()) out = "violated contacts " + indices_text(v.violated);
  if (!v.violated_unions.empty())
    out += (out.empty() ? "" : "; ") + std::string("violated union contacts ") + indices_text(v.violated_unions);
  return out;
}

std::string motion_field_text(const ContactSet& contacts, const std::vector<Vector>& field) {
  std::vector<std::string> moving;
  for (std::size_t p = 0; p < field.size(); ++p)
    if (!is_zero(field[p])) moving.push_back(contacts.parts[p] + " " + join_exact(field[p]));
  return capped(std::move(moving), ", ", 10);
}

// Why the claim fails, for people.
std::string problem_text(const ContactSet& contacts, const ClaimVerdict& v) {
  switch (v.problem) {
    case ClaimProblem::violates_contacts:
      return violations_text(v);
    case ClaimProblem::no_motion:
      return "nothing moves relative to the rest (a zero twist, or every part with the same twist)";
    case ClaimProblem::moves_fixed_part:
      return "a fixed part moves";
    case ClaimProblem::splits_body:
      return "parts of one body (a group or the ground) move differently";
    case ClaimProblem::separates:
      return "{" + capped(names_of(contacts, v.separation->subset), ", ", 10) + "} moves with twist " +
             join_exact(v.separation->twist) + " while the rest stays";
    case ClaimProblem::moves:
      return "mobile: " + motion_field_text(contacts, v.motion_field);
    case ClaimProblem::certificate_claim:
      return "the certificate proves another claim, motion or hands";
    case ClaimProblem::certificate_contacts:
      return "the certificate is about other contacts than these";
    case ClaimProblem::certificate_bodies:
      return "the certificate glues parts that the claim does not, or has another ground";
    case ClaimProblem::certificate_invalid:
      return "the certificate is invalid at " + v.certificate_path + ": " + v.certificate_reason;
    case ClaimProblem::bounds_disagree:
      return "the outer and inner bounds of the segment contacts answer differently";
    case ClaimProblem::one_bound:
      return "the contacts file holds only one bound of its segment contacts (its \"bound\"), which does not decide";
    default:
      return "";
  }
}

std::string claims_text(const ContactSet& contacts, const ClaimsFile& claims,
                        const std::vector<ClaimVerdict>& verdicts) {
  std::string out;
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const ClaimVerdict& v = verdicts[i];
    std::string verdict = to_string(v.verdict);
    for (char& c : verdict) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    out += "claim " + std::to_string(i) + " (" + to_string(claims.claims[i].kind) + ", " +
           to_string(claims.claims[i].motion) + "): " + verdict;
    if (v.problem != ClaimProblem::none) out += ": " + problem_text(contacts, v);
    out += "\n";
  }
  return out;
}

}  // namespace

ClaimsInput verify_input(const std::string& path, const std::optional<ToleranceOptions>& tolerance) {
  ContactsOrAssembly input = read_contacts_or_assembly(path);
  if (input.contacts) {
    if (tolerance) throw InputError("--tolerance", "", "snaps the meshes of an assembly, not a contacts file");
    return claims_input(*input.contacts, input.settings);
  }
  if (tolerance) apply_tolerance(input.assembly, *tolerance);
  return claims_input(input.assembly);
}

int run_claims(const ClaimsInput& input, const std::string& claims_path, bool json) {
  const ContactSet& contacts = input.contacts.assembly;
  const ClaimsFile claims = read_claims_file(claims_path, contacts.parts, contacts.ambient);
  const std::vector<ClaimVerdict> verdicts = evaluate_claims(input, claims);
  std::cout << (json ? claims_json(contacts, claims, verdicts) : claims_text(contacts, claims, verdicts));
  for (const ClaimVerdict& v : verdicts)
    if (v.verdict != Verdict::valid) return kNotAllValid;
  return kAllValid;
}

}  // namespace interlock
