// The space-time warm start (initial_path.h): seed 001's A* in the configuration time-space
// (section 2.2, lines 130–140), with hard constraints instead of the seed's costs.
//
// Seed 001 prices a location (x, y) at time t by its occupancy probability plus the probability
// that a robot of higher priority covers it (the OCR text reads "P(occ,,,)"; read as P(occ_xy)).
// Our worlds are exact: a state is either free or not, so here a state (grid point, time step)
// is free when the robot there keeps p from the static obstacles and p + m from every moving
// obstacle at that time, and A* minimises the arrival time (every move and every wait is one
// step). Rules chosen here (the seed leaves them open):
// - The grid is static_path_initial's (cell h = p along a prismatic dimension), but of at most
//   160 points per dimension (rooms-5's 15 m at p = 0.1 m keeps p).
// - One step lasts τ = max_j h_j / (½ v_max,j): a move of one cell per step is at most half the
//   speed limit along each dimension, which leaves the bang-bang blends of the planner's
//   trajectory (section 5.4) room to accelerate. Unless the static shortest path (in steps)
//   would then take more than 60 % of the task's time (the rest is for waiting): then τ is
//   shorter, down to the speed limit's h_j / v_max,j. (rooms-5's goal times, 2·d/v + 4 s,
//   leave only 4 s for waits at half the speed limit.)
// - Without a speed limit (the rotating cube's arm has torque limits only; issue 21 item 1):
//   the speeds at which speed alone takes a joint's whole torque (torque_speeds) stand in for
//   the speed limits, a move one cell at their full value, and the search keeps rest-to-motion
//   at the start: a grid point c is reached at time t after t_start only if
//   |c_d − q_start,d| ≤ ½·a_d·t² + h_d, a_d the most |q̈_d| the torque limits give at rest at
//   q_start (rest_accelerations). Neither is a proof; they keep the start's departure within
//   what the torque allows. Where no joint has a torque limit τ comes from the 60 % rule alone.
// - The margin m: the rating's safety distance of section 7.3 for half a step (min(τ_½, 2τ)/2:
//   τ_½ the half-speed step), σ_t·Δt + chord(σ_r·Δt)·e_O, per moving obstacle and instant, σ
//   the bound its motion gives within half a step of the instant (max_speed_within of
//   moving_bodies.h; almost 0 for a robot planned before while it rests), else its σ: a state is
//   tested only at its step's instant, and within half a step of it the obstacle moves at most
//   that far (until issue 21 σ_t alone: the rotating cube got none; until session 22 the largest
//   margin of all moving obstacles for each of them at every instant).
// - Before t_start the robot rests at its start (the planner's start rest); the goal state is a
//   grid point next to the goal (one a free segment reaches), and the goal itself must stay free
//   from the arrival to t_goal. After t_goal a team member rests at its goal while the others
//   still move; that the team checks before planning the member (goal_blocked_after_arrival).
// - Heuristic: the number of steps of the shortest 8-neighbour path among the static obstacles
//   (a breadth-first search from the goal over the static grid): admissible, since every move
//   of the space-time search is such a step.
// - At most kMaxExpansions states are expanded (a count, not a clock, so that the same scene
//   gives the same start on every machine); the caller then falls back to static_path_initial.
// The path found is shortened in space-time: a run of states at one velocity is one piece (the
// A*'s own states), and a straight piece of constant velocity replaces a run of such pieces
// where it stays free of both kinds of obstacle; its base points keep its own times: a wait
// becomes a rest, two base points at one place.
#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "dynamics/dynamics.h"
#include "initial_path/initial_path.h"
#include "initial_path/internal.h"
#include "moving_bodies/moving_bodies.h"
#include "rating/collision_rating.h"

