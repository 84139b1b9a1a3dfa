#include "optimise/optimise.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>
#include <ctime>

#include "arrival/arrival.h"
#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "kinematics/kinematics.h"
#include "rating/collision_rating.h"
#include "trajectory/differential_drive.h"

namespace tvplan {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double energy(const RobotModel& robot, const SampledTrajectory& s) {
  double e = 0;
  for (double w : joint_work(robot, s).absolute) e += w;
  return e;
}

double arrival_time(const Task& task, const SampledTrajectory& s) {
  size_t i = s.t.size() - 1;
  while (i > 0 && (s.states[i - 1].q - task.q_goal).lpNorm<Eigen::Infinity>() <= 1e-6) --i;
  return s.t[i] - task.t_start;
}

double length(const SampledTrajectory& s) {
  double l = 0;
  for (size_t i = 1; i < s.t.size(); ++i) l += (s.states[i].q - s.states[i - 1].q).lpNorm<1>();
  return l;
}

double relative_effort(const RobotModel& robot, const Eigen::VectorXd& effort) {
  double r = 0;
  for (int j = 0; j < robot.num_joints(); ++j) {
    const double limit = robot.joints[static_cast<size_t>(j)].max_effort;
    if (std::isfinite(limit) && limit > 0) r += std::abs(effort[j]) / limit;
  }
  return r;
}

double even_load(const RobotModel& robot, const SampledTrajectory& s, const BasePointTrajectory& bp) {
  const int m = bp.num_sections();
  std::vector<double> worst(static_cast<size_t>(m), 0.0);
  int section = 0;
  for (size_t i = 0; i < s.t.size(); ++i) {
    while (section + 1 < m && s.t[i] > bp.points[static_cast<size_t>(section) + 1].t) ++section;
    worst[static_cast<size_t>(section)] = std::max(worst[static_cast<size_t>(section)], relative_effort(robot, s.effort[i]));
  }
  double mean = 0;
  for (double w : worst) mean += w / m;
  double dev = 0;
  for (double w : worst) dev += std::abs(w - mean) / m;
  return dev;
}

double clearance_time(const Scene& scene, int robot, const std::vector<Obstacle>& moving_bodies,
                      const SampledTrajectory& s, double distance) {
  const CollisionWorld world = make_collision_world(scene, robot, moving_bodies);
  CollisionRatingData data = make_collision_rating_data(world);
  const RobotModel& model = scene.robots[static_cast<size_t>(robot)];
  double near_time = 0;
  for (size_t i = 0; i + 1 < s.t.size(); ++i) {
    forward_kinematics(model, s.states[i].q, data.kinematics);
    place_bodies(world, data.collision, data.kinematics.X_WL, s.t[i]);
    if (!pairs_within_distance(world, data.collision, distance).empty()) near_time += s.t[i + 1] - s.t[i];
  }
  return near_time;
}

double lower_bound_of(Criterion c, const RobotModel& robot, const Task& task) {
  switch (c) {
    case Criterion::Energy: return 0;
    case Criterion::Time: return arrival_lower_bound(robot, task.q_start, task.q_goal, task.v_start, task.v_goal);
    case Criterion::Length: return (task.q_goal - task.q_start).lpNorm<1>();
    case Criterion::EvenLoad: return 0;
    case Criterion::Clearance: return 0;
  }
  return 0;
}

/// The local search of optimise(); one instance per call.
class Optimiser {
 public:
  Optimiser(const PlanningProblem& problem, const SolveOptions& so, const OptimiseOptions& o,
            const std::vector<double>& fixed_times)
      : scene_(*problem.scene),
        task_index_(problem.task),
        task_(scene_.tasks[static_cast<size_t>(problem.task)]),
        robot_(scene_.robots[static_cast<size_t>(task_.robot)]),
        problem_(problem),
        so_(so),
        o_(o),
        fixed_(fixed_times),
        rater_(make_section_rater(scene_, problem.task, so.parameters, problem.moving_bodies)),
        scratch_kinematics_(make_kinematics_data(robot_)) {
    for (const WeightedCriterion& c : o.criteria) bounds_.push_back(lower_bound_of(c.criterion, robot_, task_));
  }

