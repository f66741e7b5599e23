add_library(interlock_blocking
  src/charts.cpp
  src/chart_view.cpp
  src/cut_polytopes.cpp
  src/pair_cones.cpp
  src/blocking_graph.cpp
  src/partition.cpp
  src/nonzero_cone.cpp
  src/certificate.cpp
  src/multi_hand.cpp
  src/side_search.cpp
  src/locked_bodies.cpp
  src/verify.cpp)
add_library(interlock::blocking ALIAS interlock_blocking)
target_include_directories(interlock_blocking PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(interlock_blocking PUBLIC interlock::arrangement PRIVATE Boost::boost Threads::Threads)