namespace tvplan {
namespace {

using namespace initial_path_detail;

/// States expanded at most before the search gives up (a count, see the top). 1 000 000 since
/// session 22, was 200 000: most of cyclic-corridor-2x's slow member plans had started from the
/// static path after the A* stopped there (bench/RESULTS.md, "Session 22").
constexpr long long kMaxExpansions = 1000000;
/// A move of one cell per step is this fraction of the speed limit (see the top).
constexpr double kSpeedFraction = 0.5;
/// Grid points per dimension at most: coarser than static_path_initial's (1000) where p is fine,
/// since the search runs over every time step too (crossing.xml's p = 0.01 m would otherwise
/// give 361 000 grid points, and its breadth-first search alone took 19 s).
constexpr int kMaxSpaceTimeCells = 160;
/// The static shortest path takes at most this share of the task's time if the speed limit
/// allows (see τ below).
constexpr double kPathShare = 0.6;
/// torque_speeds(): configurations probed per dimension.
constexpr int kTorqueProbes = 9;
/// Where torque_speeds() stand in for the speed limits, a move of one cell per step may take
/// this fraction of them. Not kSpeedFraction: on the rotating cube's task 31 (random series)
/// the grid has no path at half of them even without the rest-to-motion rule (2527 states
/// expanded, exhaustive), and one at the whole (7551).
constexpr double kTorqueSpeedFraction = 1;

/// The scene with its moving obstacles only (the static ones are StaticWorld's, cached per grid
/// point), for the robot of `robot` without self-collision tests: the robot's exclusions of
/// obstacles renumbered, every pair of its own links excluded.
Scene moving_part(const Scene& scene, int robot) {
  Scene out = scene;
  out.obstacles.clear();
  std::vector<int> index(scene.obstacles.size(), -1);
  for (size_t o = 0; o < scene.obstacles.size(); ++o)
    if (!scene.obstacles[o].is_static()) {
      index[o] = static_cast<int>(out.obstacles.size());
      out.obstacles.push_back(scene.obstacles[o]);
    }
  RobotModel& model = out.robots[static_cast<size_t>(robot)];
  std::vector<std::pair<int, int>> excluded;
  for (const auto& [link, o] : model.obstacle_collision_excluded)
    if (index[static_cast<size_t>(o)] >= 0) excluded.push_back({link, index[static_cast<size_t>(o)]});
  model.obstacle_collision_excluded = excluded;
  model.self_collision_excluded.clear();
  for (int a = 0; a < model.num_links(); ++a)
    for (int b = a + 1; b < model.num_links(); ++b) model.self_collision_excluded.push_back({a, b});
  return out;
}

/// The margin a moving obstacle needs around a state tested only at instant t, within
/// `half_step` of which the obstacle moves: the rating's safety distance of section 7.3 for that
/// half interval (σ_t·Δt plus the chord of the rotation σ_r·Δt at the obstacle's radius e_O), with
/// the σ of its motion over [t − half_step, t + half_step] (max_speed_within: a robot planned
/// before, its trajectory there, almost 0 while it rests), else its σ. (Until issue 21
/// only σ_t·Δt: the rotating cube's walls, σ_t = 0, got no margin. Until session 22 the largest
/// margin of any moving obstacle for all of them at every instant: on cyclic-corridor-2x, 2 m
/// corridors, step 0.3 s, a disk resting against a wall kept up to 0.3 m more than p around it,
/// σ_t up to 2 m/s, so that no other disk passed it on the grid: 1 m beside it, 1.1 m needed.)
double moving_margin(const ObstacleCollisionGeometry& o, double t, double half_step) {
  if (o.is_static) return 0;
  ObstacleCollisionGeometry local = o;
  local.sigma = max_speed_within(*o.motion, o.sigma, t - half_step, t + half_step);
  return obstacle_safety_distance(local, half_step);
}

/// The robot of one task against the moving obstacles (the scene's and the given bodies), one
/// (configuration, time) at a time, every link farther than p + the margin of each obstacle's
/// motion within half_step of the instant (moving_margin) from it.
class MovingWorld {
 public:
  MovingWorld(const Scene& scene, int robot, const std::vector<Obstacle>& moving_bodies, double p, double half_step)
      : scene_(moving_part(scene, robot)),
        model_(scene_.robots[static_cast<size_t>(robot)]),
        world_(make_collision_world(scene_, robot, moving_bodies)),
        data_(make_collision_data(world_)),
        kinematics_(make_kinematics_data(model_)),
        p_(p),
        half_step_(half_step) {}
  MovingWorld(const MovingWorld&) = delete;  // world_ points to scene_

  bool empty() const { return world_.obstacles.empty(); }
  bool free(const Eigen::VectorXd& q, double t) {
    ++tests_;
    forward_kinematics(model_, q, kinematics_);
    place_bodies(world_, data_, kinematics_.X_WL, t);
    return free_with_safety_distances(world_, data_, request_at(t), result_);
  }
  long long tests() const { return tests_; }