  std::vector<double> values(const BasePointTrajectory& bp, SampledTrajectory* samples_out = nullptr) const {
    return values_at(bp, so_.sample_dt, samples_out);
  }
  std::vector<double> values_at(const BasePointTrajectory& bp, double dt, SampledTrajectory* samples_out = nullptr) const {
    const auto trajectory = make_robot_trajectory(so_.parameters.trajectory_type, bp, robot_);
    SampledTrajectory s = sample_trajectory(*trajectory, dt);
    add_efforts(robot_, scene_.gravity, s);
    std::vector<double> v = criterion_values(scene_, task_index_, problem_.moving_bodies, s, bp, o_.criteria, o_.clearance);
    if (samples_out) *samples_out = std::move(s);
    return v;
  }
  double weighted(const std::vector<double>& v) const {
    double c = 0;
    for (size_t k = 0; k < v.size(); ++k) {
      const double span = start_[k] - bounds_[k];
      if (span > 1e-12) c += o_.criteria[k].weight * std::max(0.0, v[k] - bounds_[k]) / span;
    }
    return c;
  }
  /// About 100 samples over the whole trajectory, never finer than the output's: candidates are
  /// ranked and screened on them, the one taken is rated on the output's samples.
  double coarse_sample_dt(const BasePointTrajectory& bp) const {
    return std::max(so_.sample_dt, (bp.points.back().t - bp.points.front().t) / 100);
  }
  /// Every section's mandatory ratings with exact safety distances are zero. Probes first
  /// (probe_finds_collision): most of the corner paths ranked best collide, often in a later
  /// section than the first, which the full rating would prove free first.
  bool is_feasible(const BasePointTrajectory& bp, OptimiseResult& result) {
    const auto trajectory = make_robot_trajectory(so_.parameters.trajectory_type, bp, robot_);
    if (o_.probe && probe_finds_collision(*trajectory)) {
      ++result.probed_out;
      return false;
    }
    const RatingBound any = RatingBound::ceiling(0);
    for (int s = 0; s < trajectory->num_sections(); ++s) {
      const SectionRating r = rater_->rate_section(*trajectory, s, SafetyDistances::Exact, any);
      if (r.collision > 0 && std::isfinite(r.worst_time)) remember_collision(r.worst_time);
      if (r.exceeded || r.collision > 0 || r.torque > 0 || r.limits > 0) return false;
    }
    return true;
  }
  /// Whether the rating on the bisection's path to one instant (RatingBound::hint_path_only, a
  /// lower bound, as the planner's bounded rating probes) finds `trajectory` not free, or its
  /// limits exceeded, at an instant where an earlier candidate collided (collision_times_) or
  /// at a section's middle. Not free there proves the full rating is not zero; free there
  /// proves nothing (the full rating follows).
  bool probe_finds_collision(const Trajectory& trajectory) {
    std::vector<double> times = collision_times_;
    const std::vector<BasePoint>& points = trajectory.base_points().points;
    for (size_t s = 0; s + 1 < points.size(); ++s) times.push_back(0.5 * (points[s].t + points[s + 1].t));
    for (double t : times) {
      if (t < points.front().t || t > points.back().t) continue;
      RatingBound probe = RatingBound::ceiling(0);
      probe.hint_time = t;
      probe.hint_path_only = true;
      const SectionRating r = rater_->rate_section(trajectory, trajectory.section_of(t), SafetyDistances::Exact, probe);
      if (r.collision > 0 || r.limits > 0) return true;
    }
    return false;
  }
  /// Keeps the latest few instants where a full rating found a collision (probed first).
  void remember_collision(double t) {
    if (std::find(collision_times_.begin(), collision_times_.end(), t) != collision_times_.end()) return;
    collision_times_.insert(collision_times_.begin(), t);
    if (collision_times_.size() > 4) collision_times_.pop_back();
  }
  bool is_fixed(double t) const {
    return std::any_of(fixed_.begin(), fixed_.end(), [&](double f) { return std::abs(f - t) < 1e-12; });
  }
  /// The candidates of one pass at step scale `scale`, in order.
  std::vector<BasePointTrajectory> candidates(const BasePointTrajectory& bp, double scale) const;

