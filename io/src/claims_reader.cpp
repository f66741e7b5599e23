#include "interlock/io/claims_reader.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include "interlock/io/input_files.h"
#include "json_document.h"

namespace interlock {
namespace {

using json = nlohmann::json;

constexpr const char* kClaimsFormat = "interlock-claims/1";
constexpr const char* kCertificateFormat = "interlock-certificate/1";

std::string child(const std::string& pointer, const char* key) { return json_pointer_child(pointer, key); }
std::string child(const std::string& pointer, std::size_t index) { return json_pointer_child(pointer, index); }

// The JSON text of `value` with every number literal written back as it was
// read, so that a document embedded in another can be read on its own.
std::string exact_text(const json& value) {
  if (is_number_literal(value)) return literal_text(value);
  if (!value.is_object() && !value.is_array()) return value.dump();
  std::string out = value.is_object() ? "{" : "[";
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (it != value.begin()) out += ",";
    if (value.is_object()) out += json(it.key()).dump() + ":";
    out += exact_text(*it);
  }
  return out + (value.is_object() ? "}" : "]");
}

// Part names (strings) resolved among one list of parts; with
// `by_index`, also 0-based indices as JSON integers (as certificates allow).
class PartNames {
 public:
  PartNames(const JsonDocument& doc, const std::vector<std::string>& parts, bool by_index = false)
      : doc_(doc), count_(parts.size()), by_index_(by_index) {
    for (std::size_t p = 0; p < parts.size(); ++p) index_.emplace(parts[p], p);
  }

  std::size_t part(const json& value, const std::string& pointer) const {
    if (by_index_ && is_number_literal(value)) return index(value, pointer);
    const std::string& name = doc_.require_text(value, pointer, "a part name");
    const auto it = index_.find(name);
    if (it == index_.end()) doc_.fail(pointer, "unknown part " + in_quotes(name) + " (not a part of the assembly)");
    return it->second;
  }

  std::size_t index(const json& value, const std::string& pointer) const {
    const Rational i = doc_.integer_literal(value, pointer, "a part index");
    if (i >= Rational(static_cast<long>(count_)))
      doc_.fail(pointer, "part index " + i.to_string() + " out of range (" + std::to_string(count_) + " parts)");
    return static_cast<std::size_t>(std::stoull(i.to_string()));
  }

