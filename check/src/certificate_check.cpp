#include "interlock/check/certificate_check.h"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "exact_json.h"
#include "json_document.h"

namespace interlock {
namespace {

using json = nlohmann::json;
using Numbers = std::vector<Rational>;

std::string child(const std::string& pointer, const char* key) { return json_pointer_child(pointer, key); }
std::string child(const std::string& pointer, std::size_t index) { return json_pointer_child(pointer, index); }

// A well-formed certificate that does not prove its claim.
struct Invalid {
  std::string path;
  std::string reason;
};

struct PointPlaneIn {
  Numbers point, normal;
};

struct ContactIn {
  std::size_t moving = 0, fixed = 0;
  std::vector<std::vector<PointPlaneIn>> alternatives;  // a regular contact: one alternative of one constraint
};

Numbers plus(Numbers a, const Numbers& b, const Rational& weight) {
  for (std::size_t i = 0; i < a.size(); ++i) a[i] += weight * b[i];
  return a;
}

bool all_zero(const Numbers& v) {
  for (const Rational& x : v)
    if (x.sign() != 0) return false;
  return true;
}

std::size_t matrix_rank(std::vector<Numbers> rows) {
  std::size_t rank = 0;
  const std::size_t columns = rows.empty() ? 0 : rows[0].size();
  for (std::size_t col = 0; col < columns && rank < rows.size(); ++col) {
    std::size_t pivot = rank;
    while (pivot < rows.size() && rows[pivot][col].sign() == 0) ++pivot;
    if (pivot == rows.size()) continue;
    std::swap(rows[rank], rows[pivot]);
    for (std::size_t r = rank + 1; r < rows.size(); ++r) {
      if (rows[r][col].sign() == 0) continue;
      const Rational factor = rows[r][col] / rows[rank][col];
      for (std::size_t c = col; c < columns; ++c) rows[r][c] -= factor * rows[rank][c];
    }
    ++rank;
  }
  return rank;
}

class Checker {
 public:
  explicit Checker(const JsonDocument& doc) : doc_(doc), root_(doc.root()) {}

  CertificateVerdict run() {
    doc_.check_format("interlock-certificate/1", "interlock-contacts/1", "input to `interlock partition`");
    doc_.check_keys(root_, "",
                    {"format", "description", "claim", "motion", "hands", "contacts", "bodies", "fixed", "separation",
                     "motion_field", "tree"},
                    "a certificate");
    doc_.check_description();
    verdict_.claim = choice("/claim", "claim", {"interlocked", "separable", "locked", "mobile"});
    rigid_ = choice("/motion", "motion", {"translation", "rigid"}) == "rigid";
    any_hands_ = choice("/hands", "hands", {"two", "any"}) == "any";
    if (any_hands_ != (verdict_.claim == "locked" || verdict_.claim == "mobile"))
      doc_.fail("/claim", "claim " + in_quotes(verdict_.claim) + " does not go with hands " +
                              in_quotes(any_hands_ ? "any" : "two") +
                              " (two: interlocked or separable; any: locked or mobile)");
    read_contacts(doc_.require_key(root_, "", "contacts", "the interlock-contacts/1 document"));
    read_bodies();
    try {
      check_bodies();
      if (verdict_.claim == "separable") {
        check_separation();
      } else if (verdict_.claim == "mobile") {
        check_motion_field();
      } else {
        side_.assign(body_count_, 0);
        side_[ground_] = -1;
        chosen_.assign(contacts_.size(), -1);
        check_node(doc_.require_key(root_, "", "tree", "the proof tree"), "/tree");
      }
      verdict_.valid = true;
    } catch (const Invalid& invalid) {
      verdict_.path = invalid.path.empty() ? "/" : invalid.path;
      verdict_.reason = invalid.reason;
    }
    return verdict_;
  }

 private:
  std::string choice(const std::string& pointer, const char* key, std::initializer_list<const char*> allowed) {
    const std::string& text = doc_.require_text(doc_.require_key(root_, "", key, key), pointer, key);
    for (const char* a : allowed)
      if (text == a) return text;
    std::string list;
    for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
    doc_.fail(pointer,
              "unsupported " + std::string(key) + " " + in_quotes(text) + " (this checker knows: " + list + ")");
  }

