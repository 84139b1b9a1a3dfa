// tvplan — primitives as closed triangle meshes (section 4.1.2: "the boundary of the links is
// given via facets"). Every mesh is closed and oriented outward (counter-clockwise seen from
// outside), which mesh_mass_properties (Mirtich 1996) relies on for the sign of the volume.
#include <algorithm>
#include <cmath>

#include "model/build.h"

namespace tvplan {

TriangleMesh tessellate_box(const Eigen::Vector3d& size) {
  if (!(size.array() > 0).all() || !size.allFinite()) throw InputError("box: every edge length must be positive and finite");
  const Eigen::Vector3d h = size / 2;
  TriangleMesh m;
  // Vertex k has coordinate signs (bit0 → x, bit1 → y, bit2 → z).
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
  // Each face as a quad listed counter-clockwise seen from outside.
  const int quads[6][4] = {
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
  };
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

TriangleMesh tessellate_cylinder(double radius, double length, int segments) {
  if (!(radius > 0) || !(length > 0) || !std::isfinite(radius) || !std::isfinite(length))
    throw InputError("cylinder: radius and length must be positive and finite");
  if (segments < 3) throw InputError("cylinder: at least 3 segments are needed");
  TriangleMesh m;
  const double hz = length / 2;
  const int n = segments;
  // Circumscribed: the side faces touch the cylinder, their corners are at r / cos(π/n).
  const double corner = radius / std::cos(M_PI / n);
  // 0..n-1 bottom ring, n..2n-1 top ring, 2n bottom centre, 2n+1 top centre.
  for (int ring = 0; ring < 2; ++ring)
    for (int i = 0; i < n; ++i) {
      const double phi = 2 * M_PI * i / n;
      m.vertices.emplace_back(corner * std::cos(phi), corner * std::sin(phi), ring ? hz : -hz);
    }
  m.vertices.emplace_back(0, 0, -hz);
  m.vertices.emplace_back(0, 0, hz);
  const int cb = 2 * n, ct = 2 * n + 1;
  for (int i = 0; i < n; ++i) {
    const int i1 = (i + 1) % n;
    m.triangles.emplace_back(cb, i1, i);              // bottom, seen from -z
    m.triangles.emplace_back(ct, n + i, n + i1);      // top, seen from +z
    m.triangles.emplace_back(i, i1, n + i1);          // side
    m.triangles.emplace_back(i, n + i1, n + i);
  }
  return m;
}

TriangleMesh tessellate_sphere(double radius, int segments) {
  if (!(radius > 0) || !std::isfinite(radius)) throw InputError("sphere: radius must be positive and finite");
  if (segments < 3) throw InputError("sphere: at least 3 segments are needed");
  // Latitude–longitude grid: `segments` meridians, max(2, segments/2) bands between the poles.
  const int n = segments;
  const int bands = std::max(2, segments / 2);
  TriangleMesh m;
  m.vertices.emplace_back(0, 0, -radius);  // 0: south pole
  for (int b = 1; b < bands; ++b) {
    const double theta = M_PI * b / bands;  // from the south pole
    const double z = -radius * std::cos(theta), r = radius * std::sin(theta);
    for (int i = 0; i < n; ++i) {
      const double phi = 2 * M_PI * i / n;
      m.vertices.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
  }
  const int north = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, radius);
  auto ring = [n](int b, int i) { return 1 + (b - 1) * n + (i % n); };  // b in 1..bands-1
  for (int i = 0; i < n; ++i) {
    m.triangles.emplace_back(0, ring(1, i + 1), ring(1, i));
    for (int b = 1; b + 1 < bands; ++b) {
      m.triangles.emplace_back(ring(b, i), ring(b, i + 1), ring(b + 1, i + 1));
      m.triangles.emplace_back(ring(b, i), ring(b + 1, i + 1), ring(b + 1, i));
    }
    m.triangles.emplace_back(north, ring(bands - 1, i), ring(bands - 1, i + 1));
  }
  // The grid above has its vertices on the sphere (inscribed). Its faces are planar (each quad
  // of the grid is an isosceles trapezoid) and it is convex, so scaling it until the nearest
  // face plane is `radius` from the centre makes it contain the ball (circumscribed).
  double nearest = radius;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<size_t>(t[0])];
    const Eigen::Vector3d normal = (m.vertices[static_cast<size_t>(t[1])] - a).cross(m.vertices[static_cast<size_t>(t[2])] - a);
    nearest = std::min(nearest, std::abs(normal.normalized().dot(a)));
  }
  for (Eigen::Vector3d& v : m.vertices) v *= radius / nearest;
  return m;
}

MassProperties shape_mass_properties(const Shape& shape, double density) {
  if (!(density >= 0) || !std::isfinite(density)) throw InputError("mass properties: density must be finite and non-negative");
  MassProperties mp;
  switch (shape.kind) {
    case Shape::Kind::Box: {
      const Eigen::Vector3d s2 = shape.box_size.cwiseProduct(shape.box_size);
      mp.mass = density * shape.box_size.prod();
      mp.inertia = (mp.mass / 12 * Eigen::Vector3d(s2.y() + s2.z(), s2.z() + s2.x(), s2.x() + s2.y())).asDiagonal();
      return mp;
    }
    case Shape::Kind::Cylinder: {
      const double r2 = shape.radius * shape.radius, l2 = shape.length * shape.length;
      mp.mass = density * M_PI * r2 * shape.length;
      const double across = mp.mass * (3 * r2 + l2) / 12;
      mp.inertia = Eigen::Vector3d(across, across, mp.mass * r2 / 2).asDiagonal();
      return mp;
    }
    case Shape::Kind::Sphere:
      mp.mass = density * 4 * M_PI / 3 * shape.radius * shape.radius * shape.radius;
      mp.inertia = (2 * mp.mass * shape.radius * shape.radius / 5) * Eigen::Matrix3d::Identity();
      return mp;
    case Shape::Kind::Mesh:
      break;
  }
  return mesh_mass_properties(shape.mesh, density);
}

}  // namespace tvplan
