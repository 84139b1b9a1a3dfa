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
// acceleration limit. The planner still rates and proves everything (an addition to the
// dissertation, not a decision: nothing of the warm start is trusted).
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
};
/// "straight", "static-path".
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

}  // namespace tvplan
