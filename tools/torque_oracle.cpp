// torque_oracle: a torque-limited search in the state space (q, q̇) of a task (issue 21 item 1),
// an oracle for tasks the planner does not solve (the rotating cube's random series).
//
// The space-time oracle (ompl_spacetime) is kinematic: its paths keep speed limits, not the
// torque limits. Here the robot is driven by piecewise-constant torques: every control step
// (--step) each joint exerts one of --levels values in [−f·θ_j, f·θ_j] (f = --torque-fraction),
// the motion integrated by RK4 (--substep) through the forward dynamics q̈ = M⁻¹(τ − C q̇ − g)
// (M column by column from Newton–Euler), every --check-step instant tested free with the safety
// distance p against the obstacles at their pose then. A best-first search over the states
// reached (one per cell of (q, q̇, time bucket)) stops where a state lies near the goal at low
// speed and a saturated computed-torque controller brings it to rest exactly enough at the goal
// free of collision; the goal is then held to t_goal. The trajectory is written sampled every
// substep (q, q̇, q̈ and the torque) for `tvplan verify`, which decides: nothing here is trusted.
// Its base points every --basepoint-step seconds can be handed to `tvplan plan
// --initial-basepoints`.
//
// Declared speed and acceleration limits (issue 17's freed scenes: 30°/s, 60°/s²) are kept: a
// speed governor (Dynamics::govern) holds a joint at --hold of its speed limit instead of the
// bang-bang torque, and a step whose samples pass a limit is dropped. --earliest (the default
// for a goal window, t="free", issue 17 item 1) ends the trajectory at rest at the goal, as
// `tvplan verify` checks a timed task at the arrival the file shows, and goes on after the first
// arrival: branch and bound on s + time_to_rest_at (the declared limits only, so a lower bound),
// with --arrival-before as the first bound. "Exhausted" under that bound means no arrival before
// it at this discretisation (controls, steps, one state per cell): evidence, not a proof.
//
// Usage: torque_oracle SCENE --task-from CSV [--precision P] [--csv OUT] [--basepoints OUT] ...
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "io/io.h"
#include "task_from.h"
#include "kinematics/kinematics.h"

using namespace tvplan;

