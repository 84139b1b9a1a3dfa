#include "arrival/arrival.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>
#include <sstream>

#include "arrival/retime_repair.h"

namespace tvplan {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string seconds_text(double t) {
  std::ostringstream s;
  s << t << " s";
  return s.str();
}

/// What one segment of the task goes to: a via or the goal, with the window its time may take
/// and its configuration at a time (fixed, or the moving goal's).
struct Target {
  Eigen::VectorXd q;                           ///< fixed configuration (unused when moving)
  std::shared_ptr<const GoalMotion> moving;    ///< null: q
  double t_min = 0, t_max = 0;                 ///< [s]
  int line = 0;
  Eigen::VectorXd v;                           ///< [rad/s | m/s] velocity there when fixed; empty: rest
  Eigen::VectorXd at(double t) const { return moving ? moving->position(t) : q; }
  /// The velocity to arrive with: a moving goal's (the derivative of its formulas), else v.
  Eigen::VectorXd velocity_at(double t) const { return moving ? moving->velocity(t) : v; }
};

std::vector<Target> targets_of(const Task& task) {
  std::vector<Target> out;
  for (const Via& v : task.timing.vias) out.push_back({v.q, nullptr, v.t_min, v.t_max, v.source_line, v.v});
  Target goal{task.q_goal, task.timing.moving_goal, task.t_goal, task.t_goal, task.timing.goal_line, task.v_goal};
  if (const auto& w = task.timing.goal_window) goal.t_min = w->t_min, goal.t_max = w->t_max;
  out.push_back(goal);
  return out;
}

void add_statistics(PlanStatistics& a, const PlanStatistics& b) {
  a.iterations += b.iterations, a.moves += b.moves, a.move_attempts += b.move_attempts, a.adds += b.adds;
  a.deletes += b.deletes, a.random_moves += b.random_moves, a.sections_rated += b.sections_rated;
  a.rating_cache_hits += b.rating_cache_hits, a.ratings_cut += b.ratings_cut;
  a.instant_probes += b.instant_probes, a.instant_rejections += b.instant_rejections;
  a.speculative_ratings += b.speculative_ratings, a.speculative_dropped += b.speculative_dropped;
  a.shared_sections += b.shared_sections, a.restarts += b.restarts, a.order_switches += b.order_switches;
  a.bounded_tests.probes += b.bounded_tests.probes, a.bounded_tests.instant_probes += b.bounded_tests.instant_probes;
  a.bounded_tests.rejected += b.bounded_tests.rejected, a.bounded_tests.complete += b.bounded_tests.complete;
  a.validations += b.validations, a.wall_seconds += b.wall_seconds;
}

/// The base points of an earlier attempt with their times scaled from [t0, t_old] to [t0, t_new],
/// the goal at `goal`; inner points that would come closer than δ to a neighbour are dropped.
BasePointTrajectory rescaled(const BasePointTrajectory& bp, double t_new, const Eigen::VectorXd& goal, double delta) {
  BasePointTrajectory out;
  const double t0 = bp.points.front().t, f = (t_new - t0) / (bp.points.back().t - t0);
  out.points.push_back(bp.points.front());
  for (size_t i = 1; i + 1 < bp.points.size(); ++i) {
    const double t = t0 + (bp.points[i].t - t0) * f;
    if (spaced(out.points.back().t, t, delta) && spaced(t, t_new, delta)) out.points.push_back({bp.points[i].q, t});
  }
  out.points.push_back({goal, t_new});  // its velocity: the task's (the planner sets it)
  return out;
}

constexpr double kFinerBisection = 0.25;
constexpr int kRetimingsNoneInARow = 2;  ///< retimings finding nothing, after which a segment tries no more  ///< the bisection ends this fraction of the resolution apart

/// The goal-time search over one segment (from `from` to `target`), attempts appended to `out`.
class SegmentSearch {
 public:
  SegmentSearch(Scene& work, const PlanningProblem& problem, const SolveOptions& options, const TimedSolveOptions& timed,
                const TerminationCondition& stop, int segment, TimedSolution& out, PlanStatistics& total)
      : work_(work), problem_(problem), options_(options), timed_(timed), stop_(stop), segment_(segment), out_(out),
        total_(total) {}

  /// The solution of the earliest arrival proven, else the last attempt's.
  Solution run(const BasePoint& from, const Target& target);

