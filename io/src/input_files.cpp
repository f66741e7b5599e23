#include "interlock/io/input_files.h"

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "interlock/kernel/parse_number.h"
#include "json_document.h"

namespace interlock {
namespace {

using json = nlohmann::json;

constexpr const char* kContactsFormat = "interlock-contacts/1";
constexpr const char* kPolytopesFormat = "interlock-polytopes/1";
// Far beyond what the solvers handle; it keeps the conversion to size_t safe.
constexpr long kMaxDimension = 10000;

std::size_t to_size(const Rational& small_nonnegative_integer) {
  return static_cast<std::size_t>(std::stoull(small_nonnegative_integer.to_string()));
}

std::size_t part_reference(const JsonDocument& reader, const json& value, const std::string& pointer,
                           const std::vector<std::string>& parts,
                           const std::unordered_map<std::string, std::size_t>& by_name) {
  if (reader.is_text(value)) {
    const std::string& name = value.get_ref<const std::string&>();
    const auto it = by_name.find(name);
    if (it == by_name.end()) reader.fail(pointer, "unknown part " + in_quotes(name) + " (not listed in /parts)");
    return it->second;
  }
  if (is_number_literal(value)) {  // a 0-based index
    const Rational index = reader.integer_literal(value, pointer, "a part index");
    if (index >= Rational(static_cast<long>(parts.size())))
      reader.fail(pointer, "part index " + printable(literal_text(value), 60) + " out of range (" +
                               std::to_string(parts.size()) + " parts, indices 0 to " +
                               std::to_string(parts.size() - 1) + ")");
    return to_size(index);
  }
  reader.fail(pointer,
              "expected a part name (string) or a 0-based part index (integer), got " + reader.describe(value));
}

Halfspace read_halfspace(const JsonDocument& reader, const json& value, const std::string& pointer,
                         std::size_t dimension) {
  reader.require_object(value, pointer, "a halfspace {\"a\": [...], \"b\": ...}");
  reader.check_keys(value, pointer, {"a", "b"}, "a halfspace");
  const std::string a_pointer = json_pointer_child(pointer, "a");
  const json& a = reader.require_array(reader.require_key(value, pointer, "a", "the normal vector of a . x <= b"),
                                       a_pointer, "an array of " + std::to_string(dimension) + " numbers");
  if (a.size() != dimension)
    reader.fail(a_pointer, std::to_string(a.size()) + " components, but the dimension is " + std::to_string(dimension));
  Halfspace h;
  h.a = reader.numbers(a, a_pointer);
  h.b = reader.number(reader.require_key(value, pointer, "b", "the right-hand side of a . x <= b"),
                      json_pointer_child(pointer, "b"));
  return h;
}

std::vector<Halfspace> read_halfspaces(const JsonDocument& reader, const json& value, const std::string& pointer,
                                       std::size_t dimension) {
  std::vector<Halfspace> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i)
    out.push_back(read_halfspace(reader, value[i], json_pointer_child(pointer, i), dimension));
  return out;
}

// Reads the parts and point-plane data of contacts, keeping all of them in
// one ambient dimension (2-D or 3-D, fixed by the first one read).
class ContactReader {
 public:
  ContactReader(const JsonDocument& reader, const std::vector<std::string>& parts,
                const std::unordered_map<std::string, std::size_t>& by_name, int& ambient)
      : reader_(reader), parts_(parts), by_name_(by_name), ambient_(ambient) {}

  std::pair<std::size_t, std::size_t> parts_of(const json& c, const std::string& pointer) const {
    const std::size_t moving = part_reference(reader_, reader_.require_key(c, pointer, "moving", "the part that moves"),
                                              pointer + "/moving", parts_, by_name_);
    const std::size_t fixed = part_reference(reader_, reader_.require_key(c, pointer, "fixed", "the part it touches"),
                                             pointer + "/fixed", parts_, by_name_);
    if (moving == fixed)
      reader_.fail(pointer, "contact of part " + in_quotes(parts_[moving]) +
                                " with itself (\"moving\" and \"fixed\" are the same part)");
    return {moving, fixed};
  }