namespace {

struct Dynamics {
  const Scene& scene;
  const RobotModel& robot;
  DynamicsData dyn;
  int n;
  /// M(q), column by column from Newton–Euler.
  Eigen::MatrixXd mass(const Eigen::VectorXd& q) {
    Eigen::MatrixXd M(n, n);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < n; ++k) {
      inverse_dynamics(robot, dyn, q, zero, Eigen::VectorXd::Unit(n, k), Eigen::Vector3d::Zero());
      M.col(k) = dyn.tau;
    }
    return M;
  }
  /// C(q, q̇) q̇ + g(q).
  Eigen::VectorXd bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    inverse_dynamics(robot, dyn, q, qd, Eigen::VectorXd::Zero(n), scene.gravity);
    return dyn.tau;
  }
  /// q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)).
  Eigen::VectorXd qdd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
    return mass(q).ldlt().solve(tau - bias(q, qd));
  }
  /// The speed governor: the torque that replaces tau for one step h where a joint would pass
  /// its hold speed v_hold (below the speed limit): such a joint is given the acceleration that
  /// brings it to ±v_hold in the step, the others keep their torque (M q̈ = τ − b split into the
  /// held set S and the rest F: q̈_F = M_FF⁻¹(τ_F − b_F − M_FS a_S), τ_S = M_SF q̈_F + M_SS a_S + b_S),
  /// τ_S clamped to ±limit. Bang-bang torques alone would run past the declared speed limits.
  Eigen::VectorXd govern(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau, double h,
                         const Eigen::VectorXd& v_hold, const Eigen::VectorXd& limit) {
    const Eigen::MatrixXd M = mass(q);
    const Eigen::VectorXd b = bias(q, qd);
    const Eigen::VectorXd a = M.ldlt().solve(tau - b);
    std::vector<int> S, F;
    for (int d = 0; d < n; ++d) (std::abs(qd[d] + h * a[d]) > v_hold[d] ? S : F).push_back(d);
    if (S.empty()) return tau;
    Eigen::VectorXd aS(static_cast<Eigen::Index>(S.size()));
    for (size_t i = 0; i < S.size(); ++i) {
      const int d = S[i];
      aS[static_cast<Eigen::Index>(i)] = ((qd[d] + h * a[d] > 0 ? 1 : -1) * v_hold[d] - qd[d]) / h;
    }
    Eigen::VectorXd aF = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(F.size()));
    if (!F.empty()) {
      Eigen::MatrixXd MFF(F.size(), F.size());
      Eigen::VectorXd rhs(static_cast<Eigen::Index>(F.size()));
      for (size_t i = 0; i < F.size(); ++i) {
        rhs[static_cast<Eigen::Index>(i)] = tau[F[i]] - b[F[i]];
        for (size_t k = 0; k < S.size(); ++k) rhs[static_cast<Eigen::Index>(i)] -= M(F[i], S[k]) * aS[static_cast<Eigen::Index>(k)];
        for (size_t k = 0; k < F.size(); ++k) MFF(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = M(F[i], F[k]);
      }
      aF = MFF.ldlt().solve(rhs);
    }
    Eigen::VectorXd out = tau;
    for (size_t i = 0; i < S.size(); ++i) {
      const int d = S[i];
      double t = b[d];
      for (size_t k = 0; k < F.size(); ++k) t += M(d, F[k]) * aF[static_cast<Eigen::Index>(k)];
      for (size_t k = 0; k < S.size(); ++k) t += M(d, S[k]) * aS[static_cast<Eigen::Index>(k)];
      out[d] = std::clamp(t, -limit[d], limit[d]);
    }
    return out;
  }
  /// The torque of (q, q̇, q̈) (Newton–Euler).
  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    inverse_dynamics(robot, dyn, q, qd, qdd, scene.gravity);
    return dyn.tau;
  }
  /// One RK4 step of length h under the constant torque tau.
  void rk4(Eigen::VectorXd& q, Eigen::VectorXd& qd, const Eigen::VectorXd& tau, double h) {
    const Eigen::VectorXd k1v = qd, k1a = qdd(q, qd, tau);
    const Eigen::VectorXd k2v = qd + 0.5 * h * k1a, k2a = qdd(q + 0.5 * h * k1v, k2v, tau);
    const Eigen::VectorXd k3v = qd + 0.5 * h * k2a, k3a = qdd(q + 0.5 * h * k2v, k3v, tau);
    const Eigen::VectorXd k4v = qd + h * k3a, k4a = qdd(q + h * k3v, k4v, tau);
    q += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    qd += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
  }
};

struct Checker {
  const RobotModel& robot;
  const CollisionWorld& world;
  CollisionData data;
  KinematicsData kin;
  double d;
  long long tests = 0;
  bool free(const Eigen::VectorXd& q, double t) {
    ++tests;
    if (!within_limits(robot, q)) return false;
    forward_kinematics(robot, q, kin);
    place_bodies(world, data, kin.X_WL, t);
    return free_with_safety_distance(world, data, d);
  }
};

struct Node {
  Eigen::VectorXd q, qd;
  double t;
  int parent;
  Eigen::VectorXd tau;  // the torque from the parent to here
  double priority;
};

/// A lower bound on the time one dimension needs from (distance x to go, velocity v towards it)
/// to rest at the goal, with |q̇| ≤ V and |q̈| ≤ a (the time-optimal profile: reverse if moving
/// away, then a trapezoid or triangle, or stop and come back where it cannot stop in time).
double time_to_rest_at(double x, double v, double V, double a) {
  if (x < 0) x = -x, v = -v;
  if (!std::isfinite(V) && !std::isfinite(a)) return 0;
  if (!std::isfinite(a)) return x / V;
  double t = 0;
  if (v < 0) t += -v / a, x += v * v / (2 * a), v = 0;
  v = std::min(v, V);
  const double stop = v * v / (2 * a);
  if (stop >= x) return t + v / a + time_to_rest_at(stop - x, 0, V, a);
  if (x >= (2 * V * V - v * v) / (2 * a)) return t + (V - v) / a + V / a + (x - (2 * V * V - v * v) / (2 * a)) / V;
  const double vp = std::sqrt((2 * a * x + v * v) / 2);
  return t + (vp - v) / a + vp / a;
}

