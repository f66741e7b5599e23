# Readers (and writers) of every input format; InputError.
interlock_module(io
  SOURCES
    src/input_error.cpp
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
    src/mesh_writers.cpp
    src/file_writers.cpp
    src/certificate_json.cpp
  # blocking: the certificates that certificate_json.h writes.
  PUBLIC interlock::model interlock::arrangement interlock::blocking
  PRIVATE nlohmann_json::nlohmann_json)
