// tvplan — mass, centre of mass and inertia of polyhedral links (section 6.2: "In [Mirtich,
// 1996] an algorithm for computing polyhedral mass properties can be found ... much easier than
// to give an inertia tensor").
//
// Mirtich's method reduces the volume integrals ∫1, ∫x, ∫x², ∫xy … over the solid to surface
// integrals over the faces (divergence theorem), and each face integral to an integral over
// the face's projection onto the coordinate plane where it is largest, which in turn is a sum
// over the projected edges (Green's theorem). All of it is exact for a closed, outward-oriented
// polyhedron; only rounding remains.
#include <algorithm>
#include <cmath>

#include "model/build.h"

namespace tvplan {
namespace {

/// Integrals over the projection of one face onto the (A, B) plane (Mirtich's P-integrals).
struct ProjectionIntegrals {
  double P1 = 0, Pa = 0, Pb = 0, Paa = 0, Pab = 0, Pbb = 0, Paaa = 0, Paab = 0, Pabb = 0, Pbbb = 0;
};

ProjectionIntegrals projection_integrals(const Eigen::Vector3d* v[3], int A, int B) {
  ProjectionIntegrals p;
  for (int i = 0; i < 3; ++i) {
    const double a0 = (*v[i])[A], b0 = (*v[i])[B];
    const double a1 = (*v[(i + 1) % 3])[A], b1 = (*v[(i + 1) % 3])[B];
    const double da = a1 - a0, db = b1 - b0;
    const double a0_2 = a0 * a0, a0_3 = a0_2 * a0, a0_4 = a0_3 * a0;
    const double b0_2 = b0 * b0, b0_3 = b0_2 * b0, b0_4 = b0_3 * b0;
    const double a1_2 = a1 * a1, a1_3 = a1_2 * a1;
    const double b1_2 = b1 * b1, b1_3 = b1_2 * b1;

    const double C1 = a1 + a0;
    const double Ca = a1 * C1 + a0_2, Caa = a1 * Ca + a0_3, Caaa = a1 * Caa + a0_4;
    const double Cb = b1 * (b1 + b0) + b0_2, Cbb = b1 * Cb + b0_3, Cbbb = b1 * Cbb + b0_4;
    const double Cab = 3 * a1_2 + 2 * a1 * a0 + a0_2, Kab = a1_2 + 2 * a1 * a0 + 3 * a0_2;
    const double Caab = a0 * Cab + 4 * a1_3, Kaab = a1 * Kab + 4 * a0_3;
    const double Cabb = 4 * b1_3 + 3 * b1_2 * b0 + 2 * b1 * b0_2 + b0_3;
    const double Kabb = b1_3 + 2 * b1_2 * b0 + 3 * b1 * b0_2 + 4 * b0_3;

    p.P1 += db * C1;
    p.Pa += db * Ca;
    p.Paa += db * Caa;
    p.Paaa += db * Caaa;
    p.Pb += da * Cb;
    p.Pbb += da * Cbb;
    p.Pbbb += da * Cbbb;
    p.Pab += db * (b1 * Cab + b0 * Kab);
    p.Paab += db * (b1 * Caab + b0 * Kaab);
    p.Pabb += da * (a1 * Cabb + a0 * Kabb);
  }
  p.P1 /= 2;
  p.Pa /= 6;
  p.Paa /= 12;
  p.Paaa /= 20;
  p.Pb /= -6;
  p.Pbb /= -12;
  p.Pbbb /= -20;
  p.Pab /= 24;
  p.Paab /= 60;
  p.Pabb /= -60;
  return p;
}

/// Volume integrals T0 = ∫1, T1 = ∫(x, y, z), T2 = ∫(x², y², z²), TP = ∫(xy, yz, zx).
struct VolumeIntegrals {
  double T0 = 0;
  Eigen::Vector3d T1 = Eigen::Vector3d::Zero(), T2 = Eigen::Vector3d::Zero(), TP = Eigen::Vector3d::Zero();
};

VolumeIntegrals volume_integrals(const TriangleMesh& mesh, const Eigen::Vector3d& shift) {
  VolumeIntegrals T;
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const Eigen::Vector3i& tri : mesh.triangles) {
    for (int k = 0; k < 3; ++k)
      if (tri[k] < 0 || tri[k] >= nv) throw InputError("mesh: triangle refers to vertex " + std::to_string(tri[k]) + " of " + std::to_string(nv));
    const Eigen::Vector3d p[3] = {mesh.vertices[tri[0]] - shift, mesh.vertices[tri[1]] - shift, mesh.vertices[tri[2]] - shift};
    const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
    const double len = cross.norm();
    if (!(len > 0)) continue;  // a degenerate triangle bounds no area and adds nothing
    const Eigen::Vector3d n = cross / len;
    const double w = -n.dot(p[0]);  // face plane: n·x + w = 0

    // Project onto the plane where the face is largest: C is the normal's largest component,
    // (A, B, C) a cyclic permutation of (x, y, z).
    int C = 0;
    n.cwiseAbs().maxCoeff(&C);
    const int A = (C + 1) % 3, B = (A + 1) % 3;
    const Eigen::Vector3d* v[3] = {&p[0], &p[1], &p[2]};
    const ProjectionIntegrals P = projection_integrals(v, A, B);

    const double na = n[A], nb = n[B], nc = n[C];
    const double k1 = 1 / nc, k2 = k1 * k1, k3 = k2 * k1, k4 = k3 * k1;
    const double Fa = k1 * P.Pa, Fb = k1 * P.Pb;
    const double Fc = -k2 * (na * P.Pa + nb * P.Pb + w * P.P1);
    const double Faa = k1 * P.Paa, Fbb = k1 * P.Pbb;
    const double Fcc = k3 * (na * na * P.Paa + 2 * na * nb * P.Pab + nb * nb * P.Pbb + w * (2 * (na * P.Pa + nb * P.Pb) + w * P.P1));
    const double Faaa = k1 * P.Paaa, Fbbb = k1 * P.Pbbb;
    const double Fccc = -k4 * (na * na * na * P.Paaa + 3 * na * na * nb * P.Paab + 3 * na * nb * nb * P.Pabb + nb * nb * nb * P.Pbbb +
                               3 * w * (na * na * P.Paa + 2 * na * nb * P.Pab + nb * nb * P.Pbb) +
                               w * w * (3 * (na * P.Pa + nb * P.Pb) + w * P.P1));
    const double Faab = k1 * P.Paab;
    const double Fbbc = -k2 * (na * P.Pabb + nb * P.Pbbb + w * P.Pbb);
    const double Fcca = k3 * (na * na * P.Paaa + 2 * na * nb * P.Paab + nb * nb * P.Pabb + w * (2 * (na * P.Paa + nb * P.Pab) + w * P.Pa));

    T.T0 += n[0] * (A == 0 ? Fa : (B == 0 ? Fb : Fc));
    T.T1[A] += na * Faa;
    T.T1[B] += nb * Fbb;
    T.T1[C] += nc * Fcc;
    T.T2[A] += na * Faaa;
    T.T2[B] += nb * Fbbb;
    T.T2[C] += nc * Fccc;
    T.TP[A] += na * Faab;
    T.TP[B] += nb * Fbbc;
    T.TP[C] += nc * Fcca;
  }
  T.T1 /= 2;
  T.T2 /= 3;
  T.TP /= 2;
  return T;
}

}  // namespace

