// tvplan — Newton–Euler inverse dynamics for forked (tree) robots (section 6.2, eqs. 6.1–6.8).
//
// Forward recursion from the base to the tips: angular velocity, angular acceleration and the
// linear acceleration of every link frame, each in the link's own frame. Gravity enters as an
// upward acceleration of the base (α̂_0 = −g, as the dissertation's initial values do), so no
// link needs a separate weight term. Local equations give each link's inertial force F and
// moment N about its centre of gravity (6.4, 6.5); the backward recursion from the tips sums
// the children's joint forces and moments into each parent (6.6, 6.7) — for a tree, over all
// children i with p(i) = j — and projects them onto the joint axis (6.8).
//
// Reading of the OCR'd equations (the garbled text is reconstructed here): with R the rotation
// of the child frame in the parent frame, p the child origin in the parent frame, z = (0,0,1)
// and λ = 1 for revolute, 0 for prismatic joints,
//   ω_c = Rᵀω_p + λ z θ̇                                                   (6.1)
//   ω̇_c = Rᵀω̇_p + λ ((Rᵀω_p) × z θ̇ + z θ̈)                                (6.2)
//   a_c = Rᵀ(a_p + ω̇_p × p + ω_p × (ω_p × p)) + (1−λ)(z θ̈ + 2 (Rᵀω_p) × z θ̇)   (6.3)
//   F = m (a_c + ω̇_c × g + ω_c × (ω_c × g)),   N = I ω̇_c + ω_c × (I ω_c)   (6.4, 6.5)
//   f_j = F + Σ R_i f_i,   n_j = N + g × F + Σ (R_i n_i + p_i × R_i f_i)   (6.6, 6.7)
//   τ_j = λ n_jᵀz + (1−λ) f_jᵀz                                          (6.8)
// where g is the link's centre of gravity and I its inertia about g, both in the link frame.
// The dependent-joint extension (Def. 4.6) only changes the joint rates fed in.
#include "dynamics/dynamics.h"

#include <cmath>

#include "kinematics/kinematics.h"