  PointPlane point_plane(const json& c, const std::string& pointer) {
    const std::string point_pointer = pointer + "/point";
    const std::string normal_pointer = pointer + "/normal";
    const json& point = reader_.require_array(reader_.require_key(c, pointer, "point", "the contact point"),
                                              point_pointer, "an array of 2 or 3 numbers");
    const json& normal = reader_.require_array(reader_.require_key(c, pointer, "normal", "the contact normal"),
                                               normal_pointer, "an array of 2 or 3 numbers");
    if (point.size() != 2 && point.size() != 3)
      reader_.fail(point_pointer, std::to_string(point.size()) + " components; a point has 2 (planar) or 3 (spatial)");
    if (normal.size() != point.size())
      reader_.fail(normal_pointer,
                   std::to_string(normal.size()) + " components, but the point has " + std::to_string(point.size()));
    const int ambient = static_cast<int>(point.size());
    if (first_contact_.empty()) {
      first_contact_ = pointer;
      ambient_ = ambient;
    } else if (ambient != ambient_) {
      reader_.fail(point_pointer, std::to_string(ambient) + "-D contact, but the earlier contacts are " +
                                      std::to_string(ambient_) + "-D (from " + first_contact_ +
                                      "); 2-D and 3-D contacts cannot be mixed");
    }
    PointPlane out{reader_.numbers(point, point_pointer), reader_.numbers(normal, normal_pointer)};
    if (is_zero(out.normal)) reader_.fail(normal_pointer, "zero normal");
    return out;
  }