 private:
  /// The safety distances at instant t (cached: the search tests at its steps' instants only).
  const SafetyDistanceRequest& request_at(double t) {
    auto [it, added] = requests_.try_emplace(t);
    if (added) {
      it->second.distances.link.assign(world_.links.size(), 0);
      for (const ObstacleCollisionGeometry& o : world_.obstacles)
        it->second.distances.obstacle.push_back(p_ + moving_margin(o, t, half_step_));
    }
    return it->second;
  }

  Scene scene_;
  const RobotModel& model_;
  CollisionWorld world_;
  CollisionData data_;
  KinematicsData kinematics_;
  double p_, half_step_;
  std::map<double, SafetyDistanceRequest> requests_;
  SafetyDistanceResult result_;
  long long tests_ = 0;
};

/// The speeds the torque limits leave a robot without speed limits (issue 21 item 1: the
/// rotating cube's arm), standing in for its speed limits: per dimension d, the speed at which
/// the torque of speed alone, the Coriolis and centrifugal term C(q, q̇)q̇ of eq. 6.8 (Newton–Euler
/// with q̈ = 0 and no gravity), takes some joint's whole limit θ_j while d moves alone, the worst
/// over kTorqueProbes² configurations of the grid's range. The term is quadratic in q̇, so at
/// q̇ = v·e_d it is v²·C(q, e_d)e_d and v_d = min_j (θ_j / max_q |(C(q, e_d)e_d)_j|)^½; ∞ where
/// no joint has a torque limit or that motion costs no torque. Faster, speed alone would exceed
/// the limit: like a speed limit, a bound no motion of d alone passes. A rule for a warm start,
/// not a proof: the acceleration the path needs is left to the planner, which rates the torque.
Eigen::Vector2d torque_speeds(const RobotModel& model, const Grid& g) {
  DynamicsData dyn = make_dynamics_data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  Eigen::Vector2d v(kInfinity, kInfinity);
  for (int d = 0; d < 2; ++d) {
    Eigen::VectorXd worst = Eigen::VectorXd::Zero(model.num_joints());
    for (int a = 0; a < kTorqueProbes; ++a)
      for (int b = 0; b < kTorqueProbes; ++b) {
        const Eigen::VectorXd q = Eigen::Vector2d(g.lower[0] + g.h[0] * (g.n[0] - 1) * a / (kTorqueProbes - 1),
                                                  g.lower[1] + g.h[1] * (g.n[1] - 1) * b / (kTorqueProbes - 1));
        inverse_dynamics(model, dyn, q, Eigen::VectorXd::Unit(2, d), zero, Eigen::Vector3d::Zero());
        worst = worst.cwiseMax(dyn.tau.cwiseAbs());
      }
    for (int j = 0; j < model.num_joints(); ++j) {
      const double theta = model.joints[static_cast<size_t>(j)].max_effort;
      if (std::isfinite(theta) && worst[j] > 0) v[d] = std::min(v[d], std::sqrt(theta / worst[j]));
    }
  }
  return v;
}

/// The accelerations a torque-limited robot has from rest at q, per dimension d: Σ_k |M(q)⁻¹|_dk·θ_k
/// (M's columns from Newton–Euler with q̇ = 0, q̈ = e_k and no gravity; the Coriolis term is 0 at
/// rest). The most |q̈_d| any torque within the limits gives there (the other dimension's
/// acceleration as it falls), a rule near q, not a bound elsewhere (doomed.h bounds a region).
/// ∞ where a joint has no torque limit, or the dimensions are not one joint each.
Eigen::Vector2d rest_accelerations(const RobotModel& model, const Eigen::VectorXd& q) {
  const Eigen::Vector2d none = Eigen::Vector2d::Constant(kInfinity);
  std::vector<int> joint_of(2, -1);  // the joint of each dimension
  for (int j = 0; j < model.num_joints(); ++j) {
    const int d = model.joints[static_cast<size_t>(j)].dof;
    if (d < 0) continue;
    if (joint_of[static_cast<size_t>(d)] >= 0) return none;
    joint_of[static_cast<size_t>(d)] = j;
  }
  Eigen::Vector2d theta;
  for (int d = 0; d < 2; ++d) {
    if (joint_of[static_cast<size_t>(d)] < 0) return none;
    theta[d] = model.joints[static_cast<size_t>(joint_of[static_cast<size_t>(d)])].max_effort;
    if (!std::isfinite(theta[d])) return none;
  }
  DynamicsData dyn = make_dynamics_data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  Eigen::Matrix2d M;
  for (int k = 0; k < 2; ++k) {
    inverse_dynamics(model, dyn, q, zero, Eigen::VectorXd::Unit(2, k), Eigen::Vector3d::Zero());
    for (int d = 0; d < 2; ++d) M(d, k) = dyn.tau[joint_of[static_cast<size_t>(d)]];
  }
  return M.inverse().cwiseAbs() * theta;
}

/// Steps to cover q → grid point c, one cell per step along each dimension.
int steps_between(const Grid& g, const Eigen::VectorXd& q, const Eigen::VectorXd& c) {
  int k = 0;
  for (int j = 0; j < 2; ++j) k = std::max(k, static_cast<int>(std::ceil(std::abs(c[j] - q[j]) / g.h[j] - 1e-9)));
  return k;
}

/// The search's world: the grid, the static freedom of its points (cached), the moving test.
struct SpaceTime {
  const Grid& g;
  StaticWorld& statics;
  MovingWorld* moving = nullptr;  ///< set once τ (and with it the margin) is known
  double t_start, tau, d_point;
  int K;  ///< the step of t_goal
  std::vector<char> static_state;  ///< per grid point: 0 untested, 1 free, 2 blocked
  std::unordered_map<long long, char> moving_state;  ///< per state id: 1 free, 2 blocked
  /// Rest-to-motion at the start (torque-limited robots, rest_accelerations): a grid point c is
  /// reached at step k only if |c_d − q_start,d| ≤ ½·a_d·(kτ)² + h_d (one cell for the grid);
  /// ∞: no such rule.
  Eigen::Vector2d q_start = Eigen::Vector2d::Zero(), a_rest = Eigen::Vector2d::Constant(kInfinity);