 private:
  double earliest(const BasePoint& from, const Target& target) const;
  bool attempt(const BasePoint& from, const Target& target, double t);
  bool attempt_retried(const BasePoint& from, const Target& target, double t);
  bool attempt_once(const BasePoint& from, const Target& target, double t, bool reuse,
                    const BasePointTrajectory* initial = nullptr);
  void retime_best(const BasePoint& from, const Target& target);

  Scene& work_;
  const PlanningProblem& problem_;
  const SolveOptions& options_;
  const TimedSolveOptions& timed_;
  const TerminationCondition& stop_;
  const int segment_;
  TimedSolution& out_;
  PlanStatistics& total_;
  std::optional<Solution> best_;   ///< the earliest solved attempt
  double best_t_ = kInfinity;
  Solution last_;
  int attempts_ = 0;
  double resolution_ = 0;        ///< [s] of the bisection
  double earliest_ = 0;          ///< [s] the earliest time the limits allow
  bool last_near_miss_ = false;  ///< the last attempt's search reached zero, its re-check refused it
  int retimings_none_ = 0;       ///< retimings in a row that found no earlier timing
};

/// The earliest time the limits allow: at least the lower bound to the target's configuration
/// there and 2δ after `from`. A moving goal's bound depends on the time: the first time on a
/// 1 ms grid at which the bound is met (+∞ if none before the window's end).
double SegmentSearch::earliest(const BasePoint& from, const Target& target) const {
  const RobotModel& robot = work_.robots[static_cast<size_t>(work_.tasks[static_cast<size_t>(problem_.task)].robot)];
  const double t0 = std::max(target.t_min, from.t + 2 * options_.parameters.time_distance);
  if (!target.moving) return std::max(t0, from.t + arrival_lower_bound(robot, from.q, target.q, from.qd, target.v));
  const double latest = std::isfinite(target.t_max) ? target.t_max : from.t + kFreeGoalSpan;
  constexpr double kGrid = 1e-3;  // [s]
  for (long k = 0; t0 + static_cast<double>(k) * kGrid <= latest + 1e-12; ++k) {
    const double t = t0 + static_cast<double>(k) * kGrid;
    if (t - from.t >= arrival_lower_bound(robot, from.q, target.at(t), from.qd, target.velocity_at(t))) return t;
  }
  return kInfinity;
}

// A failure taken for infeasibility cuts the bisection off above a time that may work, so a
// failed attempt is tried again where that is cheap and may help:
// - a plan whose search reached zero but whose verification refused it (a contact the re-check
//   cannot prove free) is a near miss, not a proof: the same plan a quarter of the resolution
//   earlier (rotating-cube freed, 30°/s: 14.34 s is refused by the re-check, 1.6e-4 m from the
//   cube at 8.3 s, while fixed goal times 14.0 and 14.2 s are solved);
// - an attempt started from the earlier solution once more from the straight trajectory (the
//   rescaled solution may lead the search astray where the straight one does not).
bool SegmentSearch::attempt(const BasePoint& from, const Target& target, double t) {
  const bool solved = attempt_retried(from, target, t);
  if (solved) retime_best(from, target);
  return solved;
}

// The path–velocity decomposition (fastest_timing.h): the solved trajectory's path kept, its
// fastest timing among the moving obstacles found; where that arrives earlier, an attempt at
// its arrival rounded up to λ_t starts from the timed path's base points (repaired as a reused
// start is, then rated, repaired and verified by the planner: nothing of the timing is
// trusted). Repeated while it solves earlier. Only from rest to rest (the TOPP profile starts
// and ends there).
void SegmentSearch::retime_best(const BasePoint& from, const Target& target) {
  const bool rest = (from.qd.size() == 0 || from.qd.isZero(0)) && !target.moving &&
                    (target.v.size() == 0 || target.v.isZero(0));
  if (!rest || !timed_.retime) return;
  const double step = options_.parameters.step_size_time;
  while (best_ && best_->plan.trajectory && !stop_() && attempts_ < timed_.max_attempts) {
    ArrivalRetiming r;
    r.segment = segment_, r.from_t_goal = best_t_;
    // Later solutions of a segment mostly keep its path's tight spots: after two retimings in a
    // row found nothing, the next are not tried (on the sliding door freed, seven in a row ended
    // at the state budget, ~13 s of processor time each).
    if (retimings_none_ >= kRetimingsNoneInARow) {
      r.why_not = "not tried: the last " + std::to_string(kRetimingsNoneInARow) + " retimings found no earlier timing";
      out_.retimings.push_back(r);
      return;
    }
    FastestTimingOptions fo = timed_.retiming;
    fo.t_latest = best_t_;
    fo.termination = stop_;
    const std::clock_t c0 = std::clock();
    const FastestTiming f = fastest_timing(*best_->plan.trajectory, work_, problem_.task, from.t, fo, problem_.moving_bodies);
    r.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    r.found = f.found, r.why_not = f.why_not, r.t_timing = f.t_arrival, r.topp_s = f.topp.duration;
    r.states = f.states, r.cells = f.cells, r.cells_not_free = f.cells_not_free, r.cell_tests = f.cell_tests;
    const double t = std::max(earliest_, from.t + std::ceil((f.t_arrival - from.t) / step - 1e-9) * step);
    if (f.found && t >= best_t_ - 1e-9) r.why_not = "not earlier once rounded up to λ_t";
    retimings_none_ = f.found ? 0 : retimings_none_ + 1;
    if (!f.found || !r.why_not.empty()) {
      out_.retimings.push_back(r);
      return;
    }
    // Base points every time step of the timing: the trajectory type's blends between them then
    // stay close to the timed path (on the rotating cube, its path retimed to 11.6 s through
    // 232 base points rates 0; through the path's own 4, or one every 0.5 s, torque and the
    // cube break it).
    const BasePointTrajectory bp =
        timed_base_points(*best_->plan.trajectory, f, t, options_.parameters.time_distance, std::max(fo.time_step, 1.5 * options_.parameters.time_distance));
    r.t_attempt = t;
    r.solved = attempt_once(from, target, t, true, &bp);
    out_.retimings.push_back(r);
    if (!r.solved) return;
  }
}

bool SegmentSearch::attempt_retried(const BasePoint& from, const Target& target, double t) {
  if (attempt_once(from, target, t, true)) return true;
  auto more = [&] { return !stop_() && attempts_ < timed_.max_attempts; };
  const double nudged = t - 0.25 * resolution_;
  if (last_near_miss_ && nudged >= earliest_ && more() && attempt_once(from, target, nudged, true)) return true;
  return best_ && more() && attempt_once(from, target, t, false);
}

bool SegmentSearch::attempt_once(const BasePoint& from, const Target& target, double t, bool reuse,
                                 const BasePointTrajectory* initial) {
  Task& task = work_.tasks[static_cast<size_t>(problem_.task)];
  task.t_start = from.t;
  task.q_start = from.q;
  task.t_goal = t;
  task.q_goal = target.at(t);
  task.v_start = from.qd;
  task.v_goal = target.velocity_at(t);
  task.timing = TaskTiming{};
  SolveOptions o = options_;
  o.parameters.time_limit = kInfinity;  // the whole search's deadline is in stop_
  o.search.termination = stop_;
  if (initial || (best_ && reuse)) {
    o.search.initial = initial ? *initial : rescaled(best_->plan.base_points, t, task.q_goal, o.parameters.time_distance);
    // The retimed solution repaired as a whole first (retime_repair.h); its result replaces it
    // only when every section's ratings reach zero (the planner then validates it).
    RetimeRepairOptions ro;
    ro.termination = stop_;
    RetimeRepair r = repair_retimed(work_, problem_.task, o.parameters, o.search.initial, ro, problem_.moving_bodies);
    out_.repair_ratings += r.ratings;
    if (r.free()) o.search.initial = std::move(r.candidate), ++out_.repairs_free;
  }
  ++attempts_;
  Solution s = solve(PlanningProblem{&work_, problem_.task, problem_.moving_bodies}, o);
  out_.attempts.push_back({segment_, t, s.solved(), status_text(s), s.plan.statistics.wall_seconds});
  add_statistics(total_, s.plan.statistics);
  const bool solved = s.solved();
  last_near_miss_ = !solved && s.plan.status == PlanStatus::Solved;
  if (solved && t < best_t_) best_t_ = t, best_ = std::move(s);
  else last_ = std::move(s);
  return solved;
}

Solution SegmentSearch::run(const BasePoint& from, const Target& target) {
  double lo = earliest(from, target);
  if (!std::isfinite(lo) || lo > target.t_max + 1e-12)
    throw InputError(work_.source_file, target.line,
                     "the window ends at " + seconds_text(target.t_max) + ", before the earliest arrival the robot's " +
                         "velocity and acceleration limits allow" + (std::isfinite(lo) ? ", " + seconds_text(lo) : ""));
  const double latest = std::isfinite(target.t_max) ? target.t_max : from.t + kFreeGoalSpan;
  // No arrival before the schedule bound: the first attempt is there.
  if (out_.schedule.computed && out_.schedule.t_arrival > lo && out_.schedule.t_arrival < latest) lo = out_.schedule.t_arrival;
  const double resolution = timed_.resolution > 0 ? timed_.resolution : options_.parameters.step_size_time;
  resolution_ = resolution, earliest_ = lo;
  double failed = lo;
  if (!attempt(from, target, lo) && lo < latest && !stop_()) {
    // No trajectory at the earliest time: find a time that works, then bisect towards `failed`.
    double t = std::isfinite(target.t_max) ? target.t_max : std::min(latest, lo + std::max(lo - from.t, 1.0));
    while (!attempt(from, target, t) && !stop_() && t < latest && attempts_ < timed_.max_attempts) {
      failed = t;
      t = std::min(latest, from.t + 2 * (t - from.t));
    }
    // Down to a quarter of the resolution: near the best the attempts start from a solution a
    // little later and are cheap when they succeed.
    while (best_ && best_t_ - failed > kFinerBisection * resolution && !stop_() && attempts_ < timed_.max_attempts) {
      const double mid = 0.5 * (failed + best_t_);
      if (!attempt(from, target, mid)) failed = mid;
    }
  }
  return best_ ? std::move(*best_) : std::move(last_);
}

/// Joins segment b onto a (b starts where a ends, at rest).
void join(Solution& a, const Solution& b) {
  for (size_t i = 1; i < b.samples.t.size(); ++i) {
    a.samples.t.push_back(b.samples.t[i]);
    a.samples.states.push_back(b.samples.states[i]);
    if (i < b.samples.effort.size()) a.samples.effort.push_back(b.samples.effort[i]);
  }
  const auto& pts = b.plan.base_points.points;
  a.plan.base_points.points.insert(a.plan.base_points.points.end(), pts.begin() + 1, pts.end());
  a.plan.section_ratings.insert(a.plan.section_ratings.end(), b.plan.section_ratings.begin(), b.plan.section_ratings.end());
  a.plan.section_values.insert(a.plan.section_values.end(), b.plan.section_values.begin(), b.plan.section_values.end());
  if (a.solved() || !b.solved()) {
    // The status, ratings and trajectory that describe the whole: the first segment not solved.
    a.plan.status = b.plan.status, a.plan.message = b.plan.message, a.plan.trajectory = b.plan.trajectory;
    a.plan.rating = b.plan.rating, a.plan.worst_rating = b.plan.worst_rating, a.plan.section_ratings = b.plan.section_ratings;
    a.plan.safety_distances = b.plan.safety_distances, a.verification_skipped = b.verification_skipped;
    a.verified = b.verified, a.verification = b.verification;
  }
  a.plan.exact_safety_needed = a.plan.exact_safety_needed || b.plan.exact_safety_needed;
  a.rating.add(b.rating);
  a.plan_cpu_seconds += b.plan_cpu_seconds, a.verify_seconds += b.verify_seconds;
}

}  // namespace

