#include "interlock/apps/dot_output.h"

#include <algorithm>
#include <sstream>

#include "interlock/blocking/pair_cones.h"

namespace interlock {
namespace {

// A DOT string literal.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

}  // namespace

std::string blocking_graph_dot(const ContactSet& assembly, const MotionSpace& space,
                               const std::vector<std::vector<std::size_t>>& groups, const Vector& twist,
                               const std::vector<std::size_t>& moving) {
  const Bodies bodies = glue(assembly.parts.size(), groups);
  const std::vector<std::pair<std::size_t, std::size_t>> arcs =
      blocking_arcs(pair_cones(assembly, space, bodies), twist);
  std::string twist_text;
  for (const Rational& x : twist) twist_text += (twist_text.empty() ? "" : ", ") + x.to_string();
  std::ostringstream out;
  out << "digraph blocking_graph {\n"
      << "  label="
      << quoted("blocking graph at twist (" + twist_text + "), " + to_string(space.kind) +
                ": an arc i -> j means i, moved with the twist, collides with j")
      << ";\n  labelloc=t;\n  node [shape=box, style=rounded];\n";
  for (std::size_t b = 0; b < bodies.members.size(); ++b) {
    std::string label;
    for (const std::size_t p : bodies.members[b]) label += (label.empty() ? "" : ", ") + assembly.parts[p];
    const bool moves =
        !moving.empty() && std::all_of(bodies.members[b].begin(), bodies.members[b].end(), [&](std::size_t p) {
          return std::find(moving.begin(), moving.end(), p) != moving.end();
        });
    out << "  b" << b << " [label=" << quoted(label)
        << (moves ? ", style=\"rounded,filled\", fillcolor=\"#f4a582\"" : "") << "];\n";
  }
  for (const auto& [from, to] : arcs) out << "  b" << from << " -> b" << to << ";\n";
  out << "}\n";
  return out.str();
}

}  // namespace interlock
