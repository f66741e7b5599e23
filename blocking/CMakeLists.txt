find_package(Threads REQUIRED)
interlock_module(blocking
  SOURCES
    src/charts.cpp
    src/chart_view.cpp
    src/cut_polytopes.cpp
    src/pair_cones.cpp
    src/blocking_graph.cpp
    src/partition.cpp
    src/nonzero_cone.cpp
    src/block_cone.cpp
    src/certificate.cpp
    src/multi_hand.cpp
    src/central_twist.cpp
    src/side_search.cpp
    src/locked_bodies.cpp
    src/verify.cpp
  PUBLIC interlock::arrangement interlock::model
  PRIVATE Boost::boost Threads::Threads)