  /// The dimension that holds the tool in the held corner paths: the last moving dimension
  /// along the chain if it is a revolute joint's, there are other moving ones and the last
  /// link has a pointing axis (see hold_tool); −1 otherwise.
  int wrist_dimension(const std::vector<int>& moving) const {
    if (moving.size() < 2) return -1;
    const int w = moving.back();
    const Dof& dof = robot_.dofs[static_cast<size_t>(w)];
    if (dof.primary_joint < 0 || !is_rotational(robot_.joints[static_cast<size_t>(dof.primary_joint)].type)) return -1;
    return w;
  }
  /// Sets q[wrist] so that the tool's pointing axis (the axis of the last link's frame that is
  /// nearest the gravity direction at the start — the gripper pointing down) points as the
  /// start's and goal's, interpolated by `fraction`, as nearly as turning the wrist allows. Why:
  /// lifting joints moved alone tilt the tool; the hand-made corner path that held the gripper
  /// down with J5 saved −20.6 % of the work against −17.5 % without (README, optimisation). Not
  /// from the dissertation (its optimisation ratings are per section, ch. 6): a candidate only.
  /// A rotation by θ about the joint axis k turns v into v∥ + cos θ·v⊥ + sin θ·(k × v), so
  /// u·v is largest at θ = atan2(u·(k × v), u·v⊥).
  void hold_tool(Eigen::VectorXd& q, int wrist, const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                 double fraction) {
    KinematicsData& kin = scratch_kinematics_;
    const Eigen::Vector3d down = scene_.gravity.norm() > 0 ? Eigen::Vector3d(scene_.gravity.normalized())
                                                           : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
    forward_kinematics(robot_, q_start, kin);
    const Eigen::Matrix3d R_start = kin.X_WL.back().linear();
    int axis = 0;
    (R_start.transpose() * down).cwiseAbs().maxCoeff(&axis);
    const Eigen::Vector3d u_start = R_start.col(axis);
    forward_kinematics(robot_, q_goal, kin);
    const Eigen::Vector3d u_goal = kin.X_WL.back().linear().col(axis);
    const Eigen::Vector3d u = ((1 - fraction) * u_start + fraction * u_goal).normalized();
    forward_kinematics(robot_, q, kin);
    const Dof& dof = robot_.dofs[static_cast<size_t>(wrist)];
    const Joint& joint = robot_.joints[static_cast<size_t>(dof.primary_joint)];
    const Eigen::Vector3d k = kin.X_WJ[static_cast<size_t>(dof.primary_joint)].linear().col(2);
    const Eigen::Vector3d v = kin.X_WL.back().linear().col(axis);
    const Eigen::Vector3d v_perp = v - k.dot(v) * k;
    if (v_perp.norm() < 1e-9 || joint.dep_a == 0) return;
    const double turn = std::atan2(u.dot(k.cross(v)), u.dot(v_perp));
    q[wrist] = std::clamp(q[wrist] + turn / joint.dep_a, dof.lower, dof.upper);
  }

  /// The corner paths of the dimensions `dims` (with `wrist` ≥ 0: that dimension holding the
  /// tool at the corners), ranked on coarse samples and tried best-first; takes the first
  /// feasible one whose criterion on the coarse samples is below `coarse_current` and says
  /// whether it took one (its criterion on the output's samples is not known yet: see run()).
  bool corner_paths(const std::vector<int>& dims, int wrist, BasePointTrajectory& current, double& coarse_current,
                    OptimiseResult& r, const std::function<bool()>& stop);

  /// Global moves (before the local search): the corner paths from the first to the last base
  /// point, ranked on coarse samples; the best feasible one that is lower there is taken.
  bool global_moves(BasePointTrajectory& current, double& coarse_current, OptimiseResult& r,
                    const std::function<bool()>& stop);