  bool reachable_from_rest(int c, int k) const {
    const Eigen::VectorXd q = g.point(c);
    const double t = tau * k;
    for (int d = 0; d < 2; ++d)
      if (std::abs(q[d] - q_start[d]) > 0.5 * a_rest[d] * t * t + g.h[d]) return false;
    return true;
  }
  long long id(int c, int k) const { return static_cast<long long>(k) * g.n[0] * g.n[1] + c; }
  double time(int k) const { return t_start + tau * k; }
  bool static_free(int c) {
    char& s = static_state[static_cast<size_t>(c)];
    if (s == 0) s = statics.free(g.point(c), d_point) ? 1 : 2;
    return s == 1;
  }
  bool free(int c, int k) {
    if (!static_free(c)) return false;
    char& s = moving_state[id(c, k)];
    if (s == 0) s = moving->free(g.point(c), time(k)) ? 1 : 2;
    return s == 1;
  }
  /// Whether a diagonal move from (i, j) by (di, dj) cuts no blocked corner (static_path's rule).
  bool corner_free(int i, int j, int di, int dj) {
    return di == 0 || dj == 0 || (static_free(g.index(i + di, j)) && static_free(g.index(i, j + dj)));
  }
};

/// Steps from each grid point to the nearest of `targets` over the static grid (8 neighbours,
/// one step each, no corner cut); −1 where none is reached within `limit` steps.
std::vector<int> static_steps_to(SpaceTime& s, const std::vector<int>& targets, int limit) {
  const Grid& g = s.g;
  std::vector<int> steps(static_cast<size_t>(g.n[0] * g.n[1]), -1);
  std::queue<int> queue;
  for (int c : targets) steps[static_cast<size_t>(c)] = 0, queue.push(c);
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop();
    if (steps[static_cast<size_t>(c)] >= limit) continue;
    const int i = c % g.n[0], j = c / g.n[0];
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int ni = i + di, nj = j + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= g.n[0] || nj >= g.n[1]) continue;
        const int nc = g.index(ni, nj);
        if (steps[static_cast<size_t>(nc)] >= 0 || !s.static_free(nc) || !s.corner_free(i, j, di, dj)) continue;
        steps[static_cast<size_t>(nc)] = steps[static_cast<size_t>(c)] + 1;
        queue.push(nc);
      }
  }
  return steps;
}