  // A nonempty list of parts, sorted, each at most once.
  std::vector<std::size_t> list(const json& value, const std::string& pointer, const std::string& what) const {
    doc_.require_array(value, pointer, what + " (an array of part names)");
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::size_t p = part(value[i], child(pointer, i));
      if (std::find(out.begin(), out.end(), p) != out.end())
        doc_.fail(child(pointer, i), "part " + in_quotes(text_of(value[i]).value_or("")) + " listed twice");
      out.push_back(p);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  const JsonDocument& doc_;
  std::size_t count_;
  bool by_index_;
  std::map<std::string, std::size_t> index_;
};

ClaimKind claim_kind(const JsonDocument& doc, const json& value, const std::string& pointer) {
  const std::string& text =
      doc.require_text(value, pointer, "\"separable\", \"interlocked\", \"mobile\" or \"locked\"");
  for (const ClaimKind kind : {ClaimKind::separable, ClaimKind::interlocked, ClaimKind::mobile, ClaimKind::locked})
    if (text == to_string(kind)) return kind;
  doc.fail(pointer, "unknown claim " + in_quotes(text, 60) +
                        "; expected \"separable\", \"interlocked\", \"mobile\" or \"locked\"");
}

MotionKind motion_kind(const JsonDocument& doc, const json& value, const std::string& pointer) {
  const std::string& text = doc.require_text(value, pointer, "\"translation\" or \"rigid\"");
  if (text == "translation") return MotionKind::translation;
  if (text == "rigid") return MotionKind::rigid;
  doc.fail(pointer, "unknown motion " + in_quotes(text, 60) + "; expected \"translation\" or \"rigid\"");
}

// A twist of exactly `space.dimension()` components.
Vector read_twist(const JsonDocument& doc, const json& value, const std::string& pointer, const MotionSpace& space) {
  doc.require_array(value, pointer, "a twist (an array of numbers)");
  const std::size_t d = static_cast<std::size_t>(space.dimension());
  if (value.size() != d)
    doc.fail(pointer, std::to_string(value.size()) + " components, but a twist of " + to_string(space.kind) +
                          " motion in " + std::to_string(space.ambient) + "-D has " + std::to_string(d));
  return doc.numbers(value, pointer);
}

// The members of an interlock-certificate/1 document (at `at` in `doc`)
// that say what it proves; the checker reads the rest.
ClaimCertificate certificate_members(const JsonDocument& doc, const json& root, const std::string& at) {
  doc.require_object(root, at, "an interlock-certificate/1 document");
  const json& format = doc.require_key(root, at, "format", "\"interlock-certificate/1\"");
  if (doc.require_text(format, child(at, "format"), "the format") != kCertificateFormat)
    doc.fail(child(at, "format"), "expected \"interlock-certificate/1\", got " + doc.describe(format));
  ClaimCertificate out;
  out.claim = claim_kind(doc, doc.require_key(root, at, "claim", "what it proves"), child(at, "claim"));
  out.motion = motion_kind(doc, doc.require_key(root, at, "motion", "the motion"), child(at, "motion"));
  const std::string& hands =
      doc.require_text(doc.require_key(root, at, "hands", "\"two\" or \"any\""), child(at, "hands"), "the hands");
  if (hands != "two" && hands != "any") doc.fail(child(at, "hands"), "expected \"two\" or \"any\"");
  out.any_hands = hands == "any";
  const std::string contacts_at = child(at, "contacts");
  try {
    out.contacts =
        parse_contacts(exact_text(doc.require_key(root, at, "contacts", "the contacts document")), doc.source());
  } catch (const InputError& e) {
    throw InputError(e.file(), contacts_at + (e.place() == "/" ? "" : e.place()), e.problem());
  }
  const PartNames names(doc, out.contacts.parts, true);
  const std::string bodies_at = child(at, "bodies");
  const json& bodies = doc.require_array(doc.require_key(root, at, "bodies", "the bodies"), bodies_at, "the bodies");
  for (std::size_t b = 0; b < bodies.size(); ++b)
    out.bodies.push_back(names.list(bodies[b], child(bodies_at, b), "a body"));
  if (const auto it = root.find("fixed"); it != root.end())
    out.fixed = names.list(*it, child(at, "fixed"), "the fixed parts");
  return out;
}

std::string directory_of(const std::string& path) { return std::filesystem::path(path).parent_path().string(); }

ClaimCertificate read_certificate(const JsonDocument& doc, const json& value, const std::string& pointer) {
  if (value.is_object()) {
    ClaimCertificate out = certificate_members(doc, value, pointer);
    out.text = exact_text(value);
    out.source = doc.source() + "#" + pointer;
    return out;
  }
  const std::string& name =
      doc.require_text(value, pointer, "a certificate (a path relative to the claims file, or an object)");
  const std::string path = (std::filesystem::path(directory_of(doc.source())) / name).string();
  std::string text = read_text_file(path);
  const JsonDocument file(text, path);
  ClaimCertificate out = certificate_members(file, file.root(), "");
  out.text = std::move(text);
  out.source = path;
  return out;
}

// "group": one group (an array of names) or several (an array of arrays).
std::vector<std::vector<std::size_t>> read_groups(const JsonDocument& doc, const PartNames& names, const json& value,
                                                  const std::string& pointer) {
  doc.require_array(value, pointer, "a group (an array of part names) or an array of groups");
  if (value.empty() || !value.front().is_array()) return {names.list(value, pointer, "a group")};
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t i = 0; i < value.size(); ++i) out.push_back(names.list(value[i], child(pointer, i), "a group"));
  return out;
}

std::vector<Vector> read_motion_field(const JsonDocument& doc, const PartNames& names, const json& value,
                                      const std::string& pointer, const MotionSpace& space, std::size_t parts) {
  doc.require_object(value, pointer, "a motion field (an object: part name -> twist)");
  std::vector<Vector> out(parts, Vector(static_cast<std::size_t>(space.dimension()), Rational(0)));
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string at = child(pointer, it.key().c_str());
    const std::size_t p = names.part(json(it.key()), at);
    out[p] = read_twist(doc, *it, at, space);
  }
  return out;
}

