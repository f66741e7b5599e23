# The file readers and command implementations form a library so that the
# tests (fuzzing of the readers included) can link them; main.cpp is the CLI.
add_library(interlock_app
  src/exact_json.cpp
  src/json_document.cpp
  src/input_files.cpp
  src/puz_reader.cpp
  src/mesh_readers.cpp
  src/text_words.cpp
  src/off_reader.cpp
  src/obj_reader.cpp
  src/stl_reader.cpp
  src/ply_reader.cpp
  src/assembly_loader.cpp
  src/assembly_input.cpp
  src/manifest_reader.cpp
  src/compas_reader.cpp
  src/polygon_reader.cpp
  src/dot_output.cpp
  src/chart_svg.cpp
  src/solve.cpp
  src/certificate_json.cpp)
add_library(interlock::app ALIAS interlock_app)
target_include_directories(interlock_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(interlock_app PUBLIC interlock::blocking interlock::contact PRIVATE nlohmann_json::nlohmann_json)
target_sources(interlock_app PRIVATE src/report.cpp)

add_executable(interlock src/main.cpp src/certificate_commands.cpp)
target_compile_definitions(interlock PRIVATE INTERLOCK_VERSION="${PROJECT_VERSION}")
target_link_libraries(interlock PRIVATE interlock::app interlock::check CLI11::CLI11 nlohmann_json::nlohmann_json)