  /// The search's current trajectory and what is known of it: its criterion values `v` and
  /// weighted value `c` on the output's samples (with those samples, which go to the re-check,
  /// since sampling 4,501 instants with efforts costs more than the whole global phase: README,
  /// optimisation) where exact_known; its weighted value on the coarse samples; whether it
  /// differs from the input. After a corner path exact_known is false: it was taken on the
  /// coarse samples and is rated on the output's only if the local search goes on from it
  /// (else the re-check's samples give it, take_result).
  struct Incumbent {
    BasePointTrajectory bp;
    std::vector<double> v;
    double c = 0;
    double coarse = 0;
    SampledTrajectory samples;
    bool changed = false;
    bool exact_known = true;
  };
  enum class Step { Improved, None, ShortOfBudget };
  Step local_step(Incumbent& in, double scale, double coarse_dt, OptimiseResult& r, const std::function<bool()>& stop,
                  const std::function<bool()>& covers_output_rating);

  /// `cpu0`: std::clock() before the optimiser was made (its processor time counts from there).
  OptimiseResult run(const Solution& feasible, std::clock_t cpu0);
  void take_result(const Solution& feasible, Incumbent in, OptimiseResult& r);

 private:
  bool out_of_candidates(const OptimiseResult& r) const { return o_.max_candidates >= 0 && r.candidates >= o_.max_candidates; }
  const Scene& scene_;
  const int task_index_;
  const Task& task_;
  const RobotModel& robot_;
  const PlanningProblem& problem_;
  const SolveOptions& so_;
  const OptimiseOptions& o_;
  std::vector<double> fixed_;
  std::unique_ptr<SectionRater> rater_;
  std::vector<double> bounds_, start_;
  std::vector<double> collision_times_;  ///< [s] where full ratings found collisions, latest first (probe_finds_collision)
  KinematicsData scratch_kinematics_;  ///< hold_tool's (per-query scratch)
};

std::vector<BasePointTrajectory> Optimiser::candidates(const BasePointTrajectory& bp, double scale) const {
  std::vector<BasePointTrajectory> out;
  const PlannerParameters& p = so_.parameters;
  const double delta = p.time_distance;
  const int n = robot_.num_dofs();
  for (size_t k = 1; k + 1 < bp.points.size(); ++k) {
    if (is_fixed(bp.points[k].t)) continue;
    for (int d = 0; d < n; ++d) {
      const Dof& dof = robot_.dofs[static_cast<size_t>(d)];
      const bool rotational = is_rotational(robot_.joints[static_cast<size_t>(dof.primary_joint)].type);
      const double step = scale * (rotational ? p.step_size_revolute : p.step_size_prismatic);
      for (double sign : {-1.0, 1.0}) {
        BasePointTrajectory c = bp;
        double& q = c.points[k].q[d];
        q += sign * step;
        if (q < dof.lower || q > dof.upper) continue;
        out.push_back(std::move(c));
      }
    }
    for (double sign : {-1.0, 1.0}) {
      BasePointTrajectory c = bp;
      if (shift_section_times(c, static_cast<int>(k), sign * scale * p.step_size_time, 0, delta)) out.push_back(std::move(c));
    }
    BasePointTrajectory c = bp;
    if (delete_base_point(c, static_cast<int>(k))) out.push_back(std::move(c));
  }
  const auto trajectory = make_robot_trajectory(p.trajectory_type, bp, robot_);
  for (int s = 0; s < bp.num_sections(); ++s) {
    const double t = 0.5 * (bp.points[static_cast<size_t>(s)].t + bp.points[static_cast<size_t>(s) + 1].t);
    TrajectoryState state;
    trajectory->evaluate(t, state);
    BasePointTrajectory c = bp;
    if (insert_base_point(c, s + 1, BasePoint{state.q, t}, delta)) out.push_back(std::move(c));
    const bool time_wanted = std::any_of(o_.criteria.begin(), o_.criteria.end(),
                                         [](const WeightedCriterion& w) { return w.criterion == Criterion::Time; });
    if (time_wanted && s == bp.num_sections() - 1) {
      BasePointTrajectory g = bp;
      if (insert_base_point(g, s + 1, BasePoint{task_.q_goal, t}, delta)) out.push_back(std::move(g));
    }
  }
  return out;
}

/// The ordered set partitions of `items` (every way to move them in groups one after another):
/// 1, 3, 13, 75, 541 of them for 1–5 items.
void ordered_partitions(const std::vector<int>& items, std::vector<std::vector<int>>& prefix,
                        std::vector<std::vector<std::vector<int>>>& out) {
  if (items.empty()) {
    out.push_back(prefix);
    return;
  }
  const size_t n = items.size();
  for (unsigned mask = 1; mask < (1u << n); ++mask) {  // the first group: any non-empty subset
    std::vector<int> group, rest;
    for (size_t i = 0; i < n; ++i) ((mask >> i) & 1u ? group : rest).push_back(items[i]);
    prefix.push_back(group);
    ordered_partitions(rest, prefix, out);
    prefix.pop_back();
  }
}

bool Optimiser::global_moves(BasePointTrajectory& current, double& coarse_current, OptimiseResult& r,
                             const std::function<bool()>& stop) {
  // Why (README, optimisation): the joints' work depends on which joints move while others
  // hold the arm folded or stretched; the local steps around the planned path do not reach
  // that. A corner path moves groups of dimensions from start to goal one group after the
  // other. Not for vias (their times are fixed) and only for at most five moving dimensions
  // (541 orders).
  if (!fixed_.empty() || current.points.size() < 2) return false;
  const BasePoint& a = current.points.front();
  const BasePoint& b = current.points.back();
  std::vector<int> moving;
  for (int d = 0; d < robot_.num_dofs(); ++d)
    if (std::abs(b.q[d] - a.q[d]) > 1e-9) moving.push_back(d);
  if (moving.empty() || moving.size() > 5) return false;
  // First the held corner paths: the other moving dimensions in every order with the wrist
  // holding the tool (hold_tool), as a cell carrying a part would move; then, if none of them
  // is feasible and better, the plain ones (every moving dimension in a group).
  const int wrist = wrist_dimension(moving);
  if (wrist >= 0) {
    std::vector<int> others;
    for (int d : moving)
      if (d != wrist) others.push_back(d);
    if (corner_paths(others, wrist, current, coarse_current, r, stop)) return true;
  }
  return corner_paths(moving, -1, current, coarse_current, r, stop);
}

bool Optimiser::corner_paths(const std::vector<int>& dims, int wrist, BasePointTrajectory& current,
                             double& coarse_current, OptimiseResult& r, const std::function<bool()>& stop) {
  const BasePoint a = current.points.front();
  const BasePoint b = current.points.back();
  std::vector<std::vector<int>> prefix;
  std::vector<std::vector<std::vector<int>>> orders;
  ordered_partitions(dims, prefix, orders);
  // Ranked on about 100 samples over the whole task and compared there with the current
  // trajectory (the criterion's order; its value on the output's samples comes later, run()).
  const double coarse_dt = coarse_sample_dt(current);
  struct Ranked {
    double coarse;
    BasePointTrajectory bp;
  };
  std::vector<Ranked> ranked;
  for (const std::vector<std::vector<int>>& groups : orders) {
    const size_t m = groups.size();
    // The groups' shares of the task time: equal; for the held paths also each group in turn
    // given half (how long a group takes changes where a bang-bang path rounds the corners,
    // README: the held "J2, then J1, then J3" collides with 15 s each, not with J1 22.5 s).
    std::vector<std::vector<double>> splits{std::vector<double>(m, 1.0 / static_cast<double>(m))};
    for (size_t g = 0; wrist >= 0 && m >= 3 && g < m; ++g) {
      splits.emplace_back(m, 0.5 / static_cast<double>(m - 1));
      splits.back()[g] = 0.5;
    }
    for (const std::vector<double>& shares : splits) {
      if (stop() || out_of_candidates(r)) return false;
      if (m > 1 && (b.t - a.t) * *std::min_element(shares.begin(), shares.end()) < so_.parameters.time_distance) continue;
      BasePointTrajectory c = current;
      c.points.assign(1, a);
      Eigen::VectorXd q = a.q;
      double fraction = 0;
      for (size_t g = 0; g + 1 < m; ++g) {
        for (int d : groups[g]) q[d] = b.q[d];
        fraction += shares[g];
        if (wrist >= 0) hold_tool(q, wrist, a.q, b.q, fraction);
        c.points.push_back(BasePoint{q, a.t + (b.t - a.t) * fraction});
      }
      c.points.push_back(b);
      ++r.candidates;
      ranked.push_back(Ranked{weighted(values_at(c, coarse_dt)), std::move(c)});
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& x, const Ranked& y) { return x.coarse < y.coarse; });
  for (Ranked& c : ranked) {
    if (stop()) return false;
    if (!(c.coarse < coarse_current - 1e-9 * (1 + coarse_current))) return false;  // ranked: no later one is lower
    // Feasibility first: most of the best-ranked collide, and the rating stops at the first hit.
    ++r.rated;
    if (!is_feasible(c.bp, r)) {
      ++r.infeasible;
      continue;
    }
    current = std::move(c.bp), coarse_current = c.coarse;
    ++r.accepted, ++r.global_accepted;
    if (o_.keep_history) r.history.push_back(current);
    return true;
  }
  return false;
}

/// The result of run(): the incumbent `in` (changed: it differs from the input), sampled with
/// efforts (or with the samples it was rated on, exact_known: the same) and re-checked
/// independently as solve() does; the feasible input where that fails or, for a corner path
/// taken on the coarse samples, where it is not lower on the re-check's samples.
void Optimiser::take_result(const Solution& feasible, Incumbent in, OptimiseResult& r) {
  if (in.changed) {
    // The best, sampled with efforts (or with the samples it was rated on, the same) and
    // re-checked independently as solve() does.
    Solution s = feasible;
    s.plan.base_points = in.bp;
    s.plan.trajectory = make_robot_trajectory(so_.parameters.trajectory_type, in.bp, robot_);
    s.plan.section_ratings.assign(static_cast<size_t>(in.bp.num_sections()), SectionRating{});
    s.samples = in.exact_known ? std::move(in.samples) : SampledTrajectory{};
    verify_solution(problem_, so_, TerminationCondition::never(), s);
    if (!s.solved()) {
      r.reverted = true, in.changed = false;
    } else if (!in.exact_known) {  // a corner path taken on the coarse samples: its value on the re-check's
      in.v = criterion_values(scene_, task_index_, problem_.moving_bodies, s.samples, in.bp, o_.criteria, o_.clearance);
      in.c = weighted(in.v);
      if (!(in.c < r.weighted_before - 1e-9 * (1 + r.weighted_before))) r.not_lower = true, in.changed = false;
    }
    if (in.changed) r.solution = std::move(s);
  }
  if (!in.changed) r.solution = feasible;
  // The plan's own re-check where solve() left it to this (SolveOptions::defer_verification)
  // and the plan is what is returned: the run re-checks once, what it returns.
  if (r.solution.verification_pending) verify_solution(problem_, so_, TerminationCondition::never(), r.solution);
  r.after = in.changed ? in.v : r.before;
  r.weighted_after = in.changed ? in.c : r.weighted_before;
}

/// One pass of the local search at step scale `scale` (the candidates of candidates(), first
/// improvement taken): Improved, None (no candidate lower and feasible), or ShortOfBudget (a
/// candidate needed a rating on the output's samples the budgets no longer cover).
Optimiser::Step Optimiser::local_step(Incumbent& in, double scale, double coarse_dt, OptimiseResult& r,
                                      const std::function<bool()>& stop, const std::function<bool()>& covers_output_rating) {
  for (BasePointTrajectory& c : candidates(in.bp, scale)) {
    if (stop() || out_of_candidates(r)) break;
    ++r.candidates;
    // Cheap first: the criterion on the coarse samples must fall, then the exact one.
    const double coarse = weighted(values_at(c, coarse_dt));
    if (!(coarse < in.coarse - 1e-9 * (1 + in.coarse))) continue;
    if (!covers_output_rating()) return Step::ShortOfBudget;
    SampledTrajectory samples;
    const std::vector<double> v = values(c, &samples);
    const double w = weighted(v);
    if (!(w < in.c - 1e-9 * (1 + in.c))) continue;
    ++r.rated;
    if (!is_feasible(c, r)) {
      ++r.infeasible;
      continue;
    }
    in.coarse = coarse, in.samples = std::move(samples), in.changed = true;
    in.bp = std::move(c), in.c = w, in.v = v;
    ++r.accepted;
    if (o_.keep_history) r.history.push_back(in.bp);
    return Step::Improved;
  }
  return Step::None;
}

OptimiseResult Optimiser::run(const Solution& feasible, std::clock_t cpu0) {
  const Clock::time_point t0 = Clock::now();
  const TerminationCondition wall =
      TerminationCondition::either(o_.termination, TerminationCondition::after(o_.budget, t0));
  // The processor-time budget (OptimiseOptions::cpu_budget) as well: a wall-clock budget on a
  // loaded machine buys less work than the planning it is compared with got.
  const std::function<bool()> stop = [&] {
    return wall() || static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC > o_.cpu_budget;
  };
  // A rating on the output's samples costs about what sampling the plan did
  // (Solution::sample_cpu_seconds, 4–5 ms on the industrial scenes, the whole global phase's
  // worth): it is started only if both budgets' remainders cover that, so a short budget is
  // not overrun by a step that cannot finish within it.
  const std::function<bool()> covers_output_rating = [&] {
    const double cost = feasible.sample_cpu_seconds;
    return o_.budget - seconds_since(t0) >= cost &&
           o_.cpu_budget - static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC >= cost;
  };
  OptimiseResult r;
  Incumbent in;
  in.bp = feasible.plan.base_points;
  start_ = criterion_values(scene_, task_index_, problem_.moving_bodies, feasible.samples, in.bp, o_.criteria, o_.clearance);
  r.before = in.v = start_;
  r.weighted_before = in.c = weighted(start_);
  const double coarse_dt = coarse_sample_dt(in.bp);
  in.coarse = weighted(values_at(in.bp, coarse_dt));
  // A corner path is taken on the coarse samples (Incumbent::exact_known false), so it is not
  // returned unless it is lower than the input on the output's samples too.
  in.changed = global_moves(in.bp, in.coarse, r, stop);
  in.exact_known = !in.changed;
  double scale = 1;
  while (true) {
    if (in.exact_known && in.c <= o_.bound + 1e-12) { r.stopped_by = "bound"; break; }
    if (stop()) { r.stopped_by = o_.termination() ? "termination" : "budget"; break; }
    if (out_of_candidates(r)) { r.stopped_by = "candidates"; break; }
    if (!in.exact_known) {
      if (!covers_output_rating()) { r.stopped_by = "budget"; break; }
      in.v = values(in.bp, &in.samples), in.c = weighted(in.v), in.exact_known = true;
      if (!(in.c < r.weighted_before - 1e-9 * (1 + r.weighted_before))) {  // back to the input
        const double coarse_input = weighted(values_at(feasible.plan.base_points, coarse_dt));
        in = Incumbent{feasible.plan.base_points, start_, r.weighted_before, coarse_input, SampledTrajectory{}, false, true};
        r.not_lower = true;
      }
      continue;
    }
    const Step step = local_step(in, scale, coarse_dt, r, stop, covers_output_rating);
    if (step == Step::ShortOfBudget) { r.stopped_by = "budget"; break; }
    if (step == Step::None && !stop() && !out_of_candidates(r)) {
      scale /= 2;
      if (scale < o_.min_step_fraction) { r.stopped_by = "no improvement"; break; }
    }
  }
  r.search_cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  r.search_seconds = seconds_since(t0);
  take_result(feasible, std::move(in), r);
  r.seconds = seconds_since(t0);
  r.cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return r;
}

}  // namespace

