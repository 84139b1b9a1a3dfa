// tvplan — the planner of chapter 8: a local search on base-point trajectories.
//
// Starting from the trivial trajectory (start and goal time configurations), the planner
// repeatedly picks the section with the worst rating and modifies it: moving its base points
// (8.2.1), adding base points (8.2.2), deleting base points (8.2.3) — each accepted only if
// the new trajectory is ε-smaller (Def. 8.4) — and, when stuck in a local minimum, a
// randomised section movement (8.2.4), until the rating is zero (Def. 8.5) or the allowed
// number of random moves is used up (8.3, planTrajectory).
//
// Ratings come from a SectionRater (rating/rating.h); the planner caches them per section and
// re-rates only the sections a change affects (Trajectory::affected_sections). It searches with
// approximate safety distances; once the rating is zero it re-rates every section with exact
// ones, and if that fails continues with exact ones from then on (section 3.3).
//
// Extensions beyond the dissertation are listed in PlanOptions; those that make it faster
// (bounded ratings, helper threads) change no decision of the search.
//
// "No path found" is a status, never an exception. Bad input (an inconsistent task or
// out-of-range parameters) raises InputError.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/model.h"
#include "rating/rating.h"
#include "trajectory/trajectory.h"

namespace tvplan {

enum class PlanStatus {
  Solved,       ///< the rating is zero (Def. 8.5), validated with exact safety distances
  NotSolved,    ///< more random moves would be needed than max_random allows (8.3); best trajectory returned
  TimeLimit,    ///< parameters.time_limit elapsed; best trajectory found so far returned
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

/// Options beyond Table 8.1 (all optional).
struct PlanOptions {
  const ProgressCallback* progress = nullptr; ///< called every progress_interval and once at the end
  double progress_interval = 1.0;             ///< [s] wall clock
  std::vector<OptimisationTerm> optimisation; ///< optimisation ratings (none by default)
  /// ρ of the step-size reduction near the optimum (section 8.3) [rating units]: while the worst
  /// section rating r (minus c_o) is below ρ, every step size λ is used as
  /// λ' = λ·log_{1+ρ}(1 + r). The dissertation used ρ = λ in its own units (degrees, mm), which
  /// in SI would tie a rating to an angle; we keep the rule and make the threshold explicit.
  /// 0 disables the reduction.
  double step_reduction_threshold = 0.01;
  /// Step escalation (our extension of moveSection, 8.2.1): when no move of a section at the
  /// step size λ' gives an ε-smaller trajectory, the move list is tried again with 2λ', then
  /// 4λ', … up to 2^step_escalations·λ'. The collision rating of 7.4 is the maximum over a
  /// section's instants of a sum that is flat wherever a link's parent collides (Ĉ_l = r_l + d),
  /// so a step of λ often only trades one colliding instant for another while 4λ–8λ clears the
  /// obstacle; the text itself notes that too short a step "may not be significant enough,
  /// since the new rating has to be epsilon better" (8.2.1). 0 gives the dissertation's rule.
  int step_escalations = 3;
  /// Reduce ε near the optimum with the same factor as λ (see step_reduction_threshold), not
  /// below 10⁻³ε (our extension, see planner.cpp epsilon_for). false gives the fixed ε of 8.1.
  bool reduce_epsilon = true;
  /// Branch and bound in moveSection (our extension): a moved section's collision rating stops
  /// as soon as its maximum so far shows that the move cannot be ε-smaller (Def. 8.4 rejects it
  /// whatever the exact values: a section reaching the worst rating it has to beat, or the
  /// largest ratings falling by too little for ε), starting at the instant where the section
  /// was worst. Changes no decision of the search, only its speed. false rates every moved
  /// section fully.
  bool bounded_ratings = true;
  /// A moved section's collision rating takes the outcomes of the tests of links the move
  /// leaves where they were (and their values C_l at rated instants) from the rating of the
  /// same section before the move (RatingBound::precedent; our extension). Changes no
  /// decision, only the number of tests made. false tests every link again.
  bool take_from_precedent = true;
  /// addSection (8.2.2) first tries the new base point at the section's worst-rated instant
  /// (SectionRating::worst_time), then, if that is not accepted, at its middle (our extension;
  /// the one-section case keeps the two points at the thirds). false gives the dissertation's
  /// rule (the middle only).
  bool add_at_worst_instant = true;
  /// When moves, addSection and deleteSection all fail (8.3), go on once with the move list in
  /// the other order (bottom-up ⇄ top-down) before a random move or giving up (our extension;
  /// best search is not affected). First improvement takes the first ε-smaller move of the
  /// list, so where the re-adjustment after an add leads depends on the order; a stall in
  /// both orders in a row is treated as the dissertation treats a stall. false gives its rule.
  bool switch_order_on_stall = true;
  /// When the search gives up (8.3: a random move beyond max_random would be needed), run it
  /// once more from the trivial trajectory with the move list in the other order (bottom-up ⇄
  /// top-down; our extension, a deterministic restart; not for best search). The time limit
  /// covers both runs; the result is the first solution or the best trajectory of either.
  /// false gives the dissertation's single search.
  bool restart_other_order = true;
  /// With restart_other_order, how often a randomised search (max_random > 0 or a random
  /// start) is started again at most when it gives up: each restart goes on with the random
  /// stream where the last search left it and alternates the order of the move list (best
  /// search keeps its own). A search without randomness is restarted once only, in the other
  /// order: a further restart would repeat a search already made. puma-trap with seed 5 gives
  /// up in both orders and is solved by the fifth restart.
  int max_restarts = 7;
  /// Raters for helper threads (not owned; each for the same scene and task as the planner's
  /// own, e.g. make_section_rater(scene, task), and used by one thread only). With k of them,
  /// moveSection's k + 1 threads rate the first steps of the move list's tuples in list order
  /// until the earliest accepted one is known, and the scan then takes them as the sequential
  /// scan does; the sections of one trajectory and the random set are shared too. The same
  /// decisions, the same trajectory, in less wall time. The scan needs bounded_ratings and no
  /// optimisation ratings; otherwise it stays sequential.
  std::vector<SectionRater*> helper_raters;
};

/// Counters of one planning run.
struct PlanStatistics {
  long long iterations = 0;      ///< rounds of the planTrajectory loop
  long long moves = 0;           ///< accepted base-point moves (each step of a doubling sequence counts)
  long long move_attempts = 0;   ///< moved trajectories generated and rated
  long long adds = 0;            ///< accepted addSection operations
  long long deletes = 0;         ///< accepted deleteSection operations
  long long random_moves = 0;    ///< randomised section movements made
  long long sections_rated = 0;  ///< calls of SectionRater::rate_section
  long long rating_cache_hits = 0; ///< section ratings taken from the cache instead (same motion rated before)
  long long ratings_cut = 0;     ///< of sections_rated: stopped early by their bound (bounded_ratings)
  long long speculative_ratings = 0; ///< moved trajectories rated ahead by helper threads (helper_raters)
  long long restarts = 0;        ///< searches started again from the trivial trajectory (restart_other_order, max_restarts)
  long long order_switches = 0;  ///< stalls met by switching the move list's order (switch_order_on_stall)
  long long validations = 0;     ///< re-ratings of a zero trajectory with exact safety distances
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
  PlanStatistics statistics;
};

/// Plans task `task` of `scene` (chapter 8). `rater` rates sections of trajectories of the task's
/// robot (normally make_section_rater(scene, task)); `parameters` are usually scene.parameters.
/// Deterministic for a given seed, except where the time limit cuts the search.
/// Throws InputError if the task or the parameters are inconsistent (sizes, times, ε ≤ 0, …).
PlanResult plan(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& parameters,
                const ProgressCallback* progress = nullptr);
PlanResult plan(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& parameters,
                const PlanOptions& options);

/// Throws InputError naming the first parameter out of its range (Table 8.1).
void validate_parameters(const PlannerParameters& parameters);

}  // namespace tvplan
