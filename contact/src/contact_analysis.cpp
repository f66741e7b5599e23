#include "interlock/contact/contact_analysis.h"

#include <map>
#include <set>

namespace interlock {

const char* to_string(ContactBound bound) { return bound == ContactBound::outer ? "outer" : "inner"; }

std::vector<PairSummary> pair_summaries(const ContactSet& assembly) {
  std::vector<PairSummary> out;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> index;
  std::vector<std::set<std::pair<Vector, Rational>>> planes;
  const auto summary = [&](std::size_t moving, std::size_t fixed) -> PairSummary& {
    const auto [it, added] = index.emplace(std::pair{moving, fixed}, out.size());
    if (added) {
      out.push_back({});
      out.back().moving = moving;
      out.back().fixed = fixed;
      planes.emplace_back();
    }
    return out[it->second];
  };
  for (const Contact& c : assembly.contacts) {
    PairSummary& s = summary(c.moving, c.fixed);
    ++s.contacts;
    Vector n = c.normal;
    make_primitive(n);
    const Rational offset = dot(n, c.point);
    planes[index[{c.moving, c.fixed}]].insert({n, offset});
  }
  for (const UnionContact& u : assembly.union_contacts) ++summary(u.moving, u.fixed).union_contacts;
  for (std::size_t k = 0; k < out.size(); ++k) out[k].planes = planes[k].size();
  return out;
}

}  // namespace interlock
