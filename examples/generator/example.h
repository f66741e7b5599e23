// An example assembly as the generator writes it: exact part meshes plus the
// manifest's groups and ground.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "interlock/model/mesh.h"

namespace interlock::examples {

struct ExampleAssembly {
  std::string description;                       // manifest "description": one sentence
  std::vector<PartMesh> parts;                   // written as parts/NAME.off
  std::vector<std::vector<std::string>> groups;  // manifest "groups"
  std::vector<std::string> fixed;                // manifest "fixed"
};

struct Example {
  std::string name;  // the directory under examples/
  std::function<ExampleAssembly()> build;
};

// Every example the generator knows, in a fixed order (catalog.cpp).
const std::vector<Example>& catalog();

// Writes examples/NAME/assembly.json and examples/NAME/parts/*.off (exact
// rational coordinates) under `root`, replacing earlier parts. The
// example's README.md is written by hand and left alone.
void write_example(const std::string& root, const std::string& name, const ExampleAssembly& assembly);

}  // namespace interlock::examples
