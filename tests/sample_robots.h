// tvplan tests — sample robots built in code, finalized and ready to use (header-only).
//
//   planar_two_link_arm(spec)  two revolute joints about parallel z axes, box links along x
//                              (the dissertation's 2-dof example, section 9.2.1)
//   puma560()                  6-dof PUMA 560 equal to orocos KDL's models/puma560.cpp (same
//                              standard-DH frames and inertias), so KDL can serve as the oracle
//   branched_gripper_robot()   a 3-joint arm whose palm carries two prismatic fingers that share
//                              one configuration dimension with f(x) = x + b and f(x) = −x + b
//                              (Def. 4.6, the gripper of Figure 4.5)
//
// All builders return a RobotModel that has been through finalize_robot().
#pragma once

#include <cmath>
#include <string>
#include <utility>

#include "model/build.h"
#include "model/model.h"

namespace tvplan {
namespace sample {

constexpr double kPi = 3.14159265358979323846;
inline double deg(double d) { return d * kPi / 180; }

/// Mass properties of a solid uniform box of full edge lengths `size` centred at `centre`
/// (closed form: I_xx = m/12·(y² + z²) etc.).
inline MassProperties solid_box_mass(double mass, const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  MassProperties mp;
  mp.mass = mass;
  mp.centre_of_mass = centre;
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  mp.inertia = (mass / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal();
  return mp;
}

/// A box shape of full edge lengths `size` placed at X_FS in its link or obstacle frame.
inline Shape box_shape_at(const Eigen::Vector3d& size, const Pose& X_FS = Pose::Identity()) {
  Shape s;
  s.kind = Shape::Kind::Box;
  s.box_size = size;
  s.X_FS = X_FS;
  s.mesh = tessellate_box(size);
  return s;
}

/// A box shape of full edge lengths `size` whose centre sits at `centre` in its link frame.
inline Shape box_shape(const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  Pose X_FS = Pose::Identity();
  X_FS.translation() = centre;
  return box_shape_at(size, X_FS);
}

/// A cylinder shape (axis along the shape frame's z) placed at X_FS.
inline Shape cylinder_shape(double radius, double length, const Pose& X_FS, int segments = 16) {
  Shape s;
  s.kind = Shape::Kind::Cylinder;
  s.radius = radius;
  s.length = length;
  s.X_FS = X_FS;
  s.mesh = tessellate_cylinder(radius, length, segments);
  return s;
}

inline Pose translation(double x, double y, double z) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}
inline Pose rot_x(double a) { return Pose(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX())); }
inline Pose rot_z(double a) { return Pose(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())); }

/// Standard (distal) Denavit–Hartenberg frame Rot_z(θ)·Trans_z(d)·Trans_x(a)·Rot_x(α), as KDL's
/// Frame::DH(a, alpha, d, theta) builds it.
inline Pose standard_dh(double a, double alpha, double d, double theta) {
  return rot_z(theta) * translation(0, 0, d) * translation(a, 0, 0) * rot_x(alpha);
}

inline Joint make_joint(std::string name, JointType type, int parent, int child, const Pose& X_PJ, double lower, double upper,
                        double max_effort, int dof) {
  Joint j;
  j.name = std::move(name);
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.X_PJ = X_PJ;
  j.lower = lower;
  j.upper = upper;
  j.max_effort = max_effort;
  j.dof = dof;
  return j;
}

inline Link make_link(std::string name) {
  Link l;
  l.name = std::move(name);
  return l;
}

inline Dof make_dof(std::string name) {
  Dof d;
  d.name = std::move(name);
  return d;
}

// ---------------------------------------------------------------------------------------------

struct PlanarArmSpec {
  double length1 = 0.7;          ///< [m] first arm, from joint 1 to joint 2 (section 9.2.1: ≈ 0.7 m)
  double length2 = 0.6;          ///< [m] second arm (≈ 0.6 m)
  double width = 0.05;           ///< [m] edge of the square cross-section of both boxes
  double mass1 = 1;              ///< [kg] (section 9.2.1: 1 kg each)
  double mass2 = 1;              ///< [kg]
  double limit = deg(160);       ///< [rad] symmetric joint limits (section 9.2.1: ±160°)
  double max_effort = kInfinity; ///< [N·m] θ_max of both joints (the thesis used 0.1 N·m)
  Pose X_WB = Pose::Identity();  ///< base pose; tilt it (e.g. rot_x(π/2)) to let gravity act
};

