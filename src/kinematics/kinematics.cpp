// tvplan — configurations, joint values and forward kinematics (section 4.1.1).
//
// 0D_j = 0D_p(j) · p(j)D_j · jE(υ_j): the world pose of joint/link j is that of its parent
// link, times the fixed origin X_PJ (the Denavit–Hartenberg matrix in zero position), times the
// joint motion jE(υ) — a rotation about z (revolute) or a translation along z (prismatic).
// The joint frame and the frame of the link it moves coincide after the motion.
#include "kinematics/kinematics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tvplan {
namespace {

void check_size(const RobotModel& robot, const Eigen::VectorXd& q) {
  if (q.size() != robot.num_dofs())
    throw InputError("robot '" + robot.name + "': configuration has " + std::to_string(q.size()) + " values, expected " +
                     std::to_string(robot.num_dofs()));
}

}  // namespace

KinematicsData make_kinematics_data(const RobotModel& robot) {
  KinematicsData d;
  d.joint_values = Eigen::VectorXd::Zero(robot.num_joints());
  d.X_WL.assign(robot.num_links(), robot.X_WB);
  d.X_WJ.assign(robot.num_joints(), Pose::Identity());
  return d;
}

void joint_values(const RobotModel& robot, const Eigen::VectorXd& q, Eigen::VectorXd& theta) {
  check_size(robot, q);
  theta.resize(robot.num_joints());
  for (int j = 0; j < robot.num_joints(); ++j) {
    const Joint& jt = robot.joints[j];
    theta[j] = jt.dep_a * q[jt.dof] + jt.dep_b;  // f_j(ω_d(j)) of Def. 4.6
  }
}

void forward_kinematics(const RobotModel& robot, const Eigen::VectorXd& q, KinematicsData& data) {
  joint_values(robot, q, data.joint_values);
  if (static_cast<int>(data.X_WL.size()) != robot.num_links()) data.X_WL.resize(robot.num_links());
  if (static_cast<int>(data.X_WJ.size()) != robot.num_joints()) data.X_WJ.resize(robot.num_joints());
  data.sin_theta.resize(robot.num_joints());
  data.cos_theta.resize(robot.num_joints());
  data.X_WL[0] = robot.X_WB;
  for (int j : robot.topology.joint_order) {
    const Joint& jt = robot.joints[j];
    const Pose X_WJ = data.X_WL[jt.parent_link] * jt.X_PJ;
    data.X_WJ[j] = X_WJ;
    Pose& X_WL = data.X_WL[jt.child_link];
    switch (jt.type) {
      case JointType::Prismatic:
        data.sin_theta[j] = 0, data.cos_theta[j] = 1;
        apply_joint_motion(jt.type, X_WJ, data.joint_values[j], X_WL);
        break;
      case JointType::Revolute: {
        const double v = data.joint_values[j], s = std::sin(v), c = std::cos(v);  // one sincos
        data.sin_theta[j] = s, data.cos_theta[j] = c;
        apply_revolute_motion(X_WJ, s, c, X_WL);
        break;
      }
    }
  }
}

bool within_limits(const RobotModel& robot, const Eigen::VectorXd& q, std::string* why) {
  check_size(robot, q);
  auto fail = [why](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  // Definition 4.7: valid iff every joint value lies within its limits. Dof limits are implied by
  // the joints' (finalize_robot), but may be narrower if declared; both are checked.
  for (int i = 0; i < robot.num_dofs(); ++i) {
    const Dof& d = robot.dofs[i];
    if (!(q[i] >= d.lower && q[i] <= d.upper)) {
      std::ostringstream s;
      s << "dimension '" << d.name << "' = " << q[i] << " is outside [" << d.lower << ", " << d.upper << "]";
      return fail(s.str());
    }
  }
  for (int j = 0; j < robot.num_joints(); ++j) {
    const Joint& jt = robot.joints[j];
    const double v = jt.dep_a * q[jt.dof] + jt.dep_b;
    // A dimension at its implied limit maps back onto the joint limit only up to rounding of
    // (υ − b)/a, so the joint test allows a few ulps of the limit's magnitude.
    const double tol_lo = 1e-12 * std::max(1.0, std::fabs(jt.lower));
    const double tol_hi = 1e-12 * std::max(1.0, std::fabs(jt.upper));
    if (!(v >= jt.lower - tol_lo && v <= jt.upper + tol_hi)) {
      std::ostringstream s;
      s << "joint '" << jt.name << "' = " << v << (v < jt.lower ? " is below its lower limit " : " is above its upper limit ")
        << (v < jt.lower ? jt.lower : jt.upper);
      return fail(s.str());
    }
  }
  return true;
}

}  // namespace tvplan
