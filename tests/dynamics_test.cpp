#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <random>

#include "dynamics/dynamics.h"
#include "kinematics/kinematics.h"
#include "sample_robots.h"

namespace {
// Outside namespace tvplan so that KDL's Joint and Segment are not hidden by tvplan::Joint.
using namespace KDL;
/// KDL's models/puma560.cpp, the independent oracle (its fixed segments included).
KDL::Chain kdl_puma560() {
    Chain c;
  c.addSegment(Segment());
  c.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0, M_PI / 2, 0.0, 0.0), RigidBodyInertia(0, Vector::Zero(), RotationalInertia(0, 0.35, 0, 0, 0, 0))));
  c.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.4318, 0.0, 0.0, 0.0),
                       RigidBodyInertia(17.4, Vector(-.3638, .006, .2275), RotationalInertia(0.13, 0.524, 0.539, 0, 0, 0))));
  c.addSegment(Segment());
  c.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0203, -M_PI / 2, 0.15005, 0.0),
                       RigidBodyInertia(4.8, Vector(-.0203, -.0141, .070), RotationalInertia(0.066, 0.086, 0.0125, 0, 0, 0))));
  c.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0, M_PI / 2, 0.4318, 0.0),
                       RigidBodyInertia(0.82, Vector(0, .019, 0), RotationalInertia(1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0))));
  c.addSegment(Segment());
  c.addSegment(Segment());
  c.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0, -M_PI / 2, 0.0, 0.0),
                       RigidBodyInertia(0.34, Vector::Zero(), RotationalInertia(.3e-3, .4e-3, .3e-3, 0, 0, 0))));
  c.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0, 0.0, 0.0, 0.0),
                       RigidBodyInertia(0.09, Vector(0, 0, .032), RotationalInertia(.15e-3, 0.15e-3, .04e-3, 0, 0, 0))));
  c.addSegment(Segment());
  return c;
}

}  // namespace

namespace tvplan {
namespace {

// Agreement with KDL: both are exact recursive Newton–Euler in double precision, differing only
// in the order of operations (KDL works with spatial twists and wrenches). Rounding on efforts
// of O(100 N·m) built from O(10) terms stays around 1e-13 relative; 1e-9 of the largest effort
// leaves room for that and still catches any wrong term (the smallest physical terms here are
// ~1e-4 of the largest).
constexpr double kRelTol = 1e-9;

void expect_close(const Eigen::VectorXd& ours, const KDL::JntArray& kdl, const std::vector<int>& kdl_index, const std::string& what) {
  double scale = 0;
  for (unsigned i = 0; i < kdl.rows(); ++i) scale = std::max(scale, std::fabs(kdl(i)));
  for (int j = 0; j < ours.size(); ++j)
    EXPECT_NEAR(ours[j], kdl(kdl_index[j]), kRelTol * std::max(scale, 1.0)) << what << " joint " << j;
}

TEST(Dynamics, PumaGravityTorqueAtZeroMatchesKdlFigure) {
  // API-NOTES: KDL's PUMA 560 at q = 0 under g = (0, 0, −9.81) needs
  // τ = [0, 37.4837, 0.2489, 0, 0, 0] N·m. The figure is given to 4 decimals: ±5e-5.
  const RobotModel r = sample::puma560();
  DynamicsData d = make_dynamics_data(r);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  inverse_dynamics(r, d, zero, zero, zero, Eigen::Vector3d(0, 0, -9.81));
  const double expected[6] = {0, 37.4837, 0.2489, 0, 0, 0};
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(d.tau[j], expected[j], 5e-5) << "joint " << j;
}

TEST(Dynamics, PumaMatchesKdlChainRneForRandomStates) {
  const RobotModel r = sample::puma560();
  DynamicsData d = make_dynamics_data(r);
  const KDL::Chain chain = kdl_puma560();
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0, 0, -9.81));
  const unsigned seed = 6021;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uq(-M_PI, M_PI), uv(-2, 2), ua(-5, 5);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q(6), qd(6), qdd(6);
    KDL::JntArray kq(6), kqd(6), kqdd(6), ktau(6);
    for (int i = 0; i < 6; ++i) {
      kq(i) = q[i] = uq(rng);
      kqd(i) = qd[i] = uv(rng);
      kqdd(i) = qdd[i] = ua(rng);
    }
    KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(solver.CartToJnt(kq, kqd, kqdd, f_ext, ktau), 0);
    inverse_dynamics(r, d, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81));
    expect_close(d.tau, ktau, {0, 1, 2, 3, 4, 5}, "PUMA seed " + std::to_string(seed) + " trial " + std::to_string(trial));
  }
}