/// Two revolute joints about parallel z axes. Link i is a box of length_i × width × width whose
/// near end face is centred on joint i; joint 2 sits at (length1, 0, 0) of link 1. At q = 0 the
/// arm lies along the base's x axis. Uniform box mass; base link without shapes.
inline RobotModel planar_two_link_arm(const PlanarArmSpec& spec = {}) {
  RobotModel r;
  r.name = "planar_arm";
  r.X_WB = spec.X_WB;
  r.links = {make_link("base"), make_link("arm1"), make_link("arm2")};
  const double w = spec.width;
  const double L[2] = {spec.length1, spec.length2};
  const double M[2] = {spec.mass1, spec.mass2};
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d size(L[i], w, w), centre(L[i] / 2, 0, 0);
    r.links[i + 1].shapes.push_back(box_shape(size, centre));
    r.links[i + 1].mass = solid_box_mass(M[i], size, centre);
  }
  r.joints = {make_joint("joint1", JointType::Revolute, 0, 1, Pose::Identity(), -spec.limit, spec.limit, spec.max_effort, 0),
              make_joint("joint2", JointType::Revolute, 1, 2, translation(spec.length1, 0, 0), -spec.limit, spec.limit,
                         spec.max_effort, 1)};
  r.dofs = {make_dof("joint1"), make_dof("joint2")};
  finalize_robot(r);
  return r;
}

// ---------------------------------------------------------------------------------------------

/// The PUMA 560 of orocos KDL's models/puma560.cpp. KDL moves each joint about the z axis at
/// the root of its segment and then applies the segment's tip frame F_i = Frame::DH(a, α, d, θ)
/// (standard DH); the segment's inertia is given in that tip frame. tvplan's link frame i is the
/// KDL segment root after the joint motion, so joint i+1's fixed origin is F_i, and the inertia
/// is carried from the tip frame into the link frame (com' = F_i·com, I' = R·I·Rᵀ).
/// Joint limits and effort limits are not in the KDL model; the values here are the commonly
/// quoted PUMA 560 ranges and peak torques (approximate — for tests, not for a real arm).
inline RobotModel puma560() {
  struct Seg {
    const char* name;
    double a, alpha, d;                     // KDL Frame::DH(a, alpha, d, 0) of the segment's tip
    double m;                               // [kg]
    double cx, cy, cz;                      // [m] centre of mass in the tip frame
    double ixx, iyy, izz;                   // [kg·m²] about the centre of mass, tip axes (KDL products are 0)
    double lower_deg, upper_deg, effort;    // limits [deg], [N·m]
  };
  const Seg segs[6] = {
      {"j1", 0.0, kPi / 2, 0.0, 0.0, 0, 0, 0, 0, 0.35, 0, -160, 160, 97.6},
      {"j2", 0.4318, 0.0, 0.0, 17.4, -.3638, .006, .2275, 0.13, 0.524, 0.539, -225, 45, 186.4},
      {"j3", 0.0203, -kPi / 2, 0.15005, 4.8, -.0203, -.0141, .070, 0.066, 0.086, 0.0125, -45, 225, 89.4},
      {"j4", 0.0, kPi / 2, 0.4318, 0.82, 0, .019, 0, 1.8e-3, 1.3e-3, 1.8e-3, -266, 266, 24.2},
      {"j5", 0.0, -kPi / 2, 0.0, 0.34, 0, 0, 0, .3e-3, .4e-3, .3e-3, -100, 100, 20.1},
      {"j6", 0.0, 0.0, 0.0, 0.09, 0, 0, .032, .15e-3, .15e-3, .04e-3, -266, 266, 21.3},
  };
  RobotModel r;
  r.name = "puma560";
  r.links.push_back(make_link("base"));
  for (int i = 0; i < 6; ++i) {
    const Seg& s = segs[i];
    Link l = make_link(std::string("link") + std::to_string(i + 1));
    const Pose F = standard_dh(s.a, s.alpha, s.d, 0);
    l.mass.mass = s.m;
    l.mass.centre_of_mass = F * Eigen::Vector3d(s.cx, s.cy, s.cz);
    l.mass.inertia = F.linear() * Eigen::Vector3d(s.ixx, s.iyy, s.izz).asDiagonal() * F.linear().transpose();
    r.links.push_back(l);
    const Pose X_PJ = i == 0 ? Pose::Identity() : standard_dh(segs[i - 1].a, segs[i - 1].alpha, segs[i - 1].d, 0);
    r.joints.push_back(make_joint(s.name, JointType::Revolute, i, i + 1, X_PJ, deg(s.lower_deg), deg(s.upper_deg), s.effort, i));
    r.dofs.push_back(make_dof(s.name));
  }
  // Rough collision geometry (not used for the mass properties, which are KDL's):
  // a column under the shoulder, the upper arm along link 2's x, the forearm along link 4's z,
  // a flange on link 6.
  r.links[0].shapes.push_back(cylinder_shape(0.1, 0.6, translation(0, 0, -0.35)));
  r.links[2].shapes.push_back(box_shape(Eigen::Vector3d(0.5318, 0.1, 0.1), Eigen::Vector3d(0.2159, 0, 0)));
  r.links[4].shapes.push_back(box_shape(Eigen::Vector3d(0.08, 0.08, 0.38), Eigen::Vector3d(0, 0, 0.22)));
  r.links[6].shapes.push_back(cylinder_shape(0.03, 0.03, translation(0, 0, 0.015)));
  finalize_robot(r);
  return r;
}