JointWork joint_work(const RobotModel& robot, const SampledTrajectory& s) {
  JointWork w{std::vector<double>(static_cast<size_t>(robot.num_joints()), 0.0),
              std::vector<double>(static_cast<size_t>(robot.num_joints()), 0.0)};
  for (size_t i = 1; i < s.t.size(); ++i) {
    const double dt = s.t[i] - s.t[i - 1];
    for (int j = 0; j < robot.num_joints(); ++j) {
      const Joint& joint = robot.joints[static_cast<size_t>(j)];
      auto power = [&](size_t k) { return s.effort[k][j] * joint.dep_a * s.states[k].qd[joint.dof]; };
      w.absolute[static_cast<size_t>(j)] += 0.5 * dt * (std::abs(power(i - 1)) + std::abs(power(i)));
      w.net[static_cast<size_t>(j)] += 0.5 * dt * (power(i - 1) + power(i));
    }
  }
  return w;
}

const char* to_string(Criterion c) {
  switch (c) {
    case Criterion::Energy: return "energy";
    case Criterion::Time: return "time";
    case Criterion::Length: return "length";
    case Criterion::EvenLoad: return "even-load";
    case Criterion::Clearance: return "clearance";
  }
  return "";
}

Criterion criterion_from_string(const std::string& word) {
  for (Criterion c : {Criterion::Energy, Criterion::Time, Criterion::Length, Criterion::EvenLoad, Criterion::Clearance})
    if (word == to_string(c)) return c;
  throw InputError("unknown optimisation criterion '" + word + "' (energy, time, length, even-load, clearance)");
}

