// A DKP result as a Solution (planner/solve.h): one conversion for `tvplan plan --planner dkp`
// and for team members planned by DKP (issue 15), so both are sampled, given efforts and
// verified the same way.
#include "dkp/dkp.h"
#include "dynamics/dynamics.h"
#include "planner/solve.h"
#include "verify/verify.h"

namespace tvplan {

namespace {

PlanStatus plan_status(DkpStatus status) {
  switch (status) {
    case DkpStatus::Solved: return PlanStatus::Solved;
    case DkpStatus::ProvenInfeasible: return PlanStatus::InvalidStart;
    case DkpStatus::Exhausted:
    case DkpStatus::IterationLimit: return PlanStatus::NotSolved;
    case DkpStatus::Stopped: return PlanStatus::TimeLimit;
  }
  return PlanStatus::NotSolved;
}

}  // namespace

Solution dkp_solution(const Scene& scene, int task_index, const DkpOptions& options, const DkpResult& result,
                      double sample_dt) {
  const Task& task = scene.tasks.at(static_cast<size_t>(task_index));
  const RobotModel& robot = scene.robots.at(static_cast<size_t>(task.robot));
  Solution s;
  s.plan.status = plan_status(result.status);
  s.plan.message = result.message;
  s.plan.statistics.iterations = result.statistics.iterations;
  s.plan.statistics.wall_seconds = result.statistics.wall_seconds;
  if (result.status != DkpStatus::Solved) return s;
  std::shared_ptr<const Trajectory> trajectory = make_dkp_trajectory(robot, task, result.robot, result.pieces);
  s.plan.trajectory = trajectory;
  s.plan.base_points = trajectory->base_points();
  s.samples = sample_trajectory(*trajectory, sample_dt);
  add_efforts(robot, scene.gravity, s.samples);
  VerifyOptions v;
  v.precision = options.precision;
  v.trajectory_type = trajectory->type();
  v.moving_bodies = options.moving_bodies;
  v.termination = options.termination;
  s.verification = verify_trajectory(scene, task_index, s.samples, v);
  s.verified = true;
  return s;
}

}  // namespace tvplan