  std::size_t index(const json& value, const std::string& pointer, std::size_t count, const std::string& what) {
    if (!is_number_literal(value)) doc_.fail(pointer, what + " must be a JSON integer");
    const Rational x = doc_.integer_literal(value, pointer, what);
    if (!(x < Rational(static_cast<long>(count))))
      doc_.fail(pointer, what + " " + x.to_string() + " out of range (" + std::to_string(count) + " in all)");
    return static_cast<std::size_t>(std::stoul(x.to_string()));
  }

  std::size_t part(const json& value, const std::string& pointer) {
    if (doc_.is_text(value)) {
      const auto it = part_index_.find(value.get_ref<const std::string&>());
      if (it == part_index_.end()) doc_.fail(pointer, "unknown part " + in_quotes(value.get_ref<const std::string&>()));
      return it->second;
    }
    return index(value, pointer, parts_.size(), "part index");
  }

  Numbers numbers(const json& value, const std::string& pointer, std::size_t count, const std::string& what) {
    doc_.require_array(value, pointer, what);
    if (value.size() != count)
      doc_.fail(pointer,
                what + " has " + std::to_string(value.size()) + " components, " + std::to_string(count) + " expected");
    return doc_.numbers(value, pointer);
  }

  PointPlaneIn point_plane(const json& c, const std::string& pointer) {
    if (ambient_ == 0) {
      const json& point = doc_.require_array(doc_.require_key(c, pointer, "point", "the contact point"),
                                             child(pointer, "point"), "a point");
      if (point.size() != 2 && point.size() != 3) doc_.fail(child(pointer, "point"), "a point has 2 or 3 components");
      ambient_ = point.size();
    }
    PointPlaneIn out;
    out.point = numbers(doc_.require_key(c, pointer, "point", "the point"), child(pointer, "point"), ambient_, "point");
    out.normal =
        numbers(doc_.require_key(c, pointer, "normal", "the normal"), child(pointer, "normal"), ambient_, "normal");
    if (all_zero(out.normal)) doc_.fail(child(pointer, "normal"), "zero normal");
    return out;
  }

  ContactIn contact_parts(const json& c, const std::string& pointer) {
    ContactIn out;
    out.moving = part(doc_.require_key(c, pointer, "moving", "the moving part"), child(pointer, "moving"));
    out.fixed = part(doc_.require_key(c, pointer, "fixed", "the fixed part"), child(pointer, "fixed"));
    if (out.moving == out.fixed) doc_.fail(pointer, "a contact of a part with itself");
    return out;
  }

