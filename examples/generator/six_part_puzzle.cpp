// The paper's six-part puzzle (section 5.2.1, Figures 4-6), reconstructed:
// six blocks in a 2 x 3 layout, joined by small tabs at the bottom that
// reach into notches under the neighbours. Five blocks are one design (two
// T-shaped tabs on adjacent sides, a notch on every side), placed turned by
// quarter turns so that the tabs run both ways between neighbours; a T tab
// holds its neighbour in every direction but one vertical one. P1, in the
// +y row, has one straight tab and a straight slot instead: it is the only
// part that can move, and only along +y.
#include <array>

#include "convex_part.h"
#include "examples_list.h"
#include "rectilinear_part.h"

namespace interlock::examples {
namespace {

const Rational block_half = 5;  // blocks are 10 x 10 x 2, tabs and notches 1 high

// The five identical blocks, centred on the z axis: T tabs on the +x and +y
// sides, T notches on all four. Seen from outside a side, its tab is on
// the left and its notch on the right, so facing sides always match.
PartMesh tabbed_block(const std::string& name) {
  const Box neck_tab = {{5, Rational(-7, 2), 0}, {6, Rational(-5, 2), 1}};
  const Box head_tab = {{6, -4, 0}, {7, -2, 1}};
  const Box neck_notch = {{4, Rational(5, 2), 0}, {5, Rational(7, 2), 1}};
  const Box head_notch = {{3, 2, 0}, {4, 4, 1}};
  const auto turned = [](const Box& b, int quarter_turns) {
    Box r = b;
    for (int t = 0; t < quarter_turns; ++t) r = {{-r.hi[1], r.lo[0], r.lo[2]}, {-r.lo[1], r.hi[0], r.hi[2]}};
    return r;
  };
  std::vector<Box> solids = {{{-block_half, -block_half, 0}, {block_half, block_half, 2}}};
  std::vector<Box> holes;
  for (int side = 0; side < 4; ++side) {
    if (side < 2) {
      solids.push_back(turned(neck_tab, side));
      solids.push_back(turned(head_tab, side));
    }
    holes.push_back(turned(neck_notch, side));
    holes.push_back(turned(head_notch, side));
  }
  return rectilinear_part(name, solids, holes);
}

Matrix quarter_turns(int turns) {
  Matrix m = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int t = 0; t < turns; ++t) m = {{-m[1][0], -m[1][1], -m[1][2]}, m[0], m[2]};
  return m;
}

}  // namespace

ExampleAssembly six_part_puzzle() {
  ExampleAssembly a;
  a.description =
      "The six-part puzzle of the paper's Figure 4, reconstructed: five identical blocks with two tabs at the bottom "
      "and P1 with one; only P1 moves, along +y.";
  struct Placement {
    const char* name;
    int column, row, quarter_turns;  // turns put the tabs towards the neighbours that take them
  };
  const std::array<Placement, 5> placements = {
      {{"P2", 0, 0, 0}, {"P3", 1, 0, 0}, {"P4", 2, 0, 1}, {"P5", 0, 1, 3}, {"P6", 1, 1, 2}}};
  const Rational cell = 2 * block_half;
  for (const Placement& p : placements)
    a.parts.push_back(translated(transformed(tabbed_block(p.name), quarter_turns(p.quarter_turns)),
                                 {cell * p.column + block_half, cell * p.row + block_half, 0}));
  // P1 at column 2, row 1: a straight tab into P4's notch and a straight
  // slot around P4's tab, both open towards +y.
  a.parts.push_back(rectilinear_part("P1",
                                     {{{20, 10, 0}, {30, 20, 2}}, {{Rational(43, 2), 8, 0}, {Rational(45, 2), 10, 1}}},
                                     {{{27, 10, 0}, {29, 12, 1}}}));
  return a;
}

}  // namespace interlock::examples
