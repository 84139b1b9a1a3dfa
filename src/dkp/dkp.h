// tvplan — DKP, deterministic kinodynamic planning for flat robots (seed 002).
//
// A second planner, beside the dissertation's base-point search (planner/), for robots whose
// configuration is a position in the plane (a disk, or any footprint that translates): an
// exploration tree whose branches are quadratic subtrajectories p(τ) = p0 + v0·τ + a·τ²/2 of
// constant acceleration a (section III-A). The parameter space E(T) is the set of accelerations
// a whose subtrajectory of duration T keeps |a| ≤ A+, |v| ≤ S+ and clears every obstacle at the
// instants k·step (III-B, III-C); the propagation takes from it, per duration (0.5, 1, 1.5, 2 s
// in the paper, III-F), the point nearest the goal (III-E); the selection is A*-like on
// f = g + bias·h (IV-A), with bias 1 (optimal), 10 (greedy), or a backtracking mode that re-
// propagates a dead branch's parent with virtual obstacles (IV-D). Each subtrajectory taken is
// checked by the project's collision test with exact safety distances (rating/collision_rating.h)
// before the tree grows from it, so a path DKP returns is free between its sampled instants too.
//
// Deviation (stated where made): g is the elapsed time and h a lower bound of the time left (the
// time-optimal motion along the line to the goal under A+ and S+, from the velocity's component
// along it), so that bias 1 finds the earliest arrival the tree holds; the paper's study used
// the branch's length and the Euclidean distance, which agree with times at full speed.
#pragma once

#include <algorithm>
#include <memory>
#include <utility>
#include <string>
#include <vector>

#include "model/model.h"
#include "termination/termination.h"
#include "trajectory/trajectory.h"

namespace tvplan {

struct Solution;  // planner/solve.h: what dkp_solution returns

/// DKP's parameters (seed 002, sections III–VI); dkp_parameters(mode) gives the paper's.
struct DkpParameters {
  DkpMode mode = DkpMode::Optimal;
  double bias = 1;                                ///< f = g + bias·h (IV-A): 1 optimal, 10 greedy
  std::vector<double> durations{0.5, 1, 1.5, 2};  ///< subtrajectory durations T [s] (III-F, Table II)
  double step = 0.1;           ///< [s] instants at which E(T) is built (III-C "step")
  int max_iterations = 500;    ///< propagations before giving up (VI-A)
  double clearance = 0.1;      ///< [m] added to the robot's radius around obstacles (the "security distance", III-D)
  int quadtree_depth = 6;      ///< levels of the quadtree over [−A+, A+]² (III-E)
  /// Extra targets per duration besides the goal: the points of E nearest A+·(cos θ, sin θ) for
  /// this many θ evenly spread (0: the paper's one locally optimal subtrajectory per duration).
  /// tvplan's addition for diversity, like the paper's "various locally optimal subtrajectories".
  int directions = 0;
  double size = 10;            ///< minimal virtual-obstacle radius T·S+/size (IV-D, V-C)
  int trigger = 4;             ///< backtracks at one node before it is removed too (IV-D)
  double position_resolution = 0.25;  ///< [m] duplicate filter on endpoints (IV-A)
  double speed_resolution = 0.25;      ///< [m/s] duplicate filter on end velocities (IV-A)
  /// The waiting pass (tvplan's, issue 15): among moving obstacles (any obstacle or moving body
  /// not static), once every other pass has failed, the paper's pass again from the start
  /// (max_iterations more propagations) with the end time in the duplicate key, quantised by
  /// time_resolution [s], so that a node at rest where an earlier one rested is kept (a robot
  /// that waits for another to pass), and with the "stop and stay" pieces: from a node at rest,
  /// a piece resting in place for each of wait_durations [s]; from a moving node, the piece
  /// braking at A+ straight to rest. Each is admissible in E and proven free by the exact
  /// collision test like every other piece; waits longer than the longest of `durations` are
  /// skipped (E is built up to it). wait_durations empty: no waiting pass. A static world never
  /// has one: its plans are the paper's passes alone.
  double time_resolution = 0.5;
  std::vector<double> wait_durations{0.5, 1, 2};