double rest_to_rest_time(double distance, double v_max, double a_max) {
  const double d = std::abs(distance);
  if (d == 0) return 0;
  if (!std::isfinite(a_max)) return std::isfinite(v_max) ? d / v_max : 0;
  if (!std::isfinite(v_max) || d < v_max * v_max / a_max) return 2 * std::sqrt(d / a_max);  // triangular
  return d / v_max + v_max / a_max;                                                         // trapezoidal
}

namespace {

/// The least time of the profiles that accelerate first (+a to a peak v_p ≥ max(v0, v1), a cruise
/// at v_max if v_p would exceed it, −a to v1) over distance d: with signed velocities a phase from
/// u to w at ±a covers ±(w² − u²)/(2a), so v_p² = a·d + (v0² + v1²)/2; the least such v_p is taken.
/// +∞ when no such profile covers d.
double accelerate_first_time(double d, double v0, double v1, double v_max, double a_max) {
  const double p = a_max * d + 0.5 * (v0 * v0 + v1 * v1);
  if (p < 0) return kInfinity;
  const double floor = std::max(v0, v1), root = std::sqrt(p);
  const double peak = -root >= floor ? -root : root >= floor ? root : kInfinity;
  if (!std::isfinite(peak)) return kInfinity;
  if (peak <= v_max) return (2 * peak - v0 - v1) / a_max;
  const double ramps = (2 * v_max * v_max - v0 * v0 - v1 * v1) / (2 * a_max);  // distance of the two ramps
  return (2 * v_max - v0 - v1) / a_max + (d - ramps) / v_max;
}

}  // namespace

