// tvplan — an earlier arrival from a later one: a solved trajectory retimed to an earlier goal
// time and repaired (issue 17, item 1: "the earliest arrival it can prove").
//
// The goal-time search reuses a solved trajectory with its times scaled to the next goal time
// (arrival.cpp, `rescaled`). Scaled earlier, it usually breaks in a few places at once: the ends
// need more torque, and the middle meets the moving obstacle at another time. The base-point
// search of chapter 8 repairs section by section (bottom-up or top-down) and, on the rotating
// cube freed, gave up at every goal time from 10 to 12.5 s. repair_retimed() instead moves whole
// base points: a first-improvement coordinate search over the inner base points' time and
// configuration that lowers the *sum* over all sections of r_c + r_t + r_l (collision with exact
// safety distances, torque, velocity and acceleration limits), halving the steps when no move
// lowers it, until the sum is zero. Its result is only a starting trajectory: the planner then
// validates it (and verifies it densely) like any other.
#pragma once

#include "model/model.h"
#include "termination/termination.h"
#include "trajectory/trajectory.h"

namespace tvplan {

struct RetimeRepairOptions {
  long long max_ratings = 200;       ///< trajectory ratings at most (each rates every section)
  double time_step_factor = 4;       ///< the first time step: this × λ_t (step_size_time)
  double configuration_step_factor = 0.5;  ///< the first configuration steps: this × λ (revolute / prismatic)
  TerminationCondition termination = TerminationCondition::never();
};

struct RetimeRepair {
  BasePointTrajectory candidate;     ///< the best base points found (the input's first and last kept)
  double rating = 0;                 ///< its Σ (r_c + r_t + r_l) over the sections
  double rating_before = 0;          ///< the input's
  long long ratings = 0;             ///< trajectory ratings spent
  bool free() const { return rating == 0; }
};

/// Repairs `bp` (a trajectory of task `task` of `scene`: its first and last base points are the
/// task's start and goal and stay as they are) as described above, among the scene's obstacles
/// and `moving_bodies` (PlanningProblem::moving_bodies). Inner times stay δ apart.
RetimeRepair repair_retimed(const Scene& scene, int task, const PlannerParameters& parameters, const BasePointTrajectory& bp,
                            const RetimeRepairOptions& options = {}, std::vector<Obstacle> moving_bodies = {});

}  // namespace tvplan