 private:
  const JsonDocument& reader_;
  const std::vector<std::string>& parts_;
  const std::unordered_map<std::string, std::size_t>& by_name_;
  int& ambient_;
  std::string first_contact_;  // pointer of the contact that fixed the ambient dimension
};

// "fixed", "groups" and "bound": parts named as in the contacts.
ContactsFileSettings read_settings(const JsonDocument& reader, const std::vector<std::string>& parts,
                                   const std::unordered_map<std::string, std::size_t>& by_name) {
  const json& root = reader.root();
  ContactsFileSettings out;
  std::unordered_map<std::size_t, std::string> placed_at;  // part -> where "groups" put it
  const auto part_at = [&](const json& value, const std::string& pointer, const char* where_used) {
    const std::size_t part = part_reference(reader, value, pointer, parts, by_name);
    const auto [at, inserted] = placed_at.emplace(part, pointer);
    if (!inserted)
      reader.fail(pointer, "part " + in_quotes(parts[part]) + " is already " + where_used + " (at " + at->second + ")");
    return part;
  };
  if (const auto it = root.find("groups"); it != root.end()) {
    const json& groups = reader.require_array(*it, "/groups", "an array of groups (arrays of parts)");
    for (std::size_t i = 0; i < groups.size(); ++i) {
      const std::string pointer = json_pointer_child("/groups", i);
      const json& group = reader.require_array(groups[i], pointer, "a group (an array of parts)");
      if (group.empty()) reader.fail(pointer, "empty group; a group needs at least one part");
      std::vector<std::size_t> members;
      for (std::size_t k = 0; k < group.size(); ++k)
        members.push_back(part_at(group[k], json_pointer_child(pointer, k), "in a group"));
      out.groups.push_back(std::move(members));
    }
  }
  placed_at.clear();  // a fixed part may also be in a group
  if (const auto it = root.find("fixed"); it != root.end()) {
    const json& fixed = reader.require_array(*it, "/fixed", "an array of parts");
    for (std::size_t i = 0; i < fixed.size(); ++i)
      out.fixed.push_back(part_at(fixed[i], json_pointer_child("/fixed", i), "listed"));
    std::sort(out.fixed.begin(), out.fixed.end());
  }
  if (const auto it = root.find("bound"); it != root.end()) {
    const std::string& bound = reader.require_text(*it, "/bound", "\"outer\" or \"inner\"");
    if (bound != "outer" && bound != "inner")
      reader.fail("/bound", "unknown bound " + in_quotes(bound, 60) + "; expected \"outer\" or \"inner\"");
    out.bound = bound == "outer" ? ContactBound::outer : ContactBound::inner;
  }
  return out;
}

Contact read_contact(const JsonDocument& reader, ContactReader& contact_reader, const json& c,
                     const std::string& pointer) {
  reader.require_object(c, pointer, "a contact {\"moving\", \"fixed\", \"point\", \"normal\"}");
  reader.check_keys(c, pointer, {"moving", "fixed", "point", "normal"}, "a contact");
  Contact contact;
  std::tie(contact.moving, contact.fixed) = contact_reader.parts_of(c, pointer);
  PointPlane constraint = contact_reader.point_plane(c, pointer);
  contact.point = std::move(constraint.point);
  contact.normal = std::move(constraint.normal);
  return contact;
}

UnionContact read_union_contact(const JsonDocument& reader, ContactReader& contact_reader, const json& c,
                                const std::string& pointer) {
  reader.require_object(c, pointer, "a union contact {\"moving\", \"fixed\", \"any_of\"}");
  reader.check_keys(c, pointer, {"moving", "fixed", "any_of"}, "a union contact");
  UnionContact contact;
  std::tie(contact.moving, contact.fixed) = contact_reader.parts_of(c, pointer);
  const std::string any_pointer = pointer + "/any_of";
  const json& any_of = reader.require_array(
      reader.require_key(c, pointer, "any_of", "the alternatives, at least one of which must hold"), any_pointer,
      "an array of alternatives");
  if (any_of.empty()) reader.fail(any_pointer, "no alternatives; a union contact needs at least one");
  for (std::size_t k = 0; k < any_of.size(); ++k) {
    const std::string alt_pointer = json_pointer_child(any_pointer, k);
    const json& alternative =
        reader.require_array(any_of[k], alt_pointer, "an array of {\"point\", \"normal\"} constraints (all must hold)");
    if (alternative.empty()) reader.fail(alt_pointer, "empty alternative; it needs at least one constraint");
    std::vector<PointPlane> constraints;
    for (std::size_t m = 0; m < alternative.size(); ++m) {
      const std::string c_pointer = json_pointer_child(alt_pointer, m);
      reader.require_object(alternative[m], c_pointer, "a constraint {\"point\", \"normal\"}");
      reader.check_keys(alternative[m], c_pointer, {"point", "normal"}, "a constraint");
      constraints.push_back(contact_reader.point_plane(alternative[m], c_pointer));
    }
    contact.alternatives.push_back(std::move(constraints));
  }
  return contact;
}

// Reads an interlock-contacts/1 file without holding its large arrays as a
// DOM: /contacts and /union_contacts are read element by element while the
// text is parsed, the arrays of /analysis are dropped (information for
// people).
// Contacts need the part names: when /parts comes after /contacts (as in
// files written with sorted keys), a first pass reads only the parts and a
// second reads the rest. A problem found while parsing waits for the checks
// that come before it (the syntax of the whole text, the format, the keys,
// the parts, the contacts before a union contact), so that every file gets
// the message it would get if read as a whole.
class ContactsFileReader {
  // What `interlock contacts` writes about each pair and each union contact.
  static constexpr const char* kAnalysisPairs = "/analysis/pairs";
  static constexpr const char* kAnalysisUnions = "/analysis/union_contacts";

 public:
  explicit ContactsFileReader(const std::string& source) : reader_(source) {}

  ContactSet read(const std::string& text, ContactsFileSettings* settings) {
    const JsonStream stream{{"/contacts", "/union_contacts", kAnalysisPairs, kAnalysisUnions},
                            [this](const std::string& array, std::size_t index, json element) {
                              on_element(array, index, std::move(element));
                            },
                            [this](const std::string& key, const json& value) { on_member(key, value); }};
    reader_.parse(text, &stream);
    if (again_ && !deferred_parts_) {
      again_ = false;
      contacts_read_ = false;
      reader_.parse(text, &stream);
    }
    check_header();
    if (deferred_) throw *deferred_;
    if (const auto it = reader_.root().find("union_contacts"); it != reader_.root().end())
      reader_.require_array(*it, "/union_contacts", "an array of union contacts");
    for (auto& [index, element] : waiting_unions_) read_union_at(index, element);
    if (deferred_union_) throw *deferred_union_;
    const ContactsFileSettings read = read_settings(reader_, out_.parts, by_name_);
    if (settings) *settings = read;
    return std::move(out_);
  }

