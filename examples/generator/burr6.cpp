// A six-piece burr of the traditional kind with an unnotched key (the
// "puzzle knot" sold for centuries, cf. Hoffmann 1893, "The Nut"): three
// pairs of 2 x 2 x 8 sticks meeting in a 4 x 4 x 4 core, every notch a set
// of unit cubes inside the core, and the core solid (all 56 cells the
// sticks can share are filled). The key slides out along its axis; the
// other five sticks each lose one layer of core cells to their neighbours.
#include "examples_list.h"
#include "rectilinear_part.h"

namespace interlock::examples {
namespace {

// The core is [2, 6]^3; cell c along an axis is [2 + c, 3 + c].
Rational core(int cell) { return 2 + cell; }

}  // namespace

ExampleAssembly burr6() {
  ExampleAssembly a;
  a.description =
      "A traditional six-piece burr with an unnotched key stick: the key slides out along x, nothing else moves "
      "first.";
  // X sticks run along x at core z cells 1-2, side by side in y.
  a.parts.push_back(rectilinear_part("key", {{{0, core(0), core(1)}, {8, core(2), core(3)}}}));
  a.parts.push_back(rectilinear_part("x2", {{{0, core(2), core(1)}, {8, core(4), core(3)}}},
                                     {{{core(0), core(2), core(1)}, {core(4), core(3), core(3)}}}));
  // Y sticks run along y at core x cells 1-2, one above the other; each gives
  // its inner core layer to the key and x2.
  a.parts.push_back(rectilinear_part("y1", {{{core(1), 0, core(0)}, {core(3), 8, core(2)}}},
                                     {{{core(1), core(0), core(1)}, {core(3), core(4), core(2)}}}));
  a.parts.push_back(rectilinear_part("y2", {{{core(1), 0, core(2)}, {core(3), 8, core(4)}}},
                                     {{{core(1), core(0), core(2)}, {core(3), core(4), core(3)}}}));
  // Z sticks run along z at core y cells 1-2, side by side in x; each gives
  // the key its y cell 1 in the middle layers and the y sticks its inner x
  // cell in the outer layers.
  for (const int side : {0, 1}) {
    const int inner = 1 + side;  // the stick's x cell next to the core's middle
    const Rational lo = core(2 * side), hi = core(2 * side + 2);
    a.parts.push_back(rectilinear_part(side == 0 ? "z1" : "z2", {{{lo, core(1), 0}, {hi, core(3), 8}}},
                                       {{{lo, core(1), core(1)}, {hi, core(2), core(3)}},
                                        {{core(inner), core(1), core(0)}, {core(inner + 1), core(3), core(1)}},
                                        {{core(inner), core(1), core(3)}, {core(inner + 1), core(3), core(4)}}}));
  }
  return a;
}

}  // namespace interlock::examples