double state_to_state_time(double distance, double v0, double v1, double v_max, double a_max) {
  if (v0 == 0 && v1 == 0) return rest_to_rest_time(distance, v_max, a_max);
  if (!std::isfinite(a_max)) return std::isfinite(v_max) ? std::abs(distance) / v_max : 0;
  // Time-optimal motions of a double integrator are bang-bang with at most one switch, plus a
  // cruise at the speed limit: the better of "accelerate first" and its mirror "brake first".
  const double t = std::min(accelerate_first_time(distance, v0, v1, v_max, a_max),
                            accelerate_first_time(-distance, -v0, -v1, v_max, a_max));
  // Never below the time the velocity change alone needs (also the answer if rounding left no profile).
  return std::isfinite(t) ? std::max(t, std::abs(v1 - v0) / a_max) : std::abs(v1 - v0) / a_max;
}

double arrival_lower_bound(const RobotModel& robot, const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                           const Eigen::VectorXd& v_start, const Eigen::VectorXd& v_goal) {
  double t = 0;
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const Dof& dof = robot.dofs[static_cast<size_t>(d)];
    const double v0 = v_start.size() ? v_start[d] : 0.0, v1 = v_goal.size() ? v_goal[d] : 0.0;
    t = std::max(t, state_to_state_time(q_goal[d] - q_start[d], v0, v1, dof.max_velocity, dof.max_acceleration));
  }
  return t;
}