/// A state of the path: grid point (or q_start / q_goal) at step k.
struct TimedPoint {
  Eigen::VectorXd q;
  int k = 0;
};

/// A* over (grid point, step) from the grid points next to q_start to a grid point next to
/// q_goal from which q_goal is reached and stays free to t_goal; the path with its ends, or
/// empty.
std::vector<TimedPoint> space_time_search(SpaceTime& s, const Task& task, const std::vector<int>& sources,
                                          const std::vector<int>& targets, const std::vector<int>& h,
                                          SpaceTimePathStatistics& stats) {
  const Grid& g = s.g;
  // The goal stays free from step goal_free on (to K).
  int goal_free = s.K + 1;
  while (goal_free > 0 && s.moving->free(task.q_goal, s.time(goal_free - 1))) --goal_free;
  if (goal_free > s.K) {
    stats.outcome = SpaceTimeOutcome::GoalNotFree;
    return {};
  }
  std::unordered_map<int, int> to_goal;  // target grid point → steps to q_goal
  for (int c : targets) to_goal[c] = steps_between(g, task.q_goal, g.point(c));

  using Item = std::tuple<int, int, long long>;  // (f = k + h, −k: deeper first, state id)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::unordered_map<long long, long long> parent;  // state id → parent id (−1 for a source)
  auto push = [&](int c, int k, long long from) {
    if (k > s.K || h[static_cast<size_t>(c)] < 0 || k + h[static_cast<size_t>(c)] > s.K) return;
    if (parent.count(s.id(c, k)) || !s.reachable_from_rest(c, k) || !s.free(c, k)) return;
    parent[s.id(c, k)] = from;
    open.push({k + h[static_cast<size_t>(c)], -k, s.id(c, k)});
  };
  for (int c : sources) push(c, steps_between(g, task.q_start, g.point(c)), -1);
  if (open.empty()) {
    stats.outcome = SpaceTimeOutcome::StartBlocked;
    return {};
  }
  const long long layer = static_cast<long long>(g.n[0]) * g.n[1];
  long long reached = -1;
  while (!open.empty() && stats.expansions < kMaxExpansions) {
    const long long state = std::get<2>(open.top());
    open.pop();
    ++stats.expansions;
    const int c = static_cast<int>(state % layer), k = static_cast<int>(state / layer);
    if (const auto t = to_goal.find(c); t != to_goal.end() && k + t->second >= goal_free && k + t->second <= s.K) {
      reached = state;
      break;
    }
    const int i = c % g.n[0], j = c / g.n[0];
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        const int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= g.n[0] || nj >= g.n[1] || !s.corner_free(i, j, di, dj)) continue;
        push(g.index(ni, nj), k + 1, state);  // di = dj = 0: the wait
      }
  }
  if (reached < 0) {
    stats.outcome = open.empty() ? SpaceTimeOutcome::Exhausted : SpaceTimeOutcome::ExpansionLimit;
    return {};
  }
  stats.outcome = SpaceTimeOutcome::Found;
  std::vector<TimedPoint> path;
  for (long long state = reached; state >= 0; state = parent[state])
    path.push_back({g.point(static_cast<int>(state % layer)), static_cast<int>(state / layer)});
  std::reverse(path.begin(), path.end());
  stats.steps = path.back().k;
  for (size_t n = 1; n < path.size(); ++n) stats.waits += (path[n].q - path[n - 1].q).norm() < 1e-12 ? 1 : 0;
  path.insert(path.begin(), TimedPoint{task.q_start, 0});
  path.push_back({task.q_goal, path.back().k + to_goal[static_cast<int>(reached % layer)]});
  if (path.back().k < s.K) path.push_back({task.q_goal, s.K});
  return path;
}

/// Whether the straight piece a → b of constant velocity in (q, t) stays free: of the static
/// obstacles at d along it (every half cell), of the moving ones at each step's instant.
bool free_piece(SpaceTime& s, const TimedPoint& a, const TimedPoint& b, const Eigen::VectorXd& step, double d) {
  if (!s.statics.free_segment(a.q, b.q, step, d)) return false;
  for (int k = a.k + 1; k < b.k; ++k)
    if (!s.moving->free(a.q + (b.q - a.q) * (static_cast<double>(k - a.k) / (b.k - a.k)), s.time(k))) return false;
  return true;
}