KDL::Frame to_kdl(const Pose& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

/// A KDL tree equal to a tvplan robot: per joint a fixed segment carrying the origin X_PJ, then
/// a segment whose joint moves about/along its z axis and whose inertia is given in the link
/// frame (the segment tip, with an identity tip frame). Returns, per tvplan joint, KDL's joint
/// index (KDL numbers movable joints in the order segments are added: joint_order).
KDL::Tree kdl_tree(const RobotModel& r, std::vector<int>& kdl_index) {
  KDL::Tree tree(r.links[0].name);
  kdl_index.assign(r.num_joints(), -1);
  int next = 0;
  for (int j : r.topology.joint_order) {
    const Joint& jt = r.joints[j];
    const Link& child = r.links[jt.child_link];
    const std::string parent_name = r.links[jt.parent_link].name;
    const std::string origin = jt.name + "_origin";
    EXPECT_TRUE(tree.addSegment(KDL::Segment(origin, KDL::Joint(KDL::Joint::None), to_kdl(jt.X_PJ)), parent_name));
    const Eigen::Matrix3d& I = child.mass.inertia;
    const Eigen::Vector3d& g = child.mass.centre_of_mass;
    const KDL::RigidBodyInertia inertia(child.mass.mass, KDL::Vector(g.x(), g.y(), g.z()),
                                        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    KDL::Joint::JointType kdl_type = KDL::Joint::None;
    switch (jt.type) {
      case JointType::Revolute: kdl_type = KDL::Joint::RotZ; break;
      case JointType::Prismatic: kdl_type = KDL::Joint::TransZ; break;
    }
    const KDL::Joint joint(jt.name, kdl_type);
    EXPECT_TRUE(tree.addSegment(KDL::Segment(child.name, joint, KDL::Frame::Identity(), inertia), origin));
    kdl_index[j] = next++;
  }
  return tree;
}

/// Compares with KDL's TreeIdSolver_RNE. KDL has no dependent joints: every joint gets its own
/// value υ_j = a_j·q + b_j and rates a_j·q̇, a_j·q̈, and the efforts are compared joint by joint.
/// KDL's joint positions, velocities and accelerations (in KDL's order `index`) for the
/// configuration q, q̇, q̈, through each joint's dependency θ = a·q + b.
void to_kdl_joints(const RobotModel& r, const std::vector<int>& index, const Eigen::VectorXd& q,
                   const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, KDL::JntArray& kq, KDL::JntArray& kqd,
                   KDL::JntArray& kqdd) {
  for (int j = 0; j < r.num_joints(); ++j) {
    const Joint& jt = r.joints[j];
    kq(index[j]) = jt.dep_a * q[jt.dof] + jt.dep_b;
    kqd(index[j]) = jt.dep_a * qd[jt.dof];
    kqdd(index[j]) = jt.dep_a * qdd[jt.dof];
  }
}

void compare_with_kdl_tree(const RobotModel& r, unsigned seed, int trials) {
  std::vector<int> index;
  const KDL::Tree tree = kdl_tree(r, index);
  ASSERT_EQ(tree.getNrOfJoints(), static_cast<unsigned>(r.num_joints()));
  KDL::TreeIdSolver_RNE solver(tree, KDL::Vector(0, 0, -9.81));
  DynamicsData d = make_dynamics_data(r);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const int nj = r.num_joints(), nd = r.num_dofs();
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::VectorXd q(nd), qd(nd), qdd(nd);
    for (int i = 0; i < nd; ++i) {
      const Dof& dof = r.dofs[i];
      const double lo = std::isfinite(dof.lower) ? dof.lower : -M_PI, hi = std::isfinite(dof.upper) ? dof.upper : M_PI;
      q[i] = lo + (hi - lo) * (u(rng) + 1) / 2;
      qd[i] = 2 * u(rng);
      qdd[i] = 5 * u(rng);
    }
    KDL::JntArray kq(nj), kqd(nj), kqdd(nj), ktau(nj);
    to_kdl_joints(r, index, q, qd, qdd, kq, kqd, kqdd);
    ASSERT_GE(solver.CartToJnt(kq, kqd, kqdd, KDL::WrenchMap(), ktau), 0);
    inverse_dynamics(r, d, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81));
    expect_close(d.tau, ktau, index, r.name + " seed " + std::to_string(seed) + " trial " + std::to_string(trial));
  }
}

TEST(Dynamics, BranchedRobotMatchesKdlTreeRne) { compare_with_kdl_tree(sample::branched_gripper_robot(), 7411, 100); }

