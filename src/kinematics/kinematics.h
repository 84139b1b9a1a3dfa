// tvplan — configurations, joint values and forward kinematics (section 4.1).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "model/model.h"

namespace tvplan {

/// Per-query scratch for kinematics: sized for one robot by make_kinematics_data().
struct KinematicsData {
  Eigen::VectorXd joint_values; ///< θ_j per joint [rad | m]
  std::vector<Pose> X_WL;       ///< pose of every link frame in the world
  std::vector<Pose> X_WJ;       ///< pose of every joint frame in the world (after the fixed origin, before the motion)
  /// sin θ_j, cos θ_j per joint (revolute; 0 and 1 for prismatic): inverse_dynamics at the same
  /// q takes them instead of computing them again (the torque rating does both per sample).
  Eigen::VectorXd sin_theta, cos_theta;
};
KinematicsData make_kinematics_data(const RobotModel& robot);

/// θ_j = f_j(q[d(j)]) = a_j·q[d(j)] + b_j for every joint (Def. 4.6). Sizes: q num_dofs, out num_joints.
void joint_values(const RobotModel& robot, const Eigen::VectorXd& q, Eigen::VectorXd& theta);

/// Fills data.joint_values, data.X_WJ and data.X_WL for configuration q (size num_dofs).
/// X_WL(child) = X_WL(parent) · X_PJ · Motion(θ), Motion a rotation about / translation along z.
void forward_kinematics(const RobotModel& robot, const Eigen::VectorXd& q, KinematicsData& data);

/// X_L = X_J · jE(υ) (section 4.1.1): the frame X_J moved by a joint's motion, a rotation about
/// its z axis by υ (revolute) or a translation along it by υ (prismatic); forward kinematics and
/// inverse dynamics both place their frames with it. X_L must be a valid isometry already (its
/// last row is kept); X_L and X_J must not alias. Inline: it runs once per joint and sample.
///
/// Revolute: by columns. Eigen's general product with Rot_z (as AngleAxisd(υ, UnitZ()) builds
/// it: c, 0 − s, 0; 0 + s, c, 0; 0, 0, (1 − c) + c) forms each entry as the same two or one
/// rounded products summed, plus products with exact zeros, and the translation plus R·0: so the
/// same values, only the sign of an exact zero may differ (test
/// `Kinematics.JointMotionEqualsTheGeneralProduct`). apply_revolute_motion takes sin υ and cos υ.
inline void apply_revolute_motion(const Pose& X_J, double s, double c, Pose& X_L) {
  const auto R = X_J.linear();
  auto L = X_L.linear();
  for (int i = 0; i < 3; ++i) {
    const double x = R(i, 0), y = R(i, 1);
    L(i, 0) = c * x + s * y;
    L(i, 1) = c * y - s * x;
    L(i, 2) = R(i, 2) * ((1 - c) + c);
  }
  X_L.translation() = X_J.translation();
}

inline void apply_joint_motion(JointType type, const Pose& X_J, double value, Pose& X_L) {
  switch (type) {
    case JointType::Prismatic:
      X_L.linear() = X_J.linear();
      X_L.translation() = X_J.linear().col(2) * value + X_J.translation();
      return;
    case JointType::Revolute: apply_revolute_motion(X_J, std::sin(value), std::cos(value), X_L); return;
  }
}

/// True if q respects every dimension's and every joint's limits; otherwise false and, if
/// `why` is given, a sentence naming the joint, its value and the violated limit.
bool within_limits(const RobotModel& robot, const Eigen::VectorXd& q, std::string* why = nullptr);

}  // namespace tvplan
