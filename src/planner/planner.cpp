// tvplan — planTrajectory() of section 8.3: the loop that composes the operations of 8.2
// (move_section.h, add_section.h, random_section.h) into the planner, with the validation of
// section 3.3 and the extensions of PlanOptions.
//
// The pseudo-code in the OCR text is garbled in places; where we had to reconstruct its intent
// the comment next to the code says so. Indices here are 0-based: section s runs from base
// point s to base point s+1 (the dissertation's S_i runs from b_{i-1} to b_i).
#include "planner/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "planner/add_section.h"
#include "planner/explore.h"
#include "planner/global_rating.h"
#include "planner/move_section.h"
#include "planner/progress.h"
#include "planner/random_section.h"
#include "planner/search_context.h"

namespace tvplan {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::NotSolved: return "not solved";
    case PlanStatus::TimeLimit: return "time limit";
    case PlanStatus::InvalidStart: return "invalid start";
    case PlanStatus::InvalidGoal: return "invalid goal";
  }
  return "unknown";
}

std::pair<double, double> rest_interval(const Task& task, const PlannerParameters& parameters, bool at_start) {
  const double rest = std::min(parameters.time_distance, (task.t_goal - task.t_start) / 2);
  return at_start ? std::pair{task.t_start, task.t_start + rest} : std::pair{task.t_goal - rest, task.t_goal};
}

namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw InputError("planner parameters: " + message);
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void validate_parameters(const PlannerParameters& p) {
  auto positive = [](double v) { return v > 0 && !std::isnan(v); };
  auto finite_positive = [](double v) { return v > 0 && std::isfinite(v); };
  auto non_negative = [](double v) { return v >= 0 && std::isfinite(v); };
  require(finite_positive(p.precision), "precision must be > 0, got " + number(p.precision));
  require(non_negative(p.collision_factor), "collision factor must be ≥ 0, got " + number(p.collision_factor));
  require(non_negative(p.collision_exponent), "collision exponent must be ≥ 0, got " + number(p.collision_exponent));
  require(non_negative(p.torque_factor), "torque factor must be ≥ 0, got " + number(p.torque_factor));
  require(non_negative(p.torque_exponent), "torque exponent must be ≥ 0, got " + number(p.torque_exponent));
  // Section 8.1: "The condition for value ε is that it is greater than 0" — it is what makes
  // every accepted change a real improvement and the search finite.
  require(finite_positive(p.epsilon), "epsilon must be > 0, got " + number(p.epsilon));
  require(std::isfinite(p.zero), "zero (optimisation bound c_o) must be finite, got " + number(p.zero));
  require(finite_positive(p.step_size_revolute), "revolute step size must be > 0, got " + number(p.step_size_revolute));
  require(finite_positive(p.step_size_prismatic), "prismatic step size must be > 0, got " + number(p.step_size_prismatic));
  require(finite_positive(p.step_size_time), "time step size must be > 0, got " + number(p.step_size_time));
  require(finite_positive(p.time_distance), "time distance δ must be > 0, got " + number(p.time_distance));
  require(p.max_random >= 0, "number random must be ≥ 0, got " + std::to_string(p.max_random));
  require(p.random_set >= 1, "random set must be ≥ 1, got " + std::to_string(p.random_set));
  require(positive(p.time_limit), "time limit must be > 0, got " + number(p.time_limit));
}

