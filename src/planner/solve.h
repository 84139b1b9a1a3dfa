// tvplan — one call from a planning problem to a verified trajectory.
//
// solve() builds the raters (one per planning thread) from the problem and the one set of
// parameters it is given, runs the search of chapter 8 (plan(), planner.h), samples the exact
// trajectory, computes the efforts by Newton–Euler (section 6.2) and re-checks the samples
// independently (verify_trajectory, verify.h). A Solution is "solved" only when the search
// says so and the re-check agrees.
//
// The example in planner.h shows a whole call.
//
// "No trajectory found" is a status (PlanResult::status), never an exception; an inconsistent
// problem (task index, parameters out of range) raises InputError.
#pragma once

#include <vector>

#include "initial_path/initial_path.h"
#include "model/model.h"
#include "planner/planner.h"
#include "rating/rating.h"
#include "trajectory/trajectory.h"
#include "verify/doomed.h"
#include "verify/verify.h"

namespace tvplan {

/// What to plan: one task of a scene, among the scene's obstacles and further moving bodies.
struct PlanningProblem {
  const Scene* scene = nullptr;  ///< not owned; must outlive solve()
  int task = 0;                  ///< index into Scene::tasks
  /// Bodies to avoid besides the scene's obstacles, with poses from code and a speed bound σ:
  /// e.g. another robot following its planned trajectory (robot_as_moving_bodies,
  /// moving_bodies/moving_bodies.h) or standing still (robot_at_rest_bodies). The search and
  /// the verification treat them exactly like obstacles moving by formula.
  std::vector<Obstacle> moving_bodies;
};

/// The most samples a solution may have ((t_goal − t_start)/sample_dt + 1): a million samples
/// of a 7-joint arm with efforts hold about 400 MB. solve() refuses more before planning.
constexpr double kMaxSolutionSamples = 1e6;

/// How to plan it.
struct SolveOptions {
  /// Table 8.1. The search, every rater (precision p) and the verification read these and
  /// nothing else: Scene::parameters is only where a scene file's values come from.
  PlannerParameters parameters;
  /// The search's extensions, progress callback and termination condition. helper_raters is
  /// filled by solve() (one per thread beyond the first) and must be left empty. The
  /// termination condition (with parameters.time_limit, counted from the call) also bounds
  /// the re-check: once it says stop, the re-check is skipped, and a re-check it stops half-way
  /// ends with a "not verified" violation; once its flag is set (terminate(), a signal), the
  /// samples are skipped too. Sampling is bounded by kMaxSolutionSamples.
  PlanOptions search;
  int threads = 1;          ///< planning threads; the result does not depend on it
  double sample_dt = 0.01;  ///< [s] spacing of Solution::samples, which the verification checks
  /// Where the search starts when search.initial is empty (initial_path/initial_path.h): the
  /// dissertation's straight line, or a path among the static obstacles for two-dimensional
  /// robots (issue 15; team plans use it by default, TeamOptions::initial).
  InitialTrajectory initial = InitialTrajectory::Straight;
  /// The proof tried when the search ends unsolved (verify/doomed.h): its bounds of work.
  DoomedOptions doomed;
  /// Leave a solved plan sampled but not yet re-checked (Solution::verification_pending), for
  /// a caller that goes on from the mandatory ratings at zero and re-checks only what it
  /// returns: the optimisation (issue 17 item 4: "it runs after the mandatory ratings reach
  /// zero"), which re-checks its best and, where it keeps the plan, finishes the plan's own
  /// re-check with verify_solution(). A plan not solved is re-checked at once as always.
  bool defer_verification = false;
};

/// The outcome: the search's result, the samples that are its output, and their re-check.
struct Solution {
  PlanResult plan;                ///< status, base points, exact trajectory, ratings, statistics
  SampledTrajectory samples;      ///< every sample_dt with efforts; empty when start or goal is invalid
  VerifyResult verification;      ///< independent re-check of `samples` (verified = false when empty)
  bool verified = false;          ///< the re-check ran (a trajectory was returned)
  /// The termination condition said stop before the re-check (a time limit or
  /// PlanOptions::termination): `verification` is empty, and so is `samples` if its flag was set.
  bool verification_skipped = false;
  /// SolveOptions::defer_verification: the plan is solved and sampled with efforts, and its
  /// re-check is left to the caller (verify_solution). solved() is false until then.
  bool verification_pending = false;
  RatingStatistics rating;        ///< the raters' counters, all threads together
  int threads = 1;                ///< planning threads used
  double plan_cpu_seconds = 0;    ///< [s] processor time of the search, all threads (std::clock)
  double verify_seconds = 0;      ///< [s] wall time of sampling, efforts and the re-check
  /// [s] processor time of sampling the plan with efforts (std::clock; what rating another
  /// trajectory of the task on the output's samples costs: optimise() budgets with it)
  double sample_cpu_seconds = 0;
  /// When the search ends unsolved (NotSolved, TimeLimit): whether the task is proven to have no
  /// solution because its start or goal is doomed (verify/doomed.h). Not tried otherwise.
  DoomedTask doomed;
  /// What the space-time warm start did (InitialTrajectory::SpaceTimePath; zero otherwise).
  SpaceTimePathStatistics space_time_path;
  /// The search found a solution (Def. 8.5) and the independent re-check confirms it.
  bool solved() const { return plan.status == PlanStatus::Solved && verified && verification.ok; }
};

/// Plans problem.task (chapter 8) and verifies the result. Deterministic for a given
/// options.parameters.seed, except where the termination condition cuts the search. A start
/// or goal the search refuses (InvalidStart, InvalidGoal) gets what is not free while resting
/// there (rest_collision: the pair, the time) appended to PlanResult::message.
/// Throws InputError for a task index or parameters out of range, or for more samples than
/// kMaxSolutionSamples.
Solution solve(const PlanningProblem& problem, const SolveOptions& options);

/// The independent re-check of `solution.samples` (sampled first if empty) as solve() makes
/// it, bounded by `stop`: sets verified, verification, verification_skipped and adds to
/// verify_seconds; clears verification_pending. For a solution solve() left pending.
void verify_solution(const PlanningProblem& problem, const SolveOptions& options, const TerminationCondition& stop,
                     Solution& solution);

/// One word for a solution: "solved", "unsolved (verification failed)", "time limit (not
/// verified)", "solved (re-check pending)" (SolveOptions::defer_verification), "infeasible: the
/// start is doomed (…)" (Solution::doomed), or the search's status.
std::string status_text(const Solution& solution);

}  // namespace tvplan
