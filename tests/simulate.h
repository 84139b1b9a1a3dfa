// Rigid-body simulation for the soundness tests of proofs over the dynamics (verify/doomed.h,
// verify/phase_reach.h, arrival/torque_bound.h): forward dynamics and one RK4 step.
#pragma once

#include <Eigen/Dense>

#include "dynamics/dynamics.h"
#include "model/model.h"

namespace tvplan::test {

/// Forward dynamics q̈ = M⁻¹(τ − C q̇ − g) of robot 0 of `scene` (one joint per dimension), from
/// Newton–Euler (M column by column, the rest at q̈ = 0).
inline Eigen::VectorXd forward_dynamics(const Scene& scene, DynamicsData& dyn, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& tau) {
  const RobotModel& robot = scene.robots[0];
  const int n = robot.num_dofs();
  Eigen::MatrixXd M(n, n);
  for (int k = 0; k < n; ++k) {
    inverse_dynamics(robot, dyn, q, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Unit(n, k), Eigen::Vector3d::Zero());
    M.col(k) = dyn.tau;
  }
  inverse_dynamics(robot, dyn, q, qd, Eigen::VectorXd::Zero(n), scene.gravity);
  return M.ldlt().solve(tau - dyn.tau);
}

/// One classical Runge–Kutta step of `step` [s] under the constant torques tau: q and qd advance.
inline void rk4_step(const Scene& scene, DynamicsData& dyn, const Eigen::VectorXd& tau, double step, Eigen::VectorXd& q,
                     Eigen::VectorXd& qd) {
  auto f = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& v) { return forward_dynamics(scene, dyn, x, v, tau); };
  const Eigen::VectorXd a1 = f(q, qd), v1 = qd;
  const Eigen::VectorXd a2 = f(q + 0.5 * step * v1, qd + 0.5 * step * a1), v2 = qd + 0.5 * step * a1;
  const Eigen::VectorXd a3 = f(q + 0.5 * step * v2, qd + 0.5 * step * a2), v3 = qd + 0.5 * step * a2;
  const Eigen::VectorXd a4 = f(q + step * v3, qd + step * a3), v4 = qd + step * a3;
  q += step / 6 * (v1 + 2 * v2 + 2 * v3 + v4);
  qd += step / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
}

}  // namespace tvplan::test
