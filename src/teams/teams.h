// tvplan — teams of robots: decoupled, prioritised planning (seed 001, section 2.2) and the
// search for a solvable priority scheme (seed 001, section 3).
//
// The robots of a team are planned one after another in a priority order, each with solve()
// (planner/solve.h), or, for flat robots, with DKP (dkp/dkp.h, TeamOptions::dkp: each arrives at
// its earliest arrival and rests at its goal from then on). A planned robot's links become moving bodies for every robot planned
// after it (robot_as_moving_bodies: exact poses from its trajectory, σ from its joint speeds);
// before its start time it rests at its start configuration and after its goal time at its
// goal, for as long as anyone else still moves. Robots not yet planned are either ignored
// (TeamRule::Seed001, section 2.2) or, in revised prioritised planning (Čáp, Novák, Kleiner,
// Selecký 2015), present as resting bodies at their start configurations.
//
// The description (Scene, TeamProblem) is immutable; PlanCache is the scratch: plans already
// made, reused by every order that needs the same plan again.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dkp/dkp.h"
#include "planner/solve.h"

namespace tvplan {

/// What robots planned earlier do about those not yet planned.
enum class TeamRule {
  Seed001,  ///< ignore them (seed 001, section 2.2)
  Revised,  ///< avoid their start configurations (revised prioritised planning, Čáp et al. 2015)
};
/// "seed001", "revised".
const char* to_string(TeamRule rule);

/// A team: one task per robot. Members are indices into `tasks`.
struct TeamProblem {
  const Scene* scene = nullptr;  ///< not owned; must outlive every call
  std::vector<int> tasks;        ///< indices into Scene::tasks, of distinct robots
};

struct TeamOptions {
  /// For every robot's plan (the same seed for each). parameters.time_limit bounds each plan on
  /// its own (solve counts it from its call); search.termination stops them all, and the searches
  /// and the hill climb between plans: a deadline there bounds the team as a whole, each plan
  /// getting what is left (tvplan's --time-limit for a team).
  SolveOptions solve;
  TeamRule rule = TeamRule::Revised;
  /// Every member's plan starts from this (it replaces solve.initial): by default a path among
  /// the static obstacles (initial_path.h), since the straight line of a corridor robot runs
  /// through walls and single plans stalled on it (issue 15; README, "Teams").
  InitialTrajectory initial = InitialTrajectory::StaticPath;
  /// With solve.parameters.planner = PlannerKind::Dkp every member is planned by DKP (seed 002,
  /// dkp/dkp.h; the members must be flat) with these parameters, among the same bodies, arriving
  /// at its earliest arrival and resting at its goal from then on (DkpOptions::goal_rest_until:
  /// free while the robots planned before it still move). Its precision, time limit, termination
  /// and sample step are solve's. The scene's planner must be Dkp too (verify reads it there).
  DkpParameters dkp = dkp_parameters(DkpMode::Optimal);
  /// With initial = SpaceTimePath, or StaticPath with space_time_where_blocked where the A* is
  /// run: a member for which seed 001's A* in the configuration time-space searched its whole
  /// grid among the robots planned before it and found no way is not solved in that order,
  /// without a base-point search (seed 001's verdict, section 2.2; a heuristic of the grid and
  /// its margin, not a proof: the order search moves on). Off: the base-point planner searches
  /// from the static path. The one-order strategies (fixed, random, constrained-single) have no
  /// other order to move on to and always search (search_priorities turns it off for them).
  bool refuse_without_space_time_path = true;
  /// With initial = StaticPath (base-point planner): a member whose static path comes within p
  /// of a robot planned before it starts from seed 001's space-time A* path among them instead
  /// (section 2.2; when it finds one, else from the static path; refused as above when the A*
  /// finds no way). Off: the static path always (the team default until session 20).
  bool space_time_where_blocked = true;
};

/// One robot's plan within an order.
struct MemberPlan {
  std::shared_ptr<const Solution> solution;  ///< null: not planned (a robot before it failed)
  double seconds = 0;                        ///< [s] wall time of making the plan (when first made)
  bool reused = false;                       ///< taken from the PlanCache
};

/// Plans already made, keyed by the robot and the plans of the robots it had to avoid (seed
/// 001, section 4.3: a robot whose higher-priority robots are planned identically needs no new
/// plan). Scratch; not thread-safe.
class PlanCache {
 public:
  int plans_made() const { return made_; }
  int plans_reused() const { return reused_; }
  /// [s] wall time of making the plans stored (MemberPlan::seconds summed).
  double plan_seconds() const { return seconds_; }
  /// The plan under `key`, or null; counts a reuse when found.
  const MemberPlan* find(const std::string& key);
  /// Stores a plan just made; returns its id (part of the keys of the robots planned after it).
  int add(const std::string& key, MemberPlan plan);
  /// The id of the plan stored under `key` (which must exist).
  int id(const std::string& key) const { return ids_.at(key); }
  /// Every plan stored, by key (e.g. to count why plans failed).
  const std::map<std::string, MemberPlan>& plans() const { return plans_; }

