// Float exports of exact assemblies, as CAD tools write them: every part
// placed by one float32 rotation and offset, then either rounded to float32
// (binary STL) or perturbed by about 1e-7 relative noise (OBJ, ASCII STL).
// Also a square peg in a blind hole, a binary STL writer for such exports
// and a reader for the generated examples' exact OFF files.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "interlock/model/mesh.h"
#include "support/meshes.h"

namespace interlock::test {

using Matrix3 = std::array<std::array<double, 3>, 3>;

struct Placement {
  Matrix3 rotation{};              // entries are floats: a rotation rounded to float32, so not exactly orthogonal
  std::array<double, 3> offset{};  // float32 values
};

enum class ExportKind { float32, noisy };

inline Placement identity_placement(std::mt19937& rng, double offset_range) {
  Placement placement;
  std::uniform_real_distribution<double> offset(-offset_range, offset_range);
  for (int i = 0; i < 3; ++i) {
    placement.rotation[i][i] = 1;
    placement.offset[i] = static_cast<float>(offset(rng));
  }
  return placement;
}

// A uniformly random rotation (a normalised Gaussian quaternion), rounded to float32.
inline Placement random_placement(std::mt19937& rng, double offset_range) {
  Placement placement = identity_placement(rng, offset_range);
  std::normal_distribution<double> gauss;
  std::array<double, 4> q{};
  double length = 0;
  for (double& c : q) {
    c = gauss(rng);
    length += c * c;
  }
  length = std::sqrt(length);
  for (double& c : q) c /= length;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const Matrix3 r = {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                      {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                      {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) placement.rotation[i][j] = static_cast<float>(r[i][j]);
  return placement;
}

inline std::array<double, 3> place(const Placement& placement, const std::array<double, 3>& p) {
  std::array<double, 3> out = placement.offset;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i] += placement.rotation[i][j] * p[j];
  return out;
}

// The parts placed and exported; equal vertices of a part stay equal (files
// index shared vertices). `noise` grows to the largest coordinate error
// against the placed exact-ish position (the float rotation applied in double).
inline std::vector<PartMesh> float_export(const std::vector<PartMesh>& parts, const Placement& placement,
                                          ExportKind kind, std::mt19937& rng, double& noise) {
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<PartMesh> out;
  for (const PartMesh& part : parts) {
    PartMesh exported = part;
    std::map<Vec3, Vec3> written;
    for (Vec3& v : exported.vertices) {
      const auto known = written.find(v);
      if (known != written.end()) {
        v = known->second;
        continue;
      }
      const std::array<double, 3> placed = place(placement, {v[0].to_double(), v[1].to_double(), v[2].to_double()});
      Vec3 coordinates;
      for (std::size_t k = 0; k < 3; ++k) {
        const double c = placed[k];
        const double value =
            kind == ExportKind::float32 ? static_cast<double>(static_cast<float>(c)) : c * (1 + 1e-7 * unit(rng));
        noise = std::max(noise, std::abs(value - c));
        coordinates[k] = Rational::from_double(value);
      }
      written.emplace(v, coordinates);
      v = coordinates;
    }
    exported.source = part.source + " (float export)";
    out.push_back(std::move(exported));
  }
  return out;
}

// A square peg in a blind hole of a block, as unit voxel squares (the way a
// triangulated export splits faces): the peg only rises, along +z.
inline std::vector<PartMesh> peg_in_blind_hole() {
  VoxelGrid grid;
  grid.nx = grid.ny = grid.nz = 3;
  grid.ids = {"block", "peg"};
  grid.cells.assign(27, 0);
  for (std::size_t y = 0; y < 3; ++y)
    for (std::size_t x = 0; x < 3; ++x)
      for (std::size_t z = 0; z < 2; ++z) grid.cells[grid.index(x, y, z)] = 1;
  grid.cells[grid.index(1, 1, 1)] = grid.cells[grid.index(1, 1, 2)] = 2;
  return {voxel_part_mesh(grid, 1), voxel_part_mesh(grid, 2)};
}

// A binary STL (little-endian) of a mesh with convex faces, each split into
// a fan of triangles, its coordinates rounded to float32 (exact for a
// float32 export).
inline std::string binary_stl(const PartMesh& mesh) {
  std::string out = mesh.name;
  out.resize(80, ' ');
  const auto u32 = [&](std::uint32_t x) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((x >> (8 * i)) & 0xff));
  };
  const auto f32 = [&](double x) {
    const float f = static_cast<float>(x);
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    u32(bits);
  };
  std::uint32_t triangles = 0;
  for (const std::vector<std::size_t>& face : mesh.faces) triangles += static_cast<std::uint32_t>(face.size() - 2);
  u32(triangles);
  for (const std::vector<std::size_t>& face : mesh.faces)
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      for (int i = 0; i < 3; ++i) f32(0);  // a normal readers ignore
      for (const std::size_t v : {face[0], face[k], face[k + 1]})
        for (const Rational& x : mesh.vertices[v]) f32(x.to_double());
      out += std::string(2, '\0');
    }
  return out;
}

// A number as the example generator writes it: an integer or p/q.
inline Rational off_number(const std::string& token) {
  const std::size_t slash = token.find('/');
  if (slash == std::string::npos) return Rational(std::stol(token));
  return Rational(std::stol(token.substr(0, slash)), std::stol(token.substr(slash + 1)));
}

// An OFF file with exact coordinates (comments start with '#').
inline PartMesh read_exact_off(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::string> tokens;
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    std::size_t start = 0;
    while ((start = line.find_first_not_of(" \t\r", start)) != std::string::npos) {
      const std::size_t end = line.find_first_of(" \t\r", start);
      tokens.push_back(line.substr(start, end - start));
      start = end;
    }
  }
  if (tokens.size() < 4 || tokens[0] != "OFF") throw std::runtime_error(path + ": not an OFF file");
  std::size_t next = 1;
  const std::size_t vertices = std::stoul(tokens[next++]), faces = std::stoul(tokens[next++]);
  ++next;  // edges
  PartMesh mesh;
  mesh.name = name;
  mesh.source = path;
  for (std::size_t v = 0; v < vertices; ++v) {
    Vec3 p;
    for (Rational& x : p) x = off_number(tokens.at(next++));
    mesh.vertices.push_back(p);
  }
  for (std::size_t f = 0; f < faces; ++f) {
    std::vector<std::size_t> face(std::stoul(tokens.at(next++)));
    for (std::size_t& v : face) v = std::stoul(tokens.at(next++));
    mesh.faces.push_back(face);
  }
  return mesh;
}

}  // namespace interlock::test
