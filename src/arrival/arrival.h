// tvplan — goal time windows, moving goals and via points (issue 17; the dissertation's future
// research, lines 8102–8200: "free goal time", "time-varying goals", "via configurations").
//
// The search of chapter 8 plans a task whose goal time is fixed. solve_timed() puts it in a
// search over goal times: for a window [t_min, t_max] (t="free": no t_max) it tries the earliest
// time the velocity and acceleration limits allow (arrival_lower_bound), or the later one the
// obstacles' schedule proves (schedule_bound.h, robots of ≤ 2 dimensions), then the latest, then
// bisects between the latest time that failed and the earliest that was solved until they are a
// quarter of `resolution` apart. Each attempt starts from the solved trajectory of the attempt
// before it, its times scaled to the new goal time (PlanOptions::initial): the reuse between attempts.
// Collision-freeness is not monotonic in the goal time (a door may close again), so the result
// is the earliest arrival *proven* (solved and verified) among the attempts, not a global
// optimum; the lower bounds below say how far from the best possible it can be at most.
//
// A moving goal (TaskTiming::moving_goal) is the goal configuration at the attempt's time. Via
// points split the task into segments, start → via 1 → … → goal, each planned with the fixed
// via as its goal (the search never moves it) and its window searched as the goal's; the robot
// rests at each via (a pick or a place). A fixed task without vias goes straight to solve():
// the same decisions, the same outputs.
#pragma once

#include <string>
#include <vector>

#include "arrival/fastest_timing.h"
#include "arrival/path_bound.h"
#include "arrival/schedule_bound.h"
#include "arrival/torque_bound.h"
#include "planner/solve.h"

