# The renderings (text, JSON, DOT, SVG) and the solve pipeline form a library
# so that the tests can link them; main.cpp is the CLI.
add_library(interlock_app
  src/dot_output.cpp
  src/chart_svg.cpp
  src/solve.cpp
  src/report.cpp)
add_library(interlock::app ALIAS interlock_app)
target_include_directories(interlock_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(interlock_app PUBLIC interlock::io interlock::blocking interlock::contact
                                    PRIVATE nlohmann_json::nlohmann_json)

add_executable(interlock src/main.cpp)
target_compile_definitions(interlock PRIVATE INTERLOCK_VERSION="${PROJECT_VERSION}")
target_link_libraries(interlock PRIVATE interlock::app CLI11::CLI11)
