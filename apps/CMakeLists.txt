# The CLI: the renderings (text, JSON, DOT, SVG: the only place that
# composes sentences) form a library so that the tests can link them;
# main.cpp parses the command line.
# The notes' sentences, apart: the Python module links them too.
add_library(interlock_text src/note_text.cpp)
add_library(interlock::text ALIAS interlock_text)
target_include_directories(interlock_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(interlock_text PUBLIC interlock::blocking interlock::model PRIVATE interlock::io)

add_library(interlock_app
  src/dot_output.cpp
  src/chart_svg.cpp
  src/report.cpp
  src/solve_report.cpp)
add_library(interlock::app ALIAS interlock_app)
target_include_directories(interlock_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(interlock_app PUBLIC interlock::pipeline interlock::text
                                    PRIVATE nlohmann_json::nlohmann_json)

add_executable(interlock src/main.cpp src/certificate_commands.cpp src/verify_commands.cpp)
target_compile_definitions(interlock PRIVATE INTERLOCK_VERSION="${PROJECT_VERSION}")
target_link_libraries(interlock PRIVATE interlock::app interlock::check CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS interlock)