 private:
  void on_member(const std::string& key, const json& value) {
    if (key == "parts" && !parts_read_ && value.is_array()) {  // not an array: check_header says so
      parts_read_ = true;
      attempt(deferred_parts_, [&] { read_parts(value); });
    } else if (key == "contacts") {
      contacts_read_ = true;
    }
  }

  void on_element(const std::string& array, std::size_t index, json element) {
    if (array == kAnalysisPairs || array == kAnalysisUnions || again_ || deferred_parts_ || deferred_) return;
    if (!parts_read_) {
      again_ = true;  // the parts come later: read the contacts in a second pass
    } else if (array == "/contacts") {
      attempt(deferred_, [&] { read_contact_at(index, element); });
    } else if (array == "/union_contacts" && !deferred_union_) {
      // After the contacts (the first constraint read fixes the dimension).
      if (!contacts_read_) {
        waiting_unions_.emplace_back(index, std::move(element));
      } else {
        attempt(deferred_union_, [&] { read_union_at(index, element); });
      }
    }
  }

  template <typename Read>
  static void attempt(std::optional<InputError>& deferred, const Read& read) {
    try {
      read();
    } catch (const InputError& e) {
      deferred = e;
    }
  }

  void read_parts(const json& parts) {
    if (parts.empty()) reader_.fail("/parts", "no parts; at least one part name is needed");
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string pointer = json_pointer_child("/parts", i);
      const std::string& name = reader_.require_text(parts[i], pointer, "a part name");
      if (name.empty()) reader_.fail(pointer, "empty part name");
      const auto [it, inserted] = by_name_.emplace(name, i);
      if (!inserted)
        reader_.fail(pointer,
                     "duplicate part name " + in_quotes(name) + " (also /parts/" + std::to_string(it->second) + ")");
      out_.parts.push_back(name);
    }
  }

  void read_contact_at(std::size_t index, const json& element) {
    out_.contacts.push_back(read_contact(reader_, contact_reader_, element, json_pointer_child("/contacts", index)));
  }
  void read_union_at(std::size_t index, const json& element) {
    out_.union_contacts.push_back(
        read_union_contact(reader_, contact_reader_, element, json_pointer_child("/union_contacts", index)));
  }

  // What comes before the contacts: the format, the keys, the parts.
  void check_header() const {
    const json& root = reader_.root();
    reader_.check_format(kContactsFormat, kPolytopesFormat, "input to `interlock cells`");
    // "analysis" is what `interlock contacts` reports about how the contacts
    // were found: information for people, not read.
    reader_.check_keys(
        root, "",
        {"format", "description", "parts", "contacts", "union_contacts", "fixed", "groups", "bound", "analysis"},
        "an interlock-contacts/1 file");
    reader_.check_description();
    reader_.require_array(reader_.require_key(root, "", "parts", "the list of part names"), "/parts",
                          "an array of part names");
    if (deferred_parts_) throw *deferred_parts_;
    reader_.require_array(reader_.require_key(root, "", "contacts", "the list of contacts; may be empty"), "/contacts",
                          "an array of contacts");
  }

  JsonDocument reader_;
  ContactSet out_;
  std::unordered_map<std::string, std::size_t> by_name_;
  ContactReader contact_reader_{reader_, out_.parts, by_name_, out_.ambient};  // used once the parts are read
  bool parts_read_ = false;
  bool contacts_read_ = false;                                // /contacts complete
  bool again_ = false;                                        // elements came before the parts
  std::vector<std::pair<std::size_t, json>> waiting_unions_;  // union contacts before the end of /contacts
  std::optional<InputError> deferred_parts_;                  // the first problem in the parts
  std::optional<InputError> deferred_;                        // in the contacts
  std::optional<InputError> deferred_union_;                  // the first in the union contacts
};

}  // namespace

