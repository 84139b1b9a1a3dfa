// tvplan — optimisation once the trajectory is feasible (issue 17, item 4; dissertation ch. 6,
// lines 3896–4011: energy, even-load, time and length ratings; the extended rating and zero
// relation of Def. 8.3–8.5, lines 5220–5584).
//
// The dissertation rates optimisation criteria only once every mandatory rating is zero and
// searches on until they reach the optimisation bound c_o. optimise() does that as a phase of
// its own after solve(): first global moves (the corner paths from start to goal that move
// groups of dimensions one after another, ranked on coarse samples, the best feasible taken),
// then a first-improvement local search on the base points of the feasible
// solution (move one coordinate of an inner base point by ±λ, shift its time by ±λ_t, delete it,
// insert one in a section's middle — or, for `time`, the goal configuration there), halving λ
// when a whole pass improves nothing. A candidate is taken only if the weighted criterion falls
// and every section's mandatory ratings (collision with exact safety distances, torque,
// limits) are zero; the best is sampled and re-checked (verify_trajectory), and if that fails
// the feasible input is kept. A corner path is taken on the coarse samples' criterion; on the
// output's samples it is rated only when the local search goes on from it, else on the
// re-check's (the same samples, made once), and kept only if lower there than the input.
// It never returns a trajectory worse or less feasible than it got.
//
// Criteria, each computed from the samples with Newton–Euler efforts, with the bound b it
// cannot go below (the search stops when every weighted criterion has reached its bound):
//   energy     ∫ Σ_j |τ_j·q̇_j| dt [J], the joints' mechanical work (motors without
//              recuperation); b = 0. (Ch. 6 rates Σ|τ_j|/θ_j per section; with gravity that is
//              never zero, which is why the text needs a bound; the work is what a cell pays.)
//   time       when the robot reaches the goal and stays there, after the start [s] (ch. 6's
//              time rating: arrive early, rest in the last section); b = arrival_lower_bound.
//   length     Σ_d ∫ |q̇_d| dt, configuration-space path length [rad + m]; b = Σ_d |q_goal − q_start|.
//   even-load  Σ_i |r̂_i − mean r̂| / m, r̂_i = max over section i of Σ_j |τ_j|/θ_j (ch. 6); b = 0.
//   clearance  the time [s] some link is within the requested distance of an obstacle or
//              itself (pairs_within_distance at every sample); b = 0.
// The weighted criterion is Σ_k w_k (c_k − b_k)/(c_k⁰ − b_k) over the criteria (c_k⁰ at the
// start), 1 at the start and 0 when every criterion is at its bound.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "planner/solve.h"

namespace tvplan {

enum class Criterion { Energy, Time, Length, EvenLoad, Clearance };
const char* to_string(Criterion c);
/// "energy", "time", "length", "even-load", "clearance"; throws InputError for another word.
Criterion criterion_from_string(const std::string& word);

struct WeightedCriterion {
  Criterion criterion = Criterion::Energy;
  double weight = 1;  ///< w_k > 0
};

/// Parses "energy", "energy:2,length:1" (criterion[:weight], comma separated); throws InputError.
std::vector<WeightedCriterion> parse_criteria(const std::string& text);

/// The joints' work over a sampled trajectory with efforts, joint by joint [J]: `absolute` is
/// ∫ |τ_j·q̇_j| dt (the energy criterion: motors without recuperation), `net` is ∫ τ_j·q̇_j dt.
/// Trapezoidal rule over the sample intervals; a joint moves at a·q̇ of its dimension.
struct JointWork {
  std::vector<double> absolute, net;
};
JointWork joint_work(const RobotModel& robot, const SampledTrajectory& s);

struct OptimiseOptions {
  std::vector<WeightedCriterion> criteria;
  double budget = 1;           ///< [s] wall time of the search (the re-check comes on top)
  /// [s] processor time (std::clock, from the call) of the search as well; infinite: none
  double cpu_budget = std::numeric_limits<double>::infinity();
  double clearance = 0.05;     ///< [m] the distance `clearance` asks for
  double bound = 0;            ///< stop when the weighted criterion is ≤ this (0: every criterion at its bound)
  double min_step_fraction = 1.0 / 64;  ///< λ is halved down to this fraction of Table 8.1's step
  TerminationCondition termination = TerminationCondition::never();
  bool keep_history = false;   ///< keep every accepted base-point trajectory (tests)
  long long max_candidates = -1;  ///< stop after this many candidates (< 0: no limit; deterministic tests)
  /// Probe the rating on a few instants' bisection paths before the full rating of a candidate
  /// (a collision found there refuses it at a fraction of the cost; off: tests compare)
  bool probe = true;
};

struct OptimiseResult {
  Solution solution;                   ///< the best feasible solution (the input if nothing better)
  std::vector<double> before, after;   ///< per criterion, raw values (units above)
  double weighted_before = 1, weighted_after = 1;
  long long candidates = 0;            ///< base-point trajectories generated
  long long rated = 0;                 ///< of those rated for feasibility (the criterion fell)
  long long infeasible = 0;            ///< of those refused: a mandatory rating was not zero
  long long probed_out = 0;            ///< of those, refused by a probe (OptimiseOptions::probe)
  long long accepted = 0;
  long long global_accepted = 0;       ///< of those accepted, corner paths (global moves)
  std::string stopped_by;              ///< "bound", "budget", "candidates", "no improvement", "termination"
  double seconds = 0;                  ///< [s] search and re-check (with the plan's, if it was pending and kept)
  double search_seconds = 0;           ///< [s] the search alone (wall)
  /// [s] processor time (std::clock, as Solution::plan_cpu_seconds): the search alone (what
  /// "within 2x the planning time" compares with plan_cpu_seconds), and with the re-check.
  double search_cpu_seconds = 0, cpu_seconds = 0;
  bool reverted = false;               ///< the best failed the re-check and the input was kept
  /// The corner path taken on the coarse samples was not lower than the input on the output's
  /// samples, so the search went on from the input, or (found by the re-check's samples) the
  /// input was kept.
  bool not_lower = false;
  std::vector<BasePointTrajectory> history;  ///< with keep_history
};

/// The criteria's raw values for samples with efforts (and base points for even-load).
std::vector<double> criterion_values(const Scene& scene, int task, const std::vector<Obstacle>& moving_bodies,
                                     const SampledTrajectory& samples, const BasePointTrajectory& base_points,
                                     const std::vector<WeightedCriterion>& criteria, double clearance);

/// Optimises `feasible` (a solved Solution of problem.task, whose task holds the goal time as
/// planned) under `options`. `feasible` may be solved with its re-check still pending
/// (SolveOptions::defer_verification): the search starts from the mandatory ratings at zero, and
/// the result's re-check is then the only one, of the best if it passes, else of the plan.
/// Throws InputError if `feasible` is not solved or no criterion is given.
/// `fixed_times`: base-point times the search must not move or delete (vias).
OptimiseResult optimise(const PlanningProblem& problem, const SolveOptions& solve_options, const Solution& feasible,
                        const OptimiseOptions& options, const std::vector<double>& fixed_times = {});

}  // namespace tvplan
