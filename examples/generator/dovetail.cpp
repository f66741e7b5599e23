// A dovetail joint: a tail (a trapezoid widening into the socket, on a
// stem) in a fixed socket block, both extruded along z. It slides out only
// along the joint axis; every other translation and every rotation pushes
// a flank of the trapezoid into the socket.
#include "convex_part.h"
#include "examples_list.h"

namespace interlock::examples {

ExampleAssembly dovetail() {
  ExampleAssembly a;
  a.description =
      "A dovetail joint: the tail (a trapezoid widening into the socket, on a stem) slides out only along the "
      "joint axis z.";
  const Rational length = 4;
  // The tail's cross-section; the socket's slot follows the same outline.
  a.parts.push_back(extruded_part("tail", {{-1, -2}, {1, -2}, {1, 0}, {2, 2}, {-2, 2}, {-1, 0}}, 0, length));
  a.parts.push_back(
      extruded_part("socket", {{-4, 0}, {-1, 0}, {-2, 2}, {2, 2}, {1, 0}, {4, 0}, {4, 4}, {-4, 4}}, 0, length));
  a.fixed = {"socket"};
  return a;
}

}  // namespace interlock::examples
