// tvplan — a lower bound on the arrival that counts the torque limits (issue 17, item 1: "how
// close to the earliest possible arrival it is, with a lower bound from the speed limits").
//
// arrival_lower_bound() takes each dimension's declared speed and acceleration limits. Where
// the torque limits allow less acceleration than declared (or nothing is declared), the earliest
// rest-to-rest motion is slower. torque_lower_bound() proves that per dimension: from each end,
// at rest, a speed envelope |q̇_d(τ)| ≤ U_d(τ) that every motion keeping the limits obeys τ after
// the start (before the goal), built from the torque bound of |q̈| (verify/doomed.h) over the
// region the motion can have reached by then; then the least T with
//   ∫_0^T min(U_start,d(t), U_goal,d(T − t)) dt ≥ |q_goal,d − q_start,d|.
// Why each step is sound: the file comment of torque_bound.cpp. Obstacles are left out (the
// schedule bound, schedule_bound.h, counts them for the speed limits).
#pragma once

#include <string>
#include <vector>

#include "model/model.h"

namespace tvplan {

struct TorqueBoundOptions {
  double dt = 0.002;           ///< [s] the envelope's time step, and the integral's
  double horizon = 5;          ///< [s] the envelope follows the torque bound at most this long from each end
  double cell_half_width = 0.001;  ///< [rad] half width of the sub-boxes the region is split into (where M depends on q_d)
  int max_sub_boxes = 4096;    ///< sub-boxes per bound at most (beyond: the declared limits from there on)
};

struct TorqueBound {
  bool computed = false;       ///< false: see why_not (e.g. not at rest at both ends)
  std::string why_not;
  /// "" when the torque bound of q̈ applied; else why only the declared limits were used
  /// (the robot has no torque model: a prismatic joint, a planar base, …).
  std::string torque_note;
  double duration = 0;         ///< [s] no motion from rest at q_start to rest at q_goal within the limits is shorter
  int dimension = -1;          ///< the dimension whose bound that is
  Eigen::VectorXd per_dimension;       ///< [s] the bound of each dimension
  Eigen::VectorXd start_acceleration;  ///< [rad/s² | m/s²] the bound of |q̈_d| used at the start (at rest), per dimension
  Eigen::VectorXd goal_acceleration;   ///< the same at the goal
  double start_torque_time = 0;        ///< [s] how long from the start the torque bound was below a declared limit (or the only one)
  double goal_torque_time = 0;         ///< the same before the goal
};

/// The speed envelope from rest at one end (torque_bound.cpp, 1.): every motion from rest at q
/// within the limits has |q̇_d| ≤ speed(d, τ) τ after the rest (and, reversed in time, τ before a
/// rest there). s[k] bounds |q̇| at τ_k = k·dt and b[k] bounds |q̈| on [τ_k, τ_{k+1}]; after the
/// last step the declared accelerations `after` (infinite: the speed limit v at once).
struct SpeedEnvelope {
  double dt = 0;
  std::vector<Eigen::VectorXd> s, b;  ///< s has one entry more than b
  Eigen::VectorXd v, after;
  std::string note;                   ///< why the torque bound did not apply at all ("" if it did)
  double speed(Eigen::Index d, double tau) const;  ///< non-decreasing in τ
};
SpeedEnvelope speed_envelope(const Scene& scene, int robot, const Eigen::VectorXd& q, const TorqueBoundOptions& options = {});

/// The bound for robot `robot` of `scene` from rest at q_start to rest at q_goal.
TorqueBound torque_lower_bound(const Scene& scene, int robot, const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                               const TorqueBoundOptions& options = {});

}  // namespace tvplan