double path_lower_bound(const RobotModel& robot, const SampledTrajectory& samples) {
  double t = 0;
  for (int d = 0; d < robot.num_dofs(); ++d) {
    double distance = 0;
    for (size_t i = 1; i < samples.states.size(); ++i) distance += std::abs(samples.states[i].q[d] - samples.states[i - 1].q[d]);
    const Dof& dof = robot.dofs[static_cast<size_t>(d)];
    // Along the distance travelled the speed |q̇| changes no faster than |q̈|: a motion of that
    // length from speed |q̇(start)| to |q̇(end)| (rest to rest when both rest).
    const double v0 = std::abs(samples.states.front().qd[d]), v1 = std::abs(samples.states.back().qd[d]);
    t = std::max(t, state_to_state_time(distance, v0, v1, dof.max_velocity, dof.max_acceleration));
  }
  // The dimensions share the time: each sample interval lasts at least as long as its slowest
  // dimension needs at its speed limit (|Δq_d| ≤ v_d·Δt), so Σ_i max_d |Δq_{i,d}|/v_d bounds
  // any timing of the path too, and is never below the largest dimension's distance / v_d.
  double shared = 0;
  for (size_t i = 1; i < samples.states.size(); ++i) {
    double slowest = 0;
    for (int d = 0; d < robot.num_dofs(); ++d) {
      const double v = robot.dofs[static_cast<size_t>(d)].max_velocity;
      if (std::isfinite(v)) slowest = std::max(slowest, std::abs(samples.states[i].q[d] - samples.states[i - 1].q[d]) / v);
    }
    shared += slowest;
  }
  return std::max(t, shared);
}