namespace tvplan {

DynamicsData make_dynamics_data(const RobotModel& robot) {
  DynamicsData d;
  const int nl = robot.num_links(), nj = robot.num_joints();
  d.theta = Eigen::VectorXd::Zero(nj);
  d.theta_d = Eigen::VectorXd::Zero(nj);
  d.theta_dd = Eigen::VectorXd::Zero(nj);
  d.tau = Eigen::VectorXd::Zero(nj);
  d.X_PL.assign(nl, Pose::Identity());
  d.omega.assign(nl, Eigen::Vector3d::Zero());
  d.alpha.assign(nl, Eigen::Vector3d::Zero());
  d.accel.assign(nl, Eigen::Vector3d::Zero());
  d.force.assign(nl, Eigen::Vector3d::Zero());
  d.moment.assign(nl, Eigen::Vector3d::Zero());
  return d;
}

namespace {

/// Newton–Euler; `sin_theta` and `cos_theta`, if given, are the joints' sines and cosines at q.
void newton_euler(const RobotModel& robot, DynamicsData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                  const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_W, const Eigen::VectorXd* sin_theta,
                  const Eigen::VectorXd* cos_theta) {
  const int nd = robot.num_dofs(), nj = robot.num_joints(), nl = robot.num_links();
  if (q.size() != nd || qd.size() != nd || qdd.size() != nd)
    throw InputError("inverse_dynamics: robot '" + robot.name + "' has " + std::to_string(nd) + " dimensions, got q, q̇, q̈ of sizes " +
                     std::to_string(q.size()) + ", " + std::to_string(qd.size()) + ", " + std::to_string(qdd.size()));
  if (data.tau.size() != nj || static_cast<int>(data.omega.size()) != nl) data = make_dynamics_data(robot);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();

  // Base link: fixed, no rotation; gravity as an upward acceleration in the base frame.
  data.X_PL[0] = robot.X_WB;
  data.omega[0].setZero();
  data.alpha[0].setZero();
  data.accel[0] = robot.X_WB.linear().transpose() * (-gravity_W);

  for (int j : robot.topology.joint_order) {
    const Joint& jt = robot.joints[j];
    const int p = jt.parent_link, c = jt.child_link;
    const double th = jt.dep_a * q[jt.dof] + jt.dep_b;
    const double thd = jt.dep_a * qd[jt.dof];
    const double thdd = jt.dep_a * qdd[jt.dof];
    data.theta[j] = th;
    data.theta_d[j] = thd;
    data.theta_dd[j] = thdd;

    Pose& X = data.X_PL[c];  // child link frame in the parent link frame: X_PJ · jE(υ)
    if (sin_theta && jt.type == JointType::Revolute)
      apply_revolute_motion(jt.X_PJ, (*sin_theta)[j], (*cos_theta)[j], X);  // υ_j as the kinematics had it
    else
      apply_joint_motion(jt.type, jt.X_PJ, th, X);
    const Eigen::Matrix3d Rt = X.linear().transpose();
    const Eigen::Vector3d& pv = X.translation();

    const Eigen::Vector3d& wp = data.omega[p];
    const Eigen::Vector3d w_in = Rt * wp;  // parent's angular velocity in the child frame
    const Eigen::Vector3d a_origin = Rt * (data.accel[p] + data.alpha[p].cross(pv) + wp.cross(wp.cross(pv)));
    switch (jt.type) {
      case JointType::Revolute:
        data.omega[c] = w_in + z * thd;
        data.alpha[c] = Rt * data.alpha[p] + w_in.cross(z * thd) + z * thdd;
        data.accel[c] = a_origin;
        break;
      case JointType::Prismatic:
        data.omega[c] = w_in;
        data.alpha[c] = Rt * data.alpha[p];
        data.accel[c] = a_origin + z * thdd + 2 * w_in.cross(z * thd);
        break;
    }
  }

  // Local equations (6.4, 6.5); the force and moment through each link's parent joint start as
  // the link's own, about its frame origin.
  for (int l = 1; l < nl; ++l) {
    const MassProperties& mp = robot.links[l].mass;
    const Eigen::Vector3d& w = data.omega[l];
    const Eigen::Vector3d& g = mp.centre_of_mass;
    const Eigen::Vector3d F = mp.mass * (data.accel[l] + data.alpha[l].cross(g) + w.cross(w.cross(g)));
    const Eigen::Vector3d N = mp.inertia * data.alpha[l] + w.cross(mp.inertia * w);
    data.force[l] = F;
    data.moment[l] = N + g.cross(F);
  }

  // Backward recursion (6.6–6.8): tips first, so every child is complete before its parent.
  const std::vector<int>& order = robot.topology.joint_order;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int j = *it;
    const Joint& jt = robot.joints[j];
    const int c = jt.child_link, p = jt.parent_link;
    switch (jt.type) {
      case JointType::Revolute: data.tau[j] = data.moment[c].dot(z); break;   // torque about the axis
      case JointType::Prismatic: data.tau[j] = data.force[c].dot(z); break;   // force along it
    }
    if (p == 0) continue;  // the base carries everything; nothing above it to report
    const Pose& X = data.X_PL[c];
    const Eigen::Vector3d f_in_parent = X.linear() * data.force[c];
    data.force[p] += f_in_parent;
    data.moment[p] += X.linear() * data.moment[c] + X.translation().cross(f_in_parent);
  }
}

}  // namespace

void inverse_dynamics(const RobotModel& robot, DynamicsData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_W) {
  newton_euler(robot, data, q, qd, qdd, gravity_W, nullptr, nullptr);
}

void inverse_dynamics(const RobotModel& robot, DynamicsData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_W, const Eigen::VectorXd& sin_theta,
                      const Eigen::VectorXd& cos_theta) {
  if (sin_theta.size() != robot.num_joints() || cos_theta.size() != robot.num_joints())
    throw InputError("inverse_dynamics: robot '" + robot.name + "' has " + std::to_string(robot.num_joints()) +
                     " joints, got " + std::to_string(sin_theta.size()) + " sines and " + std::to_string(cos_theta.size()) + " cosines");
  newton_euler(robot, data, q, qd, qdd, gravity_W, &sin_theta, &cos_theta);
}

void add_efforts(const RobotModel& robot, const Eigen::Vector3d& gravity_W, SampledTrajectory& samples) {
  DynamicsData data = make_dynamics_data(robot);
  samples.effort.resize(samples.t.size());
  for (size_t i = 0; i < samples.t.size(); ++i) {
    const TrajectoryState& s = samples.states[i];
    inverse_dynamics(robot, data, s.q, s.qd, s.qdd, gravity_W);
    samples.effort[i] = data.tau;
  }
}

}  // namespace tvplan