TEST(Dynamics, BranchedRobotWithTiltedBaseAndProductsOfInertia) {
  // The same robot with every inertia turned (non-zero products of inertia) and the base
  // tilted, so that gravity has components along every axis. KDL's tree has no base pose:
  // the tilt is folded into the first joint's origin, which is equivalent.
  RobotModel r = sample::branched_gripper_robot();
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Link& l : r.links) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(2 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    l.mass.inertia = R * l.mass.inertia * R.transpose();
  }
  const Pose tilt = sample::rot_x(0.4) * Pose(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  RobotModel folded = r;
  r.X_WB = tilt;
  folded.joints[0].X_PJ = tilt * folded.joints[0].X_PJ;
  // Ours with the base pose against KDL with the folded origin: build the oracle from `folded`.
  std::vector<int> index;
  const KDL::Tree tree = kdl_tree(folded, index);
  KDL::TreeIdSolver_RNE solver(tree, KDL::Vector(0, 0, -9.81));
  DynamicsData d = make_dynamics_data(r);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(4), qd(4), qdd(4);
    for (int i = 0; i < 4; ++i) {
      q[i] = i == 3 ? 0.01 + 0.02 * u(rng) : u(rng);
      qd[i] = 2 * u(rng);
      qdd[i] = 5 * u(rng);
    }
    KDL::JntArray kq(5), kqd(5), kqdd(5), ktau(5);
    to_kdl_joints(r, index, q, qd, qdd, kq, kqd, kqdd);
    ASSERT_GE(solver.CartToJnt(kq, kqd, kqdd, KDL::WrenchMap(), ktau), 0);
    inverse_dynamics(r, d, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81));
    expect_close(d.tau, ktau, index, "tilted seed 99 trial " + std::to_string(trial));
  }
}

// Newton–Euler with the sines and cosines of forward_kinematics at the same q (what the torque
// rating passes) gives bit for bit the torques it computes alone, on a branched robot with a
// prismatic joint; sines and cosines of another robot are refused. Fails if the given values are
// applied to the wrong joints or the prismatic joint takes them.
TEST(Dynamics, SinesAndCosinesOfTheKinematicsGiveTheSameTorques) {
  const RobotModel r = sample::branched_gripper_robot();
  DynamicsData alone = make_dynamics_data(r), given = make_dynamics_data(r);
  KinematicsData k = make_kinematics_data(r);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const int nd = r.num_dofs();
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(nd), qd(nd), qdd(nd);
    for (int i = 0; i < nd; ++i) {
      const Dof& dof = r.dofs[i];
      const double lo = std::isfinite(dof.lower) ? dof.lower : -M_PI, hi = std::isfinite(dof.upper) ? dof.upper : M_PI;
      q[i] = lo + (hi - lo) * (u(rng) + 1) / 2, qd[i] = 2 * u(rng), qdd[i] = 5 * u(rng);
    }
    forward_kinematics(r, q, k);
    inverse_dynamics(r, alone, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81));
    inverse_dynamics(r, given, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81), k.sin_theta, k.cos_theta);
    for (int j = 0; j < r.num_joints(); ++j) EXPECT_EQ(alone.tau[j], given.tau[j]) << "joint " << j << " trial " << trial;
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nd), short_trig = Eigen::VectorXd::Zero(r.num_joints() - 1);
  EXPECT_THROW(inverse_dynamics(r, given, zero, zero, zero, Eigen::Vector3d::Zero(), short_trig, short_trig), InputError);
}

TEST(Dynamics, PlanarArmHandComputedGravityTorque) {
  // The arm in a vertical plane (base turned so the joint axes are horizontal): held out
  // straight, joint 1 carries m1·g·l1/2 + m2·g·(l1 + l2/2) and joint 2 m2·g·l2/2.
  sample::PlanarArmSpec spec;
  spec.X_WB = sample::rot_x(M_PI / 2);  // base z → world −y; the arm's x stays horizontal
  const RobotModel r = sample::planar_two_link_arm(spec);
  DynamicsData d = make_dynamics_data(r);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  inverse_dynamics(r, d, zero, zero, zero, Eigen::Vector3d(0, 0, -9.81));
  const double g = 9.81, l1 = spec.length1, l2 = spec.length2;
  // Rounding only: 1e-12 N·m.
  EXPECT_NEAR(std::fabs(d.tau[0]), g * (spec.mass1 * l1 / 2 + spec.mass2 * (l1 + l2 / 2)), 1e-12);
  EXPECT_NEAR(std::fabs(d.tau[1]), g * spec.mass2 * l2 / 2, 1e-12);
  // Holding the arm against gravity: the sign turns with the arm (q1 = 180° mirrors it).
  Eigen::VectorXd q(2);
  q << M_PI, 0;
  const double tau0 = d.tau[0];
  inverse_dynamics(r, d, q, zero, zero, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_NEAR(d.tau[0], -tau0, 1e-12);
}

TEST(Dynamics, WrongSizesAreAnInputError) {
  const RobotModel r = sample::planar_two_link_arm();
  DynamicsData d = make_dynamics_data(r);
  EXPECT_THROW(inverse_dynamics(r, d, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(2), Eigen::Vector3d::Zero()),
               InputError);
}

}  // namespace
}  // namespace tvplan
