// tvplan — a warm start for the planner of chapter 8: a base-point trajectory along a shortest
// path among the static obstacles (issue 15, item 2).
//
// The dissertation's search starts from the trivial trajectory, the straight line from start to
// goal (section 8.2). In a corridor that turns a corner the line runs through walls, and the
// local search spends seconds pushing it round the corner (bench-teams: a 6-robot team 88 s CPU,
// 99 % of it in single plans). For robots of two configuration dimensions (the planar disk robots
// on two prismatic joints of scenes/teams/) static_path_initial gives the planner a start
// instead: A* on a grid over the joint limits, every grid point tested with the project's
// collision test (the robot's real shape against each static obstacle at the precision p, the
// distance the collision rating counts as touching, section 7.2), the path shortened where a
// straight segment stays free, short sections put around each corner so that the blends of the
// bang-bang path (section 5.4) cut it little, and the base points timed along the path from
// t_start to t_goal: one path speed, slower where a turn would ask more than half the
// acceleration limit, on ramps of growing sections from each corner and rest, the generated
// trajectory checked and retimed where it still asks more (session 19: a staircase round a
// door's corner had asked 1.2 m/s² of a 1 m/s² disk). The planner still rates and proves
// everything (an addition to the dissertation, not a decision: nothing of the warm start is
// trusted).
#pragma once

#include <string>
#include <vector>

#include "model/model.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// Where the search of a plan starts (SolveOptions::initial).
enum class InitialTrajectory {
  Straight,    ///< the dissertation's trivial start→goal trajectory
  StaticPath,  ///< static_path_initial for robots of two dimensions, else Straight
  SpaceTimePath,  ///< space_time_path_initial among moving obstacles, else StaticPath
};
/// "straight", "static-path", "space-time-path".
const char* to_string(InitialTrajectory initial);
/// The enum of a name given by to_string; false if `name` is none.
bool parse_initial_trajectory(const std::string& name, InitialTrajectory& out);

/// What static_path_initial did (for benchmarks and tests).
struct StaticPathStatistics {
  long long points_tested = 0;  ///< configurations tested against the static obstacles
  int grid_points = 0;          ///< grid points of the path A* found
  int base_points = 0;          ///< of the trajectory returned (0: none)
};

/// The warm start of task `task` (see above), with δ, p and the trajectory type of `parameters`;
/// its first and last base points are the task's start and goal at t_start and t_goal (what
/// PlanOptions::initial requires). Empty when the robot has not two dimensions, the task does
/// not rest at both ends with a fixed goal time, or no path is found; the planner then starts
/// from the straight line.
BasePointTrajectory static_path_initial(const Scene& scene, int task, const PlannerParameters& parameters,
                                        StaticPathStatistics* statistics = nullptr);

/// A given path of the robot's two dimensions (start to goal, e.g. another planner's, such as
/// DKP's positions) as a warm start: points put around its corners and timed from t_start to
/// t_goal as static_path_initial does with its own path (nothing of it is trusted either).
/// Empty under the same conditions as static_path_initial, or for fewer than two points.
BasePointTrajectory timed_path_initial(const Scene& scene, int task, const PlannerParameters& parameters,
                                       const std::vector<Eigen::VectorXd>& path);

/// How space_time_path_initial's search ended (why it gave no start, for the team's diagnosis).
enum class SpaceTimeOutcome {
  NotRun,           ///< no search: not two dimensions, nothing moves, or no static path
  Found,            ///< a path reached the goal
  GoalNotFree,      ///< the goal is not free at t_goal (or at the last steps before it)
  StartBlocked,     ///< no grid point next to the start is free at its first step
  Exhausted,        ///< every reachable state was expanded: no path on the grid
  ExpansionLimit,   ///< stopped after kMaxExpansions
};
/// "not run", "found", "goal not free", "start blocked", "exhausted", "expansion limit".
const char* to_string(SpaceTimeOutcome outcome);

/// What space_time_path_initial did (for benchmarks and tests).
struct SpaceTimePathStatistics {
  SpaceTimeOutcome outcome = SpaceTimeOutcome::NotRun;
  long long expansions = 0;     ///< states (grid point, time step) taken from A*'s open list
  long long static_tests = 0;   ///< configurations tested against the static obstacles
  long long moving_tests = 0;   ///< (configuration, time) tested against the moving obstacles
  double time_step = 0;         ///< [s] of one move or wait (0: no search)
  int steps = 0;                ///< time steps from t_start to the arrival at the goal
  int waits = 0;                ///< of them, steps the robot waits (goal rest not counted)
  int base_points = 0;          ///< of the trajectory returned (0: none)
};

/// Seed 001's A* in the configuration time-space (section 2.2), as a warm start among moving
/// obstacles (issue 15): for a robot of two dimensions, A* over (grid point, time step) with
/// moves to the 8 neighbours and a wait, each one time step, every state free of the static
/// obstacles and of the scene's moving obstacles and `moving_bodies` at its time (in a team plan
/// the robots planned before), the goal free from the arrival to t_goal. Its base points keep
/// the path's own times (a wait is a rest: two base points at one place). See
/// space_time_path.cpp for the step, the margins and the bound on the search. Empty under the
/// conditions of static_path_initial, when nothing in the world moves (static_path_initial is
/// the better start then), or when the search finds no path within its bound.
BasePointTrajectory space_time_path_initial(const Scene& scene, int task, const PlannerParameters& parameters,
                                            const std::vector<Obstacle>& moving_bodies,
                                            SpaceTimePathStatistics* statistics = nullptr);

}  // namespace tvplan
