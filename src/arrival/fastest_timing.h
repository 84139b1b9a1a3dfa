// tvplan — the fastest timing of a solved trajectory's path among the moving obstacles: the
// path–velocity decomposition (Kant & Zucker 1986, discussed in the dissertation's related work,
// seed 000 lines ~780–900), for the free-time search of issue 17 (item 1) and the fixed-path
// figures of item 5 ("the time-optimal duration under the limits").
//
// The path is the solved exact trajectory q(τ), parametrised by its own time τ ∈ [τ_0, τ_1]
// (so q'(τ) = q̇ and q''(τ) = q̈ of that trajectory, known exactly at any τ). A new timing τ(t)
// moves the robot with q̇ = q'(τ)·τ̇ and q̈ = q'(τ)·τ̈ + q''(τ)·τ̇². The path is cut into N nodes
// τ_i, evenly spaced by Δτ, and the timing is described on them as in the classic numerical
// time-optimal path parametrisation (TOPP): x_i = τ̇² at node i, and between nodes a constant
// u_i = τ̈ = (x_{i+1} − x_i)/(2Δτ). The limits, per configuration dimension d, at node i:
//   speed:        |q'_d(τ_i)|·τ̇ ≤ v_d
//   acceleration: −a_d ≤ q'_d(τ_i)·u + q''_d(τ_i)·x ≤ a_d   (linear in u and x)
//   torque:       −θ_j ≤ A_j(τ_i)·u + B_j(τ_i)·x + G_j(τ_i) ≤ θ_j   (Newton–Euler; optional)
// Checked at the nodes only, so neither bound below is a proof for the continuous path; both
// converge as N grows. The planner re-rates and re-verifies whatever is built from a timing.
//
// - path_topp(): the time-optimal timing without obstacles (from rest to rest), by a backward
//   pass (the largest x_i from which rest at τ_1 stays reachable, by bisection on a convex set
//   that holds 0) and a forward pass (the largest x_{i+1} reachable from x_i).
// - fastest_timing(): the earliest timing among the moving obstacles, a Dijkstra search over
//   states (node i, x, t) from rest at τ_0 at t_start to rest at τ_1. From a state the search goes
//   to node i+1 with the least and the largest x the limits allow, with its own x, and with every
//   "velocity level" √x = √x_f,i+1 · m/V (m = 0 … V) between them, x_f being path_topp's forward
//   profile (never exceeded, so the timing never beats path_topp), or, at rest, waits a time
//   step h. States are merged by (i, level, ⌊(t − t_start)/h⌋), the earliest kept.
// - The (τ, t) obstacle map: cell (i, k) is the path segment [τ_i, τ_{i+1}] over the time step
//   [t_start + k·h, t_start + (k+1)·h]. A move or a wait may use it only if it is *proven free*:
//   the safety-distance test of the collision rating (collision/collision.h,
//   free_with_safety_distances, section 7.3) at the cell's middle (q(τ_m), t_m), with link l's
//   distance the link-chain bound D_l for every q the path takes over the segment (within
//   q(τ_m) ± max|q̇|·Δτ/2, the trajectory's conservative section speeds) plus `clearance`, and
//   obstacle o's the σ bound over half the time step. Every point of link l at any q of the
//   segment lies within D_l of where it is at q(τ_m), every point of o at any t of the step within
//   its σ bound of where it is at t_m, so distance at the middle above the sum proves the whole
//   cell free, between samples too. A cell not proven so is bisected (the longer of its τ and t
//   sides, as the rating's intervals are) up to `max_depth` levels; what is still not proven is
//   not used (it may be free: the search is conservative, never unsound).
//   Static obstacles and self-collision are not tested: the path is the solved trajectory's,
//   which the planner's re-check proved free of them over every sample interval, and neither
//   depends on the timing. (A robot whose path those touch is not solved, and not retimed.)
#pragma once

#include <string>
#include <vector>

#include "model/model.h"
#include "termination/termination.h"
#include "trajectory/trajectory.h"

