// tvplan — the planner of chapter 8: a local search on base-point trajectories.
//
// From the trivial trajectory (start and goal), the planner repeatedly takes the worst-rated
// section and moves its base points (8.2.1), adds (8.2.2) or deletes (8.2.3) base points —
// each accepted only if the trajectory becomes ε-smaller (Def. 8.4) — and, in a local minimum,
// moves a section at random (8.2.4), until the rating is zero (Def. 8.5) or max_random random
// moves are used up (8.3). It searches with approximate safety distances and validates a zero
// rating with exact ones (3.3). The operations are in move_section.h, add_section.h and
// random_section.h; SearchContext (search_context.h) is what they share.
//
// "No path found" and "time is up" are statuses, never exceptions. Bad input (an inconsistent
// task or out-of-range parameters) raises InputError.
//
// Most callers want one call from a problem to a verified trajectory, solve() in solve.h: it
// builds the raters for every thread from one set of parameters, runs plan() below, samples
// the trajectory with efforts and re-checks it independently.
//
//   #include "planner/solve.h"
//   Scene scene = load_scene("scenes/demo.xml");                 // io/io.h
//   PlanningProblem problem{&scene, /*task=*/0, /*moving_bodies=*/{}};
//   SolveOptions options;
//   options.parameters = scene.parameters;                       // Table 8.1, read by every part
//   options.threads = 2;                                         // changes the wall time only
//   options.search.termination = TerminationCondition::after(10.0);  // and/or ::flag(...)
//   Solution s = solve(problem, options);
//   if (s.solved()) write_trajectory_csv(std::cout, scene.robots[0], s.samples);
//   else std::cerr << status_text(s) << " " << s.plan.message << "\n";
//
// plan() itself is the search alone, for callers that bring their own SectionRater (tests
// with an analytic rater, benchmarks).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/model.h"
#include "planner/termination.h"
#include "rating/rating.h"
#include "trajectory/trajectory.h"