// ---------------------------------------------------------------------------------------------

/// A branched robot: base → "turn" (revolute about the base z) → column → "shoulder" (revolute
/// about a horizontal axis, 0.3 m up) → upper arm (0.5 m along its x) → "wrist" (revolute) →
/// palm → two prismatic fingers. Both fingers slide along the palm's y axis and follow one
/// configuration dimension "grip": left θ = x + 0.01, right θ = −x − 0.01, so x opens the jaws
/// symmetrically. Finger limits: left θ ∈ [0, 0.05] (x ∈ [−0.01, 0.04]), right θ ∈ [−0.04, 0]
/// (x ∈ [−0.01, 0.03]); the implied grip limits are x ∈ [−0.01, 0.03].
/// Dimensions: 0 turn, 1 shoulder, 2 wrist, 3 grip. Joints: 0 turn, 1 shoulder, 2 wrist,
/// 3 finger_left, 4 finger_right. Links: 0 base, 1 column, 2 upper_arm, 3 palm, 4 finger_left,
/// 5 finger_right.
inline RobotModel branched_gripper_robot() {
  RobotModel r;
  r.name = "branched_gripper";
  r.links = {make_link("base"), make_link("column"), make_link("upper_arm"), make_link("palm"), make_link("finger_left"),
             make_link("finger_right")};
  auto body = [&r](int link, double mass, const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
    r.links[link].shapes.push_back(box_shape(size, centre));
    r.links[link].mass = solid_box_mass(mass, size, centre);
  };
  body(0, 5.0, Eigen::Vector3d(0.2, 0.2, 0.1), Eigen::Vector3d(0, 0, -0.05));
  body(1, 2.0, Eigen::Vector3d(0.08, 0.08, 0.3), Eigen::Vector3d(0.01, 0.005, 0.15));  // off-axis com on purpose
  body(2, 1.5, Eigen::Vector3d(0.5, 0.06, 0.06), Eigen::Vector3d(0.25, 0.0, 0.01));
  body(3, 0.5, Eigen::Vector3d(0.12, 0.1, 0.04), Eigen::Vector3d(0.06, 0.0, 0.0));
  // Finger frames: z along the palm's y (joint axis); the finger body extends along the palm's x.
  body(4, 0.1, Eigen::Vector3d(0.06, 0.02, 0.01), Eigen::Vector3d(0.03, 0.0, 0.005));
  body(5, 0.12, Eigen::Vector3d(0.06, 0.02, 0.01), Eigen::Vector3d(0.03, 0.0, -0.005));
  const Pose shoulder = translation(0, 0, 0.3) * rot_x(kPi / 2);
  const Pose finger = translation(0.12, 0, 0) * rot_x(-kPi / 2);  // joint z → palm +y
  r.joints = {make_joint("turn", JointType::Revolute, 0, 1, Pose::Identity(), deg(-170), deg(170), 50, 0),
              make_joint("shoulder", JointType::Revolute, 1, 2, shoulder, deg(-120), deg(120), 40, 1),
              make_joint("wrist", JointType::Revolute, 2, 3, translation(0.5, 0, 0), deg(-150), deg(150), 10, 2),
              make_joint("finger_left", JointType::Prismatic, 3, 4, finger, 0.0, 0.05, 20, 3),
              make_joint("finger_right", JointType::Prismatic, 3, 5, finger, -0.04, 0.0, 20, 3)};
  r.joints[3].dep_a = 1;
  r.joints[3].dep_b = 0.01;
  r.joints[4].dep_a = -1;
  r.joints[4].dep_b = -0.01;
  r.dofs = {make_dof("turn"), make_dof("shoulder"), make_dof("wrist"), make_dof("grip")};
  finalize_robot(r);
  return r;
}

}  // namespace sample
}  // namespace tvplan
