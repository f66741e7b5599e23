# Voxel puzzles and polyhedral meshes -> exact point-plane and union contact constraints.
find_package(Threads REQUIRED)
interlock_module(contact
  SOURCES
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
    src/tolerance.cpp
  PUBLIC interlock::model
  PRIVATE interlock::lp CGAL::CGAL Threads::Threads)
