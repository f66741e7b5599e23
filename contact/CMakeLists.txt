# Voxel puzzles and polyhedral meshes -> exact point-plane and union contact constraints.
add_library(interlock_contact
  src/contact_analysis.cpp
  src/voxel_contacts.cpp
  src/solid.cpp
  src/local_cone.cpp
  src/broad_phase.cpp
  src/boundary_intersection.cpp
  src/contact_kinds.cpp
  src/contact_areas.cpp
  src/polyhedral_contacts.cpp
  src/planar_contacts.cpp
  src/triangulate.cpp
  src/tolerance.cpp)
add_library(interlock::contact ALIAS interlock_contact)
target_include_directories(interlock_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(interlock_contact PUBLIC interlock::blocking PRIVATE CGAL::CGAL Threads::Threads)