MassProperties mesh_mass_properties(const TriangleMesh& mesh, double density) {
  if (!(density >= 0) || !std::isfinite(density)) throw InputError("mass properties: density must be finite and non-negative");
  if (mesh.vertices.empty() || mesh.triangles.empty()) throw InputError("mass properties: the mesh has no triangles");
  // Integrate about the vertex centroid: the integrals of x² etc. then stay of the size of the
  // body, not of its distance from the frame origin, which keeps rounding small.
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  for (const auto& p : mesh.vertices) shift += p;
  shift /= static_cast<double>(mesh.vertices.size());
  const VolumeIntegrals T = volume_integrals(mesh, shift);
  // Relative threshold: a closed mesh whose signed volume is ≤ 0 (or rounding-level) is either
  // inside-out or not closed; both are bad input.
  double extent = 0;
  for (const auto& p : mesh.vertices) extent = std::max(extent, (p - shift).cwiseAbs().maxCoeff());
  if (!(T.T0 > 1e-12 * extent * extent * extent))
    throw InputError("mass properties: the mesh encloses no positive volume (is it closed and oriented outward?)");

  MassProperties mp;
  mp.mass = density * T.T0;
  const Eigen::Vector3d r = T.T1 / T.T0;  // centre of mass relative to the shift point
  mp.centre_of_mass = r + shift;
  // Inertia about the shift point, then moved to the centre of mass (parallel-axis theorem).
  Eigen::Matrix3d I;
  I(0, 0) = density * (T.T2[1] + T.T2[2]);
  I(1, 1) = density * (T.T2[2] + T.T2[0]);
  I(2, 2) = density * (T.T2[0] + T.T2[1]);
  I(0, 1) = I(1, 0) = -density * T.TP[0];
  I(1, 2) = I(2, 1) = -density * T.TP[1];
  I(2, 0) = I(0, 2) = -density * T.TP[2];
  mp.inertia = I - mp.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return mp;
}

MassProperties combine_mass_properties(const std::vector<MassProperties>& bodies, const std::vector<Pose>& X_FB) {
  if (bodies.size() != X_FB.size())
    throw InputError("combine_mass_properties: " + std::to_string(bodies.size()) + " bodies but " + std::to_string(X_FB.size()) + " poses");
  MassProperties total;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (!(bodies[i].mass >= 0)) throw InputError("combine_mass_properties: negative mass");
    total.mass += bodies[i].mass;
    weighted += bodies[i].mass * (X_FB[i] * bodies[i].centre_of_mass);
  }
  if (total.mass > 0) total.centre_of_mass = weighted / total.mass;
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Eigen::Matrix3d R = X_FB[i].linear();
    const Eigen::Vector3d d = X_FB[i] * bodies[i].centre_of_mass - total.centre_of_mass;
    total.inertia += R * bodies[i].inertia * R.transpose() +
                     bodies[i].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return total;
}

}  // namespace tvplan
