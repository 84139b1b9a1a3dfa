// A space-time oracle and peer for tvplan (issue 21 item 1, issue 17 item 5): OMPL 1.5's
// RRTConnect in the time-configuration space (q, t) of section 4.5.
//
// OMPL 1.5.2 (Debian's libompl-dev) has no SpaceTimeStateSpace and no ST-RRT* (both came with
// OMPL 1.6, Grothe et al., ICRA 2022), so the space-time formulation is built here from its
// parts: a compound of the robot's RealVectorStateSpace within the joint limits and a bounded
// TimeStateSpace, and a directed MotionValidator. A motion from (q_a, t_a) to (q_b, t_b) is
// valid only forward in time (t_b > t_a) and within the joint speed limits
// (|q_b,j − q_a,j| ≤ υ_j · (t_b − t_a)); a motion with q_b = q_a is waiting. RRTConnect grows
// its goal tree with the motions reversed (it asks checkMotion(new, tree node) there), so both
// trees keep time running from start to goal.
//
// A state is valid when the robot, placed at q, is farther than the scene's precision p from
// every obstacle placed at t and from itself: tvplan's own collision world and safety-distance
// test (free_with_safety_distance), as tools/ompl_peer does. Motions are checked at discrete
// states only, every --check-q [rad | m] of the largest joint step and every --check-t [s] of
// time, whichever needs more (OMPL's discrete motion checking, not a proof between states); the
// path is therefore written as a CSV (--csv) for `tvplan verify`, whose collision test is exact
// between samples. That CSV is the path as it is: piecewise linear, with velocity steps at the
// nodes and no rest at the ends, so verify reports its continuity, rest and torque honestly.
// What the oracle shows is kinematic solvability within the speed limits (no dynamics).
//
// Goal: the task's goal configuration at its goal time, or for a goal window (issue 17:
// <goal t="free"> or t_min/t_max) at any of --goal-times times spread over the window; the
// first solution's arrival is the time of the goal state it reached (RRTConnect does not
// optimise it; a horizon growing per restarted round, as ST-RRT* bounds time, solved nothing
// in 3 × 60 s wall at load 15 on the free-time rotating cube, so it was dropped).
//
// Usage: ompl_spacetime SCENE [--task N] [--task-from CSV] [--speed V] [--runs N]
//                             [--time-limit S] [--csv FILE]
// Built only with -DTVPLAN_OMPL_PEER=ON. One line per run, then a summary line.
#include <CLI/CLI.hpp>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/TimeStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "io/io.h"
#include "kinematics/kinematics.h"
#include "stats.h"

namespace {

using namespace tvplan;
namespace ob = ompl::base;
constexpr double kPi = 3.14159265358979323846;
namespace og = ompl::geometric;

/// The collision question of one state: tvplan's world and scratch for the task's robot.
struct StateChecker {
  StateChecker(const RobotModel& r, const CollisionWorld& w, double precision)
      : robot(r), world(w), collision(make_collision_data(w)), kinematics(make_kinematics_data(r)), p(precision) {}
  const RobotModel& robot;
  const CollisionWorld& world;
  CollisionData collision;
  KinematicsData kinematics;
  double p;
  long long tests = 0;  ///< configurations placed and tested

  /// --rest-ends: per dimension the acceleration bound a_j and speed limit υ_j, and the ends
  /// (empty a: no constraint).
  Eigen::VectorXd a, v, q_start, q_goal;
  double t_start = 0, t_goal = 0;
  bool goal_side = false;  ///< a fixed goal time (a window has many; only the start side then)

  /// Farthest a dimension gets in time T from rest within |q̈| ≤ a and |q̇| ≤ υ.
  static double reach(double a, double v, double T) {
    if (T <= 0) return 0;
    return T <= v / a ? 0.5 * a * T * T : v * T - v * v / (2 * a);
  }
  /// A necessary condition of resting at the ends (section 4.5) under the acceleration bounds:
  /// (q, t) is reachable from (q_start, t_start) at rest and can reach (q_goal, t_goal) at rest.
  bool reachable_from_rest(const Eigen::VectorXd& q, double t) const {
    for (int j = 0; j < a.size(); ++j) {
      if (std::abs(q[j] - q_start[j]) > reach(a[j], v[j], t - t_start) * (1 + 1e-12) + 1e-12) return false;
      if (goal_side && std::abs(q_goal[j] - q[j]) > reach(a[j], v[j], t_goal - t) * (1 + 1e-12) + 1e-12) return false;
    }
    return true;
  }

