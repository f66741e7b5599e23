add_library(interlock_arrangement
  src/covered_cells.cpp
  src/distinct_polytopes.cpp)
add_library(interlock::arrangement ALIAS interlock_arrangement)
target_include_directories(interlock_arrangement PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(interlock_arrangement PUBLIC interlock::lp)
