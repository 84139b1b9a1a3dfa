#include "planner/solve.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <memory>
#include <string>

#include "dynamics/dynamics.h"

namespace tvplan {

namespace {

const Task& checked_task(const PlanningProblem& problem) {
  if (!problem.scene) throw InputError("planning problem: no scene");
  const Scene& scene = *problem.scene;
  if (problem.task < 0 || problem.task >= static_cast<int>(scene.tasks.size()))
    throw InputError(scene.source_file, 0,
                     "task " + std::to_string(problem.task) + ": the scene has " + std::to_string(scene.tasks.size()) +
                         " task(s)");
  return scene.tasks[static_cast<size_t>(problem.task)];
}

}  // namespace

Solution solve(const PlanningProblem& problem, const SolveOptions& options) {
  const Task& task = checked_task(problem);
  const Scene& scene = *problem.scene;
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  validate_parameters(options.parameters);
  if (!options.search.helper_raters.empty()) throw InputError("solve(): SolveOptions::search.helper_raters must be empty");

  Solution solution;
  solution.threads = std::max(1, options.threads);
  // One rater per planning thread, all from the same parameters (PlanOptions::helper_raters).
  std::vector<std::unique_ptr<SectionRater>> raters;
  PlanOptions search = options.search;
  for (int i = 0; i < solution.threads; ++i) {
    raters.push_back(make_section_rater(scene, problem.task, options.parameters, problem.moving_bodies));
    if (i > 0) search.helper_raters.push_back(raters.back().get());
  }
  const std::clock_t cpu0 = std::clock();
  solution.plan = plan(scene, problem.task, *raters.front(), options.parameters, search);
  solution.plan_cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  for (const auto& r : raters) solution.rating.add(r->statistics());
  if (!solution.plan.trajectory || solution.plan.status == PlanStatus::InvalidStart ||
      solution.plan.status == PlanStatus::InvalidGoal)
    return solution;

  // The planner's own verdict is checked again from the samples alone (section 3.3's exact
  // safety distances, dense torque samples); a disagreement makes the run unsolved.
  const auto t0 = std::chrono::steady_clock::now();
  solution.samples = sample_trajectory(*solution.plan.trajectory, options.sample_dt);
  add_efforts(robot, scene.gravity, solution.samples);
  solution.verification = verify_trajectory(scene, problem.task, solution.samples, options.parameters.precision,
                                              problem.moving_bodies);
  solution.verified = true;
  solution.verify_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return solution;
}

std::string status_text(const Solution& solution) {
  if (solution.solved()) return "solved";
  if (solution.plan.status == PlanStatus::Solved) return "unsolved (verification failed)";
  return to_string(solution.plan.status);
}

}  // namespace tvplan