  bool free(const Eigen::VectorXd& q, double t) {
    ++tests;
    if (!within_limits(robot, q)) return false;
    if (a.size() > 0 && !reachable_from_rest(q, t)) return false;
    forward_kinematics(robot, q, kinematics);
    place_bodies(world, collision, kinematics.X_WL, t);
    return free_with_safety_distance(world, collision, p);
  }
};

/// (q, t) of a compound state: subspace 0 the configuration, subspace 1 the time.
Eigen::VectorXd config_of(const ob::State* s, int n) {
  const auto* c = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0);
  Eigen::VectorXd q(n);
  for (int j = 0; j < n; ++j) q[j] = c->values[j];
  return q;
}
double time_of(const ob::State* s) { return s->as<ob::CompoundState>()->as<ob::TimeStateSpace::StateType>(1)->position; }

/// Forward in time, within the speed limits, and free at discrete states along the segment.
class SpaceTimeMotionValidator : public ob::MotionValidator {
 public:
  SpaceTimeMotionValidator(const ob::SpaceInformationPtr& si, StateChecker& checker, Eigen::VectorXd speed,
                           double check_q, double check_t)
      : ob::MotionValidator(si), checker_(checker), speed_(std::move(speed)), check_q_(check_q), check_t_(check_t) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const int n = static_cast<int>(speed_.size());
    const double t1 = time_of(s1), t2 = time_of(s2);
    const double dt = t2 - t1;
    if (!(dt > 0)) {
      ++invalid_;
      return false;
    }
    const Eigen::VectorXd q1 = config_of(s1, n), q2 = config_of(s2, n);
    const Eigen::VectorXd dq = (q2 - q1).cwiseAbs();
    for (int j = 0; j < n; ++j)
      if (dq[j] > speed_[j] * dt) {
        ++invalid_;
        return false;
      }
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(dq.maxCoeff() / check_q_, dt / check_t_))));
    for (int i = 1; i <= steps; ++i) {
      const double s = static_cast<double>(i) / steps;
      if (!checker_.free(q1 + s * (q2 - q1), t1 + s * dt)) {
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    // Only the planners that need the last valid state call this; RRTConnect does not.
    last.second = 0;
    si_->copyState(last.first, s1);
    return checkMotion(s1, s2);
  }

 private:
  StateChecker& checker_;
  Eigen::VectorXd speed_;
  double check_q_, check_t_;
};

struct Run {
  bool solved = false;
  double seconds = 0;   ///< OMPL's planning time (getLastPlanComputationTime)
  double arrival = 0;   ///< [s] the time of the goal state reached
  long long tests = 0;  ///< configurations tested
  double reached = 0;   ///< --grid: the last time a grid state was reached (where every branch ends, if unsolved)
  std::vector<std::pair<Eigen::VectorXd, double>> path;  ///< (q, t) of the path's states
};

struct Problem {
  const Scene& scene;
  const Task& task;
  Eigen::VectorXd speed;  ///< υ_j per dimension
  Eigen::VectorXd acceleration;  ///< --rest-ends: a_j per dimension; empty: no rest constraint
  double check_q, check_t;
  int goal_times;
  double range;  ///< RRTConnect's range, 0: OMPL's default
};