void read_kind_members(const JsonDocument& doc, const PartNames& names, const json& value, const std::string& pointer,
                       const MotionSpace& space, std::size_t parts, Claim& claim) {
  switch (claim.kind) {
    case ClaimKind::separable:
      doc.check_keys(value, pointer, {"claim", "motion", "fixed", "group", "subset", "twist"}, "a separable claim");
      claim.subset = names.list(doc.require_key(value, pointer, "subset", "the parts that move"),
                                child(pointer, "subset"), "the subset");
      if (claim.subset.empty()) doc.fail(child(pointer, "subset"), "the subset is empty");
      if (claim.subset.size() == parts) doc.fail(child(pointer, "subset"), "the subset contains every part");
      claim.twist = read_twist(doc, doc.require_key(value, pointer, "twist", "the subset's twist"),
                               child(pointer, "twist"), space);
      return;
    case ClaimKind::mobile:
      doc.check_keys(value, pointer, {"claim", "motion", "fixed", "group", "motion_field"}, "a mobile claim");
      claim.motion_field =
          read_motion_field(doc, names, doc.require_key(value, pointer, "motion_field", "one twist per moving part"),
                            child(pointer, "motion_field"), space, parts);
      return;
    default:
      doc.check_keys(value, pointer, {"claim", "motion", "fixed", "group", "certificate"},
                     std::string("an ") + to_string(claim.kind) + " claim");
      if (const auto it = value.find("certificate"); it != value.end())
        claim.certificate = read_certificate(doc, *it, child(pointer, "certificate"));
  }
}

Claim read_claim(const JsonDocument& doc, const PartNames& names, const json& value, const std::string& pointer,
                 std::size_t parts, int ambient) {
  doc.require_object(value, pointer, "a claim {\"claim\", \"motion\", ...}");
  Claim claim;
  claim.place = pointer;
  claim.kind = claim_kind(doc, doc.require_key(value, pointer, "claim", "what is claimed"), child(pointer, "claim"));
  claim.motion = motion_kind(doc, doc.require_key(value, pointer, "motion", "\"translation\" or \"rigid\""),
                             child(pointer, "motion"));
  if (const auto it = value.find("fixed"); it != value.end())
    claim.fixed = names.list(*it, child(pointer, "fixed"), "the fixed parts");
  if (const auto it = value.find("group"); it != value.end())
    claim.groups = read_groups(doc, names, *it, child(pointer, "group"));
  read_kind_members(doc, names, value, pointer, MotionSpace{ambient, claim.motion}, parts, claim);
  return claim;
}

}  // namespace

const char* to_string(ClaimKind kind) {
  switch (kind) {
    case ClaimKind::separable:
      return "separable";
    case ClaimKind::interlocked:
      return "interlocked";
    case ClaimKind::mobile:
      return "mobile";
    default:
      return "locked";
  }
}

ClaimsFile parse_claims(const std::string& text, const std::string& source, const std::vector<std::string>& parts,
                        int ambient) {
  const JsonDocument doc(text, source);
  doc.check_format(kClaimsFormat, kCertificateFormat, "input to `interlock check`");
  doc.check_keys(doc.root(), "", {"format", "description", "claims"}, "an interlock-claims/1 file");
  doc.check_description();
  const json& claims =
      doc.require_array(doc.require_key(doc.root(), "", "claims", "the claims"), "/claims", "an array of claims");
  const PartNames names(doc, parts);
  ClaimsFile out{source, {}};
  for (std::size_t i = 0; i < claims.size(); ++i)
    out.claims.push_back(read_claim(doc, names, claims[i], child("/claims", i), parts.size(), ambient));
  return out;
}

ClaimsFile read_claims_file(const std::string& path, const std::vector<std::string>& parts, int ambient) {
  return parse_claims(read_text_file(path), path, parts, ambient);
}

}  // namespace interlock
