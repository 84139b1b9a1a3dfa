#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <algorithm>
#include <random>

#include "kinematics/kinematics.h"
#include "sample_robots.h"

namespace tvplan {
namespace {

// Poses are compositions of a handful of exact rotations and sums of metre-sized numbers:
// 1e-12 m / rad is far above rounding (~1e-16 per operation) and far below any modelling error.
constexpr double kTol = 1e-12;

TEST(Kinematics, PlanarArmHandComputed) {
  sample::PlanarArmSpec spec;
  spec.length1 = 0.7;
  spec.length2 = 0.6;
  const RobotModel r = sample::planar_two_link_arm(spec);
  KinematicsData data = make_kinematics_data(r);
  Eigen::VectorXd q(2);

  q << 0, 0;
  forward_kinematics(r, q, data);
  EXPECT_NEAR((data.X_WL[2].translation() - Eigen::Vector3d(0.7, 0, 0)).norm(), 0, kTol);
  EXPECT_NEAR((data.X_WL[2] * Eigen::Vector3d(0.6, 0, 0) - Eigen::Vector3d(1.3, 0, 0)).norm(), 0, kTol);

  // q = (90°, −90°): arm 1 along world y, arm 2 back along world x.
  q << M_PI / 2, -M_PI / 2;
  forward_kinematics(r, q, data);
  EXPECT_NEAR((data.X_WL[1].translation()).norm(), 0, kTol);
  EXPECT_NEAR((data.X_WJ[1].translation() - Eigen::Vector3d(0, 0.7, 0)).norm(), 0, kTol);
  EXPECT_NEAR((data.X_WL[2] * Eigen::Vector3d(0.6, 0, 0) - Eigen::Vector3d(0.6, 0.7, 0)).norm(), 0, kTol);
  EXPECT_NEAR((data.X_WL[2].linear() - Eigen::Matrix3d::Identity()).norm(), 0, kTol);

  // q = (30°, 60°): tip at l1·(cos 30°, sin 30°) + l2·(cos 90°, sin 90°).
  q << M_PI / 6, M_PI / 3;
  forward_kinematics(r, q, data);
  const Eigen::Vector3d tip(0.7 * std::cos(M_PI / 6), 0.7 * std::sin(M_PI / 6) + 0.6, 0);
  EXPECT_NEAR((data.X_WL[2] * Eigen::Vector3d(0.6, 0, 0) - tip).norm(), 0, kTol);
  EXPECT_DOUBLE_EQ(data.joint_values[1], M_PI / 3);
}

TEST(Kinematics, BasePoseIsApplied) {
  sample::PlanarArmSpec spec;
  spec.X_WB = sample::translation(1, 2, 3) * sample::rot_x(M_PI / 2);
  const RobotModel r = sample::planar_two_link_arm(spec);
  KinematicsData data = make_kinematics_data(r);
  Eigen::VectorXd q(2);
  q << M_PI / 2, 0;
  forward_kinematics(r, q, data);
  // In the base frame the tip is at (0, 1.3, 0); Rot_x(90°) maps y to z.
  EXPECT_NEAR((data.X_WL[2] * Eigen::Vector3d(0.6, 0, 0) - Eigen::Vector3d(1, 2, 4.3)).norm(), 0, kTol);
}

TEST(Kinematics, PumaHandComputed) {
  const RobotModel r = sample::puma560();
  KinematicsData data = make_kinematics_data(r);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  // q = 0 (standard DH, a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318): the wrist centre
  // (frame of links 4–6) is at (a2 + a3, −d3, d4) with the world orientation.
  forward_kinematics(r, q, data);
  const Eigen::Vector3d wrist(0.4318 + 0.0203, -0.15005, 0.4318);
  EXPECT_NEAR((data.X_WL[6].translation() - wrist).norm(), 0, kTol);
  EXPECT_NEAR((data.X_WL[6].linear() - Eigen::Matrix3d::Identity()).norm(), 0, kTol);
  EXPECT_NEAR((data.X_WL[3].translation() - Eigen::Vector3d(0.4318, 0, 0)).norm(), 0, kTol);

  // q1 = 90°: everything turns about the world z axis: (x, y) → (−y, x).
  q << M_PI / 2, 0, 0, 0, 0, 0;
  forward_kinematics(r, q, data);
  EXPECT_NEAR((data.X_WL[6].translation() - Eigen::Vector3d(0.15005, 0.4521, 0.4318)).norm(), 0, kTol);

  // q2 = 90°: the upper arm points up (elbow at (0, 0, a2)); the forearm, still perpendicular to
  // it, points along −x: wrist at (−d4, −d3, a2 + a3).
  q << 0, M_PI / 2, 0, 0, 0, 0;
  forward_kinematics(r, q, data);
  EXPECT_NEAR((data.X_WL[3].translation() - Eigen::Vector3d(0, 0, 0.4318)).norm(), 0, kTol);
  EXPECT_NEAR((data.X_WL[6].translation() - Eigen::Vector3d(-0.4318, -0.15005, 0.4521)).norm(), 0, kTol);
}

TEST(Kinematics, PumaMatchesKdlForRandomConfigurations) {
  // The KDL chain of models/puma560.cpp (the oracle the sample robot is built to match).
  using KDL::Frame;
  using KDL::Joint;
  using KDL::Segment;
  KDL::Chain chain;
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0, M_PI / 2, 0.0, 0.0)));
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.4318, 0.0, 0.0, 0.0)));
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0203, -M_PI / 2, 0.15005, 0.0)));
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0, M_PI / 2, 0.4318, 0.0)));
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0, -M_PI / 2, 0.0, 0.0)));
  chain.addSegment(Segment(Joint(Joint::RotZ), Frame::DH(0.0, 0.0, 0.0, 0.0)));
  KDL::ChainFkSolverPos_recursive fk(chain);
  const RobotModel r = sample::puma560();
  KinematicsData data = make_kinematics_data(r);
  const unsigned seed = 20240611;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(6);
    KDL::JntArray jq(6);
    for (int i = 0; i < 6; ++i) jq(i) = q[i] = u(rng);
    forward_kinematics(r, q, data);
    // KDL's segment i tip = tvplan link i+1 frame · F_(i+1); compare the last tip (F_6 = I).
    Frame f;
    ASSERT_GE(fk.JntToCart(jq, f), 0);
    const Pose& X = data.X_WL[6];
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(X.translation()[a], f.p(a), kTol) << "seed " << seed << " trial " << trial;
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(X.linear()(a, b), f.M(a, b), kTol) << "seed " << seed << " trial " << trial;
    }
  }
}