  void read_contacts(const json& doc) {
    const std::string at = "/contacts";
    doc_.require_object(doc, at, "an interlock-contacts/1 document");
    doc_.check_keys(doc, at, {"format", "description", "parts", "contacts", "union_contacts", "analysis"},
                    "a contacts document");
    if (doc_.require_text(doc_.require_key(doc, at, "format", "the format"), child(at, "format"), "the format") !=
        "interlock-contacts/1")
      doc_.fail(child(at, "format"), "the embedded document must be interlock-contacts/1");
    const json& parts =
        doc_.require_array(doc_.require_key(doc, at, "parts", "the parts"), child(at, "parts"), "parts");
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string& name = doc_.require_text(parts[i], child(child(at, "parts"), i), "a part name");
      if (!part_index_.emplace(name, parts_.size()).second)
        doc_.fail(child(child(at, "parts"), i), "duplicate part name " + in_quotes(name));
      parts_.push_back(name);
    }
    const std::string list = child(at, "contacts");
    const json& contacts = doc_.require_array(doc_.require_key(doc, at, "contacts", "the contacts"), list, "contacts");
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      const std::string pointer = child(list, k);
      doc_.require_object(contacts[k], pointer, "a contact");
      doc_.check_keys(contacts[k], pointer, {"moving", "fixed", "point", "normal"}, "a contact");
      ContactIn c = contact_parts(contacts[k], pointer);
      c.alternatives = {{point_plane(contacts[k], pointer)}};
      contacts_.push_back(std::move(c));
    }
    regular_count_ = contacts_.size();
    if (!doc.contains("union_contacts")) return;
    const std::string ulist = child(at, "union_contacts");
    const json& unions = doc_.require_array(doc["union_contacts"], ulist, "union contacts");
    for (std::size_t u = 0; u < unions.size(); ++u) {
      const std::string pointer = child(ulist, u);
      doc_.require_object(unions[u], pointer, "a union contact");
      doc_.check_keys(unions[u], pointer, {"moving", "fixed", "any_of"}, "a union contact");
      ContactIn c = contact_parts(unions[u], pointer);
      const std::string apointer = child(pointer, "any_of");
      const json& any_of = doc_.require_array(doc_.require_key(unions[u], pointer, "any_of", "the alternatives"),
                                              apointer, "alternatives");
      if (any_of.empty()) doc_.fail(apointer, "no alternatives");
      for (std::size_t a = 0; a < any_of.size(); ++a) {
        const json& all_of = doc_.require_array(any_of[a], child(apointer, a), "an alternative");
        if (all_of.empty()) doc_.fail(child(apointer, a), "an empty alternative");
        std::vector<PointPlaneIn> alternative;
        for (std::size_t i = 0; i < all_of.size(); ++i) {
          const std::string cpointer = child(child(apointer, a), i);
          doc_.require_object(all_of[i], cpointer, "a point-plane constraint");
          doc_.check_keys(all_of[i], cpointer, {"point", "normal"}, "a point-plane constraint");
          alternative.push_back(point_plane(all_of[i], cpointer));
        }
        c.alternatives.push_back(std::move(alternative));
      }
      contacts_.push_back(std::move(c));
    }
    if (ambient_ == 0) ambient_ = 3;
  }

  std::size_t motion_dimension() const {
    const std::size_t a = ambient_ == 0 ? 3 : ambient_;
    return rigid_ ? (a == 2 ? 3 : 6) : a;
  }

  // D: one twist (two hands), or one per body but the ground (any).
  std::size_t dimension() const { return any_hands_ ? motion_dimension() * (body_count_ - 1) : motion_dimension(); }

  // normal . velocity(point) for the twist (v, w): the row of the contact.
  Numbers row_of(const PointPlaneIn& c) const {
    Numbers row = c.normal;
    if (!rigid_) return row;
    const Numbers& p = c.point;
    const Numbers& n = c.normal;
    if (ambient_ == 2) {
      row.push_back(p[0] * n[1] - p[1] * n[0]);
    } else {
      row.push_back(p[1] * n[2] - p[2] * n[1]);
      row.push_back(p[2] * n[0] - p[0] * n[2]);
      row.push_back(p[0] * n[1] - p[1] * n[0]);
    }
    return row;
  }

