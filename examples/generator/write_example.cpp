#include <filesystem>

#include "example.h"
#include "interlock/io/writers.h"

namespace interlock::examples {

void write_example(const std::string& root, const std::string& name, const ExampleAssembly& assembly) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(root) / name;
  fs::remove_all(dir / "parts");
  fs::create_directories(dir / "parts");
  Manifest manifest{assembly.description, {}, assembly.groups, assembly.fixed};
  for (const PartMesh& part : assembly.parts) {
    const std::string file = "parts/" + part.name + ".off";
    write_text_file((dir / file).string(),
                    off_text(part, part.name + ": exact rational coordinates (interlock example generator)"));
    manifest.parts.push_back({part.name, file});
  }
  write_manifest_file(manifest, (dir / "assembly.json").string());
}

}  // namespace interlock::examples