namespace {

/// The proven lower bounds of a task without vias whose goal is fixed: the obstacles' schedule
/// (a proof: no attempt before it can be solved, so the first attempt is there) and the torque
/// limits (reported only). Otherwise their why_not says why none was computed.
void prove_arrival_bounds(const Scene& scene, const Task& task, const std::vector<Target>& targets,
                          const TerminationCondition& stop, TimedSolution& out) {
  if (targets.size() == 1 && !targets[0].moving) {
    const double latest = std::isfinite(targets[0].t_max) ? targets[0].t_max : task.t_start + kFreeGoalSpan;
    ScheduleBoundOptions o;
    o.termination = stop;
    out.schedule = schedule_lower_bound(scene, task.robot, task.q_start, task.t_start, task.q_goal, latest, o);
    if (task.at_rest_at_both_ends()) out.torque = torque_lower_bound(scene, task.robot, task.q_start, task.q_goal);
    else out.torque.why_not = "not at rest at both ends";
  } else {
    out.schedule.why_not = targets.size() > 1 ? "a task with vias" : "a moving goal";
    out.torque.why_not = out.schedule.why_not;
  }
}

/// Adds one segment's figures (from `from` to `target`, reached at t by `s`) to the durations
/// the summary compares the arrival with: the limits' least time, the path's (path_lower_bound)
/// and the path's TOPP under the velocity and acceleration limits (item 5; −1 once a segment is
/// in motion at an end, which has no TOPP figure), and the proven bound along its path
/// (path_bound.h; once a segment has none, the sum is not computed).
void add_segment_bounds(const Scene& scene, int robot_index, const BasePoint& from, const Target& target, double t,
                        const Solution& s, bool first, TimedSolution& out) {
  const RobotModel& robot = scene.robots[static_cast<size_t>(robot_index)];
  out.lower_bound += arrival_lower_bound(robot, from.q, target.at(t), from.qd, target.velocity_at(t));
  if (!s.samples.t.empty()) out.path_bound += path_lower_bound(robot, s.samples);
  if (s.plan.trajectory && (first || out.path_limits_computed)) {
    const PathLimitsBound b = path_limits_lower_bound(scene, robot_index, *s.plan.trajectory);
    out.path_limits_computed = b.computed;
    out.path_limits_bound += b.duration;
    if (!b.torque_note.empty()) out.path_limits_note = "torque not counted: " + b.torque_note;
  } else if (!s.plan.trajectory) {
    out.path_limits_computed = false, out.path_limits_note = "a segment without a trajectory";
  }
  const bool rests = (from.qd.size() == 0 || from.qd.isZero(0)) && !target.moving && (target.v.size() == 0 || target.v.isZero(0));
  FastestTimingOptions speed_and_acceleration;
  speed_and_acceleration.torque_limits = false;
  if (s.plan.trajectory && rests && out.topp_bound >= 0)
    out.topp_bound += path_topp(robot, scene.gravity, *s.plan.trajectory, speed_and_acceleration).duration;
  else out.topp_bound = -1;
}

/// The trajectory joined from several segments, re-checked as a whole against the task as
/// planned (out.task).
void recheck_joined(Scene& work, const PlanningProblem& problem, const SolveOptions& options,
                    const TerminationCondition& stop, TimedSolution& out) {
  const Clock::time_point v0 = Clock::now();
  work.tasks[static_cast<size_t>(problem.task)] = out.task;
  VerifyOptions verify;
  verify.precision = options.parameters.precision;
  verify.trajectory_type = options.parameters.trajectory_type;
  verify.moving_bodies = problem.moving_bodies;
  verify.termination = stop;
  out.solution.verification = verify_trajectory(work, problem.task, out.solution.samples, verify);
  out.solution.verify_seconds += seconds_since(v0);
}

}  // namespace