 private:
  std::map<std::string, MemberPlan> plans_;
  std::map<std::string, int> ids_;
  int made_ = 0, reused_ = 0;
  double seconds_ = 0;
};

/// The team's check as one (`tvplan verify` with several trajectories): each robot against the
/// obstacles, itself and every other robot over each of its sample intervals, with the exact
/// safety distances (verify_trajectory, verify.h).
struct TeamVerification {
  bool ok = false;
  std::vector<VerifyResult> members;  ///< per member
  int first_member = -1;              ///< the member with the earliest violation, −1 if none
  Violation first;                    ///< that violation: its time and message (naming both bodies)
};

/// The outcome of planning one order.
struct TeamSolution {
  std::vector<int> order;          ///< members, highest priority first
  std::vector<MemberPlan> plans;   ///< per member
  TeamVerification verification;   ///< run only when every member is solved
  bool all_planned_solved = false; ///< every member planned and solved
  /// The member not solved (−1: none), and the member planned before it whose body blocked it
  /// (−1: not known), first at `blocked_at` [s]: the start or goal rest's first collision for a
  /// refused start or goal, else the first sample of its best trajectory within p of a moving body
  /// (a heuristic the constrained search learns from, not a proof).
  int failed_member = -1, blocked_by = -1;
  double blocked_at = 0;
  bool solved() const { return all_planned_solved && verification.ok; }
};

/// Plans the members in `order` (seed 001, section 2.2) and, when each is solved, checks the team
/// (verify_team on the sampled trajectories). Stops at the first member not solved. Throws
/// InputError for an order that is not a permutation of the members, or two tasks of one robot.
TeamSolution plan_team(const TeamProblem& problem, const std::vector<int>& order, const TeamOptions& options,
                       PlanCache& cache);

/// Each member planned alone among the obstacles (seed 001, section 2.2: the "independently
/// planned optimal paths"), cached under their own keys.
std::vector<std::shared_ptr<const Solution>> plan_independently(const TeamProblem& problem, const TeamOptions& options,
                                                                PlanCache& cache);

/// Moving bodies of a robot following sampled trajectory `samples` (a trajectory CSV): the
/// samples joined as verify joins them (make_sampled_trajectory), then robot_as_moving_bodies.
std::vector<Obstacle> sampled_robot_bodies(const Scene& scene, int robot, const SampledTrajectory& samples,
                                           TrajectoryType type);

/// Verifies the team's sampled trajectories (one per member) as one (see TeamVerification).
TeamVerification verify_team(const Scene& scene, const std::vector<int>& tasks,
                             const std::vector<const SampledTrajectory*>& samples, const VerifyOptions& options);

/// The sum of the members' path lengths in configuration space (Σ over samples of |Δq|), the
/// team cost of seed 001, section 4.4. Members not planned count as infinite.
double team_path_length(const TeamSolution& solution);

// ---- the search for solvable priority schemes (seed 001, section 3) --------------------------

/// p_higher > p_lower: `higher` is planned before `lower` (members).
struct PriorityConstraint {
  int higher = -1, lower = -1;
  bool operator==(const PriorityConstraint& o) const { return higher == o.higher && lower == o.lower; }
};

/// Constraints from the independently planned trajectories (section 3.2), with conflict
/// distance δ [m] between bodies (section 2.2; 1.2 m between robot centres in the paper):
///  - p_i > p_j when robot j at its goal is within δ of robot i's trajectory (j resting there
///    would block i);
///  - p_j > p_i when robot j at its start is within δ of robot i's trajectory where it blocks i
///    planned before j: under TeamRule::Revised anywhere on the trajectory (i must avoid j's
///    start throughout), under TeamRule::Seed001 only before j's start time (j, planned before i,
///    rests there until then; planned after i, it is ignored by i). Section 3.2 has the goal
///    constraint only; with every start time at 0 s (the bench's instances) seed 001's rule
///    gives exactly that.
/// `independent[m]` null means member m has no trajectory (no constraints from it).
std::vector<PriorityConstraint> priority_constraints(const TeamProblem& problem,
                                                     const std::vector<std::shared_ptr<const Solution>>& independent,
                                                     double conflict_distance, TeamRule rule);

/// Section 3.2's split of the members: R1, the robots off every cycle of the constraint graph
/// with a higher priority than every robot on one, in an order that satisfies the constraints
/// (kept through the search); R2, every other robot (reordered by the search), in a topological
/// order of the graph's strongly connected components (members of one cycle by index).
struct ConstraintSplit {
  std::vector<int> r1, r2;
  std::vector<int> on_cycle;  ///< members on a cycle, ascending
};
ConstraintSplit split_constraints(int members, const std::vector<PriorityConstraint>& constraints);

/// The four strategies of seed 001, section 4.2, and the fixed order.
enum class PrioritySearch {
  Fixed,                  ///< the given order only
  Random,                 ///< 1. one random order
  ConstrainedSingle,      ///< 2. R1 in constraint order, then R2 in a random order
  Randomized,             ///< 3. Table 1 from random orders
  /// 4. Table 1 from orders as in 2, swapping within R2 only; then (a deviation, see
  /// search_priorities) the rest of Table 1's budget on the unconstrained search from that order.
  ConstrainedRandomized,
};
/// "fixed", "random", "constrained-single", "randomized", "constrained-randomized".
const char* to_string(PrioritySearch search);

struct PrioritySearchOptions {
  PrioritySearch strategy = PrioritySearch::Fixed;
  int max_tries = 3;              ///< Table 1's maxTries (section 4.2: 3)
  int max_flips = 3;              ///< Table 1's maxFlips (section 4.2: 3)
  std::uint64_t seed = 1;         ///< of the orders and swaps
  double conflict_distance = 0;   ///< δ [m] of priority_constraints
  std::vector<int> initial_order; ///< for Fixed (members, highest priority first)
  /// For the constrained strategies: these constraints instead of those priority_constraints
  /// finds (e.g. kept from an earlier run of the same team). Members must be in range.
  std::optional<std::vector<PriorityConstraint>> constraints;
  /// The constrained randomized search's flips learn from failures: the member that failed moves
  /// before the member that blocked it (TeamSolution::blocked_by), where that keeps the
  /// constraints learned before (it may reorder R1: a deviation from section 4.2, see
  /// priority_search.cpp); else the failed member swaps with a random member before it, or, with
  /// no failure named, a random swap within R2 as in Table 1. A learned flip whose order
  /// solves more members than the one before it is free (no flip of maxFlips, not counted in the
  /// budget; at most n per try), and every try's first order keeps the constraints learned so
  /// far. Off: Table 1's random swaps and budget.
  bool learn_from_failures = true;
};

struct PrioritySearchResult {
  TeamSolution best;   ///< the solved order found, else the last order tried
  int iterations = 0;  ///< orders planned
  bool found = false;
  /// No order was solved with the A*'s refusal (TeamOptions::refuse_without_space_time_path), so
  /// the best one was planned once more without it (searches over orders only).
  bool replanned_without_refusal = false;
  std::vector<PriorityConstraint> constraints;  ///< for the constrained strategies
  ConstraintSplit split;                        ///< for the constrained strategies
};

/// Searches for a solvable priority scheme (seed 001, Table 1; section 4.2's strategies). Each
/// try's first order is planned too, before its swaps: at most maxTries·(1 + maxFlips) orders,
/// plus, for the constrained randomized search learning from failures, the free learned flips
/// (at most n per try, see PrioritySearchOptions::learn_from_failures).
/// The constrained randomized search is never given fewer orders than the randomized one: when
/// its swaps within R2 end early (fewer than two robots in R2), the rest of the budget goes to
/// Table 1 over every robot from the constrained order (a deviation from section 4.2, whose
/// search then tries one order only). Deterministic for a given seed.
PrioritySearchResult search_priorities(const TeamProblem& problem, const PrioritySearchOptions& search,
                                       const TeamOptions& options, PlanCache& cache);

/// The cost a hill climb lowers (seed 001, section 4.4); team_path_length by default.
using TeamCost = std::function<double(const TeamSolution&)>;

struct ImproveOptions {
  int iterations = 0;          ///< orders planned by the climb
  int patience = 10;           ///< iterations without a lower cost before a random restart
  std::uint64_t seed = 1;
  TeamCost cost = team_path_length;
};

struct ImproveResult {
  TeamSolution best;               ///< the solved order of lowest cost found (`start` if none is lower)
  double best_cost = 0;
  std::vector<double> best_costs;  ///< the best cost after each iteration (Fig. 12)
};

/// Hill climbing over priority orders with random restarts, keeping the best solution found
/// (seed 001, section 4.4): each iteration swaps two random robots of the current order and
/// keeps the swap when the team is solved at a lower cost; after `patience` iterations without
/// one it restarts from a random order. `start` must be solved. Deterministic for a given seed.
ImproveResult improve_priorities(const TeamProblem& problem, const TeamSolution& start, const ImproveOptions& improve,
                                 const TeamOptions& options, PlanCache& cache);

}  // namespace tvplan