namespace {

using Clock = std::chrono::steady_clock;

/// The task `task` of `scene`, checked with the parameters and options (throws InputError).
const Task& checked_task(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& p,
                         const PlanOptions& options) {
  if (task < 0 || task >= static_cast<int>(scene.tasks.size()))
    throw InputError(scene.source_file, 0,
                     "task " + std::to_string(task) + " does not exist (the scene has " +
                         std::to_string(scene.tasks.size()) + ")");
  const Task& t = scene.tasks[task];
  if (t.robot < 0 || t.robot >= static_cast<int>(scene.robots.size()))
    throw InputError(scene.source_file, t.source_line,
                     "task '" + t.name + "' names robot " + std::to_string(t.robot) + ", which does not exist");
  validate_parameters(p);
  for (const SectionRater* helper : options.helper_raters)
    require(helper != nullptr && helper != &rater, "a helper rater is missing or is the planner's own rater");
  for (const OptimisationTerm& term : options.optimisation) {
    require(term.rater != nullptr, "an optimisation term has no rater");
    require(term.factor >= 0 && std::isfinite(term.factor), "optimisation factor must be ≥ 0");
    require(term.exponent >= 0 && std::isfinite(term.exponent), "optimisation exponent must be ≥ 0");
  }
  require(options.step_reduction_threshold >= 0 && std::isfinite(options.step_reduction_threshold),
          "step reduction threshold must be ≥ 0");
  require(options.step_escalations >= 0 && options.step_escalations <= 30, "step escalations must be in [0, 30]");
  require(options.max_explorations >= 0, "max explorations must be ≥ 0");
  require(options.explore_edges >= 1, "explore edges must be ≥ 1");
  auto task_error = [&](const std::string& what) {
    return InputError(scene.source_file, t.source_line, "task '" + t.name + "': " + what);
  };
  const int n = scene.robots[t.robot].num_dofs();
  if (t.q_start.size() != n || t.q_goal.size() != n)
    throw task_error("start and goal need " + std::to_string(n) + " values (one per configuration dimension)");
  if (!(t.t_goal > t.t_start) || !std::isfinite(t.t_start) || !std::isfinite(t.t_goal))
    throw task_error("goal time must be after start time");
  if (!t.q_start.allFinite() || !t.q_goal.allFinite()) throw task_error("start and goal must be finite");
  return t;
}

/// Whether q lies within every configuration dimension's limits; else `why` names the first
/// dimension that does not.
bool within_limits(const RobotModel& robot, const Eigen::VectorXd& q, std::string& why) {
  for (int j = 0; j < robot.num_dofs(); ++j) {
    const Dof& dof = robot.dofs[j];
    if (q[j] < dof.lower || q[j] > dof.upper) {
      std::ostringstream s;
      s << "value " << q[j] << " of dimension '" << dof.name << "' is outside [" << dof.lower << ", " << dof.upper
        << "]";
      why = s.str();
      return false;
    }
  }
  return true;
}

/// Why PlanOptions::initial cannot replace the trivial trajectory, or "" when it can: at least two
/// base points, from the task's start to its goal (exactly), times at least δ apart. An empty initial
/// (none given) is not refused.
std::string initial_refusal(const BasePointTrajectory& bp, const Task& task, double delta) {
  if (bp.points.empty()) return {};
  if (bp.points.size() < 2) return "the initial trajectory has only one base point";
  const BasePoint &a = bp.points.front(), &b = bp.points.back();
  if (a.t != task.t_start || a.q != task.q_start) return "the initial trajectory does not begin at the task's start";
  if (b.t != task.t_goal || b.q != task.q_goal) return "the initial trajectory does not end at the task's goal";
  for (size_t i = 1; i < bp.points.size(); ++i) {
    if (bp.points[i].q.size() != task.q_start.size())
      return "base point " + std::to_string(i + 1) + " of the initial trajectory has the wrong number of dimensions";
    if (!spaced(bp.points[i - 1].t, bp.points[i].t, delta))
      return "base points " + std::to_string(i) + " and " + std::to_string(i + 1) +
             " of the initial trajectory are less than the time distance δ apart";
  }
  return {};
}

/// Bottom-up ⇄ top-down (best search has no order).
SearchStrategy other_order(SearchStrategy s) {
  return s == SearchStrategy::BottomUp ? SearchStrategy::TopDown : SearchStrategy::BottomUp;
}

class Planner {
 public:
  Planner(const Scene& scene, const Task& task, SectionRater& rater, const PlannerParameters& parameters,
          const PlanOptions& options)
      : p_(parameters),
        options_(options),
        task_(task),
        start_(Clock::now()),
        progress_(options, start_),
        ctx_(scene.robots[task.robot], rater, parameters, options,
             TerminationCondition::either(options.termination, TerminationCondition::after(parameters.time_limit, start_)),
             &progress_),
        explore_random_(parameters.seed ^ 0x9E3779B97F4A7C15ULL) {
    // Issue 17: the task's end velocities (empty: at rest) ride on the start and goal base points.
    trivial_.points = {BasePoint{task.q_start, task.t_start, task.v_start}, BasePoint{task.q_goal, task.t_goal, task.v_goal}};
    initial_refused_ = initial_refusal(options.initial, task, parameters.time_distance);
    if (!options.initial.points.empty() && initial_refused_.empty()) {
      trivial_ = options.initial;
      trivial_.points.front().qd = task.v_start, trivial_.points.back().qd = task.v_goal;
    }
  }

