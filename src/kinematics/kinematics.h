// tvplan — configurations, joint values and forward kinematics (section 4.1).
#pragma once

#include <string>
#include <vector>

#include "model/model.h"

namespace tvplan {

/// Per-query scratch for kinematics: sized for one robot by make_kinematics_data().
struct KinematicsData {
  Eigen::VectorXd joint_values; ///< θ_j per joint [rad | m]
  std::vector<Pose> X_WL;       ///< pose of every link frame in the world
  std::vector<Pose> X_WJ;       ///< pose of every joint frame in the world (after the fixed origin, before the motion)
};
KinematicsData make_kinematics_data(const RobotModel& robot);

/// θ_j = f_j(q[d(j)]) = a_j·q[d(j)] + b_j for every joint (Def. 4.6). Sizes: q num_dofs, out num_joints.
void joint_values(const RobotModel& robot, const Eigen::VectorXd& q, Eigen::VectorXd& theta);

/// Fills data.joint_values, data.X_WJ and data.X_WL for configuration q (size num_dofs).
/// X_WL(child) = X_WL(parent) · X_PJ · Motion(θ), Motion a rotation about / translation along z.
void forward_kinematics(const RobotModel& robot, const Eigen::VectorXd& q, KinematicsData& data);

/// True if q respects every dimension's and every joint's limits; otherwise false and, if
/// `why` is given, a sentence naming the joint, its value and the violated limit.
bool within_limits(const RobotModel& robot, const Eigen::VectorXd& q, std::string* why = nullptr);

}  // namespace tvplan
