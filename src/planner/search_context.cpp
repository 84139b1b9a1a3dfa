// tvplan — SearchContext (see search_context.h).
#include "planner/search_context.h"

namespace tvplan {

namespace {

/// Whether configuration dimension j's primary joint is revolute (a dimension without a valid
/// primary joint counts as revolute).
bool primary_joint_revolute(const RobotModel& robot, int j) {
  const int pj = robot.dofs[j].primary_joint;
  if (pj < 0 || pj >= robot.num_joints()) return true;
  return is_rotational(robot.joints[pj].type);
}

}  // namespace

SearchContext::SearchContext(const RobotModel& robot_model, SectionRater& rater, const PlannerParameters& p,
                             const PlanOptions& plan_options, TerminationCondition termination,
                             ProgressReporter* progress)
    : robot(robot_model),
      parameters(p),
      options(plan_options),
      n(robot_model.num_dofs()),
      order(p, plan_options),
      evaluator(robot_model, rater, p, plan_options, std::move(termination), progress),
      random(p.seed),
      first(p.search != SearchStrategy::Best),
      list_order(p.search) {
  // Step sizes λ per configuration dimension, by the type of its primary joint (Table 8.1,
  // Table 9.1: degrees for revolute, the scene's length unit for prismatic dimensions).
  step.resize(n + 1);
  revolute.resize(n);
  for (int j = 0; j < n; ++j) {
    revolute[j] = primary_joint_revolute(robot, j);
    step[j] = revolute[j] ? p.step_size_revolute : p.step_size_prismatic;
  }
  step[n] = p.step_size_time;
}

}  // namespace tvplan