namespace tvplan {

struct FastestTimingOptions {
  int nodes = 200;                 ///< N, path nodes (at least 3)
  int velocity_levels = 48;        ///< V (24 found no timing on the rotating cube's torque-bound path, 48 did)
  double time_step = 0.05;         ///< h [s]: the obstacle map's time cells, and the wait
  double clearance = 0;            ///< [m] added to every link's safety distance
  /// Bisection levels of a cell not proven free at once (the rotating cube's solved paths pass
  /// within 10⁻⁴ m of the cube: 4 levels left them no timing at all, 14 did).
  int max_depth = 14;
  double t_latest = kInfinity;     ///< [s] arrivals after this are not searched (e.g. an arrival already found)
  long long max_states = 3'000'000;    ///< states expanded at most
  long long max_cell_tests = 200'000;  ///< safety-distance tests at most (cells beyond: not used)
  double max_path_speed = 1e3;     ///< τ̇ at most (where the path rests, the limits give none)
  /// Also the joints' torque limits (Newton–Euler along the path, linear in τ̈ and τ̇²), each
  /// lowered by torque_margin (a fraction) for what varies between nodes. false: only the
  /// velocity and acceleration limits (the path bound of issue 17, item 5).
  bool torque_limits = true;
  double torque_margin = 0.03;
  TerminationCondition termination = TerminationCondition::never();
};

/// The time-optimal timing along a path without obstacles (path_topp).
struct PathTopp {
  bool feasible = false;     ///< false: the limits leave no timing on the nodes (never for a path that keeps them)
  double duration = 0;       ///< [s] Σ_i 2Δτ/(√x_i + √x_{i+1})
  std::vector<double> tau;   ///< [s] the nodes τ_i
  std::vector<double> x;     ///< forward profile x_f,i = τ̇² at the nodes
  std::vector<double> controllable;  ///< backward pass: the largest x_i from which rest at the end is reachable
};

/// path_topp of `path` for the limits of `robot` (gravity_W [m/s²] for its torques) on
/// options.nodes nodes, from rest to rest.
PathTopp path_topp(const RobotModel& robot, const Eigen::Vector3d& gravity_W, const Trajectory& path,
                   const FastestTimingOptions& options = {});

/// A timing found: the nodes it passes in order, a wait being a node repeated.
struct TimedNode {
  int node = 0;
  double x = 0;       ///< τ̇² there
  double t = 0;       ///< [s] when
};

struct FastestTiming {
  bool found = false;
  std::string why_not;          ///< when not found: "no timing before 12.5 s", "state budget", …
  double t_start = 0;           ///< [s]
  double t_arrival = 0;         ///< [s] at rest at the path's end
  PathTopp topp;                ///< the bound it never beats (duration from t_start)
  std::vector<TimedNode> timing;
  long long states = 0;         ///< states expanded
  long long cells = 0;          ///< obstacle-map cells decided
  long long cells_not_free = 0; ///< of which not proven free
  long long cell_tests = 0;     ///< safety-distance tests (bisection included)
  double duration() const { return t_arrival - t_start; }
  /// [s] the new time of path time τ (τ_0 → t_start, τ_1 → t_arrival; a node where the timing
  /// waits maps to the wait's end, when it moves on).
  double time_of(double tau) const;
};

/// The fastest timing of `path` (a trajectory of task `task` of `scene`, robot of the task) from
/// rest at t_start, among the scene's moving obstacles and `moving_bodies`, as described above.
FastestTiming fastest_timing(const Trajectory& path, const Scene& scene, int task, double t_start,
                             const FastestTimingOptions& options = {}, const std::vector<Obstacle>& moving_bodies = {});

/// Base points of the path with the timing's times: the path's inner base points at time_of(τ)
/// (spacing 0) or the timed path every `spacing` [s], each wait's start and end, and the path's
/// end at t_goal ≥ t_arrival (the times scaled from [t_start, t_arrival] to [t_start, t_goal]),
/// inner points closer than δ to the one before or to the end dropped. The goal's base point is
/// the path's last.
BasePointTrajectory timed_base_points(const Trajectory& path, const FastestTiming& timing, double t_goal, double delta,
                                      double spacing = 0);

/// The path moved with the timing, sampled every dt [s] from t_start to t_arrival inclusive:
/// q = q(τ(t)), q̇ = q'(τ)·τ̇, q̈ = q'(τ)·τ̈ + q''(τ)·τ̇² (efforts empty), e.g. for `verify`.
SampledTrajectory timed_samples(const Trajectory& path, const FastestTiming& timing, double dt);

}  // namespace tvplan
