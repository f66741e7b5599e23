# solve: contacts, then partitioning with the outer and inner bounds.
interlock_module(pipeline
  SOURCES src/contacts.cpp src/solve.cpp src/field_check.cpp src/claims.cpp
  PUBLIC interlock::io interlock::contact interlock::blocking
  PRIVATE interlock::check)