  PlanResult run();

 private:
  bool stopped() const { return ctx_.evaluator.stopped(); }
  std::optional<PlanResult> check_rest();
  bool rest_violates(const Eigen::VectorXd& q, double ta, double tb, std::string& why);
  PlanResult search();
  std::optional<PlanResult> validate(RatedTrajectory& t);
  void round(RatedTrajectory& t, int& r);
  void accept(RatedTrajectory& t, RatedTrajectory& tt);
  PlanResult give_up();
  bool switch_order();
  bool restart();
  std::optional<RatedTrajectory> explore();
  void note_best(const RatedTrajectory& r);
  void watch(const RatedTrajectory* current);
  PlanResult result(const RatedTrajectory& r, PlanStatus status) const;
  PlanResult trivial_result(PlanStatus status, const std::string& why = std::string());
  PlanResult time_limit();
  PlanResult finish(PlanResult res);

  const PlannerParameters& p_;
  const PlanOptions& options_;
  const Task& task_;
  Clock::time_point start_;
  ProgressReporter progress_;
  SearchContext ctx_;
  BasePointTrajectory trivial_;
  std::string initial_refused_;  ///< why PlanOptions::initial was not used (PlanResult::initial_refused)
  bool order_switched_ = false;  ///< switched since the last accepted change
  bool exact_needed_ = false;
  std::optional<RatedTrajectory> best_;
  /// The explorations' own random stream (explore.h), apart from the search's: a search that
  /// never explores draws exactly what it drew before.
  RandomStream explore_random_;
};

PlanResult Planner::run() {
  std::string why;
  const RobotModel& robot = ctx_.robot;
  if (!within_limits(robot, task_.q_start, why)) return trivial_result(PlanStatus::InvalidStart, "start " + why);
  if (!within_limits(robot, task_.q_goal, why)) return trivial_result(PlanStatus::InvalidGoal, "goal " + why);
  if (std::optional<PlanResult> invalid = check_rest()) return std::move(*invalid);
  return search();
}

// The robot rests at start and goal (section 4.5); if resting there already violates a
// mandatory constraint no trajectory can be free. We rate the rest over δ (at most half the
// task), the shortest interval the planner ever gives a section.
std::optional<PlanResult> Planner::check_rest() {
  std::string why;
  const auto [s0, s1] = rest_interval(task_, p_, true);
  if (rest_violates(task_.q_start, s0, s1, why)) return trivial_result(PlanStatus::InvalidStart, "start: " + why);
  if (stopped()) return time_limit();
  const auto [g0, g1] = rest_interval(task_, p_, false);
  if (rest_violates(task_.q_goal, g0, g1, why))
    return trivial_result(PlanStatus::InvalidGoal, "goal: " + why);
  if (stopped()) return time_limit();
  return std::nullopt;
}

bool Planner::rest_violates(const Eigen::VectorXd& q, double ta, double tb, std::string& why) {
  BasePointTrajectory rest;
  rest.points = {BasePoint{q, ta}, BasePoint{q, tb}};
  // With the exact safety distances, as `tvplan check` and solve()'s message decide it
  // (rest_collision): a rest the approximate distances call free may not be.
  const SafetyDistances mode = ctx_.evaluator.mode();
  ctx_.evaluator.set_mode(SafetyDistances::Exact);
  const RatedTrajectory r = ctx_.evaluator.rate_all(rest);
  ctx_.evaluator.set_mode(mode);
  if (r.partial || r.mandatory[0] <= 0) return false;
  std::ostringstream s;
  s << "resting there for " << (tb - ta) << " s is rated collision " << r.ratings[0].collision << ", torque "
    << r.ratings[0].torque << " (no trajectory starting or ending there can be rated zero: the robot touches a body "
    << "there, or a body comes closer than the rating resolves at p = " << p_.precision << " m; FORMAT.md, Clearance)";
  why = s.str();
  return true;
}

// planTrajectory (section 8.3), with the validation of section 3.3 where the rating is zero;
// run again from the trivial trajectory in the other order if it gives up (restart()).
PlanResult Planner::search() {
  RatedTrajectory t = ctx_.evaluator.rate_all(trivial_);
  if (stopped()) return time_limit();
  watch(&t);
  note_best(t);
  int r = 0;  // randomised movements made so far
  while (true) {
    if (ctx_.evaluator.stop(kMainThread)) return time_limit();
    if (ctx_.order.zero(t)) {
      if (std::optional<PlanResult> done = validate(t)) return std::move(*done);
      continue;
    }
    // The OCR shows "while (r ? max …)"; "<" would never run with max = 0, which the
    // experiments used (Table 9.1), so it is "≤": the search fails once a random move beyond
    // max would be needed.
    if (r > p_.max_random) {
      if (restart()) {
        r = 0;
        t = ctx_.evaluator.rate_all(trivial_);
        if (stopped()) return time_limit();
        continue;
      }
      std::optional<RatedTrajectory> explored = explore();
      if (stopped()) return time_limit();
      if (!explored) break;
      r = 0;
      t = std::move(*explored);
      note_best(t);
      continue;
    }
    if ((options_.max_iterations > 0 && ctx_.statistics.iterations >= options_.max_iterations) ||
        (options_.max_section_ratings > 0 && ctx_.evaluator.counts().rated >= options_.max_section_ratings)) {
      ctx_.statistics.iteration_budget_spent = true;
      break;
    }
    ++ctx_.statistics.iterations;
    round(t, r);
    if (stopped()) return time_limit();
  }
  return give_up();
}

// Searching used approximate safety distances; validate with exact ones on every section, and
// if that fails go on with exact ones from then on (section 3.3).
std::optional<PlanResult> Planner::validate(RatedTrajectory& t) {
  if (ctx_.evaluator.mode() == SafetyDistances::Exact) return finish(result(t, PlanStatus::Solved));
  ++ctx_.statistics.validations;
  ctx_.evaluator.set_mode(SafetyDistances::Exact);
  RatedTrajectory v = ctx_.evaluator.rate_all(t.bp);
  if (stopped()) return time_limit();
  t = std::move(v);
  if (ctx_.order.zero(t)) return finish(result(t, PlanStatus::Solved));
  exact_needed_ = true;
  note_best(t);
  return std::nullopt;
}

/// One round of planTrajectory: moveInterval over the whole trajectory, then at the worst
/// section addSection, else deleteSection, else (our extension) the other order of the move
/// list, else a random movement while r ≤ max_random. Every accepted change is fully rated.
void Planner::round(RatedTrajectory& t, int& r) {
  RatedTrajectory tt;
  if (move_interval(ctx_, tt, t, 0, t.num_sections() - 1)) accept(t, tt);
  if (stopped() || ctx_.order.zero(t)) return;
  const int s = ctx_.order.max_rating(t);
  if (add_section(ctx_, tt, t, s)) {
    accept(t, tt);
    ++ctx_.statistics.adds;
  } else if (stopped()) {
    return;
  } else if (delete_section(ctx_, tt, t, s)) {
    accept(t, tt);
    ++ctx_.statistics.deletes;
  } else if (stopped()) {
    return;
  } else if (switch_order()) {
    // A stall of first improvement in one order of the move list is not yet a local minimum
    // of the other order's search (PlanOptions::switch_order_on_stall).
    ++ctx_.statistics.order_switches;
  } else if (r++ < p_.max_random) {
    if (random_section(ctx_, tt, t, s)) {
      t = std::move(tt);
      ++ctx_.statistics.random_moves;
    }
  }
}

void Planner::accept(RatedTrajectory& t, RatedTrajectory& tt) {
  t = std::move(tt);
  note_best(t);
  order_switched_ = false;
}

// The search gave up on the approximate ratings, which are only the search's estimate: the
// best trajectory may still be free with the exact safety distances (a near miss within p at
// an approximate test instant that the exact bisection does not rate). Exact zero is what
// Solved means (3.3), so check it once before giving up.
PlanResult Planner::give_up() {
  if (best_->mode == SafetyDistances::Approximate) {
    ++ctx_.statistics.validations;
    ctx_.evaluator.set_mode(SafetyDistances::Exact);
    RatedTrajectory v = ctx_.evaluator.rate_all(best_->bp);
    if (stopped()) return time_limit();
    if (ctx_.order.zero(v)) return finish(result(v, PlanStatus::Solved));
    ctx_.evaluator.set_mode(SafetyDistances::Approximate);
  }
  return finish(result(*best_, PlanStatus::NotSolved));
}

// At a stall (moves, add and delete all failed): whether to go on in the other order of the
// move list (bottom-up ⇄ top-down) before a random move or giving up. Once per stall: the flag
// is cleared by every accepted change, so a stall in both orders in a row is a real local
// minimum of the search of 8.2 and ends as the dissertation's does. Best search scans the
// whole list and takes the best move, so its order does not matter.
bool Planner::switch_order() {
  if (!options_.switch_order_on_stall || order_switched_ || ctx_.list_order == SearchStrategy::Best) return false;
  ctx_.list_order = other_order(ctx_.list_order);
  order_switched_ = true;
  return true;
}

// When the search gives up (8.3): whether to run it again from the trivial trajectory
// (PlanOptions::restart_other_order, max_restarts), first with the move list in the other order
// than the parameters', then alternating. Which basin first improvement descends into is
// decided by the first dimensions of the list, and a stall in both orders in a row does not
// leave it. Further restarts only help a randomised search: its random moves then come from
// further on in the stream.
bool Planner::restart() {
  if (!options_.restart_other_order) return false;
  const bool randomised = p_.max_random > 0 || p_.random_start;
  const long long allowed = randomised ? options_.max_restarts : (p_.search == SearchStrategy::Best ? 0 : 1);
  long long& restarts = ctx_.statistics.restarts;
  if (restarts >= std::min<long long>(allowed, options_.max_restarts)) return false;
  ++restarts;
  ctx_.list_order = restarts % 2 == 1 && p_.search != SearchStrategy::Best ? other_order(p_.search) : p_.search;
  order_switched_ = false;
  return true;
}

// When the search and its restarts have given up (PlanOptions::explore_on_stall): grow
// space-time trees (explore.h) until one reaches the goal, at most max_explorations in one
// plan(); the search goes on from its path's base points in the parameters' order, with its
// random moves counted afresh. An exploration that does not reach the goal proposes base points
// instead (ExploreOutcome::proposal: its forward branch nearest the goal, then the goal), and
// the search goes on from those: the subgoals of 8.2.4's outlook, refined by the local search.
std::optional<RatedTrajectory> Planner::explore() {
  if (!options_.explore_on_stall) return std::nullopt;
  ExploreLimits limits;
  limits.max_edges = options_.explore_edges;
  PlanStatistics& stats = ctx_.statistics;
  while (stats.explorations < options_.max_explorations) {
    ++stats.explorations;
    ExploreOutcome o = explore_space_time(ctx_, task_, explore_random_, limits);
    stats.exploration_edges += o.edges_rated;
    if (stopped()) return std::nullopt;
    if (!o.path && !o.proposal) continue;
    if (o.path) ++stats.explorations_found;
    else ++stats.explorations_proposed;
    if (!o.path) o.path = std::move(o.proposal);
    ctx_.list_order = p_.search;
    order_switched_ = false;
    RatedTrajectory t = ctx_.evaluator.rate_all(std::move(*o.path));
    if (stopped()) return std::nullopt;
    return t;
  }
  return std::nullopt;
}

// The best trajectory seen (for NotSolved and TimeLimit results): lexicographic on the rating
// sequences; a change of safety-distance mode makes earlier ratings incomparable.
void Planner::note_best(const RatedTrajectory& r) {
  if (!best_ || best_->mode != r.mode ||
      lexicographically_better(ctx_.order.sequence(r), ctx_.order.sequence(*best_)))
    best_ = r;
}

/// Progress reports describe *current from now on (null: no periodic reports).
void Planner::watch(const RatedTrajectory* current) {
  if (!current) return progress_.set_source(nullptr);
  progress_.set_source([this, current] {
    PlanProgress pr;
    pr.moves = ctx_.statistics.moves;
    pr.exact_safety = ctx_.evaluator.mode() == SafetyDistances::Exact;
    pr.restarts = ctx_.statistics.restarts;
    pr.base_points = static_cast<int>(current->bp.points.size());
    pr.worst_rating = ctx_.order.worst_value(*current);
    return pr;
  });
}

PlanResult Planner::result(const RatedTrajectory& r, PlanStatus status) const {
  PlanResult res;
  res.status = status;
  res.base_points = r.bp;
  res.trajectory = r.exact;
  res.section_ratings = r.ratings;
  res.section_values = ctx_.order.extended(r);
  res.rating = ctx_.order.sequence(r);
  res.worst_rating = res.rating.empty() ? p_.zero : res.rating.front();
  res.safety_distances = r.mode;
  return res;
}

PlanResult Planner::trivial_result(PlanStatus status, const std::string& why) {
  PlanResult res;
  res.status = status;
  res.message = why;
  res.base_points = trivial_;
  res.trajectory = ctx_.evaluator.generate(trivial_);
  return finish(std::move(res));
}

PlanResult Planner::time_limit() {
  if (best_) return finish(result(*best_, PlanStatus::TimeLimit));
  return trivial_result(PlanStatus::TimeLimit);
}

PlanResult Planner::finish(PlanResult res) {
  watch(nullptr);
  PlanStatistics& stats = ctx_.statistics;
  const RatingCounts counts = ctx_.evaluator.counts();
  stats.sections_rated = counts.rated;
  stats.rating_cache_hits = counts.hits;
  stats.ratings_cut = counts.cut;
  stats.instant_probes = ctx_.evaluator.instant_probes();
  stats.instant_rejections = ctx_.evaluator.instant_rejections();
  stats.shared_sections = ctx_.evaluator.shared_sections();
  stats.bounded_tests = ctx_.evaluator.bounded_tests();
  stats.wall_seconds = progress_.elapsed();
  res.exact_safety_needed = exact_needed_;
  res.initial_refused = initial_refused_;
  res.statistics = stats;
  PlanProgress pr;
  pr.elapsed = stats.wall_seconds;
  pr.base_points = static_cast<int>(res.base_points.points.size());
  pr.worst_rating = res.worst_rating;
  pr.moves = stats.moves;
  pr.exact_safety = ctx_.evaluator.mode() == SafetyDistances::Exact;
  pr.restarts = stats.restarts;
  progress_.report(pr);
  return res;
}

}  // namespace

PlanResult plan(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& parameters,
                const ProgressCallback* progress) {
  PlanOptions options;
  options.progress = progress;
  return plan(scene, task, rater, parameters, options);
}

PlanResult plan(const Scene& scene, int task, SectionRater& rater, const PlannerParameters& parameters,
                const PlanOptions& options) {
  const Task& checked = checked_task(scene, task, rater, parameters, options);
  Planner planner(scene, checked, rater, parameters, options);
  return planner.run();
}

}  // namespace tvplan
