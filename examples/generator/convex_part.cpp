#include "convex_part.h"

#include <algorithm>
#include <stdexcept>

namespace interlock::examples {
namespace {

Vector cross(const Vector& a, const Vector& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vector minus(const Vector& a, const Vector& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

bool inside(const std::vector<Plane>& planes, const Vector& x) {
  for (const Plane& p : planes)
    if (dot(p.normal, x) > p.offset) return false;
  return true;
}

// Orders the vertices of a convex face counter-clockwise around `normal`:
// insertion by the sign of the turn, which is exact (no angles).
std::vector<std::size_t> ordered_face(const std::vector<Vector>& vertices, std::vector<std::size_t> face,
                                      const Vector& normal) {
  const Vector origin = vertices[face[0]];
  std::sort(face.begin() + 1, face.end(), [&](std::size_t a, std::size_t b) {
    // a before b if b lies counter-clockwise of a, seen from origin.
    return dot(cross(minus(vertices[a], origin), minus(vertices[b], origin)), normal).sign() > 0;
  });
  return face;
}

}  // namespace

Plane plane_through(const Vector& point, const Vector& normal) { return Plane{normal, dot(normal, point)}; }

PartMesh convex_part(const std::string& name, const std::vector<Plane>& planes) {
  PartMesh mesh;
  mesh.name = name;
  mesh.source = "example part " + name;
  // Vertices: points where three independent planes meet, inside all others.
  std::vector<Vector> points;
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = i + 1; j < planes.size(); ++j)
      for (std::size_t k = j + 1; k < planes.size(); ++k) {
        const std::optional<Vector> x = solve({planes[i].normal, planes[j].normal, planes[k].normal},
                                              {planes[i].offset, planes[j].offset, planes[k].offset});
        if (!x || !inside(planes, *x)) continue;
        if (std::find(points.begin(), points.end(), *x) == points.end()) points.push_back(*x);
      }
  if (points.size() < 4) throw std::invalid_argument(name + ": the planes bound no solid");
  for (const Plane& p : planes) {
    std::vector<std::size_t> face;
    for (std::size_t v = 0; v < points.size(); ++v)
      if (dot(p.normal, points[v]) == p.offset) face.push_back(v);
    if (face.size() < 3) continue;  // redundant plane, or touching in an edge or a vertex
    mesh.faces.push_back(ordered_face(points, std::move(face), p.normal));
  }
  for (const Vector& x : points) mesh.vertices.push_back({x[0], x[1], x[2]});
  // Bounded and solid iff Euler's formula holds for the face lattice found
  // and no face repeats (two planes describing the same face).
  std::size_t edges2 = 0;
  for (const auto& f : mesh.faces) edges2 += f.size();
  if (edges2 % 2 != 0 || mesh.vertices.size() + mesh.faces.size() != edges2 / 2 + 2)
    throw std::invalid_argument(name +
                                ": the planes do not bound a convex solid (unbounded, flat, or repeated planes)");
  return mesh;
}

PartMesh box_part(const std::string& name, const Vector& lo, const Vector& hi) {
  std::vector<Plane> planes;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    Vector n(3);
    n[axis] = 1;
    planes.push_back(Plane{n, hi[axis]});
    n[axis] = -1;
    planes.push_back(Plane{n, -lo[axis]});
  }
  return convex_part(name, planes);
}

PartMesh prism_part(const std::string& name, const std::vector<Vector>& polygon, const Rational& z0,
                    const Rational& z1) {
  std::vector<Plane> planes = {Plane{{0, 0, 1}, z1}, Plane{{0, 0, -1}, -z0}};
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vector& a = polygon[i];
    const Vector& b = polygon[(i + 1) % polygon.size()];
    const Vector normal = {b[1] - a[1], a[0] - b[0], 0};  // right of a -> b: outside a counter-clockwise polygon
    planes.push_back(plane_through({a[0], a[1], 0}, normal));
  }
  return convex_part(name, planes);
}

PartMesh extruded_part(const std::string& name, const std::vector<Vector>& polygon, const Rational& z0,
                       const Rational& z1) {
  PartMesh mesh;
  mesh.name = name;
  mesh.source = "example part " + name;
  const std::size_t n = polygon.size();
  for (const Rational& z : {z0, z1})
    for (const Vector& p : polygon) mesh.vertices.push_back({p[0], p[1], z});
  std::vector<std::size_t> bottom, top;
  for (std::size_t i = 0; i < n; ++i) {
    bottom.push_back(n - 1 - i);  // seen from below: clockwise from above
    top.push_back(n + i);
    const std::size_t j = (i + 1) % n;
    mesh.faces.push_back({i, j, n + j, n + i});
  }
  mesh.faces.push_back(bottom);
  mesh.faces.push_back(top);
  return mesh;
}

PartMesh translated(PartMesh mesh, const Vector& offset) {
  for (Vec3& v : mesh.vertices)
    for (std::size_t l = 0; l < 3; ++l) v[l] += offset[l];
  return mesh;
}

PartMesh transformed(PartMesh mesh, const Matrix& linear) {
  const Rational determinant = dot(linear[0], cross(linear[1], linear[2]));
  if (determinant.sign() <= 0)
    throw std::invalid_argument(mesh.name + ": a transform must keep orientation (positive determinant)");
  for (Vec3& v : mesh.vertices) {
    const Vector x(v.begin(), v.end());
    v = {dot(linear[0], x), dot(linear[1], x), dot(linear[2], x)};
  }
  return mesh;
}

}  // namespace interlock::examples