/// The indices of the states of `path` where its velocity (the move per step) changes, its ends
/// kept: between two of them the path is one piece of constant velocity in (q, t), made of the
/// A*'s own free states. (Shortcuts over every state kept nearly every state where a run passes
/// within p + h/2 of a wall: rooms-5-2x's starts had 60–138 base points, session 20.)
std::vector<size_t> turning_states(const std::vector<TimedPoint>& path) {
  std::vector<size_t> out{0};
  auto velocity = [&](size_t n) { return Eigen::VectorXd((path[n + 1].q - path[n].q) / (path[n + 1].k - path[n].k)); };
  for (size_t n = 1; n + 1 < path.size(); ++n)
    if (path[n + 1].k == path[n].k || path[n].k == path[n - 1].k || (velocity(n) - velocity(n - 1)).norm() > 1e-9)
      out.push_back(n);
  out.push_back(path.size() - 1);
  return out;
}

/// The search's time steps (per grid cell): τ_min at the speed limit, τ_½ at half of it. Where no
/// dimension has a speed limit (the rotating cube's arm has torque limits only), the speeds the
/// torque limits leave (torque_speeds) stand in for them, a move then taking kTorqueSpeedFraction
/// of them (issue 21 item 1); where those are ∞ too, τ_min = 0 and τ_½ = ∞, so that τ comes from
/// the task's time alone. (h / ∞ = 0 would make τ_½ = 0 and the step τ = 0.)
struct StepTimes {
  double tau_min = 0, tau_half = 0;
  bool speed_limited = false;  ///< some dimension has a speed limit
};

StepTimes step_times(const RobotModel& model, const Grid& g) {
  StepTimes out;
  for (int j = 0; j < 2; ++j) out.speed_limited |= std::isfinite(model.dofs[static_cast<size_t>(j)].max_velocity);
  const Eigen::Vector2d v_torque = out.speed_limited ? Eigen::Vector2d(kInfinity, kInfinity) : torque_speeds(model, g);
  for (int j = 0; j < 2; ++j) {
    const double v = out.speed_limited ? model.dofs[static_cast<size_t>(j)].max_velocity : v_torque[j];
    if (!std::isfinite(v)) continue;
    out.tau_min = std::max(out.tau_min, g.h[j] / v);
    out.tau_half = std::max(out.tau_half, g.h[j] / ((out.speed_limited ? kSpeedFraction : kTorqueSpeedFraction) * v));
  }
  if (!(out.tau_half > 0)) out.tau_half = kInfinity;
  return out;
}

/// Base points at the shortened path's own times (the points `kept` of `path`); the last one is
/// the goal at t_goal (a point less than δ = time_distance after the previous one, or before the
/// goal, is left out, as static_path_initial does).
BasePointTrajectory base_points_of(const SpaceTime& s, const std::vector<TimedPoint>& path, const std::vector<size_t>& kept,
                                   const Task& task, double time_distance) {
  BasePointTrajectory out;
  out.points.push_back(BasePoint{task.q_start, task.t_start});
  for (size_t n = 1; n + 1 < kept.size(); ++n) {
    const TimedPoint& p = path[kept[n]];
    if (s.time(p.k) - out.points.back().t >= time_distance && task.t_goal - s.time(p.k) >= time_distance)
      out.points.push_back(BasePoint{p.q, s.time(p.k)});
  }
  out.points.push_back(BasePoint{task.q_goal, task.t_goal});
  return out;
}

}  // namespace

const char* to_string(SpaceTimeOutcome outcome) {
  switch (outcome) {
    case SpaceTimeOutcome::NotRun: return "not run";
    case SpaceTimeOutcome::Found: return "found";
    case SpaceTimeOutcome::GoalNotFree: return "goal not free";
    case SpaceTimeOutcome::StartBlocked: return "start blocked";
    case SpaceTimeOutcome::Exhausted: return "exhausted";
    case SpaceTimeOutcome::ExpansionLimit: return "expansion limit";
  }
  return "?";
}

