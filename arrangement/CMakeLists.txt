interlock_module(arrangement SOURCES src/covered_cells.cpp src/distinct_polytopes.cpp PUBLIC interlock::lp)