namespace tvplan {

enum class PlanStatus {
  Solved,       ///< the rating is zero (Def. 8.5), validated with exact safety distances
  NotSolved,    ///< more random moves would be needed than max_random allows (8.3); best trajectory returned
  TimeLimit,    ///< parameters.time_limit elapsed or PlanOptions::termination said stop; best trajectory so far returned
  InvalidStart, ///< the start is outside the limits, or resting there violates a mandatory constraint
  InvalidGoal,  ///< the same for the goal
};
const char* to_string(PlanStatus status);

/// What the planner reports periodically while it runs (for the command line's progress line).
struct PlanProgress {
  double elapsed = 0;         ///< [s] wall-clock time since plan() started
  int base_points = 0;        ///< base points of the current trajectory
  double worst_rating = 0;    ///< largest extended section rating of the current trajectory
  long long moves = 0;        ///< accepted base-point moves so far
  bool exact_safety = false;  ///< whether the search has switched to exact safety distances
  long long restarts = 0;     ///< searches started again in the other order (PlanOptions::restart_other_order)
};
using ProgressCallback = std::function<void(const PlanProgress&)>;

/// An optimisation rating (section 8.1, Def. 8.3): ≥ 0 per section, larger is better. It is
/// only considered once every mandatory rating is zero; the planner then keeps improving until
/// every section's weighted sum reaches −c_o (PlannerParameters::zero, which must be < 0 for
/// optimisation ratings to matter at all).
class OptimisationRater {
 public:
  virtual ~OptimisationRater() = default;
  virtual double rate_section(const Trajectory& trajectory, int section) = 0;
};
struct OptimisationTerm {
  OptimisationRater* rater = nullptr; ///< not owned; must outlive plan()
  double factor = 1;                  ///< f_j ≥ 0
  double exponent = 1;                ///< e_j ≥ 0
};

/// Options beyond Table 8.1 (all optional). Each extension of the dissertation's search says
/// which setting gives the dissertation's rule; those marked "no decision" change only speed.
struct PlanOptions {
  const ProgressCallback* progress = nullptr; ///< called every progress_interval and once at the end
  double progress_interval = 1.0;             ///< [s] wall clock
  /// Stops the search (status TimeLimit, best trajectory so far), in addition to
  /// PlannerParameters::time_limit. May be shared with other plans and threads.
  TerminationCondition termination;
  /// A deterministic budget (issue 16, the base-point study): once the planTrajectory loop has
  /// run this many rounds (PlanStatistics::iterations), the search gives up as when max_random is
  /// spent (status NotSolved, best trajectory, iteration_budget_spent set). Unlike a time limit
  /// the outcome repeats on any machine and load, and on any number of threads (rounds are
  /// counted on the planning thread). 0: no budget, the dissertation's rule.
  long long max_iterations = 0;
  /// A second deterministic budget, of work rather than rounds: once PlanStatistics::
  /// sections_rated has reached it at the start of a round, the search gives up as at
  /// max_iterations (iteration_budget_spent set). A round among many moving bodies may rate
  /// hundreds of sections, so rounds alone leave a plan's cost to the wall-clock cap (issue 15,
  /// bench-teams). Counted by the planning thread's rater: the same on any load; use one
  /// planning thread where it must repeat exactly. 0: none.
  long long max_section_ratings = 0;
  std::vector<OptimisationTerm> optimisation; ///< optimisation ratings (none by default)
  /// ρ of the step-size reduction near the optimum (8.3) [rating units]: while the worst rating
  /// r (minus c_o) is below ρ, each step λ becomes λ·log_{1+ρ}(1 + r). The dissertation used the
  /// numerical value of λ as ρ; 0 disables the reduction.
  double step_reduction_threshold = 0.01;
  /// moveSection (8.2.1): when no move at λ' is ε-smaller, try the list again at 2λ', 4λ', …
  /// up to 2^step_escalations·λ'. A collision rating flat where a link's parent collides (7.4)
  /// often needs more than one step to clear an obstacle. 0: the dissertation's rule.
  int step_escalations = 3;
  /// moveSection (8.2.1), first improvement: a tuple whose steps were accepted starts its next
  /// steps in the same scan at half its last accepted step, and at λ' only if that is not
  /// ε-smaller (move_section.cpp, step_tuple). false: the dissertation's λ' every time.
  bool step_memory = true;
  /// With helper threads: a thread whose moved trajectory of a batch rated ahead is done first
  /// helps rate the sections of the earlier ones still in their full phase, and only then takes
  /// the next move of the list (SectionShare). No decision. false: it takes the next move.
  bool share_sections = true;
  /// Reduce ε near the optimum with the factor of λ (not below 10⁻³ε). false: the fixed ε of 8.1.
  bool reduce_epsilon = true;
  /// Branch and bound: a moved section's collision rating stops once it shows the move cannot
  /// be ε-smaller (Def. 8.4). No decision. false rates every moved section fully.
  bool bounded_ratings = true;
  /// A moved section's collision rating takes the test outcomes of links the move leaves alone
  /// from the rating before the move (RatingBound::precedent). No decision.
  bool take_from_precedent = true;
  /// A moved section is first probed where bounded ratings of it were last cut, as well as
  /// where it was worst (RejectionInstants, issue 21). No decision.
  bool probe_rejection_instants = true;
  /// addSection (8.2.2) tries the section's worst-rated instant before its middle. false: the
  /// middle only.
  bool add_at_worst_instant = true;
  /// When move, add and delete all fail (8.3), go on once with the move list in the other order
  /// (bottom-up ⇄ top-down) before a random move or giving up. false: the dissertation's rule.
  bool switch_order_on_stall = true;
  /// When the search gives up (8.3), run it again from the trivial trajectory with the move list
  /// in the other order (not for best search). The time limit covers all runs; the result is
  /// the first solution or the best trajectory of any. false: the dissertation's single search.
  bool restart_other_order = true;
  /// With restart_other_order, the most restarts of a randomised search (max_random > 0 or a
  /// random start), alternating the order and going on with the random stream. A search without
  /// randomness restarts once only: another restart would repeat a search already made.
  int max_restarts = 7;
  /// When the search has given up and every restart is used, explore globally instead of
  /// returning NotSolved: a space-time tree over (q, t) rated by the same SectionRater proposes
  /// base points, from which the search goes on (explore.h, issue 21 item 1). Only turns "not
  /// solved" into another search. false: give up as before.
  bool explore_on_stall = true;
  /// With explore_on_stall, the most explorations (each a new tree) in one plan().
  int max_explorations = 4;
  /// Edges one exploration may rate before it gives up (ExploreLimits::max_edges).
  int explore_edges = 1500;
  /// Raters for helper threads (not owned; each for the same scene and task as the planner's own
  /// and used by one thread only). moveSection rates the first steps of later tuples ahead on
  /// them, and the sections of one trajectory and the random set are shared. No decision.
  /// Needs bounded_ratings and no optimisation ratings; otherwise the search stays sequential.
  std::vector<SectionRater*> helper_raters;
  /// Where the search starts instead of the trivial start→goal trajectory (issue 17: a goal-time
  /// search reuses the trajectory of an earlier attempt, see arrival/arrival.h). Its first and
  /// last base points must be the task's start and goal, its times spaced by δ. Empty: the
  /// dissertation's trivial trajectory. One that is not usable is refused (PlanResult::initial_refused).
  BasePointTrajectory initial;
};

/// The collision tests of bounded ratings (rate_bounded: moved trajectories and the random set)
/// by phase: where a moved trajectory's tests go (issue 21, the sliding door). Ratings without
/// a bound (the first trajectory, addSection, deleteSection, validation) are in none of them.
struct BoundedRatingTests {
  long long probes = 0;          ///< hint paths to the worst instants of the trajectory moved from
  long long instant_probes = 0;  ///< hint paths to where ratings were last cut (RejectionInstants)
  long long rejected = 0;        ///< full phase of trajectories that came out partial (rejected or cancelled)
  long long complete = 0;        ///< full phase of trajectories rated completely
};

/// Counters of one planning run.
struct PlanStatistics {
  long long iterations = 0;      ///< rounds of the planTrajectory loop
  bool iteration_budget_spent = false;  ///< the search gave up at PlanOptions::max_iterations
  long long moves = 0;           ///< accepted base-point moves (each step of a doubling sequence counts)
  long long move_attempts = 0;   ///< moved trajectories generated and rated
  long long adds = 0;            ///< accepted addSection operations
  long long deletes = 0;         ///< accepted deleteSection operations
  long long random_moves = 0;    ///< randomised section movements made
  long long sections_rated = 0;  ///< calls of SectionRater::rate_section
  long long rating_cache_hits = 0; ///< section ratings taken from the cache instead (same motion rated before)
  long long ratings_cut = 0;     ///< of sections_rated: stopped early by their bound (bounded_ratings)
  long long instant_probes = 0;  ///< of sections_rated: probes where a rating was last cut (probe_rejection_instants)
  long long instant_rejections = 0;  ///< of instant_probes: those that rejected their move
  long long speculative_ratings = 0; ///< moved trajectories rated ahead by helper threads (helper_raters)
  /// Of the moved trajectories begun ahead of the scan: those thrown away unused — cancelled
  /// because an earlier one was accepted, or rated but cleared when the anchor moved.
  long long speculative_dropped = 0;
  long long shared_sections = 0;  ///< sections of a moved trajectory rated by another thread of its batch (SectionShare)
  BoundedRatingTests bounded_tests;  ///< collision tests of bounded ratings by phase
  long long restarts = 0;        ///< searches started again from the trivial trajectory (restart_other_order, max_restarts)
  long long order_switches = 0;  ///< stalls met by switching the move list's order (switch_order_on_stall)
  long long validations = 0;     ///< re-ratings of a zero trajectory with exact safety distances
  long long explorations = 0;    ///< space-time trees grown after the search gave up (explore_on_stall)
  long long explorations_found = 0; ///< of explorations: those that reached the goal and gave the search base points
  long long exploration_edges = 0;  ///< edges the explorations rated
  long long explorations_proposed = 0;  ///< of explorations: those that did not reach the goal and proposed base points (ExploreOutcome::proposal)
  double wall_seconds = 0;       ///< [s]
};

struct PlanResult {
  PlanStatus status = PlanStatus::NotSolved;
  std::string message;                       ///< why, for InvalidStart / InvalidGoal; empty otherwise
  BasePointTrajectory base_points;           ///< the solution, or the best trajectory found
  std::shared_ptr<const Trajectory> trajectory; ///< the exact trajectory generated from base_points
  std::vector<SectionRating> section_ratings;   ///< per section, with `safety_distances`
  std::vector<double> section_values;        ///< extended rating R^e_i per section (Def. 8.3)
  std::vector<double> rating;                ///< the global rating: sorted sequence of R^e_i ≠ c_o; empty ⇔ zero
  double worst_rating = 0;                   ///< rating.front(), or c_o when zero
  SafetyDistances safety_distances = SafetyDistances::Approximate; ///< the mode section_ratings were made with
  bool exact_safety_needed = false;          ///< the approximate solution failed exact validation (3.3)
  /// Why PlanOptions::initial was refused and the search began from the trivial trajectory
  /// instead (its ends are not the task's, or its times are not δ apart); empty when it was used
  /// or none was given. The summary reports it, so that a refused start is never silent.
  std::string initial_refused;
  PlanStatistics statistics;
};

/// Plans task `task` of `scene` (chapter 8). `rater` rates sections of trajectories of the task's
/// robot (normally make_section_rater(scene, task)); `parameters` are usually scene.parameters.
/// Deterministic for a given seed, except where the time limit or PlanOptions::termination cuts
/// the search.
/// Throws InputError if the task or the parameters are inconsistent (sizes, times, ε ≤ 0, …).
PlanResult plan(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& parameters,
                const ProgressCallback* progress = nullptr);

/// The rest the planner rates at the start (at_start) or the goal before it searches (section
/// 4.5): δ, at most half the task, from t_start or up to t_goal, as {ta, tb} [s]. Resting there
/// must be free: `tvplan check` and solve()'s refusals test the same interval
/// (rest_collision, rating/collision_rating.h).
std::pair<double, double> rest_interval(const Task& task, const PlannerParameters& parameters, bool at_start);
PlanResult plan(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& parameters,
                const PlanOptions& options);

/// Throws InputError naming the first parameter out of its range (Table 8.1).
void validate_parameters(const PlannerParameters& parameters);

}  // namespace tvplan
