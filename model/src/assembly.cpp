#include "interlock/model/assembly.h"

namespace interlock {

std::vector<std::string> part_names(const Assembly& assembly) {
  if (assembly.voxels) return assembly.voxels->ids;
  std::vector<std::string> out;
  for (const PolygonPart& p : assembly.polygons) out.push_back(p.name);
  for (const PartMesh& p : assembly.parts) out.push_back(p.name);
  return out;
}

}  // namespace interlock