BasePointTrajectory space_time_path_initial(const Scene& scene, int task_index, const PlannerParameters& parameters,
                                            const std::vector<Obstacle>& moving_bodies,
                                            SpaceTimePathStatistics* statistics) {
  SpaceTimePathStatistics local;
  SpaceTimePathStatistics& stats = statistics ? *statistics : local;
  stats = {};
  const Task* const warm = warm_start_task(scene, task_index);
  if (!warm) return {};
  const Task& task = *warm;
  const RobotModel& model = scene.robots[static_cast<size_t>(task.robot)];
  Grid g;
  Eigen::VectorXd step;
  if (!make_grid(model, parameters, g, step, kMaxSpaceTimeCells)) return {};
  const double T = task.t_goal - task.t_start;
  const auto [tau_min, tau_half, speed_limited] = step_times(model, g);
  if (!(T > 0) || (tau_min > 0 && T / tau_min > 1e6)) return {};
  bool moves = !moving_bodies.empty();
  for (const Obstacle& o : scene.obstacles) moves |= !o.is_static();
  if (!moves) return {};
  long long static_tests = 0;
  StaticWorld statics(scene, task, task.t_start, static_tests);
  SpaceTime s{g, statics, nullptr, task.t_start, 0, parameters.precision, 0,
              std::vector<char>(static_cast<size_t>(g.n[0] * g.n[1]), 0), {}};
  if (!speed_limited) {  // rest-to-motion at the start: the accelerations the torque limits (or declared ones) give there
    s.q_start = task.q_start;
    s.a_rest = rest_accelerations(model, task.q_start);
    for (int j = 0; j < 2; ++j) s.a_rest[j] = std::min(s.a_rest[j], model.dofs[static_cast<size_t>(j)].max_acceleration);
  }
  auto static_free = [&](int c) { return s.static_free(c); };
  const std::vector<int> sources = attached_grid_points(statics, g, task.q_start, step, s.d_point, static_free);
  const std::vector<int> targets = attached_grid_points(statics, g, task.q_goal, step, s.d_point, static_free);
  const std::vector<int> h = static_steps_to(s, targets, tau_min > 0 ? static_cast<int>(std::floor(T / tau_min + 1e-9)) : g.n[0] * g.n[1]);
  int shortest = -1;  // steps of the static shortest path from a source
  for (int c : sources)
    if (h[static_cast<size_t>(c)] >= 0 && (shortest < 0 || h[static_cast<size_t>(c)] < shortest)) shortest = h[static_cast<size_t>(c)];
  if (shortest < 0) {
    stats.static_tests = static_tests;
    return {};
  }
  // τ: the slow step of kSpeedFraction, unless the static shortest path would then take more
  // than kPathShare of the task's time (the rest is for waiting); never above the speed limit.
  s.tau = std::max(tau_min, std::min(tau_half, kPathShare * T / std::max(1, shortest + 4)));
  // The margin of the half-speed step (the search's own where there is no speed limit).
  MovingWorld moving(scene, task.robot, moving_bodies, parameters.precision, std::min(tau_half, s.tau * 2) / 2);
  s.moving = &moving;
  if (!(s.tau > 0) || T / s.tau > 1e6) return {};
  s.K = static_cast<int>(std::floor(T / s.tau + 1e-9));
  stats.time_step = s.tau;
  std::vector<TimedPoint> path = space_time_search(s, task, sources, targets, h, stats);
  if (path.size() < 2) {
    stats.static_tests = static_tests, stats.moving_tests = moving.tests();
    return {};
  }
  // Shortened in space-time: first to its turning states (runs of one velocity are the A*'s own
  // free states, as static_path_initial's turning points), then by shortcuts over those, pieces
  // free at p + h/2 of the static obstacles (as static_path_initial's, so that the blends stay off
  // the walls).
  const std::vector<size_t> turning = turning_states(path);
  const double d_segment = parameters.precision + g.h.minCoeff() / 2;
  std::vector<size_t> kept = shortcut_indices(turning.size(), [&](size_t a, size_t b) {
    return free_piece(s, path[turning[a]], path[turning[b]], step, d_segment);
  });
  for (size_t& k : kept) k = turning[k];
  stats.static_tests = static_tests, stats.moving_tests = moving.tests();
  BasePointTrajectory out = base_points_of(s, path, kept, task, parameters.time_distance);
  stats.base_points = static_cast<int>(out.points.size());
  return out;
}

}  // namespace tvplan
