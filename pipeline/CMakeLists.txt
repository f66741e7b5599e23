# solve: contacts, then partitioning with the outer and inner bounds;
# certificates as interlock-certificate/1 documents.
interlock_module(pipeline
  SOURCES src/contacts.cpp src/solve.cpp src/certificate_json.cpp src/field_check.cpp src/claims.cpp
  PUBLIC interlock::io interlock::contact interlock::blocking
  PRIVATE interlock::check nlohmann_json::nlohmann_json)
