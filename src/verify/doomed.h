// tvplan — a proof that a task has no solution because its start (or its goal) is doomed
// (issue 21, item 1: tasks no oracle can solve are told apart from tasks the search misses).
//
// The robot rests at q_s at t_s (section 4.5). Every motion that keeps the declared limits lies,
// τ after t_s, in the box q_s ± r(τ) (the reachable box, doomed.cpp). If at some τ every
// configuration of that box collides with an obstacle (blocked_cell.h, the test of
// schedule_bound.h with the box as one cell), every such motion collides at t_s + τ: the task is
// infeasible. The same holds backwards from the goal: a motion that arrives at rest at q_g at t_g,
// reversed in time, is a motion from rest within the same limits (the torque of a reversed
// motion is the same, M q̈ + C(q, q̇) q̇ + g(q) being even in q̇).
//
// r(τ), per dimension d, the least of:
// - v_d·τ and ½·a_d·τ² (the dimension's speed and acceleration limits);
// - the energy bound (Σ θ_j² )^½ + G over the torque limits θ_j and a bound G on the gravity
//   load ‖g(q)‖, K·τ² / (2 λ), with λ a proven lower bound of the smallest eigenvalue of the
//   mass matrix M(q) in a ball of radius ρ about q_s, valid while K·τ²/(2λ) ≤ ρ (doomed.cpp
//   derives both and takes the smallest such ρ at each τ). Only for robots of revolute joints,
//   one joint per dimension, on a fixed base.
//
// What the proof leaves out can only make it rarer, never wrong: the joint limits, self-collision,
// shapes that are not boxes, the moving bodies of other robots, the safety distances.
#pragma once

#include <string>
#include <vector>

#include "model/model.h"
#include "verify/phase_reach.h"

namespace tvplan {

struct DoomedOptions {
  double horizon = 5;       ///< [s] the latest τ tested (never past the other end of the task)
  double dt = 0.002;        ///< [s] spacing of the times τ tested
  bool phase_space = true;  ///< doomed_task: where the box proves nothing, try phase_reach_rest (verify/phase_reach.h)
  PhaseReachOptions phase;
};

enum class RestEnd { Start, Goal };

struct DoomedProof {
  bool proven = false;      ///< every motion that keeps the limits collides at time `t`
  std::string why_not;      ///< no bound of the reachable box for this robot ("" if there is one)
  double t = 0;             ///< [s] the time at which every motion collides (t_s + τ, or t_g − τ)
  int robot = -1;           ///< index into Scene::robots
  int link = -1;            ///< the robot's link that meets
  int obstacle = -1;        ///< the obstacle (index into Scene::obstacles)
  Eigen::VectorXd reach;    ///< [rad | m] half widths of the reachable box at `t`
  double lambda = 0;        ///< [kg·m²] the lower bound of M's smallest eigenvalue used at `t` (0: none)
  double horizon = 0;       ///< [s] the energy bound's horizon from the rest (kInfinity: none; 0: no energy bound)
  long long times_tested = 0;  ///< times τ whose box was tested
};

/// Whether the robot resting at `q` at time `t_rest` is doomed: every motion from rest there
/// (RestEnd::Start, forward in time) or to rest there (RestEnd::Goal, backward in time) within
/// the limits collides before `t_other` (the task's other end) or within options.horizon.
DoomedProof doomed_rest(const Scene& scene, int robot, const Eigen::VectorXd& q, double t_rest, double t_other, RestEnd end,
                        const DoomedOptions& options = {});

/// doomed_rest() at the task's start, then at its goal; where neither is proven (and
/// options.phase_space), phase_reach_rest() at the start, then at the goal; the first proof, or
/// why an end had no bound of its reachable box.
/// A task whose goal is not fixed (a goal window or a moving goal) is not tried (why_not).
struct DoomedTask {
  DoomedProof proof;
  RestEnd end = RestEnd::Start;
  /// When proven: "the start is doomed (every motion within the limits from rest there collides
  /// with cube (link arm1) at t = 17.9 s)"; else "".
  std::string message;
  /// Which method proved it: "reach box" (doomed_rest) or "phase space" (phase_reach_rest); "" if none.
  std::string method;
  /// The phase-space method's run at the end it proved, else at the last end it was tried on
  /// (why_not / stopped say why it proved nothing).
  PhaseReachProof phase;
};
DoomedTask doomed_task(const Scene& scene, const Task& task, const DoomedOptions& options = {});

/// A per-dimension bound of |q̈_d| [rad/s² | m/s²] for every motion of `robot` within its torque
/// limits while |q_d − q_d(centre)| ≤ radius_d and |q̇_d| ≤ speed_d (doomed.cpp derives it from
/// M(q), the Coriolis form and the energy bound's L_k and G). Empty `a` and a reason when there
/// is none (the energy bound's preconditions, or M not proven positive definite within the radius).
/// Assumes the torque limits hold at every instant (the planner checks them at its samples).
struct AccelerationBound {
  std::string why_not;
  Eigen::VectorXd a;
};
AccelerationBound torque_acceleration_bound(const Scene& scene, int robot, const Eigen::VectorXd& q, const Eigen::VectorXd& radius,
                                            const Eigen::VectorXd& speed);

/// What torque_acceleration_bound() needs of the centre q alone (M(q)⁻¹, λ_min(M(q)), the
/// Coriolis form at q, the energy bound's L_k and G), to bound many regions about one centre.
struct TorqueAccelerationModel {
  std::string why_not;                 ///< as AccelerationBound::why_not ("" if there is a model)
  Eigen::MatrixXd M_inv_abs;           ///< |M(q)⁻¹| entrywise
  double lambda = 0;                   ///< λ_min(M(q)), less a rounding allowance
  Eigen::VectorXd L, theta;            ///< L_k; the torque limit per dimension
  double lipschitz = 0, G = 0;         ///< ‖L‖; the bound of ‖g‖
  std::vector<Eigen::VectorXd> gamma;  ///< [j·n + k], j ≤ k: |Γ_·jj| (j = k), |2Γ_·jk| (j < k)
  double rounding = 0;                 ///< allowance on the Coriolis bound per (rad/s)²
};
TorqueAccelerationModel torque_acceleration_model(const Scene& scene, int robot, const Eigen::VectorXd& q);
AccelerationBound torque_acceleration_bound(const TorqueAccelerationModel& model, const Eigen::VectorXd& radius,
                                            const Eigen::VectorXd& speed);

}  // namespace tvplan