ContactSet parse_contacts(const std::string& text, const std::string& source, ContactsFileSettings* settings) {
  return ContactsFileReader(source).read(text, settings);
}

ContactSet read_contacts_file(const std::string& path, ContactsFileSettings* settings) {
  return parse_contacts(read_text_file(path), path, settings);
}

PolytopesFile parse_polytopes(const std::string& text, const std::string& source) {
  const JsonDocument reader(text, source);
  const json& root = reader.root();
  reader.check_format(kPolytopesFormat, kContactsFormat, "input to `interlock partition` and `interlock verify`");
  reader.check_keys(root, "", {"format", "description", "dimension", "domain", "polytopes"},
                    "an interlock-polytopes/1 file");
  reader.check_description();

  PolytopesFile out;
  const json& dimension_value = reader.require_key(root, "", "dimension", "the dimension of the space");
  const Rational dimension = reader.number(dimension_value, "/dimension");
  if (!dimension.is_integer() || dimension.sign() <= 0)
    reader.fail("/dimension", "the dimension must be a positive integer, got " + printable(dimension.to_string(), 60));
  if (dimension > Rational(kMaxDimension))
    reader.fail("/dimension", "dimension " + printable(dimension.to_string(), 60) + " is too large (at most " +
                                  std::to_string(kMaxDimension) + ")");
  const std::size_t d = to_size(dimension);
  out.problem.dimension = d;

  const json& domain =
      reader.require_array(reader.require_key(root, "", "domain", "the halfspaces of the bounded domain"), "/domain",
                           "an array of halfspaces");
  if (domain.empty()) reader.fail("/domain", "empty domain; the domain must be a bounded set given by halfspaces");
  out.problem.domain = read_halfspaces(reader, domain, "/domain", d);

  const json& polytopes = reader.require_array(reader.require_key(root, "", "polytopes", "the list of polytopes"),
                                               "/polytopes", "an array of polytopes");
  struct NameUse {
    std::size_t index;
    bool by_default;
  };
  std::unordered_map<std::string, NameUse> by_name;
  for (std::size_t i = 0; i < polytopes.size(); ++i) {
    const std::string pointer = json_pointer_child("/polytopes", i);
    const json& p = polytopes[i];
    reader.require_object(p, pointer, "a polytope {\"name\", \"halfspaces\"}");
    reader.check_keys(p, pointer, {"name", "halfspaces"}, "a polytope");

    std::string name = "P" + std::to_string(i);
    bool by_default = true;
    std::string name_pointer = pointer;
    if (const auto it = p.find("name"); it != p.end()) {
      name_pointer = pointer + "/name";
      name = reader.require_text(*it, name_pointer, "a polytope name");
      if (name.empty()) reader.fail(name_pointer, "empty polytope name");
      by_default = false;
    }
    const auto [it, inserted] = by_name.emplace(name, NameUse{i, by_default});
    if (!inserted) {
      const std::string other = "/polytopes/" + std::to_string(it->second.index);
      reader.fail(name_pointer, std::string("duplicate polytope name ") + in_quotes(name) +
                                    (by_default ? " (the default name of this unnamed polytope)" : "") + " (also " +
                                    (it->second.by_default ? "the default name of " : "") + other + ")");
    }

    const std::string halfspaces_pointer = pointer + "/halfspaces";
    const json& halfspaces =
        reader.require_array(reader.require_key(p, pointer, "halfspaces", "the halfspaces a . x <= b of the polytope"),
                             halfspaces_pointer, "an array of halfspaces");
    out.problem.polytopes.push_back(read_halfspaces(reader, halfspaces, halfspaces_pointer, d));
    out.names.push_back(std::move(name));
  }
  return out;
}

PolytopesFile read_polytopes_file(const std::string& path) { return parse_polytopes(read_text_file(path), path); }

}  // namespace interlock
