# The example generator: writes the generated examples' exact part meshes
# (scripts/make-examples runs it on the source tree).
add_executable(make_examples
  generator/main.cpp
  generator/catalog.cpp
  generator/write_example.cpp
  generator/convex_part.cpp
  generator/rectilinear_part.cpp
  generator/revolved_part.cpp
  generator/symmetry.cpp
  generator/golden_number.cpp
  generator/dovetail.cpp
  generator/three_part_rotation.cpp
  generator/six_part_puzzle.cpp
  generator/six_tetrahedra.cpp
  generator/thirty_parts.cpp
  generator/engine.cpp
  generator/burr6.cpp
  generator/ti_plate.cpp)
target_link_libraries(make_examples PRIVATE interlock::contact interlock::io)
