#include "planner/solve.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "initial_path/initial_path.h"
#include "kinematics/kinematics.h"
#include "rating/collision_rating.h"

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

/// Refuses a sample spacing that would give more than kMaxSolutionSamples samples.
void check_sample_count(const PlanningProblem& problem, const Task& task, double dt) {
  const double span = task.t_goal - task.t_start;
  if (!(dt > 0) || !std::isfinite(dt))
    throw InputError(problem.scene->source_file, 0, "sample spacing must be a positive number of seconds");
  const double samples = span / dt + 1;
  if (samples > kMaxSolutionSamples) {
    std::ostringstream s;
    s << "task '" << task.name << "': sample spacing " << dt << " s over " << span << " s gives " << samples
      << " samples, more than the limit of " << kMaxSolutionSamples << " (raise the spacing, e.g. --dt "
      << span / (kMaxSolutionSamples - 1) << ")";
    throw InputError(problem.scene->source_file, task.source_line, s.str());
  }
}

/// For a start or goal the search refused: what is not free while the robot rests there, by
/// the rating's own criterion (rest_collision: what touches, or comes closer than the rating
/// resolves), with the time; empty when nothing is (e.g. a torque limit refused it).
std::string what_blocks_rest(const PlanningProblem& problem, const SolveOptions& options, bool at_start) {
  const Scene& scene = *problem.scene;
  const Task& task = scene.tasks[static_cast<size_t>(problem.task)];
  const CollisionWorld world = make_collision_world(scene, task.robot, problem.moving_bodies);
  CollisionRatingData data = make_collision_rating_data(world);
  const auto [ta, tb] = rest_interval(task, options.parameters, at_start);
  const SectionCollision c = rest_collision(world, data, at_start ? task.q_start : task.q_goal, ta, tb,
                                            options.parameters.precision);
  switch (c.status) {
    case SectionCollision::Status::Free: return "";
    case SectionCollision::Status::Collision:
    case SectionCollision::Status::TooClose: return c.message;
  }
  return "";
}

/// Samples the trajectory and adds the efforts: the run's output even when the deadline has
/// passed (bounded by kMaxSolutionSamples), but not once `stop`'s flag is set. False if skipped.
bool sample_solution(const PlanningProblem& problem, const SolveOptions& options, const TerminationCondition& stop,
                     Solution& solution) {
  const Scene& scene = *problem.scene;
  const Task& task = scene.tasks[static_cast<size_t>(problem.task)];
  if (stop.flagged()) return false;
  const std::clock_t cpu0 = std::clock();
  solution.samples = sample_trajectory(*solution.plan.trajectory, options.sample_dt);
  if (stop.flagged()) return false;
  add_efforts(scene.robots[static_cast<size_t>(task.robot)], scene.gravity, solution.samples);
  solution.sample_cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return true;
}

/// Re-checks the samples (section 3.3's exact safety distances, dense torque samples); skipped
/// once `stop` says stop. False if skipped.
bool recheck_samples(const PlanningProblem& problem, const SolveOptions& options, const TerminationCondition& stop,
                     Solution& solution) {
  if (stop()) return false;
  VerifyOptions verify;
  verify.precision = options.parameters.precision;
  verify.trajectory_type = options.parameters.trajectory_type;
  verify.moving_bodies = problem.moving_bodies;
  verify.termination = stop;  // a re-check cut short is a Budget violation: not solved
  solution.verification = verify_trajectory(*problem.scene, problem.task, solution.samples, verify);
  return true;
}

/// Whether the re-check ran; if not, the solution says so (and drops samples a flag cut short).
void record_recheck(bool ran, const TerminationCondition& stop, Solution& solution) {
  solution.verified = ran;
  solution.verification_pending = false;
  if (!ran) {
    solution.verification_skipped = true;
    if (stop.flagged()) solution.samples = SampledTrajectory{};
    solution.verification = VerifyResult{};
  }
}

}  // namespace

Solution solve(const PlanningProblem& problem, const SolveOptions& options) {
  const Task& task = checked_task(problem);
  const Scene& scene = *problem.scene;
  validate_parameters(options.parameters);
  check_sample_count(problem, task, options.sample_dt);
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
  // What the search stops at also stops what follows it.
  const TerminationCondition stop = TerminationCondition::either(
      options.search.termination, TerminationCondition::after(options.parameters.time_limit));
  const std::clock_t cpu0 = std::clock();
  if (options.initial == InitialTrajectory::SpaceTimePath && search.initial.points.empty())
    search.initial = space_time_path_initial(scene, problem.task, options.parameters, problem.moving_bodies,
                                             &solution.space_time_path);  // counted in plan_cpu_seconds
  if (options.initial != InitialTrajectory::Straight && search.initial.points.empty())
    search.initial = static_path_initial(scene, problem.task, options.parameters);  // counted in plan_cpu_seconds
  solution.plan = plan(scene, problem.task, *raters.front(), options.parameters, search);
  solution.plan_cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  for (const auto& r : raters) solution.rating.add(r->statistics());
  if (solution.plan.status == PlanStatus::InvalidStart || solution.plan.status == PlanStatus::InvalidGoal) {
    // Name what collides: the search's rating says only how much (issue 19: refusals name things).
    const std::string what = what_blocks_rest(problem, options, solution.plan.status == PlanStatus::InvalidStart);
    if (!what.empty()) solution.plan.message += "; " + what;
    return solution;
  }
  if (!solution.plan.trajectory) return solution;
  // Not solved: perhaps it cannot be (issue 21 item 1). The search's decisions are made already.
  if ((solution.plan.status == PlanStatus::NotSolved || solution.plan.status == PlanStatus::TimeLimit) && !stop.flagged())
    solution.doomed = doomed_task(scene, task, options.doomed);

  // The planner's own verdict is checked again from the samples alone; a disagreement makes
  // the run unsolved. A caller that re-checks what it returns may take the re-check over.
  const auto t0 = std::chrono::steady_clock::now();
  const bool sampled = sample_solution(problem, options, stop, solution);
  if (sampled && options.defer_verification && solution.plan.status == PlanStatus::Solved) {
    solution.verification_pending = true;
  } else {
    record_recheck(sampled && recheck_samples(problem, options, stop, solution), stop, solution);
  }
  solution.verify_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return solution;
}

void verify_solution(const PlanningProblem& problem, const SolveOptions& options, const TerminationCondition& stop,
                     Solution& solution) {
  checked_task(problem);
  if (!solution.plan.trajectory) throw InputError("verify_solution(): the solution has no trajectory");
  const auto t0 = std::chrono::steady_clock::now();
  const bool sampled = !solution.samples.t.empty() || sample_solution(problem, options, stop, solution);
  record_recheck(sampled && recheck_samples(problem, options, stop, solution), stop, solution);
  solution.verify_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string status_text(const Solution& solution) {
  if (solution.solved()) return "solved";
  if (solution.doomed.proof.proven) return "infeasible: " + solution.doomed.message;
  if (solution.verification_skipped) return "time limit (not verified)";
  if (solution.verification_pending) return "solved (re-check pending)";
  if (solution.plan.status == PlanStatus::Solved) return "unsolved (verification failed)";
  return to_string(solution.plan.status);
}

}  // namespace tvplan
