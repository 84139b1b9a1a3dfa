// tvplan — inverse dynamics of tree-shaped robots with dependent joints (section 6.2).
//
// pinocchio style: the immutable RobotModel apart from per-query scratch (DynamicsData, one per
// thread), and one free function whose result lands in data.tau.
#pragma once

#include <vector>

#include "model/model.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// Scratch for inverse_dynamics, sized for one robot by make_dynamics_data(). After a call it
/// also holds the intermediate quantities of eqs. 6.1–6.7, all expressed in the link's own frame
/// (the joint frame after the joint motion, section 4.1.1).
struct DynamicsData {
  Eigen::VectorXd theta;     ///< υ_j per joint [rad | m]
  Eigen::VectorXd theta_d;   ///< σ_j = a_j·q̇[d(j)] per joint [rad/s | m/s]
  Eigen::VectorXd theta_dd;  ///< α_j = a_j·q̈[d(j)] per joint [rad/s² | m/s²]
  std::vector<Pose> X_PL;                  ///< per link: pose in its parent link frame (link 0: X_WB)
  std::vector<Eigen::Vector3d> omega;      ///< per link: angular velocity σ̆ [rad/s]
  std::vector<Eigen::Vector3d> alpha;      ///< per link: angular acceleration ᾰ [rad/s²]
  std::vector<Eigen::Vector3d> accel;      ///< per link: linear acceleration α̂ of the frame origin, minus gravity [m/s²]
  std::vector<Eigen::Vector3d> force;      ///< per link: force f exerted on it through its parent joint [N]
  std::vector<Eigen::Vector3d> moment;     ///< per link: moment n about its frame origin through its parent joint [N·m]
  Eigen::VectorXd tau;                     ///< per joint: effort τ_j (eq. 6.8) [N·m | N]
};
DynamicsData make_dynamics_data(const RobotModel& robot);

/// Newton–Euler inverse dynamics (eqs. 6.1–6.8) for a tree robot fixed at X_WB, with
/// gravity_W [m/s²] given in the world frame. q, qd, qdd have one entry per configuration
/// dimension (size num_dofs); joint j moves by υ_j = a_j·q[d(j)] + b_j at rates a_j·qd[d(j)] and
/// a_j·qdd[d(j)] (Def. 4.6). Leaves in data.tau (size num_joints) the torque [N·m] or force [N]
/// each joint must exert about/along its z axis. Throws InputError on wrong sizes.
void inverse_dynamics(const RobotModel& robot, DynamicsData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_W);
/// The same, with sin υ_j and cos υ_j of every joint at this q given (KinematicsData::sin_theta,
/// cos_theta of forward_kinematics at the same q; entries of prismatic joints unused): taken
/// instead of computed again. The same result.
void inverse_dynamics(const RobotModel& robot, DynamicsData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_W, const Eigen::VectorXd& sin_theta,
                      const Eigen::VectorXd& cos_theta);

/// The effort of every joint at every sample (eq. 6.8 at each (q, q̇, q̈)): fills
/// samples.effort, one vector of num_joints() values [N·m | N] per sample.
void add_efforts(const RobotModel& robot, const Eigen::Vector3d& gravity_W, SampledTrajectory& samples);

}  // namespace tvplan