namespace tvplan {

/// The least time [s] a motion over `distance` [rad | m] takes from rest to rest with speed ≤
/// v_max and acceleration ≤ a_max (trapezoidal, or triangular when v_max is not reached).
double rest_to_rest_time(double distance, double v_max, double a_max);

/// The least time [s] a motion over `distance` takes from velocity v0 to velocity v1 [per s],
/// with speed ≤ v_max and acceleration ≤ a_max (the time-optimal double-integrator profile; at
/// rest at both ends rest_to_rest_time). A moving goal is met with its velocity (issue 17).
double state_to_state_time(double distance, double v0, double v1, double v_max, double a_max);

/// The least duration [s] of any trajectory from q_start to q_goal, with the velocities v_start
/// and v_goal there (empty: at rest): the largest state_to_state_time over the configuration
/// dimensions. No trajectory can be faster.
double arrival_lower_bound(const RobotModel& robot, const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                           const Eigen::VectorXd& v_start = {}, const Eigen::VectorXd& v_goal = {});

/// The least duration [s] of a motion along the path of `samples`: per dimension the distance it
/// travels (the sum of |Δq| over the samples, which never exceeds the trajectory's own) at the
/// limits, from the speed at its first sample to that at its last, the largest over the dimensions;
/// or, if larger, the sum over the sample intervals of the time the slowest dimension needs there
/// at its speed limit.
double path_lower_bound(const RobotModel& robot, const SampledTrajectory& samples);

struct TimedSolveOptions {
  double resolution = 0;  ///< [s] bisection ends when solved and failed times are a quarter of this apart; 0: λ_t (Table 8.1)
  int max_attempts = 40;  ///< plans per segment at most (a free goal time doubles its span up to kFreeGoalSpan)
  /// Retime each solved attempt's path (fastest_timing.h) and try the arrival it proposes; the
  /// options of that search (t_latest and termination are the search's own).
  bool retime = true;
  FastestTimingOptions retiming;
};

/// One plan of the goal-time search.
struct ArrivalAttempt {
  int segment = 0;          ///< 0 … number of vias (the last is the goal)
  double t_goal = 0;        ///< [s] the goal (or via) time tried
  bool solved = false;
  std::string status;       ///< status_text of the attempt
  double wall_seconds = 0;  ///< [s] the attempt's search
};

/// One path–velocity retiming of a solved attempt (fastest_timing.h): the fastest timing of its
/// path among the moving obstacles, and the attempt made at that arrival rounded up to λ_t.
struct ArrivalRetiming {
  int segment = 0;
  double from_t_goal = 0;      ///< [s] the solved attempt's goal time whose path was retimed
  bool found = false;          ///< a timing proven free arriving before from_t_goal
  std::string why_not;         ///< when not found, or not tried
  double t_timing = 0;         ///< [s] the timing's arrival
  double topp_s = 0;           ///< [s] the path's TOPP duration (no obstacles; torque limits too)
  double t_attempt = 0;        ///< [s] the attempt's goal time (t_timing rounded up to λ_t), 0: none
  bool solved = false;         ///< that attempt solved (and verified)
  long long states = 0, cells = 0, cells_not_free = 0, cell_tests = 0;
  double cpu_seconds = 0;      ///< [s] processor time of fastest_timing (std::clock)
};

struct TimedSolution {
  /// The whole trajectory: samples of all segments joined, their base points joined, the
  /// statistics summed, and its re-check against `task` (vias rest; verify_trajectory).
  Solution solution;
  Task task;                          ///< the task as planned: t_goal and q_goal at the arrival
  bool timed = false;                 ///< the task had a window, a moving goal or vias
  std::vector<double> via_times;      ///< [s] when each via is passed
  std::vector<ArrivalAttempt> attempts;
  /// [s] durations from t_start: the least any trajectory could take (arrival_lower_bound
  /// through every via), and the least along the path found (path_lower_bound per segment).
  double lower_bound = 0, path_bound = 0;
  /// The obstacles' schedule: schedule_lower_bound() from the start to the goal, for a task
  /// without vias whose goal is fixed, once an arrival is solved (its t_arrival never above it).
  /// The duration it proves is schedule_duration() (never below lower_bound).
  ScheduleBound schedule;
  double schedule_duration() const { return std::max(lower_bound, schedule.t_arrival - task.t_start); }
  /// The torque limits: torque_lower_bound() from rest at the start to rest at the goal, for a
  /// task without vias whose goal is fixed (obstacles left out; the duration it proves is
  /// torque_duration(), never below lower_bound). Reported only: the search does not use it.
  TorqueBound torque;
  double torque_duration() const { return std::max(lower_bound, torque.duration); }
  double seconds = 0;                 ///< [s] wall time of the whole search
  /// The retimed solutions repaired before an attempt (retime_repair.h): trajectory ratings
  /// spent, and how many repairs reached zero (and became the attempt's initial trajectory).
  long long repair_ratings = 0;
  int repairs_free = 0;
  /// The retimings tried, in order; and the time-optimal duration along the path found without
  /// obstacles under the velocity and acceleration limits (path_topp per segment at rest at both
  /// ends; 0 when a segment is not), beside path_bound.
  std::vector<ArrivalRetiming> retimings;
  double topp_bound = 0;
  /// The proven bound along the path found (path_bound.h): path_limits_lower_bound() of each
  /// segment's path summed (speed, acceleration and torque limits at every τ); path_limits_note
  /// says why it was not computed or why torque did not count ("" if it did).
  bool path_limits_computed = false;
  double path_limits_bound = 0;
  std::string path_limits_note;
  /// The goal's occupancy (a task without vias whose goal is fixed, once solved): from the
  /// largest proven duration (path_limits_bound and the global bounds), the steps in which the
  /// goal configuration is proven to collide, crossed (goal_blocked_until); its t is the
  /// earliest arrival any retiming of the path found can have.
  bool goal_blocked_tested = false;
  GoalBlocked goal_blocked;
  /// [s] the lower bound of item 1: the largest of the proven durations above, moved past the
  /// goal's proven occupancy (0 when path_limits_computed is false).
  double proven_path_bound = 0;
};

/// Plans problem.task as solve() does, searching its goal time in its window, meeting a moving
/// goal and passing its vias. options.parameters.time_limit and options.search.termination
/// bound the whole search (anytime: the earliest arrival solved so far is the result when they
/// stop it). Throws InputError (the goal's line) when the window ends before the earliest
/// arrival the limits allow.
TimedSolution solve_timed(const PlanningProblem& problem, const SolveOptions& options,
                          const TimedSolveOptions& timed = {});

/// The task a trajectory of a timed task is checked against (`tvplan verify`): the goal time is
/// the samples' end where that lies in the window (else the nearest end of the window, which
/// the re-check then reports), the goal configuration the moving goal's there; no window or vias.
Task task_as_planned(const Task& task, const SampledTrajectory& samples);

/// The vias the samples do not pass: for each, why ("via at line 12 (t in [2, 3] s) is not
/// passed at rest"); empty when every via is met by a sample at rest (or with the via's
/// velocity) within its window (to 10⁻⁹ of the values' scale, the CSV's round trip).
std::vector<std::string> vias_missed(const Task& task, const SampledTrajectory& samples);

}  // namespace tvplan