std::vector<WeightedCriterion> parse_criteria(const std::string& text) {
  std::vector<WeightedCriterion> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    WeightedCriterion w;
    const size_t colon = item.find(':');
    w.criterion = criterion_from_string(item.substr(0, colon));
    if (colon != std::string::npos) {
      const std::string weight = item.substr(colon + 1);
      char* end = nullptr;
      w.weight = std::strtod(weight.c_str(), &end);
      if (weight.empty() || *end != '\0' || !(w.weight > 0) || !std::isfinite(w.weight))
        throw InputError("optimisation weight '" + weight + "' of " + to_string(w.criterion) + " must be a positive number");
    }
    out.push_back(w);
  }
  if (out.empty()) throw InputError("no optimisation criterion given");
  return out;
}

std::vector<double> criterion_values(const Scene& scene, int task, const std::vector<Obstacle>& moving_bodies,
                                     const SampledTrajectory& samples, const BasePointTrajectory& base_points,
                                     const std::vector<WeightedCriterion>& criteria, double clearance) {
  const Task& t = scene.tasks[static_cast<size_t>(task)];
  const RobotModel& robot = scene.robots[static_cast<size_t>(t.robot)];
  std::vector<double> v;
  for (const WeightedCriterion& c : criteria) {
    switch (c.criterion) {
      case Criterion::Energy: v.push_back(energy(robot, samples)); break;
      case Criterion::Time: v.push_back(arrival_time(t, samples)); break;
      case Criterion::Length: v.push_back(length(samples)); break;
      case Criterion::EvenLoad: v.push_back(even_load(robot, samples, base_points)); break;
      case Criterion::Clearance: v.push_back(clearance_time(scene, t.robot, moving_bodies, samples, clearance)); break;
    }
  }
  return v;
}

OptimiseResult optimise(const PlanningProblem& problem, const SolveOptions& solve_options, const Solution& feasible,
                        const OptimiseOptions& options, const std::vector<double>& fixed_times) {
  if (!feasible.solved() && !(feasible.verification_pending && feasible.plan.status == PlanStatus::Solved))
    throw InputError("optimise(): the trajectory to optimise is not solved (nor solved with its re-check pending)");
  if (options.criteria.empty()) throw InputError("optimise(): no optimisation criterion given");
  const std::clock_t cpu0 = std::clock();
  Optimiser o(problem, solve_options, options, fixed_times);
  return o.run(feasible, cpu0);
}

}  // namespace tvplan