Run run_once(const Problem& pb, double time_limit, double t_upper) {
  const Task& task = pb.task;
  const RobotModel& robot = pb.scene.robots.at(static_cast<size_t>(task.robot));
  const CollisionWorld world = make_collision_world(pb.scene, task.robot);
  StateChecker checker(robot, world, pb.scene.parameters.precision);
  const int n = robot.num_dofs();
  if (pb.acceleration.size() > 0) {
    checker.a = pb.acceleration, checker.v = pb.speed;
    checker.q_start = task.q_start, checker.q_goal = task.q_goal;
    checker.t_start = task.t_start, checker.t_goal = task.t_goal;
    checker.goal_side = !task.timing.goal_window;
  }

  // Goal times: the goal time, or --goal-times times spread over the window (issue 17).
  std::vector<double> goal_times{task.t_goal};
  if (task.timing.goal_window) {
    const double lo = std::max(task.timing.goal_window->t_min, task.t_start), hi = std::max(lo, t_upper);
    goal_times.clear();
    for (int k = 0; k < pb.goal_times; ++k) goal_times.push_back(lo + (hi - lo) * (k + 1) / pb.goal_times);
  }

  auto qspace = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int j = 0; j < n; ++j) {
    const Dof& d = robot.dofs[static_cast<size_t>(j)];
    bounds.setLow(static_cast<unsigned>(j), std::isfinite(d.lower) ? d.lower : -kPi);
    bounds.setHigh(static_cast<unsigned>(j), std::isfinite(d.upper) ? d.upper : kPi);
  }
  qspace->setBounds(bounds);
  auto tspace = std::make_shared<ob::TimeStateSpace>();
  tspace->setBounds(task.t_start, t_upper);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  // Distance: one second of time weighs as much as the largest joint moves in it, so the
  // nearest node is one the speed limits can plausibly join.
  space->addSubspace(qspace, 1.0);
  space->addSubspace(tspace, pb.speed.maxCoeff());

  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr si = setup.getSpaceInformation();
  setup.setStateValidityChecker([&](const ob::State* s) { return checker.free(config_of(s, n), time_of(s)); });
  si->setMotionValidator(std::make_shared<SpaceTimeMotionValidator>(si, checker, pb.speed, pb.check_q, pb.check_t));

  auto make_state = [&](const Eigen::VectorXd& q, double t) {
    ob::ScopedState<ob::CompoundStateSpace> s(space);
    auto* c = s->as<ob::RealVectorStateSpace::StateType>(0);
    for (int j = 0; j < n; ++j) c->values[j] = q[j];
    s->as<ob::TimeStateSpace::StateType>(1)->position = t;
    return s;
  };
  setup.addStartState(make_state(task.q_start, task.t_start));
  auto goal = std::make_shared<ob::GoalStates>(si);
  for (double t : goal_times) goal->addState(make_state(task.q_goal, t));
  setup.setGoal(goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  if (pb.range > 0) planner->setRange(pb.range);
  setup.setPlanner(planner);

  Run r;
  const ob::PlannerStatus status = setup.solve(time_limit);
  r.seconds = setup.getLastPlanComputationTime();
  r.tests = checker.tests;
  r.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (r.solved) {
    og::PathGeometric& path = setup.getSolutionPath();
    for (const ob::State* s : path.getStates()) r.path.emplace_back(config_of(s, n), time_of(s));
    r.arrival = r.path.back().second;
  }
  return r;
}