TimedSolution solve_timed(const PlanningProblem& problem, const SolveOptions& asked, const TimedSolveOptions& timed) {
  const Clock::time_point t0 = Clock::now();
  // A fixed task is solve()'s alone; the attempts of a timed one are decided by their re-check.
  SolveOptions options = asked;
  if (problem.scene && problem.task >= 0 && problem.task < static_cast<int>(problem.scene->tasks.size()) &&
      !problem.scene->tasks[static_cast<size_t>(problem.task)].timing.fixed())
    options.defer_verification = false;
  TimedSolution out;
  if (!problem.scene || problem.task < 0 || problem.task >= static_cast<int>(problem.scene->tasks.size())) {
    out.solution = solve(problem, options);  // solve() names the problem
    return out;
  }
  const Task& task = problem.scene->tasks[static_cast<size_t>(problem.task)];
  out.task = task;
  if (task.timing.fixed()) {
    out.solution = solve(problem, options);
    out.seconds = seconds_since(t0);
    return out;
  }
  out.timed = true;
  const TerminationCondition stop =
      TerminationCondition::either(options.search.termination, TerminationCondition::after(options.parameters.time_limit));
  Scene work = *problem.scene;
  BasePoint from{task.q_start, task.t_start};
  const std::vector<Target> targets = targets_of(task);
  PlanStatistics total;
  prove_arrival_bounds(*problem.scene, task, targets, stop, out);
  for (size_t k = 0; k < targets.size(); ++k) {
    SegmentSearch search(work, problem, options, timed, stop, static_cast<int>(k), out, total);
    Solution s = search.run(from, targets[k]);
    const double t = s.plan.base_points.points.back().t;
    add_segment_bounds(*problem.scene, task.robot, from, targets[k], t, s, k == 0, out);
    const bool solved = s.solved();
    if (k == 0) out.solution = std::move(s);
    else join(out.solution, s);
    from = BasePoint{targets[k].at(t), t, targets[k].velocity_at(t)};
    if (k + 1 < targets.size()) out.via_times.push_back(t);
    if (!solved) break;
  }
  out.solution.plan.statistics = total;  // every attempt's: the search's whole work
  out.task.t_goal = from.t;
  out.task.q_goal = from.q;
  out.task.v_goal = from.qd;
  out.task.timing = TaskTiming{};
  if (targets.size() > 1 && out.solution.solved()) recheck_joined(work, problem, options, stop, out);
  out.topp_bound = std::max(0.0, out.topp_bound);
  if (out.schedule.computed && out.solution.solved()) out.schedule.t_arrival = std::min(out.schedule.t_arrival, out.task.t_goal);
  if (out.path_limits_computed) {
    // Every bound here is proven for any retiming of the path found (the global ones for every
    // path): the largest, then the goal's occupancy from there.
    double d = std::max(out.path_limits_bound, out.lower_bound);
    if (out.schedule.computed) d = std::max(d, out.schedule_duration());
    if (out.torque.computed) d = std::max(d, out.torque_duration());
    out.proven_path_bound = d;
    if (targets.size() == 1 && !targets[0].moving && out.solution.solved()) {
      out.goal_blocked_tested = true;
      out.goal_blocked = goal_blocked_until(*problem.scene, task.robot, task.q_goal, task.t_start, task.t_start + d, out.task.t_goal);
      out.proven_path_bound = std::max(d, out.goal_blocked.t - task.t_start);
    }
  }
  out.seconds = seconds_since(t0);
  return out;
}

Task task_as_planned(const Task& task, const SampledTrajectory& samples) {
  Task out = task;
  if (task.timing.goal_window && !samples.t.empty())
    out.t_goal = std::clamp(samples.t.back(), task.timing.goal_window->t_min, task.timing.goal_window->t_max);
  if (task.timing.moving_goal) {
    out.q_goal = task.timing.moving_goal->position(out.t_goal);
    out.v_goal = task.timing.moving_goal->velocity(out.t_goal);  // met at arrival (issue 17, item 2)
  }
  out.timing = TaskTiming{};
  return out;
}

std::vector<std::string> vias_missed(const Task& task, const SampledTrajectory& samples) {
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + std::abs(a) + std::abs(b)); };
  std::vector<std::string> out;
  for (const Via& v : task.timing.vias) {
    bool passed = false;
    for (size_t i = 0; i < samples.t.size() && !passed; ++i) {
      if (samples.t[i] < v.t_min - 1e-9 || samples.t[i] > v.t_max + 1e-9) continue;
      const TrajectoryState& s = samples.states[i];
      bool at = true;
      for (Eigen::Index d = 0; d < v.q.size(); ++d) {
        const double w = v.v.size() ? v.v[d] : 0.0;
        at = at && near(s.q[d], v.q[d]) && std::abs(s.qd[d] - w) <= 1e-9 * (1 + std::abs(w));
      }
      passed = at;
    }
    if (!passed) {
      std::ostringstream m;
      m << "the via at line " << v.source_line << " (t in [" << v.t_min << ", " << v.t_max << "] s) is not passed "
        << (v.v.size() && !v.v.isZero(0) ? "with its velocity" : "at rest");
      out.push_back(m.str());
    }
  }
  return out;
}

}  // namespace tvplan