  void read_bodies() {
    const json& bodies =
        doc_.require_array(doc_.require_key(root_, "", "bodies", "the glued bodies"), "/bodies", "bodies");
    body_of_part_.assign(parts_.size(), kNone);
    body_count_ = bodies.size();
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const json& members = doc_.require_array(bodies[b], child("/bodies", b), "a body (an array of parts)");
      for (std::size_t i = 0; i < members.size(); ++i) {
        const std::string pointer = child(child("/bodies", b), i);
        const std::size_t p = part(members[i], pointer);
        if (body_of_part_[p] != kNone) duplicate_.emplace_back(pointer, p);
        body_of_part_[p] = b;
      }
    }
    if (root_.contains("fixed")) {
      const json& fixed = doc_.require_array(root_["fixed"], "/fixed", "the fixed parts");
      for (std::size_t i = 0; i < fixed.size(); ++i) fixed_.push_back(part(fixed[i], child("/fixed", i)));
    }
  }

  void check_bodies() {
    for (const auto& [pointer, p] : duplicate_)
      throw Invalid{pointer, "part " + in_quotes(parts_[p]) + " is in two bodies"};
    for (std::size_t p = 0; p < parts_.size(); ++p)
      if (body_of_part_[p] == kNone) throw Invalid{"/bodies", "part " + in_quotes(parts_[p]) + " is in no body"};
    if (body_count_ < 2) throw Invalid{"/bodies", "fewer than two bodies"};
    for (std::size_t b = 0; b < body_count_; ++b)
      if (std::find(body_of_part_.begin(), body_of_part_.end(), b) == body_of_part_.end())
        throw Invalid{child("/bodies", b), "an empty body"};
    ground_ = fixed_.empty() ? 0 : body_of_part_[fixed_[0]];
    for (std::size_t p : fixed_)
      if (body_of_part_[p] != ground_) throw Invalid{"/fixed", "the fixed parts are not all in one body"};
  }

  // +1: the contact's moving part is on the moving side and its fixed part
  // on the staying side; -1 the other way round; 0 otherwise.
  int orientation(const ContactIn& c, const std::vector<int>& side) const {
    const int a = side[body_of_part_[c.moving]], b = side[body_of_part_[c.fixed]];
    if (a == 0 || b == 0 || a == b) return 0;
    return a;
  }

  void check_separation() {
    const json& s = doc_.require_object(doc_.require_key(root_, "", "separation", "the separation"), "/separation",
                                        "a separation {\"subset\", \"twist\"}");
    doc_.check_keys(s, "/separation", {"subset", "twist"}, "a separation");
    const json& subset = doc_.require_array(doc_.require_key(s, "/separation", "subset", "the moving parts"),
                                            "/separation/subset", "the moving parts");
    std::vector<int> side(body_count_, -1);
    std::vector<bool> in_subset(parts_.size(), false);
    for (std::size_t i = 0; i < subset.size(); ++i) in_subset[part(subset[i], child("/separation/subset", i))] = true;
    const Numbers twist = numbers(doc_.require_key(s, "/separation", "twist", "the twist"), "/separation/twist",
                                  motion_dimension(), "the twist");
    for (std::size_t p = 0; p < parts_.size(); ++p) {
      if (in_subset[p]) side[body_of_part_[p]] = 1;
      if (in_subset[p] && std::find(fixed_.begin(), fixed_.end(), p) != fixed_.end())
        throw Invalid{"/separation/subset", "fixed part " + in_quotes(parts_[p]) + " moves"};
    }
    for (std::size_t p = 0; p < parts_.size(); ++p)
      if (in_subset[p] != (side[body_of_part_[p]] == 1))
        throw Invalid{"/separation/subset", "part " + in_quotes(parts_[p]) + " is cut off from its body"};
    if (std::find(side.begin(), side.end(), 1) == side.end()) throw Invalid{"/separation/subset", "nothing moves"};
    if (std::find(side.begin(), side.end(), -1) == side.end()) throw Invalid{"/separation/subset", "everything moves"};
    if (all_zero(twist)) throw Invalid{"/separation/twist", "the twist is zero"};
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      const int sign = orientation(contacts_[k], side);
      if (sign == 0) continue;
      if (!allows(contacts_[k], twist, sign)) throw Invalid{"/separation", "the twist violates " + contact_name(k)};
    }
  }

  // Claim mobile: parts missing from the field stay; the field must move
  // the parts of a body alike, keep the fixed parts, not move every part
  // alike, and satisfy every contact.
  void check_motion_field() {
    const json& field = doc_.require_object(doc_.require_key(root_, "", "motion_field", "the twists of the parts"),
                                            "/motion_field", "an object of twists by part name");
    std::vector<Numbers> twist(parts_.size(), Numbers(motion_dimension()));
    for (auto it = field.begin(); it != field.end(); ++it) {
      const std::string pointer = json_pointer_child("/motion_field", it.key());
      const auto p = part_index_.find(it.key());
      if (p == part_index_.end()) doc_.fail(pointer, "unknown part " + in_quotes(it.key()));
      twist[p->second] = numbers(it.value(), pointer, motion_dimension(), "the twist");
    }
    for (std::size_t p = 0; p < parts_.size(); ++p) {
      for (std::size_t q = 0; q < p; ++q)
        if (body_of_part_[p] == body_of_part_[q] && twist[p] != twist[q])
          throw Invalid{"/motion_field", "parts " + in_quotes(parts_[q]) + " and " + in_quotes(parts_[p]) +
                                             " of one body move differently"};
      if (std::find(fixed_.begin(), fixed_.end(), p) != fixed_.end() && !all_zero(twist[p]))
        throw Invalid{"/motion_field", "fixed part " + in_quotes(parts_[p]) + " moves"};
    }
    if (std::all_of(twist.begin(), twist.end(), [&](const Numbers& t) { return t == twist[0]; }))
      throw Invalid{"/motion_field", "every part has the same twist: nothing moves relative to the rest"};
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      const ContactIn& c = contacts_[k];
      Numbers relative = twist[c.moving];
      for (std::size_t l = 0; l < relative.size(); ++l) relative[l] -= twist[c.fixed][l];
      if (!allows(c, relative, 1)) throw Invalid{"/motion_field", "the motion field violates " + contact_name(k)};
    }
  }

  // Whether some alternative of contact c holds for the twist of its moving
  // part relative to its fixed part, times `sign`.
  bool allows(const ContactIn& c, const Numbers& twist, int sign) const {
    for (const std::vector<PointPlaneIn>& alternative : c.alternatives) {
      bool all = true;
      for (const PointPlaneIn& constraint : alternative) {
        Rational value;
        const Numbers row = row_of(constraint);
        for (std::size_t l = 0; l < row.size(); ++l) value += row[l] * twist[l];
        all = all && value.sign() * sign >= 0;
      }
      if (all) return true;
    }
    return false;
  }

  std::string contact_name(std::size_t k) const {
    if (k < regular_count_) return "contact " + std::to_string(k);
    return "union contact " + std::to_string(k - regular_count_);
  }

  // One node of the tree, recursively; side_ and chosen_ hold the path.
  void check_node(const json& node, const std::string& path) {
    ++verdict_.nodes;
    doc_.require_object(node, path, "a tree node");
    if (node.size() == 0) doc_.fail(path, "an empty tree node");
    if (any_hands_ && (node.contains("split") || node.contains("no_mover")))
      throw Invalid{path, "a multi-handed proof has only choose, spans and zero nodes"};
    if (node.contains("split")) return check_split(node, path);
    if (node.contains("choose")) return check_choose(node, path);
    if (node.contains("zero")) {
      doc_.check_keys(node, path, {"zero"}, "a zero node");
      return check_zero(node["zero"], child(path, "zero"));
    }
    if (node.contains("spans")) {
      doc_.check_keys(node, path, {"spans"}, "a spans node");
      return check_spans(node["spans"], child(path, "spans"));
    }
    doc_.check_keys(node, path, {"no_mover"}, "a tree node");
    if (node["no_mover"] != json(true)) doc_.fail(child(path, "no_mover"), "expected true");
    for (std::size_t b = 0; b < body_count_; ++b) {
      if (side_[b] == 0) throw Invalid{path, "no_mover, but body " + std::to_string(b) + " is undecided"};
      if (side_[b] == 1) throw Invalid{path, "no_mover, but body " + std::to_string(b) + " moves"};
    }
  }

  void check_split(const json& node, const std::string& path) {
    doc_.check_keys(node, path, {"split", "moves", "stays"}, "a split node");
    const std::size_t b = index(node["split"], child(path, "split"), body_count_, "body index");
    if (side_[b] != 0) throw Invalid{path, "body " + std::to_string(b) + " is split again on its path"};
    for (const char* branch : {"moves", "stays"}) {
      if (!node.contains(branch))
        throw Invalid{path, "the split of body " + std::to_string(b) + " has no \"" + branch +
                                "\" branch: those assignments are not covered"};
      side_[b] = std::string(branch) == "moves" ? 1 : -1;
      check_node(node[branch], child(path, branch));
    }
    side_[b] = 0;
  }

  void check_choose(const json& node, const std::string& path) {
    doc_.check_keys(node, path, {"choose", "options"}, "a choose node");
    const std::size_t u =
        index(node["choose"], child(path, "choose"), contacts_.size() - regular_count_, "union contact index");
    const std::size_t k = regular_count_ + u;
    if (!usable(contacts_[k]))
      throw Invalid{path, "union contact " + std::to_string(u) + " is not between " + usable_what()};
    if (chosen_[k] >= 0) throw Invalid{path, "union contact " + std::to_string(u) + " is chosen again on its path"};
    const json& options = doc_.require_array(doc_.require_key(node, path, "options", "one option per alternative"),
                                             child(path, "options"), "options");
    if (options.size() != contacts_[k].alternatives.size())
      throw Invalid{path, "union contact " + std::to_string(u) + " has " +
                              std::to_string(contacts_[k].alternatives.size()) + " alternatives but " +
                              std::to_string(options.size()) + " options: not every case is covered"};
    for (std::size_t a = 0; a < options.size(); ++a) {
      chosen_[k] = static_cast<long>(a);
      check_node(options[a], child(child(path, "options"), a));
    }
    chosen_[k] = -1;
  }

  // The oriented row of ROW at `pointer` on the current path.
  Numbers row(const json& ref, const std::string& pointer, const std::string& path) {
    doc_.require_object(ref, pointer, "a row {\"contact\": k} or {\"union\": U, \"constraint\": c}");
    std::size_t k = 0, constraint = 0;
    if (ref.contains("contact")) {
      doc_.check_keys(ref, pointer, {"contact"}, "a row");
      k = index(ref["contact"], child(pointer, "contact"), regular_count_, "contact index");
    } else {
      doc_.check_keys(ref, pointer, {"union", "constraint"}, "a row");
      const std::size_t u = index(doc_.require_key(ref, pointer, "union", "the union contact"), child(pointer, "union"),
                                  contacts_.size() - regular_count_, "union contact index");
      k = regular_count_ + u;
      const json& c = doc_.require_key(ref, pointer, "constraint", "the constraint");
      if (chosen_[k] < 0)
        throw Invalid{path, "row " + pointer + ": union contact " + std::to_string(u) +
                                " has no alternative chosen on this path"};
      const auto& alternative = contacts_[k].alternatives[static_cast<std::size_t>(chosen_[k])];
      constraint = index(c, child(pointer, "constraint"), alternative.size(), "constraint index");
    }
    if (!usable(contacts_[k]))
      throw Invalid{path, "row " + pointer + ": " + contact_name(k) + " is not between " + usable_what()};
    const std::size_t alternative = k < regular_count_ ? 0 : static_cast<std::size_t>(chosen_[k]);
    Numbers r = row_of(contacts_[k].alternatives[alternative][constraint]);
    if (any_hands_) return expand(r, contacts_[k]);
    if (orientation(contacts_[k], side_) < 0)
      for (Rational& x : r) x = -x;
    return r;
  }

  // Two hands: a contact between the moving and the staying side; any: between two bodies.
  bool usable(const ContactIn& c) const {
    if (any_hands_) return body_of_part_[c.moving] != body_of_part_[c.fixed];
    return orientation(c, side_) != 0;
  }
  std::string usable_what() const { return any_hands_ ? "two bodies" : "bodies on opposite sides"; }

  // Multi-handed: row a on the twist of the moving part's body, -a on the fixed part's (none for the ground).
  Numbers expand(const Numbers& a, const ContactIn& c) const {
    Numbers out(dimension());
    for (const auto& [part, sign] : {std::pair{c.moving, 1}, std::pair{c.fixed, -1}}) {
      const std::size_t b = body_of_part_[part];
      if (b == ground_) continue;
      const std::size_t offset = (b < ground_ ? b : b - 1) * motion_dimension();
      for (std::size_t l = 0; l < a.size(); ++l) out[offset + l] = sign > 0 ? a[l] : -a[l];
    }
    return out;
  }

  // sum weights . rows, after checking every weight is positive.
  std::pair<Numbers, std::vector<Numbers>> combine(const json& combo, const std::string& pointer,
                                                   const std::string& path, std::initializer_list<const char*> keys) {
    doc_.require_object(combo, pointer, "a combination {\"rows\", \"weights\"}");
    doc_.check_keys(combo, pointer, keys, "a combination");
    const json& refs =
        doc_.require_array(doc_.require_key(combo, pointer, "rows", "the rows"), child(pointer, "rows"), "rows");
    const Numbers weights = numbers(doc_.require_key(combo, pointer, "weights", "the weights"),
                                    child(pointer, "weights"), refs.size(), "weights");
    std::vector<Numbers> rows;
    Numbers sum(dimension());
    for (std::size_t i = 0; i < refs.size(); ++i) {
      if (weights[i].sign() <= 0)
        throw Invalid{path, "weight " + std::to_string(i) + " is " + weights[i].to_string() + ", not positive"};
      rows.push_back(row(refs[i], child(child(pointer, "rows"), i), path));
      sum = plus(std::move(sum), rows.back(), weights[i]);
    }
    return {std::move(sum), std::move(rows)};
  }

  void check_zero(const json& zero, const std::string& pointer) {
    const std::string path = pointer.substr(0, pointer.size() - 5);  // the node
    auto [sum, rows] = combine(zero, pointer, path, {"rows", "weights", "basis"});
    if (!all_zero(sum)) throw Invalid{path, "the weighted rows do not sum to zero"};
    const json& basis = doc_.require_array(doc_.require_key(zero, pointer, "basis", "D independent rows"),
                                           child(pointer, "basis"), "basis");
    if (basis.size() != dimension())
      throw Invalid{
          path, "the basis lists " + std::to_string(basis.size()) + " rows, not D = " + std::to_string(dimension())};
    std::vector<Numbers> chosen;
    for (std::size_t i = 0; i < basis.size(); ++i)
      chosen.push_back(rows[index(basis[i], child(child(pointer, "basis"), i), rows.size(), "row position")]);
    if (matrix_rank(chosen) < dimension()) throw Invalid{path, "the basis rows are not linearly independent"};
  }

  void check_spans(const json& spans, const std::string& pointer) {
    const std::string path = pointer.substr(0, pointer.size() - 6);
    doc_.require_array(spans, pointer, "2 D combinations");
    if (spans.size() != 2 * dimension())
      throw Invalid{path, std::to_string(spans.size()) + " combinations, not 2 D = " + std::to_string(2 * dimension())};
    for (std::size_t i = 0; i < spans.size(); ++i) {
      Numbers target(dimension());
      target[i / 2] = i % 2 == 0 ? 1 : -1;
      const Numbers sum = combine(spans[i], child(pointer, i), path, {"rows", "weights"}).first;
      if (sum != target) throw Invalid{path, "combination " + std::to_string(i) + " is not its unit vector"};
    }
  }

  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const JsonDocument& doc_;
  const json& root_;
  CertificateVerdict verdict_;
  bool rigid_ = false;
  bool any_hands_ = false;
  std::size_t ambient_ = 0;
  std::vector<std::string> parts_;
  std::map<std::string, std::size_t> part_index_;
  std::vector<ContactIn> contacts_;  // regular contacts, then union contacts
  std::size_t regular_count_ = 0;
  std::vector<std::size_t> body_of_part_;
  std::vector<std::pair<std::string, std::size_t>> duplicate_;  // parts listed in a second body
  std::size_t body_count_ = 0;
  std::vector<std::size_t> fixed_;
  std::size_t ground_ = 0;
  std::vector<int> side_;     // per body: 1 moves, -1 stays, 0 undecided
  std::vector<long> chosen_;  // per contact: the alternative chosen on the path, or -1
};

}  // namespace

CertificateVerdict check_certificate(const std::string& text, const std::string& source) {
  const JsonDocument doc(text, source);
  return Checker(doc).run();
}

CertificateVerdict check_certificate_file(const std::string& path) {
  return check_certificate(read_text_file(path), path);
}

}  // namespace interlock