/// The brute-force oracle (--grid DT): a breadth-first search over a space-time grid for robots
/// of at most 3 dimensions. Layer k is the time t_start + k·Δt; a cell is q_start + i·h with
/// h_j = υ_j·Δt, so each of the 3ⁿ moves (waiting included) to a neighbouring cell of the next
/// layer is at most the speed limit; a move is taken when its end state and the states checked
/// along it (--check-q, --check-t) are free. The goal is joined from a cell within one step of it
/// by the same motion check: at t_goal for a fixed goal time, else at the first layer inside the
/// window that can (the earliest arrival at this resolution). Deterministic; it says "no path on
/// this grid", which is evidence, not a proof, that the task is kinematically unsolvable.
Run grid_search(const Problem& pb, double grid_dt) {
  const Task& task = pb.task;
  const RobotModel& robot = pb.scene.robots.at(static_cast<size_t>(task.robot));
  const CollisionWorld world = make_collision_world(pb.scene, task.robot);
  StateChecker checker(robot, world, pb.scene.parameters.precision);
  const int n = robot.num_dofs();
  const auto t0 = std::chrono::steady_clock::now();
  const int K = std::max(1, static_cast<int>(std::ceil((task.t_goal - task.t_start) / grid_dt)));
  const double dt = (task.t_goal - task.t_start) / K;
  const double t_arrive_min = task.timing.goal_window ? std::max(task.timing.goal_window->t_min, task.t_start) : task.t_goal;
  const Eigen::VectorXd h = pb.speed * dt;
  std::vector<int> lo(n), size(n);
  long long cells = 1;
  for (int j = 0; j < n; ++j) {
    const Dof& d = robot.dofs[static_cast<size_t>(j)];
    lo[j] = static_cast<int>(std::ceil((d.lower - task.q_start[j]) / h[j] - 1e-9));
    const int hi = static_cast<int>(std::floor((d.upper - task.q_start[j]) / h[j] + 1e-9));
    size[j] = hi - lo[j] + 1;
    cells *= size[j];
  }
  auto q_of = [&](long long c) {
    Eigen::VectorXd q(n);
    for (int j = 0; j < n; ++j) {
      q[j] = task.q_start[j] + (lo[j] + static_cast<int>(c % size[j])) * h[j];
      c /= size[j];
    }
    return q;
  };
  // A motion forward in time from (qa, ta) to (qb, tb), checked as the validator checks it.
  auto motion_free = [&](const Eigen::VectorXd& qa, double ta, const Eigen::VectorXd& qb, double tb) {
    const double span = (qb - qa).cwiseAbs().maxCoeff();
    const int steps = std::max(1, static_cast<int>(std::ceil(std::max(span / pb.check_q, (tb - ta) / pb.check_t))));
    for (int i = 1; i <= steps; ++i) {
      const double s = static_cast<double>(i) / steps;
      if (!checker.free(qa + s * (qb - qa), ta + s * (tb - ta))) return false;
    }
    return true;
  };
  long long start_cell = 0;
  for (int j = n - 1; j >= 0; --j) start_cell = start_cell * size[j] + (0 - lo[j]);
  std::vector<std::vector<long long>> parent(static_cast<size_t>(K));  // parent cell, −1: not reached
  parent[0].assign(static_cast<size_t>(cells), -1);
  parent[0][static_cast<size_t>(start_cell)] = start_cell;
  int moves = 1;
  for (int j = 0; j < n; ++j) moves *= 3;
  Run r;
  for (int k = 0; k < K; ++k) {
    const double t = task.t_start + k * dt, t_next = task.t_start + (k + 1) * dt;
    // Join the goal from this layer?
    if (t_next >= t_arrive_min - 1e-9) {
      for (long long c = 0; c < cells && !r.solved; ++c) {
        if (parent[static_cast<size_t>(k)][static_cast<size_t>(c)] < 0) continue;
        const Eigen::VectorXd q = q_of(c);
        if (((q - task.q_goal).cwiseAbs().array() > h.array() * (1 + 1e-9)).any()) continue;
        if (!motion_free(q, t, task.q_goal, t_next)) continue;
        r.solved = true, r.arrival = t_next;
        r.path.emplace_back(task.q_goal, t_next);
        long long cell = c;
        for (int i = k; i >= 0; --i) {
          r.path.emplace_back(q_of(cell), task.t_start + i * dt);
          cell = parent[static_cast<size_t>(i)][static_cast<size_t>(cell)];
        }
        std::reverse(r.path.begin(), r.path.end());
      }
      if (r.solved) break;
    }
    if (k + 1 == K) break;
    std::vector<long long>& next = parent[static_cast<size_t>(k + 1)];
    next.assign(static_cast<size_t>(cells), -1);
    std::vector<signed char> state_free(static_cast<size_t>(cells), -1);  // the next layer's states, tested once
    for (long long c = 0; c < cells; ++c) {
      if (parent[static_cast<size_t>(k)][static_cast<size_t>(c)] < 0) continue;
      const Eigen::VectorXd q = q_of(c);
      for (int m = 0; m < moves; ++m) {
        long long to = 0, stride = 1;
        bool inside = true;
        long long rest = c;
        int mm = m;
        for (int j = 0; j < n; ++j) {
          const int i = static_cast<int>(rest % size[j]) + (mm % 3) - 1;
          rest /= size[j], mm /= 3;
          inside = inside && i >= 0 && i < size[j];
          to += stride * i, stride *= size[j];
        }
        if (!inside || next[static_cast<size_t>(to)] >= 0) continue;
        signed char& f = state_free[static_cast<size_t>(to)];
        const Eigen::VectorXd q_to = q_of(to);
        if (f < 0) f = checker.free(q_to, t_next) ? 1 : 0;
        if (f == 0) continue;
        if (motion_free(q, t, q_to, t_next)) next[static_cast<size_t>(to)] = c;
      }
    }
    if (std::none_of(next.begin(), next.end(), [](long long p) { return p >= 0; })) break;  // every branch blocked
    r.reached = t_next;
  }
  r.tests = checker.tests;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// The path as a trajectory CSV for `tvplan verify`: linear in each segment, sampled every
/// `step` seconds and at every node (the later segment's velocity there), accelerations zero.
void write_path_csv(const std::string& file, const RobotModel& robot, const Run& run, double step) {
  SampledTrajectory st;
  const size_t m = run.path.size();
  for (size_t i = 0; i + 1 < m; ++i) {
    const auto& [qa, ta] = run.path[i];
    const auto& [qb, tb] = run.path[i + 1];
    const Eigen::VectorXd v = (qb - qa) / (tb - ta);
    const int k = std::max(1, static_cast<int>(std::ceil((tb - ta) / step)));
    for (int s = 0; s < k; ++s) {
      const double t = ta + (tb - ta) * s / k;
      st.t.push_back(t);
      st.states.push_back({qa + (qb - qa) * (static_cast<double>(s) / k), v, Eigen::VectorXd::Zero(v.size())});
      st.effort.emplace_back();
    }
  }
  st.t.push_back(run.path.back().second);
  st.states.push_back({run.path.back().first, Eigen::VectorXd::Zero(robot.num_dofs()), Eigen::VectorXd::Zero(robot.num_dofs())});
  st.effort.emplace_back();
  write_file_atomically(file, [&](std::ostream& out) { write_trajectory_csv(out, robot, st); });
}

/// An estimate of the largest |q̈_j| the effort limits allow near rest (q̇ = 0), where the
/// tasks start and end: M(q) q̈ = τ − g(q) (eq. 6.8 with q̇ = 0), so |q̈_j| ≤ Σ_k |M⁻¹_jk|
/// (θ_k + |g_k(q)|), maximised over the start, the goal and 2000 random configurations (mt19937
/// seed 1) — sampled, so an estimate, not a bound; the columns of M(q) are Newton–Euler's
/// efforts for q̈ = e_k minus those for q̈ = 0. Needs one joint per dimension with a = 1.
Eigen::VectorXd acceleration_near_rest(const Scene& scene, const Task& task) {
  const RobotModel& robot = scene.robots.at(static_cast<size_t>(task.robot));
  const int n = robot.num_dofs();
  DynamicsData dyn = make_dynamics_data(robot);
  std::mt19937_64 rng(1);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(n), zero = Eigen::VectorXd::Zero(n), effort(n);
  for (const Joint& j : robot.joints) effort[j.dof] = j.max_effort;
  for (int i = 0; i < 2002; ++i) {
    Eigen::VectorXd q(n);
    if (i == 0) q = task.q_start;
    else if (i == 1) q = task.q_goal;
    else
      for (int j = 0; j < n; ++j) {
        const Dof& d = robot.dofs[static_cast<size_t>(j)];
        q[j] = std::uniform_real_distribution<double>(std::isfinite(d.lower) ? d.lower : -kPi,
                                                      std::isfinite(d.upper) ? d.upper : kPi)(rng);
      }
    inverse_dynamics(robot, dyn, q, zero, zero, scene.gravity);
    const Eigen::VectorXd g = dyn.tau;
    Eigen::MatrixXd M(n, n);
    for (int k = 0; k < n; ++k) {
      inverse_dynamics(robot, dyn, q, zero, Eigen::VectorXd::Unit(n, k), scene.gravity);
      M.col(k) = dyn.tau - g;
    }
    const Eigen::VectorXd bound = M.inverse().cwiseAbs() * (effort + g.cwiseAbs());
    if (i < 2) std::cout << (i == 0 ? "rest-ends: at the start up to" : "rest-ends: at the goal up to") << " "
                         << bench::fixed(bound[0], 4) << (n > 1 ? " " + bench::fixed(bound[1], 4) : std::string()) << (n > 2 ? " …" : "") << "\n";
    a = a.cwiseMax(bound);
  }
  for (int j = 0; j < n; ++j) a[j] = std::min(a[j], robot.dofs[static_cast<size_t>(j)].max_acceleration);
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ompl_spacetime: OMPL RRTConnect in the space-time (q, t) of a tvplan task (forward in time, within speed limits)"};
  std::string scene_file, task_from, csv, basepoints;
  int task_index = 0, runs = 1, goal_times = 200;
  bool rest_ends = false;
  double precision = 0;
  double grid = 0;
  double time_limit = 60, speed = 0, check_q = 0.005, check_t = 0.02, range = 0, csv_step = 0.01;
  app.add_option("scene", scene_file, "scene file (XML)")->required()->check(CLI::ExistingFile);
  app.add_option("--task", task_index, "task index")->check(CLI::NonNegativeNumber);
  app.add_option("--task-from", task_from,
                 "base-point CSV (tvplan_bench --dump-dir): start = its first row, goal = its last row (q and t)");
  app.add_option("--speed", speed, "speed limit [rad/s | m/s] for every dimension the scene gives none")
      ->check(CLI::PositiveNumber);
  app.add_option("--precision", precision,
                 "safety distance p [m] instead of the scene's (tvplan_bench's rotating-cube series plans with 0.01)")
      ->check(CLI::PositiveNumber);
  app.add_option("--runs", runs, "runs (OMPL's generator seeded once with 1; the runs continue its sequence)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--time-limit", time_limit, "limit per run [s]")->check(CLI::PositiveNumber);
  app.add_option("--check-q", check_q, "motion check: largest joint step between checked states [rad | m]")
      ->check(CLI::PositiveNumber);
  app.add_option("--check-t", check_t, "motion check: largest time step between checked states [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--goal-times", goal_times, "goal window: goal states spread over it")->check(CLI::Range(1, 100000));
  app.add_option("--range", range, "RRTConnect's range (0: OMPL's default)")->check(CLI::NonNegativeNumber);
  app.add_flag("--rest-ends", rest_ends,
               "also require each state reachable from rest at the start and, with a fixed goal time, able to "
               "stop at the goal, with the accelerations the effort limits allow near rest (a necessary condition "
               "of the torque limits, estimated)");
  app.add_option("--grid", grid,
                 "brute force instead of OMPL: breadth-first search on a space-time grid with this time step [s] "
                 "(cells one speed-limit step apart; at most 3 dimensions)")
      ->check(CLI::PositiveNumber);
  app.add_option("--csv", csv, "write the first run's path here as a trajectory CSV for tvplan verify");
  app.add_option("--basepoints", basepoints,
                 "write the first run's path states as a base-point CSV (for tvplan rate --basepoints: the task's "
                 "trajectory type through them, rated under every limit)");
  app.add_option("--csv-step", csv_step, "sample step of that CSV [s]")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  ompl::RNG::setSeed(1);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  Scene scene;
  Task task;
  try {
    scene = load_scene(scene_file);
    if (static_cast<size_t>(task_index) >= scene.tasks.size())
      throw InputError(scene_file + ": no task " + std::to_string(task_index) + " (the scene has " +
                       std::to_string(scene.tasks.size()) + ")");
    task = scene.tasks[static_cast<size_t>(task_index)];
    if (precision > 0) scene.parameters.precision = precision;
    if (!task_from.empty()) {
      const BasePointTrajectory b = read_basepoints_csv(task_from, scene.robots.at(static_cast<size_t>(task.robot)));
      task.q_start = b.points.front().q, task.t_start = b.points.front().t;
      task.q_goal = b.points.back().q, task.t_goal = b.points.back().t;
      task.timing = TaskTiming{};
    }
  } catch (const InputError& e) {
    std::cerr << "ompl_spacetime: " << e.what() << "\n";
    return 2;
  }
  if (!task.timing.vias.empty() || task.timing.moving_goal) {
    std::cerr << "ompl_spacetime: " << scene_file << ": task " << task_index
              << " has vias or a moving goal; only a fixed goal or a goal window is planned\n";
    return 2;
  }
  const RobotModel& robot = scene.robots.at(static_cast<size_t>(task.robot));
  Eigen::VectorXd v(robot.num_dofs());
  for (int j = 0; j < robot.num_dofs(); ++j) {
    const double limit = robot.dofs[static_cast<size_t>(j)].max_velocity;
    if (!std::isfinite(limit) && speed <= 0) {
      std::cerr << "ompl_spacetime: " << scene_file << ": joint '" << robot.dofs[static_cast<size_t>(j)].name
                << "' has no velocity limit; give --speed\n";
      return 2;
    }
    v[j] = std::isfinite(limit) ? limit : speed;
  }
  Eigen::VectorXd a;
  if (rest_ends) {
    bool simple = robot.num_joints() == robot.num_dofs();
    for (const Joint& j : robot.joints) simple = simple && j.dep_a == 1 && std::isfinite(j.max_effort);
    if (!simple) {
      std::cerr << "ompl_spacetime: " << scene_file << ": --rest-ends needs one joint per dimension with a finite effort limit\n";
      return 2;
    }
    a = acceleration_near_rest(scene, task);
    std::cout << "rest-ends: acceleration near rest up to";
    for (int j = 0; j < a.size(); ++j) std::cout << " " << bench::fixed(a[j], 4);
    std::cout << " per s² (" << robot.dofs[0].name << "…)\n";
  }
  if (grid > 0 && (robot.num_dofs() > 3 || rest_ends)) {
    std::cerr << "ompl_spacetime: --grid is for at most 3 dimensions and without --rest-ends (the grid's first step "
                 "would be a whole cell)\n";
    return 2;
  }
  const Problem pb{scene, task, v, a, check_q, check_t, goal_times, range};

  {
    // How long the robot may rest at its ends: the start configuration held from t_start, the
    // goal configuration held until t_goal, scanned every 1 ms with the safety distance p. If the
    // start must be left within X s, a motion from rest with |q̈| ≤ a moves at most a·X²/2 by then.
    const CollisionWorld world = make_collision_world(scene, task.robot);
    StateChecker checker(robot, world, scene.parameters.precision);
    double hold_start = 0, hold_goal = 0;
    const double span = task.t_goal - task.t_start;
    while (hold_start < span && checker.free(task.q_start, task.t_start + hold_start + 1e-3)) hold_start += 1e-3;
    while (hold_goal < span && checker.free(task.q_goal, task.t_goal - hold_goal - 1e-3)) hold_goal += 1e-3;
    std::cout << "rest: the start configuration stays free for " << bench::fixed(hold_start, 3)
              << " s after t_start, the goal configuration for " << bench::fixed(hold_goal, 3)
              << " s before t_goal (p = " << scene.parameters.precision << " m, 1 ms scan)\n";
  }
  int solved = 0;
  std::vector<double> seconds, arrivals;
  for (int i = 0; i < runs; ++i) {
    const Run r = grid > 0 ? grid_search(pb, grid) : run_once(pb, time_limit, task.t_goal);
    std::cout << "run " << i + 1 << ": " << (r.solved ? "solved" : "not solved") << ", planning "
              << bench::fixed(r.seconds, 4) << " s, " << r.tests << " states tested";
    if (grid > 0 && !r.solved) std::cout << ", grid reached up to t = " << bench::fixed(r.reached, 2) << " s";
    if (r.solved) std::cout << ", arrival " << bench::fixed(r.arrival, 3) << " s, " << r.path.size() << " states";
    std::cout << std::endl;
    seconds.push_back(r.seconds);
    if (r.solved) {
      ++solved;
      arrivals.push_back(r.arrival);
      if (!csv.empty() && solved == 1) write_path_csv(csv, robot, r, csv_step);
      if (!basepoints.empty() && solved == 1) {
        BasePointTrajectory b;
        for (const auto& [q, t] : r.path) b.points.push_back(BasePoint{q, t});
        write_file_atomically(basepoints, [&](std::ostream& out) { write_basepoints_csv(out, robot, b); });
      }
    }
  }
  std::sort(seconds.begin(), seconds.end());
  std::sort(arrivals.begin(), arrivals.end());
  auto med = [](const std::vector<double>& x) { return x.empty() ? 0.0 : x[x.size() / 2]; };
  std::cout << "summary: " << solved << "/" << runs << " solved, median planning " << bench::fixed(med(seconds), 4)
            << " s, median arrival " << (arrivals.empty() ? std::string("-") : bench::fixed(med(arrivals), 3) + " s")
            << " (window " << bench::fixed(task.t_start, 3) << " .. " << bench::fixed(task.t_goal, 3) << " s)\n";
  return solved > 0 ? 0 : 1;
}