struct Sample {
  double t;
  Eigen::VectorXd q, qd, tau;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"torque_oracle: best-first search over piecewise-constant torques in the state space of a task"};
  std::string scene_file, task_from, csv, basepoints_file;
  int task_index = 0, levels = 3;
  bool backward = false, earliest = false, torque_heuristic = false;
  double arrival_before = kInfinity;
  long long max_expansions = 200000;
  double precision = 0, step = 0.1, substep = 0.005, check_step = 0.02, fraction = 0.9, q_cell = 0.02, v_cell = 0.02,
         t_bucket = 0.5, goal_q = 0.05, goal_v = 0.05, speed = 0.5, weight = 2, basepoint_step = 0.5, settle = 1.0,
         settle_max = 0, settle_accel = 0.02, hold = 0.98;
  app.add_option("scene", scene_file, "scene file (XML)")->required()->check(CLI::ExistingFile);
  app.add_option("--task", task_index, "task index")->check(CLI::NonNegativeNumber);
  app.add_option("--task-from", task_from, "base-point CSV (tvplan_bench --dump-dir): start = first row, goal = last row");
  app.add_option("--precision", precision, "safety distance p [m] instead of the scene's")->check(CLI::PositiveNumber);
  app.add_option("--step", step, "control step [s]")->check(CLI::PositiveNumber);
  app.add_option("--substep", substep, "RK4 step and sample step of the CSV [s]")->check(CLI::PositiveNumber);
  app.add_option("--check-step", check_step, "collision test spacing [s]")->check(CLI::PositiveNumber);
  app.add_option("--levels", levels, "torque levels per joint (odd: includes 0)")->check(CLI::Range(2, 9));
  app.add_option("--torque-fraction", fraction, "the largest torque as a fraction of the limit")->check(CLI::Range(0.01, 1.0));
  app.add_option("--q-cell", q_cell, "state cell width in q [rad]")->check(CLI::PositiveNumber);
  app.add_option("--v-cell", v_cell, "state cell width in q̇ [rad/s]")->check(CLI::PositiveNumber);
  app.add_option("--t-bucket", t_bucket, "time bucket of the state cells [s]")->check(CLI::PositiveNumber);
  app.add_option("--goal-q", goal_q, "near the goal: |q − q_goal| per joint [rad]")->check(CLI::PositiveNumber);
  app.add_option("--goal-v", goal_v, "near the goal: |q̇| per joint [rad/s]")->check(CLI::PositiveNumber);
  app.add_option("--speed", speed, "heuristic speed [rad/s]: priority = t + weight·|q − q_goal|∞ / speed")->check(CLI::PositiveNumber);
  app.add_option("--weight", weight, "heuristic weight")->check(CLI::NonNegativeNumber);
  app.add_option("--settle", settle, "the goal controller's natural frequency [rad/s]")->check(CLI::PositiveNumber);
  app.add_option("--settle-max", settle_max,
                 "the goal controller's largest natural frequency [rad/s]: ω = clamp(sqrt(--settle-accel / |e|∞), "
                 "--settle, --settle-max), so the tail is short (default: --settle, a fixed ω)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--settle-accel", settle_accel, "with --settle-max: the acceleration ω²|e| aimed at [rad/s²]")
      ->check(CLI::PositiveNumber);
  app.add_option("--hold", hold, "a joint is held at this fraction of its declared speed limit (the speed governor)")
      ->check(CLI::Range(0.5, 1.0));
  app.add_flag("--earliest", earliest,
               "the earliest arrival (a goal window, t=\"free\"; the default for such a task): the trajectory ends at "
               "rest at the goal (not before the window opens); after the first one found the search goes on "
               "(branch and bound on s + max_d |q_d − q_goal,d| / v_d) for an earlier one until --max-expansions");
  app.add_option("--arrival-before", arrival_before,
                 "with --earliest: only arrivals at rest before this time [s] are looked for (states that cannot "
                 "make it are pruned)");
  app.add_flag("--torque-heuristic", torque_heuristic,
               "order the search with each joint's acceleration also at most f·θ_d / M_dd(q)");
  app.add_option("--max-expansions", max_expansions, "states expanded at most")->check(CLI::PositiveNumber);
  app.add_option("--csv", csv, "write the trajectory here (tvplan verify)");
  app.add_option("--basepoints", basepoints_file, "write base points here (tvplan plan --initial-basepoints)");
  app.add_option("--basepoint-step", basepoint_step, "base-point spacing [s]")->check(CLI::PositiveNumber);
  app.add_flag("--backward", backward,
               "search backward in time from rest at the goal to the start (a motion to rest at the goal, reversed in "
               "time, is a motion from rest under the same torque: M q̈ + C(q, q̇) q̇ + g is even in q̇)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  Scene scene;
  Task task;
  if (!bench::load_task("torque_oracle", scene_file, task_index, task_from, precision, scene, task)) return 2;
  const RobotModel& robot = scene.robots.at(static_cast<size_t>(task.robot));
  const int n = robot.num_dofs();
  if (robot.num_joints() != n) {
    std::cerr << "torque_oracle: one joint per dimension only\n";
    return 2;
  }
  Eigen::VectorXd theta(n);
  for (int j = 0; j < n; ++j) theta[j] = robot.joints[static_cast<size_t>(j)].max_effort;
  Dynamics dyn{scene, robot, make_dynamics_data(robot), n};
  const CollisionWorld world = make_collision_world(scene, task.robot);
  Checker checker{robot, world, make_collision_data(world), make_kinematics_data(robot), scene.parameters.precision};
  // The declared speed and acceleration limits (tvplan verify checks them at every sample).
  Eigen::VectorXd v_max(n), a_max(n), v_hold(n), tau_limit = fraction * theta;
  for (int d = 0; d < n; ++d) {
    v_max[d] = robot.dofs[static_cast<size_t>(d)].max_velocity;
    a_max[d] = robot.dofs[static_cast<size_t>(d)].max_acceleration;
    v_hold[d] = hold * v_max[d];
  }
  auto within_rates = [&](const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    for (int d = 0; d < n; ++d)
      if (std::abs(qd[d]) > v_max[d] || std::abs(qdd[d]) > a_max[d]) return false;
    return true;
  };
  if (task.timing.goal_window) earliest = true;
  if (earliest && backward) {
    std::cerr << "torque_oracle: --earliest searches forward only\n";
    return 2;
  }
  // The window opens at t_min: an arrival at rest before it waits there.
  const double t_open = task.timing.goal_window ? task.timing.goal_window->t_min : task.t_start;

  // The controls: every combination of the levels per joint.
  std::vector<Eigen::VectorXd> controls;
  {
    long long count = 1;
    for (int j = 0; j < n; ++j) count *= levels;
    for (long long c = 0; c < count; ++c) {
      Eigen::VectorXd tau(n);
      long long r = c;
      for (int j = 0; j < n; ++j) {
        const int l = static_cast<int>(r % levels);
        r /= levels;
        tau[j] = fraction * theta[j] * (-1 + 2.0 * l / (levels - 1));
      }
      controls.push_back(tau);
    }
  }
  const int substeps = std::max(1, static_cast<int>(std::lround(step / substep)));
  const double h = step / substeps;
  const int check_every = std::max(1, static_cast<int>(std::lround(check_step / h)));

  // The search runs in s, the time since its origin: forward from rest at the start (world time
  // t_start + s), or with --backward from rest at the goal (world time t_goal − s). It ends at
  // rest at `to` by s = T.
  const double T = task.t_goal - task.t_start;
  const Eigen::VectorXd from = backward ? task.q_goal : task.q_start, to = backward ? task.q_start : task.q_goal;
  auto world_time = [&](double s) { return backward ? task.t_goal - s : task.t_start + s; };
  auto free_at = [&](const Eigen::VectorXd& q, double s) { return checker.free(q, world_time(s)); };
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);

  // Integrate from (q, q̇) at s under tau for one control step, testing every check_every
  // substeps; false where a test fails.
  // Each substep's torque is the governed one (Dynamics::govern) and its q̇, q̈ keep the declared
  // limits.
  auto advance = [&](Eigen::VectorXd& q, Eigen::VectorXd& qd, double s0, const Eigen::VectorXd& tau,
                     std::vector<Sample>* samples) {
    for (int k = 1; k <= substeps; ++k) {
      const Eigen::VectorXd t = dyn.govern(q, qd, tau, h, v_hold, tau_limit);
      if (!within_rates(qd, dyn.qdd(q, qd, t))) return false;
      if (samples) samples->push_back({s0 + (k - 1) * h, q, qd, t});
      dyn.rk4(q, qd, t, h);
      if ((k % check_every == 0 || k == substeps) && !free_at(q, s0 + k * h)) return false;
    }
    return within_rates(qd, Eigen::VectorXd::Zero(n));
  };
  // The controller to rest at `to` from (q, q̇) at s: computed torque q̈* = −ω²e − 2ωq̇, τ clamped
  // to ±f·θ, held per substep; its samples appended; false on a collision, a speed or
  // acceleration limit passed, where it does not reach |e|, |q̇| < 1e-6 by T, or where `to` is
  // not free from then to T (--earliest: to the window's opening, if later). With --settle-max,
  // ω grows as |e| shrinks (ω²|e| ≈ --settle-accel), so the exponential tail is short. `rest`
  // gets the time it rests at `to` from.
  const double w_max = std::max(settle, settle_max);
  // Why the controller failed: collision, a rate limit, no convergence, the goal not free.
  long long settle_failed[4] = {0, 0, 0, 0};
  auto settle_to = [&](Eigen::VectorXd q, Eigen::VectorXd qd, double s, std::vector<Sample>* samples, double* rest) {
    long long k = 0;
    while (s + h <= T + 1e-12) {
      const Eigen::VectorXd e = q - to;
      const double e_max = e.cwiseAbs().maxCoeff();
      if (e_max < 1e-9 && qd.cwiseAbs().maxCoeff() < 1e-9) break;
      const double w = std::clamp(std::sqrt(settle_accel / std::max(e_max, 1e-300)), settle, w_max);
      Eigen::VectorXd tau = dyn.torque(q, qd, -w * w * e - 2 * w * qd);
      for (int j = 0; j < n; ++j) tau[j] = std::clamp(tau[j], -fraction * theta[j], fraction * theta[j]);
      if (!within_rates(qd, dyn.qdd(q, qd, tau))) return ++settle_failed[1], false;
      if (samples) samples->push_back({s, q, qd, tau});
      dyn.rk4(q, qd, tau, h);
      s += h;
      if (++k % check_every == 0 && !free_at(q, s)) return ++settle_failed[0], false;
    }
    const Eigen::VectorXd e = q - to;
    if (!(e.cwiseAbs().maxCoeff() < 1e-6 && qd.cwiseAbs().maxCoeff() < 1e-6)) return ++settle_failed[2], false;
    if (!free_at(to, s)) return ++settle_failed[3], false;
    const double until = earliest ? std::max(s, t_open - task.t_start) : T;
    for (double r = s; r <= until; r += check_step)
      if (!free_at(to, r)) return ++settle_failed[3], false;
    if (!free_at(to, until)) return ++settle_failed[3], false;
    if (samples) samples->push_back({s, to, zero, dyn.torque(to, zero, zero)});
    if (rest) *rest = s;
    return true;
  };

  std::vector<Node> nodes;
  // The time to the goal: within the declared speed and acceleration limits where there are
  // (a lower bound on the time to rest there: time_to_rest_at), else at --speed. With
  // `torque`, the heuristic of the search's order: the acceleration is also at most
  // f·θ_d / M_dd(q) (what the joint's torque gives alone; not a bound, the others' torques add).
  auto time_to_go = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, bool torque) {
    const Eigen::MatrixXd M = torque ? dyn.mass(q) : Eigen::MatrixXd();
    double r = 0;
    for (int d = 0; d < n; ++d) {
      const double e = to[d] - q[d];
      const double a = torque ? std::min(a_max[d], tau_limit[d] / M(d, d)) : a_max[d];
      r = std::max(r, std::isfinite(v_max[d]) ? time_to_rest_at(e, qd[d], v_max[d], a) : std::abs(e) / speed);
    }
    return r;
  };
  auto priority = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double s) {
    return s + weight * time_to_go(q, qd, torque_heuristic);
  };
  nodes.push_back({from, zero, 0.0, -1, zero, priority(from, zero, 0.0)});
  auto key = [&](const Node& v) {
    std::uint64_t k = 1469598103934665603ull;
    auto mix = [&](long long x) { k = (k ^ static_cast<std::uint64_t>(x)) * 1099511628211ull; };
    for (int j = 0; j < n; ++j) mix(std::llround(v.q[j] / q_cell)), mix(std::llround(v.qd[j] / v_cell));
    mix(std::llround(v.t / t_bucket));
    return k;
  };
  std::unordered_map<std::uint64_t, int> seen;
  auto cmp = [&](int a, int b) {
    const Node& x = nodes[static_cast<size_t>(a)];
    const Node& y = nodes[static_cast<size_t>(b)];
    return x.priority > y.priority || (x.priority == y.priority && a > b);
  };
  std::priority_queue<int, std::vector<int>, decltype(cmp)> open(cmp);
  open.push(0);
  long long expansions = 0;
  int found = -1;
  // arrival: --earliest's best rest time so far (s), or the bound asked for.
  double best = 1e300, latest = 0, arrival = earliest ? arrival_before - task.t_start : kInfinity;
  long long pruned = 0;
  size_t closest = 0;  // the state nearest the goal
  long long settled_late = 0;  // --earliest: brought to rest, but not before the best arrival
  while (!open.empty() && expansions < max_expansions) {
    const int i = open.top();
    open.pop();
    const Node cur = nodes[static_cast<size_t>(i)];
    // Branch and bound: a state that cannot reach the goal before the best arrival is skipped.
    if (cur.t + time_to_go(cur.q, cur.qd, false) >= arrival) {
      ++pruned;
      continue;
    }
    ++expansions;
    const double dist = (cur.q - to).cwiseAbs().maxCoeff();
    if (dist < best) closest = static_cast<size_t>(i);
    best = std::min(best, dist);
    latest = std::max(latest, cur.t);
    double rest = 0;
    if (dist <= goal_q && cur.qd.cwiseAbs().maxCoeff() <= goal_v && settle_to(cur.q, cur.qd, cur.t, nullptr, &rest)) {
      if (!earliest) {
        found = i;
        break;
      }
      if (rest < arrival) {
        found = i, arrival = rest;
        std::cerr << "arrival at rest " << world_time(rest) << " s after " << expansions << " expansions\n";
      } else {
        ++settled_late;
      }
    }
    if (cur.t + step > T) continue;
    for (const Eigen::VectorXd& tau : controls) {
      Eigen::VectorXd q = cur.q, qd = cur.qd;
      if (!advance(q, qd, cur.t, tau, nullptr)) continue;
      Node next{q, qd, cur.t + step, i, tau, priority(q, qd, cur.t + step)};
      const std::uint64_t k = key(next);
      if (!seen.try_emplace(k, static_cast<int>(nodes.size())).second) continue;
      nodes.push_back(next);
      open.push(static_cast<int>(nodes.size()) - 1);
    }
    if (expansions % 20000 == 0)
      std::cerr << expansions << " expanded, " << nodes.size() << " states, closest " << best << " rad, latest t "
                << world_time(latest) << "\n";
  }
  std::cout << (backward ? "backward" : "forward") << (earliest ? " earliest" : "") << ": expanded " << expansions
            << ", pruned " << pruned << ", states " << nodes.size() << ", collision tests " << checker.tests << ", closest " << best << " rad, latest t " << world_time(latest)
            << " s: " << (found >= 0 ? "found" : "no trajectory") << (open.empty() ? " (exhausted)" : "")
            << "; goal controller failed: " << settle_failed[0] << " collision, " << settle_failed[1] << " rate limit, "
            << settle_failed[2] << " not at rest, " << settle_failed[3] << " goal not free; " << settled_late
            << " at rest too late\n";
  {
    const Node& c = nodes[closest];
    std::cout << "nearest the goal: t " << world_time(c.t) << " s, q − q_goal " << (c.q - to).transpose() << " rad, q̇ "
              << c.qd.transpose() << " rad/s\n";
  }
  if (found < 0) return 1;

  // The controls from the origin, re-simulated with the samples kept.
  std::vector<int> chain;
  for (int i = found; i > 0; i = nodes[static_cast<size_t>(i)].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  std::vector<Sample> samples;
  Eigen::VectorXd q = from, qd = zero;
  double s = 0;
  for (int i : chain) {
    if (!advance(q, qd, s, nodes[static_cast<size_t>(i)].tau, &samples)) {
      std::cerr << "torque_oracle: the re-simulation collides\n";
      return 1;
    }
    s += step;
  }
  if (!settle_to(q, qd, s, &samples, nullptr)) {
    std::cerr << "torque_oracle: the controller failed on re-simulation\n";
    return 1;
  }
  const double s_rest = samples.back().t;
  std::cout << "near the end at t = " << world_time(s) << " s (" << chain.size() << " control steps), at rest there from t = "
            << world_time(s_rest) << " s\n";
  // In world time: q̇ changes sign where the search ran backward; q̈ and τ do not.
  struct Out {
    double t;
    Eigen::VectorXd q, qd, qdd;
  };
  std::vector<Out> out;
  for (const Sample& v : samples) {
    const Eigen::VectorXd a = v.t < s_rest ? dyn.qdd(v.q, v.qd, v.tau) : zero;
    out.push_back({world_time(v.t), v.q, backward ? Eigen::VectorXd(-v.qd) : v.qd, a});
  }
  // Held at the goal to T, or with --earliest until the window opens (the file ends there).
  const double s_end = earliest ? std::max(s_rest, t_open - task.t_start) : T;
  for (double r = s_rest + substep; r < s_end - 1e-9; r += substep) out.push_back({world_time(r), to, zero, zero});
  if (s_end > s_rest) out.push_back({world_time(s_end), to, zero, zero});
  if (backward) std::reverse(out.begin(), out.end());
  SampledTrajectory st;
  double worst = 0;
  for (const Out& o : out) {
    st.t.push_back(o.t);
    st.states.push_back({o.q, o.qd, o.qdd});
    st.effort.push_back(dyn.torque(o.q, o.qd, o.qdd));
    for (int j = 0; j < n; ++j) worst = std::max(worst, std::abs(st.effort.back()[j]) / theta[j]);
  }
  std::cout << "largest torque " << worst << " of the limit\n";
  if (!csv.empty()) write_file_atomically(csv, [&](std::ostream& o) { write_trajectory_csv(o, robot, st); });
  if (!basepoints_file.empty()) {
    // Base points where the robot moves, about every basepoint_step.
    BasePointTrajectory b;
    b.points.push_back({task.q_start, task.t_start});
    for (size_t i = 0; i + 1 < st.t.size(); ++i) {
      const bool moving = st.states[i].qd.cwiseAbs().maxCoeff() > 1e-7 || st.states[i + 1].qd.cwiseAbs().maxCoeff() > 1e-7;
      if (moving && st.t[i] >= b.points.back().t + basepoint_step - 1e-9) b.points.push_back({st.states[i].q, st.t[i]});
    }
    if (st.t.back() - b.points.back().t < basepoint_step / 2) b.points.pop_back();
    b.points.push_back({task.q_goal, st.t.back()});
    write_file_atomically(basepoints_file, [&](std::ostream& o) { write_basepoints_csv(o, robot, b); });
  }
  return 0;
}