TEST(Kinematics, JointMotionEqualsTheGeneralProduct) {
  // forward_kinematics multiplies by a joint's motion column by column; the values must be
  // those of Eigen's general product X_WJ · jE(υ) (a rotation built by AngleAxisd, a
  // translation along z), so that planning decides exactly as with the general product. Exact
  // zeros compare equal whatever their sign.
  const unsigned seed = 20261218;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  const double special[] = {0.0, -0.0, M_PI / 2, -M_PI / 2, M_PI, 1e-300};
  for (const RobotModel& r : {sample::puma560(), sample::branched_gripper_robot()}) {
    KinematicsData data = make_kinematics_data(r);
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::VectorXd q(r.num_dofs());
      for (int i = 0; i < q.size(); ++i) {
        const Dof& d = r.dofs[static_cast<size_t>(i)];
        const double x = trial % 4 == 0 ? special[static_cast<size_t>(trial / 4 + i) % 6] : u(rng);
        q[i] = std::clamp(x, d.lower, d.upper);
      }
      forward_kinematics(r, q, data);
      for (int j = 0; j < r.num_joints(); ++j) {
        const Joint& jt = r.joints[static_cast<size_t>(j)];
        const double v = data.joint_values[j];
        Pose X_JL = Pose::Identity();
        switch (jt.type) {
          case JointType::Revolute: X_JL = Pose(Eigen::AngleAxisd(v, Eigen::Vector3d::UnitZ())); break;
          case JointType::Prismatic: X_JL.translation().z() = v; break;
        }
        const Pose expected = data.X_WJ[static_cast<size_t>(j)] * X_JL;
        const Pose& X = data.X_WL[static_cast<size_t>(jt.child_link)];
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b)
            ASSERT_EQ(X.matrix()(a, b), expected.matrix()(a, b))
                << r.name << " joint " << jt.name << " entry (" << a << ", " << b << ") seed " << seed << " trial " << trial;
      }
    }
  }
}

TEST(Kinematics, DependentFingersMoveOppositely) {
  const RobotModel r = sample::branched_gripper_robot();
  KinematicsData data = make_kinematics_data(r);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  q[3] = 0.02;
  forward_kinematics(r, q, data);
  EXPECT_DOUBLE_EQ(data.joint_values[3], 0.03);
  EXPECT_DOUBLE_EQ(data.joint_values[4], -0.03);
  // Both fingers slide along the palm's y axis: separated by 0.06 m, symmetric about the palm.
  const Eigen::Vector3d left = data.X_WL[3].inverse() * data.X_WL[4].translation();
  const Eigen::Vector3d right = data.X_WL[3].inverse() * data.X_WL[5].translation();
  EXPECT_NEAR((left - Eigen::Vector3d(0.12, 0.03, 0)).norm(), 0, kTol);
  EXPECT_NEAR((right - Eigen::Vector3d(0.12, -0.03, 0)).norm(), 0, kTol);
  // Joint frames are the link frames before the motion.
  EXPECT_NEAR((data.X_WJ[3].translation() - data.X_WJ[4].translation()).norm(), 0, kTol);
}

TEST(Kinematics, WithinLimitsNamesTheJoint) {
  const RobotModel r = sample::branched_gripper_robot();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  std::string why;
  EXPECT_TRUE(within_limits(r, q, &why));
  q[3] = 0.03;  // the implied upper limit itself is valid
  EXPECT_TRUE(within_limits(r, q, &why)) << why;
  q[3] = 0.035;
  EXPECT_FALSE(within_limits(r, q, &why));
  EXPECT_NE(why.find("grip"), std::string::npos) << why;
  q[3] = 0;
  q[1] = sample::deg(130);
  EXPECT_FALSE(within_limits(r, q, &why));
  EXPECT_NE(why.find("shoulder"), std::string::npos) << why;
}

TEST(Kinematics, WrongSizeIsAnInputError) {
  const RobotModel r = sample::planar_two_link_arm();
  KinematicsData data = make_kinematics_data(r);
  EXPECT_THROW(forward_kinematics(r, Eigen::VectorXd::Zero(3), data), InputError);
  EXPECT_THROW(within_limits(r, Eigen::VectorXd::Zero(1)), InputError);
}

}  // namespace
}  // namespace tvplan