  // tvplan's additions beyond the paper (issue 16); false / 0 gives the paper's method alone.
  /// When the paper's pass ends with its tree died out (Exhausted) or at max_iterations, search
  /// again, from the start: best-first on f = g + bias·h with h from the free plane's wavefront
  /// (dkp/detail/wavefront.h: the grid path's length to the goal around the static obstacles,
  /// never below the paper's h) and bias at least `fallback_bias`, each duration also aiming at the point S+·T along that path,
  /// durations 0.2, 0.3, 0.5–2 s in every mode, quadtree depth 8, the security distance
  /// `fallback_clearance`, `fallback_iterations` propagations.
  bool fallback = true;
  int fallback_iterations = 2000;
  /// [m] the security distance of the fallback pass's E(T) (the paper's pass: `clearance`). A
  /// start moving fast within 0.1 m of a disk can have an empty E(T) under the paper's 0.1 m and
  /// still be feasible; soundness rests on the exact collision test, not on this margin.
  double fallback_clearance = 0;
  /// The fallback's bias, at least (weighted A*: with 1 it fills a pocket before leaving it).
  double fallback_bias = 2;
  double wavefront_cell = 0.05;  ///< [m] the wavefront's grid
  /// When the fallback pass fails too: the escape pass. E(T) sees the robot as a disk of its
  /// footprint's corner radius about obstacles' circumscribing polygons, so a start that must
  /// brake and swerve within millimetres of an obstacle can have an empty E(T) although a
  /// motion exists. The escape pass searches as the fallback does, from the start's escapes as
  /// well as from the start: every constant acceleration A+·(cos θ, sin θ), θ = 2πi/
  /// `escape_directions`, for every duration k·step up to the longest, within the speed and
  /// position bounds, kept only if the exact collision test proves it free (the test, not E,
  /// is what makes any piece sound). Resolution completeness over escapes of that form.
  bool escape = true;
  int escape_directions = 360;
  /// After a solution whose goal velocity is free: the earliest arrival by "one piece of constant
  /// acceleration to a velocity aimed at the goal, then coasting straight to it" from any instant
  /// k·step of the solution, admissible in E (bounds, obstacles at the instants) and checked
  /// free by the exact collision test like every piece, if it arrives earlier (never later).
  bool shortcut = true;
};
/// The paper's parameters for a mode: optimal bias 1, greedy bias 10, durations 0.5–2 s;
/// backtracking bias 1 with 0.5 s subtrajectories (Table II).
DkpParameters dkp_parameters(DkpMode mode);
const char* to_string(DkpMode mode);

/// One subtrajectory: p(τ) = p0 + v0·τ + a·τ²/2 for τ ∈ [0, duration], starting at t0.
/// Positions are in the robot's planar coordinates, its (x, y) configuration dimensions [m].
struct QuadraticPiece {
  double t0 = 0;                  ///< [s]
  double duration = 0;            ///< [s]
  Eigen::Vector2d p0{0, 0};       ///< [m]
  Eigen::Vector2d v0{0, 0};       ///< [m/s]
  Eigen::Vector2d a{0, 0};        ///< [m/s²]
  Eigen::Vector2d position(double tau) const { return p0 + v0 * tau + 0.5 * a * tau * tau; }
  Eigen::Vector2d velocity(double tau) const { return v0 + a * tau; }
  /// The smallest and largest coordinate `axis` (0: x, 1: y) takes over [0, duration] [m]:
  /// the ends, and the parabola's vertex where it lies inside.
  std::pair<double, double> extent(int axis) const {
    auto f = [&](double tau) { return p0[axis] + v0[axis] * tau + 0.5 * a[axis] * tau * tau; };
    double lo = std::min(f(0), f(duration)), hi = std::max(f(0), f(duration));
    if (a[axis] != 0) {
      const double vertex = -v0[axis] / a[axis];
      if (vertex > 0 && vertex < duration) lo = std::min(lo, f(vertex)), hi = std::max(hi, f(vertex));
    }
    return {lo, hi};
  }
};

/// How a robot is flat for DKP: its planar dimensions and bounds, and its footprint.
struct PlanarRobot {
  int dof_x = -1, dof_y = -1;
  int dof_heading = -1;               ///< held at the start's value (DKP plans the translation)
  Eigen::Vector3d e_x{1, 0, 0}, e_y{0, 1, 0};  ///< world directions of +x and +y
  double max_speed = kInfinity;       ///< S+ [m/s]
  double max_acceleration = kInfinity; ///< A+ [m/s²]
  Eigen::Vector3d reference_W{0, 0, 0}; ///< footprint centre in the world at the task's start [m]
  double radius = 0;        ///< every point of the robot within this of the reference axis [m]
  /// A disk of this radius about the reference point is inside the robot at height reference_W.z
  /// (one vertical cylinder or a sphere), 0 if tvplan cannot say: what the braking proof needs.
  double inner_radius = 0;
  double z_lo = 0, z_hi = 0;          ///< the robot's height range [m]
};
/// The robot of `task` as a flat robot: planar_base if the scene declares one, else two
/// prismatic dimensions that translate every link with geometry along orthogonal horizontal
/// directions (S+ and A+ the smaller of their speed and acceleration limits). Every other
/// dimension must keep its start value at the goal. Throws InputError naming the task's line.
PlanarRobot planar_robot(const Scene& scene, int task);

enum class DkpStatus {
  Solved,            ///< a trajectory to the goal, checked free with the exact safety distances
  ProvenInfeasible,  ///< the braking check: every motion from the start collides (see below)
  Exhausted,         ///< the tree cannot grow any more ("DKP fails" in Table II)
  IterationLimit,    ///< max_iterations propagations without reaching the goal ("not finished")
  Stopped,           ///< the termination condition said stop
};
const char* to_string(DkpStatus status);

struct DkpStatistics {
  int iterations = 0;          ///< propagations (parameter spaces built from a node)
  long long nodes = 0;         ///< subtrajectories added to the tree
  long long duplicates = 0;    ///< children dropped by the duplicate filter
  long long collision_checks = 0;    ///< subtrajectories checked by the exact collision test
  long long collision_rejected = 0;  ///< of which not proven free (dropped)
  long long backtracks = 0;    ///< virtual obstacles added (backtracking mode)
  long long point_tests = 0;   ///< accelerations tested against all constraints
  int shortcuts = 0;           ///< rounds of the shortcut that made the solution earlier
  int escapes = 0;             ///< escape pass: the start's escapes proven free (DkpParameters::escape)
  long long waits = 0;         ///< "stop and stay" children added (DkpParameters::wait_durations)
  double wall_seconds = 0;     ///< [s]
};

struct DkpResult {
  DkpStatus status = DkpStatus::Exhausted;
  std::string message;               ///< what happened, for people
  std::vector<QuadraticPiece> pieces; ///< the path, start to goal (Solved only)
  double arrival = 0;                ///< [s] time at the goal (Solved only)
  DkpStatistics statistics;
  PlanarRobot robot;
  /// The paper's pass alone (DkpParameters::fallback and shortcut are tvplan's): its outcome and,
  /// if it solved, its arrival before the shortcut [s]. `pass` says which pass solved: 1 the
  /// paper's, 2 the wavefront fallback, 3 the escape pass, 4 the waiting pass (0: not solved).
  DkpStatus paper_status = DkpStatus::Exhausted;
  double paper_arrival = 0;
  int pass = 0;
  double search_arrival = 0;  ///< [s] the arrival the solving pass found, before the shortcut
};

struct DkpOptions {
  DkpParameters parameters;
  double precision = 0.01;             ///< p [m] of the exact collision check (the scene's)
  std::vector<Obstacle> moving_bodies; ///< besides the scene's obstacles
  TerminationCondition termination = TerminationCondition::never();
  /// [s] A goal reached at t_a is taken only if resting at the goal from t_a to this time is free
  /// among the obstacles and moving_bodies (rest_collision); otherwise the search goes on. A team
  /// member arrives early and rests there while the robots planned before it still move (issue
  /// 15, seed 001 section 2.2); −∞: no such check (a single plan ends at its arrival).
  double goal_rest_until = -kInfinity;
};

/// Plans task `task` of `scene` with DKP from q_start (moving at v_start) to q_goal, arriving by
/// t_goal at the earliest time the search finds (at v_goal, or at any velocity when the task's
/// goal velocity is free). Before searching, the braking check: if at some instant τ every
/// position the robot can reach (the disk of radius A+·τ²/2 about p0 + v0·τ) lies within an
/// obstacle that is a vertical prism across the robot's centre height, by at least the robot's
/// inner radius, no motion avoids it: ProvenInfeasible, with τ and the obstacle named.
DkpResult plan_dkp(const Scene& scene, int task, const DkpOptions& options);

/// The exact trajectory of every configuration dimension through the pieces (sections =
/// pieces; other dimensions held at q_start), for the collision test, sampling and verify.
std::unique_ptr<Trajectory> make_dkp_trajectory(const RobotModel& robot, const Task& task, const PlanarRobot& planar,
                                                const std::vector<QuadraticPiece>& pieces);

/// A DKP result as the base-point planner's Solution (planner/solve.h), for `tvplan plan
/// --planner dkp` and team plans alike: the exact trajectory through the pieces (plan.trajectory,
/// its piece ends as plan.base_points), sampled every `sample_dt` with efforts by Newton–Euler,
/// and verified independently among the obstacles and options.moving_bodies at options.precision
/// (verify_trajectory; the scene's planner must be PlannerKind::Dkp for verify to accept an arrival
/// before the goal time). plan.status: Solved, NotSolved (Exhausted, IterationLimit),
/// InvalidStart (ProvenInfeasible) or TimeLimit (Stopped); no samples unless solved.
/// plan_cpu_seconds is left to the caller.
Solution dkp_solution(const Scene& scene, int task, const DkpOptions& options, const DkpResult& result, double sample_dt);

}  // namespace tvplan
