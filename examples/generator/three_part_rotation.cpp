// The paper's three-part assembly (section 5.2.1, Figures 7-10),
// reconstructed: P1 is a big horizontal plate carrying four pinwheel bars
// and a retaining frame, P2 a square block between them, P3 a small block
// in a recess of the plate under P2. No translation frees any part, but P2
// turns counter-clockwise about the z axis through the centre of P1's upper
// face: the pinwheel bars touch each of its sides on the half that moves
// away under that turn, and all its other contacts are horizontal.
#include "convex_part.h"
#include "examples_list.h"
#include "rectilinear_part.h"

namespace interlock::examples {

ExampleAssembly three_part_rotation() {
  ExampleAssembly a;
  a.description =
      "The three-part assembly of the paper's Figure 7, reconstructed: P1 (plate with pinwheel bars and a frame), "
      "P2 (a block that only a rotation about z frees), P3 (a small block in a recess under P2).";
  const std::vector<Box> plate = {{{-6, -6, -2}, {6, 6, 0}}};
  // Each bar touches half of one side of P2 = [-2, 2]^2 x [0, 1].
  const std::vector<Box> pinwheel = {
      {{2, 0, 0}, {4, 4, 1}}, {{-4, 2, 0}, {0, 4, 1}}, {{-4, -4, 0}, {-2, 0, 1}}, {{0, -4, 0}, {4, -2, 1}}};
  const Box frame = {{-4, -4, 1}, {4, 4, 2}};  // over P2's rim, open above its centre
  std::vector<Box> p1 = plate;
  p1.insert(p1.end(), pinwheel.begin(), pinwheel.end());
  p1.push_back(frame);
  const Box recess = {{-1, -1, -1}, {1, 1, 0}};
  const Box opening = {{-1, -1, 1}, {1, 1, 2}};
  a.parts.push_back(rectilinear_part("P1", p1, {recess, opening}));
  a.parts.push_back(box_part("P2", {-2, -2, 0}, {2, 2, 1}));
  a.parts.push_back(box_part("P3", recess.lo, recess.hi));
  return a;
}

}  // namespace interlock::examples
