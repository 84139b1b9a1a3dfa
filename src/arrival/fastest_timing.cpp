#include "arrival/fastest_timing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <queue>
#include <unordered_map>

#include "collision/collision.h"
#include "dynamics/dynamics.h"
#include "kinematics/kinematics.h"
#include "rating/collision_rating.h"

namespace tvplan {

namespace {

/// The path on its nodes: τ_i, q'(τ_i) = q̇ and q''(τ_i) = q̈ of the solved trajectory, and per
/// segment [τ_i, τ_{i+1}] a bound of |q'| on it: the least of the largest section speed of the
/// trajectory's sections it overlaps and (|q'_i| + |q'_{i+1}|)/2 + A·Δτ/2, A their largest |q̈|
/// (both conservative bounds of the trajectory; |q'| grows from either end by at most A per s).
struct PathNodes {
  double dtau = 0;
  std::vector<double> tau;
  std::vector<TrajectoryState> state;
  std::vector<TrajectoryState> middle;  ///< per segment, at τ_i + Δτ/2
  /// Of the first and last kEndSegments segments: the states at σ = k·Δτ/kEndPoints, 0 < k < kEndPoints.
  std::vector<std::vector<std::pair<double, TrajectoryState>>> inner;
  std::vector<Eigen::VectorXd> speed;
};

/// Where the path rests (its ends, q' → 0), a constant τ̈ moves the robot with q̈ = q'·τ̈ + q''·τ̇²
/// that can peak between three checks: those segments are checked at more points.
constexpr size_t kEndSegments = 2;
constexpr int kEndPoints = 16;

PathNodes path_nodes(const Trajectory& path, int n) {
  PathNodes p;
  n = std::max(3, n);
  const double t0 = path.start_time(), t1 = path.end_time();
  p.dtau = (t1 - t0) / (n - 1);
  p.tau.resize(static_cast<size_t>(n));
  p.state.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    p.tau[static_cast<size_t>(i)] = i + 1 == n ? t1 : t0 + i * p.dtau;
    path.evaluate(p.tau[static_cast<size_t>(i)], p.state[static_cast<size_t>(i)]);
  }
  p.speed.resize(static_cast<size_t>(n) - 1);
  p.middle.resize(static_cast<size_t>(n) - 1);
  p.inner.resize(static_cast<size_t>(n) - 1);
  for (size_t i = 0; i + 1 < static_cast<size_t>(n); ++i) {
    path.evaluate(0.5 * (p.tau[i] + p.tau[i + 1]), p.middle[i]);
    if (i < kEndSegments || i + 1 + kEndSegments >= static_cast<size_t>(n))
      for (int k = 1; k < kEndPoints; ++k) {
        const double sigma = p.dtau * k / kEndPoints;
        p.inner[i].emplace_back(sigma, TrajectoryState{});
        path.evaluate(p.tau[i] + sigma, p.inner[i].back().second);
      }
    const int a = path.section_of(p.tau[i]), b = path.section_of(p.tau[i + 1]);
    Eigen::VectorXd s = path.section_max_speed(a), acc = path.section_max_acceleration(a);
    for (int k = a + 1; k <= b; ++k) s = s.cwiseMax(path.section_max_speed(k)), acc = acc.cwiseMax(path.section_max_acceleration(k));
    for (Eigen::Index d = 0; d < s.size(); ++d)
      if (std::isfinite(acc[d]))
        s[d] = std::min(s[d], 0.5 * (std::abs(p.state[i].qd[d]) + std::abs(p.state[i + 1].qd[d]) + acc[d] * p.dtau));
    p.speed[i] = s;
  }
  return p;
}

/// One row of segment i: lo ≤ P·u + C·x ≤ hi, u = τ̈ on the segment, x = τ̇² at its start.
/// Acceleration of dimension d at node i: P = q'_d(τ_i), C = q''_d(τ_i), ±a_d. At σ into the
/// segment, where τ̇² = x + 2σ·u, any row P'·u + C'·x' there reads (P' + 2σ·C')·u + C'·x. Each
/// segment is checked at its start, middle (σ = Δτ/2) and end (σ = Δτ): the ends keep a segment
/// that starts where the path rests (q' = 0, as at τ_0) from accelerating without bound, the
/// middle catches the torque peak of a braking into rest (the rotating cube's 11.8 s timing
/// needed 0.175 N·m of J1's 0.1 between the last nodes with the ends alone).
/// Torque of joint j (TOPP's classic constraint, Bobrow et al. 1985): along the path the
/// Newton–Euler effort is linear in u and x, τ_j = A_j·u + B_j·x + G_j with G = ID(q, 0, 0)
/// (gravity), A = ID(q, 0, q') − G (the inertia along q') and B = ID(q, q', q'') − G (inertia
/// along q'' and the velocity terms, quadratic in q̇ = q'·τ̇), so −θ_j − G_j ≤ A_j·u + B_j·x ≤ θ_j − G_j.
struct Row {
  double P, C, lo, hi;
};

/// The path's limits on the nodes: per node the speed limit on x (the maximum velocity curve,
/// capped), per segment its acceleration rows. On a segment τ̇² is linear in τ (constant u), so
/// τ̇ lies between its values at the two nodes; the speed limit at node i therefore takes the
/// largest |q'| over both segments next to it, which keeps |q'(τ)|·τ̇ ≤ v between the nodes too.
struct Limits {
  std::vector<double> mvc;
  std::vector<std::vector<Row>> rows;
};

Limits path_limits(const RobotModel& robot, const Eigen::Vector3d& gravity, const PathNodes& p, const FastestTimingOptions& o) {
  const double max_path_speed = o.max_path_speed;
  Limits l;
  const size_t n = p.tau.size();
  l.mvc.assign(n, max_path_speed * max_path_speed);
  l.rows.resize(n - 1);
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < robot.num_dofs(); ++d) {
      const Dof& dof = robot.dofs[static_cast<size_t>(d)];
      double qd = 0;
      if (i > 0) qd = std::max(qd, p.speed[i - 1][d]);
      if (i + 1 < n) qd = std::max(qd, p.speed[i][d]);
      if (std::isfinite(dof.max_velocity) && qd > 0) l.mvc[i] = std::min(l.mvc[i], std::pow(dof.max_velocity / qd, 2));
    }
  DynamicsData dyn = make_dynamics_data(robot);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.num_dofs());
  // The rows of segment i at state s, σ into it.
  auto add_rows = [&](size_t i, const TrajectoryState& s, double sigma) {
    for (int d = 0; d < robot.num_dofs(); ++d) {
      const double a = robot.dofs[static_cast<size_t>(d)].max_acceleration;
      if (std::isfinite(a)) l.rows[i].push_back({s.qd[d] + 2 * sigma * s.qdd[d], s.qdd[d], -a, a});
    }
    if (!o.torque_limits) return;
    inverse_dynamics(robot, dyn, s.q, zero, zero, gravity);
    const Eigen::VectorXd G = dyn.tau;
    inverse_dynamics(robot, dyn, s.q, zero, s.qd, gravity);
    const Eigen::VectorXd A = dyn.tau - G;
    inverse_dynamics(robot, dyn, s.q, s.qd, s.qdd, gravity);
    const Eigen::VectorXd B = dyn.tau - G;
    for (size_t j = 0; j < robot.joints.size(); ++j) {
      const double theta = robot.joints[j].max_effort * (1 - o.torque_margin);
      if (!std::isfinite(theta)) continue;
      const auto k = static_cast<Eigen::Index>(j);
      l.rows[i].push_back({A[k] + 2 * sigma * B[k], B[k], -theta - G[k], theta - G[k]});
    }
  };
  for (size_t i = 0; i + 1 < n; ++i) {
    add_rows(i, p.state[i], 0.0);
    add_rows(i, p.middle[i], 0.5 * p.dtau);
    add_rows(i, p.state[i + 1], p.dtau);
    for (const auto& [sigma, state] : p.inner[i]) add_rows(i, state, sigma);
  }
  return l;
}

/// The interval [α, β] of u the rows allow at x; empty (α > β) where x itself breaks a row.
std::pair<double, double> u_bounds(const std::vector<Row>& rows, double x) {
  double lo = -kInfinity, hi = kInfinity;
  for (const Row& r : rows) {
    const double c = r.C * x;
    if (r.P == 0) {
      if (c < r.lo || c > r.hi) return {kInfinity, -kInfinity};
      continue;
    }
    double a = (r.lo - c) / r.P, b = (r.hi - c) / r.P;
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a), hi = std::min(hi, b);
  }
  return {lo, hi};
}

}  // namespace

PathTopp path_topp(const RobotModel& robot, const Eigen::Vector3d& gravity, const Trajectory& path,
                   const FastestTimingOptions& options) {
  const PathNodes p = path_nodes(path, options.nodes);
  const Limits lim = path_limits(robot, gravity, p, options);
  const size_t n = p.tau.size();
  const double two_ds = 2 * p.dtau;
  PathTopp out;
  out.tau = p.tau;
  out.controllable.assign(n, 0.0);
  // Backward: K_i = {x ≤ mvc_i : some u in [α(x), β(x)] leads into [0, K_{i+1}]}, an interval
  // holding 0 (α is convex in x, β concave: every condition cuts out an interval), so its top
  // is found by bisection.
  for (size_t i = n - 1; i-- > 0;) {
    const double next = out.controllable[i + 1];
    auto ok = [&](double x) {
      const auto [a, b] = u_bounds(lim.rows[i], x);
      return a <= b && x + two_ds * a <= next && x + two_ds * b >= 0;
    };
    double lo = 0, hi = lim.mvc[i];
    if (ok(hi)) {
      lo = hi;
    } else {
      for (int k = 0; k < 100 && hi - lo > 1e-14 * (1 + hi); ++k) {
        const double mid = 0.5 * (lo + hi);
        (ok(mid) ? lo : hi) = mid;
      }
    }
    out.controllable[i] = lo;
  }
  // Forward: the largest x reachable from the one before, within the controllable set.
  out.x.assign(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    const auto [a, b] = u_bounds(lim.rows[i], out.x[i]);
    (void)a;
    out.x[i + 1] = std::max(0.0, std::min(out.controllable[i + 1], out.x[i] + two_ds * b));
  }
  out.x.back() = 0;
  out.feasible = true;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double s = std::sqrt(out.x[i]) + std::sqrt(out.x[i + 1]);
    if (s <= 0) {
      out.feasible = false, out.duration = kInfinity;
      break;
    }
    out.duration += two_ds / s;
  }
  return out;
}

double FastestTiming::time_of(double tau) const {
  if (!found || timing.empty()) return t_start;
  const double t0 = topp.tau.front(), dtau = topp.tau.size() > 1 ? topp.tau[1] - topp.tau[0] : 1;
  const int last = static_cast<int>(topp.tau.size()) - 1;
  if (tau >= topp.tau.back()) return t_arrival;
  const int i = std::clamp(static_cast<int>(std::floor((tau - t0) / dtau)), 0, last - 1);
  for (size_t j = 0; j + 1 < timing.size(); ++j) {
    if (timing[j].node != i || timing[j + 1].node != i + 1) continue;
    // Constant u on the segment: τ̇(σ) = √(x_i + 2uσ), and the time to σ is 2σ/(τ̇_i + τ̇(σ)).
    const double xa = timing[j].x, xb = timing[j + 1].x, u = (xb - xa) / (2 * dtau);
    const double sigma = std::clamp(tau - topp.tau[static_cast<size_t>(i)], 0.0, dtau);
    const double va = std::sqrt(xa), vs = std::sqrt(std::max(0.0, xa + 2 * u * sigma));
    return timing[j].t + (sigma > 0 ? 2 * sigma / (va + vs) : 0.0);
  }
  return t_arrival;
}

namespace {

/// The obstacle map of the header: lazily decided cells (segment, time step), cached.
class ObstacleMap {
 public:
  ObstacleMap(const Scene& scene, int robot, const std::vector<Obstacle>& moving_bodies, const Trajectory& path,
              const PathNodes& nodes, const FastestTimingOptions& options, FastestTiming& stats)
      : scene_(without_static_pairs(scene, robot)),
        world_(make_collision_world(scene_, robot, moving_bodies)),
        path_(path),
        nodes_(nodes),
        options_(options),
        stats_(stats) {
    // Self-collision is the path's, not the timing's (header): no self pairs.
    world_.self_pairs = SelfPairs(std::vector<char>(static_cast<size_t>(world_.num_links()), 0), {});
    data_ = std::make_unique<CollisionRatingData>(make_collision_rating_data(world_));
    request_.distances.link.assign(static_cast<size_t>(world_.num_links()), 0.0);
    request_.distances.obstacle.assign(static_cast<size_t>(world_.num_obstacles()), 0.0);
    for (const auto& O : world_.obstacles) moving_ = moving_ || !O.is_static;
  }

  /// Whether segment i is proven free over [ta, tb] (every time cell it touches).
  bool free(int i, double ta, double tb) {
    if (!moving_) return true;  // nothing the timing could meet
    const double h = options_.time_step, t0 = stats_.t_start;
    const long long k0 = static_cast<long long>(std::floor((ta - t0) / h)), k1 = static_cast<long long>(std::floor((tb - t0) / h));
    for (long long k = std::max(0LL, k0); k <= k1; ++k)
      if (!cell_free(i, k)) return false;
    return true;
  }

 private:
  static Scene without_static_pairs(const Scene& scene, int robot) {
    Scene s = scene;
    RobotModel& r = s.robots[static_cast<size_t>(robot)];
    for (size_t o = 0; o < s.obstacles.size(); ++o)
      if (s.obstacles[o].is_static())
        for (size_t l = 0; l < r.links.size(); ++l) r.obstacle_collision_excluded.emplace_back(static_cast<int>(l), static_cast<int>(o));
    return s;
  }

  bool cell_free(int i, long long k) {
    const std::uint64_t key = (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint64_t>(k);
    if (const auto it = cache_.find(key); it != cache_.end()) return it->second != 0;
    const double ta = stats_.t_start + static_cast<double>(k) * options_.time_step;
    const bool f = test(i, nodes_.tau[static_cast<size_t>(i)], nodes_.tau[static_cast<size_t>(i) + 1], ta,
                        ta + options_.time_step, 0);
    ++stats_.cells;
    if (!f) ++stats_.cells_not_free;
    cache_.emplace(key, f ? 1 : 0);
    return f;
  }

  /// The cell [τa, τb] × [ta, tb] of segment i, bisected where it is not proven free at once.
  bool test(int i, double tau_a, double tau_b, double ta, double tb, int depth) {
    if (stats_.cell_tests >= options_.max_cell_tests) return false;
    ++stats_.cell_tests;
    const double tau_m = 0.5 * (tau_a + tau_b), tm = 0.5 * (ta + tb);
    path_.evaluate(tau_m, state_);
    const Eigen::VectorXd reach = nodes_.speed[static_cast<size_t>(i)] * (0.5 * (tau_b - tau_a));
    const Eigen::VectorXd lo = state_.q - reach, hi = state_.q + reach;
    link_chain_safety_distances(world_, *data_, state_.q, lo, hi, request_.distances.link);
    double link_most = 0, obstacle_most = 0;
    for (double& d : request_.distances.link) link_most = std::max(link_most, d), d += options_.clearance;
    for (size_t o = 0; o < world_.obstacles.size(); ++o) {
      const auto& O = world_.obstacles[o];
      const double d = O.is_static ? 0.0 : obstacle_safety_distance(O, 0.5 * (tb - ta));
      request_.distances.obstacle[o] = d, obstacle_most = std::max(obstacle_most, d);
    }
    forward_kinematics(world_.robot_model(), state_.q, data_->kinematics);
    place_bodies(world_, data_->collision, data_->kinematics.X_WL, tm);
    if (free_with_safety_distances(world_, data_->collision, request_, result_)) return true;
    if (depth >= options_.max_depth) return false;
    if (link_most >= obstacle_most)
      return test(i, tau_a, tau_m, ta, tb, depth + 1) && test(i, tau_m, tau_b, ta, tb, depth + 1);
    return test(i, tau_a, tau_b, ta, tm, depth + 1) && test(i, tau_a, tau_b, tm, tb, depth + 1);
  }

  const Scene scene_;
  CollisionWorld world_;
  const Trajectory& path_;
  const PathNodes& nodes_;
  const FastestTimingOptions& options_;
  FastestTiming& stats_;
  std::unique_ptr<CollisionRatingData> data_;
  SafetyDistanceRequest request_;
  SafetyDistanceResult result_;
  TrajectoryState state_;
  bool moving_ = false;  ///< the world holds a moving obstacle
  std::unordered_map<std::uint64_t, char> cache_;
};

struct SearchState {
  int node = 0;
  double x = 0, t = 0;
  int parent = -1;
};

/// The search's states and its open list (Dijkstra over (node, τ̇², t) by arrival time): a state is
/// kept only if it is the earliest of its (node, velocity level, time step) key.
struct TimingFrontier {
  const std::vector<double>& xf;  ///< the TOPP's τ̇² per node, the top of the levels
  int levels;
  double t_start, h;              ///< [s] the search's start and time step
  std::vector<SearchState> states;
  std::unordered_map<std::uint64_t, int> best;  // (node, level, time step) → earliest state
  using Entry = std::pair<double, int>;          // (t, state index): the earliest first, ties by index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;

  TimingFrontier(const std::vector<double>& xf_, int levels_, double t_start_, double h_)
      : xf(xf_), levels(levels_), t_start(t_start_), h(h_) {}
  int level_of(int i, double x) const {
    if (x <= 0 || xf[static_cast<size_t>(i)] <= 0) return 0;
    return std::clamp(static_cast<int>(std::lround(std::sqrt(x / xf[static_cast<size_t>(i)]) * levels)), 1, levels);
  }
  void push(int i, double x, double t, int parent) {
    const auto step = static_cast<std::uint64_t>(std::floor((t - t_start) / h));
    const std::uint64_t key =
        ((static_cast<std::uint64_t>(i) * static_cast<std::uint64_t>(levels + 1) + static_cast<std::uint64_t>(level_of(i, x))) << 32) | step;
    const auto it = best.find(key);
    if (it != best.end() && states[static_cast<size_t>(it->second)].t <= t) return;
    states.push_back({i, x, t, parent});
    const int index = static_cast<int>(states.size()) - 1;
    best[key] = index;
    open.push({t, index});
  }
  /// The timing from the start to state `goal`, in time order.
  std::vector<TimedNode> timing_to(int goal) const {
    std::vector<TimedNode> out;
    for (int k = goal; k >= 0; k = states[static_cast<size_t>(k)].parent) {
      const SearchState& s = states[static_cast<size_t>(k)];
      out.push_back({s.node, s.x, s.t});
    }
    std::reverse(out.begin(), out.end());
    return out;
  }
};

/// The τ̇² to try at node `next` from τ̇² = x at the node before it (the section "On to the next
/// node"): the largest the limits allow, the same τ̇² (cruise, τ̈ = 0), the velocity levels between
/// and the least; at the last node only rest. Empty where the limits leave none.
void next_speeds(const std::pair<double, double>& u_range, double x, double xf_next, bool last, int levels, double two_ds,
                 std::vector<double>& candidates) {
  candidates.clear();
  const auto [ua, ub] = u_range;
  if (ua > ub) return;
  const double lo = std::max(0.0, x + two_ds * ua), hi = std::min(xf_next, x + two_ds * ub);
  if (lo > hi) return;
  if (last) {
    if (lo == 0) candidates.push_back(0.0);  // rest at the end
    return;
  }
  candidates.push_back(hi);
  if (x > lo && x < hi) candidates.push_back(x);  // cruise: τ̈ = 0
  for (int m = levels; m >= 0; --m) {
    const double level = xf_next * std::pow(static_cast<double>(m) / levels, 2);
    if (level > lo && level < hi) candidates.push_back(level);
  }
  if (lo < hi) candidates.push_back(lo);
}

}  // namespace

FastestTiming fastest_timing(const Trajectory& path, const Scene& scene, int task_index, double t_start,
                             const FastestTimingOptions& options, const std::vector<Obstacle>& moving_bodies) {
  FastestTiming out;
  out.t_start = t_start;
  const Task& task = scene.tasks[static_cast<size_t>(task_index)];
  const RobotModel& robot = scene.robots[static_cast<size_t>(task.robot)];
  out.topp = path_topp(robot, scene.gravity, path, options);
  if (!out.topp.feasible) {
    out.why_not = "the limits leave no timing on the path's nodes";
    return out;
  }
  const PathNodes nodes = path_nodes(path, options.nodes);
  const Limits lim = path_limits(robot, scene.gravity, nodes, options);
  ObstacleMap map(scene, task.robot, moving_bodies, path, nodes, options, out);
  const int n = static_cast<int>(nodes.tau.size()), levels = std::max(1, options.velocity_levels);
  const double two_ds = 2 * nodes.dtau, h = options.time_step;
  const std::vector<double>& xf = out.topp.x;

  TimingFrontier frontier(xf, levels, t_start, h);
  frontier.push(0, 0.0, t_start, -1);
  int goal = -1;
  std::vector<double> candidates;
  while (!frontier.open.empty()) {
    const auto [t, index] = frontier.open.top();
    frontier.open.pop();
    const SearchState s = frontier.states[static_cast<size_t>(index)];
    if (s.t != t) continue;
    if (s.node == n - 1) {
      goal = index;
      break;
    }
    if (out.states >= options.max_states) {
      out.why_not = "the state budget (" + std::to_string(options.max_states) + ") ended the search";
      break;
    }
    if ((++out.states & 1023) == 0 && options.termination()) {
      out.why_not = "stopped by the termination condition";
      break;
    }
    // At rest: wait one time step.
    if (s.x == 0 && t + h <= options.t_latest && map.free(s.node, t, t + h)) frontier.push(s.node, 0.0, t + h, index);
    // On to the next node (next_speeds).
    const size_t next = static_cast<size_t>(s.node) + 1;
    next_speeds(u_bounds(lim.rows[static_cast<size_t>(s.node)], s.x), s.x, xf[next], static_cast<int>(next) == n - 1, levels,
                two_ds, candidates);
    for (const double x : candidates) {
      const double speed = std::sqrt(s.x) + std::sqrt(x);
      if (speed <= 0) continue;
      const double t2 = t + two_ds / speed;
      if (t2 > options.t_latest || !map.free(s.node, t, t2)) continue;
      frontier.push(static_cast<int>(next), x, t2, index);
    }
  }
  if (goal < 0) {
    if (out.why_not.empty())
      out.why_not = std::isfinite(options.t_latest) ? "no timing proven free arrives by " + std::to_string(options.t_latest) + " s"
                                                    : "no timing proven free";
    return out;
  }
  out.timing = frontier.timing_to(goal);
  out.found = true;
  out.t_arrival = out.timing.back().t;
  return out;
}

namespace {

/// τ, τ̇ and τ̈ of the timing at time t; j is the timing's entry to start looking from (times
/// asked in increasing order), left at the entry whose move or wait holds t.
void timing_at(const FastestTiming& timing, double t, size_t& j, double& tau, double& v, double& u) {
  const double dtau = timing.topp.tau[1] - timing.topp.tau[0];
  while (j + 2 < timing.timing.size() && timing.timing[j + 1].t <= t) ++j;
  const TimedNode& a = timing.timing[j];
  const TimedNode& b = timing.timing[j + 1];
  tau = timing.topp.tau[static_cast<size_t>(a.node)], v = 0, u = 0;
  if (b.node != a.node) {  // a move with constant τ̈ = u; else a wait at rest
    u = (b.x - a.x) / (2 * dtau);
    const double theta = std::clamp(t - a.t, 0.0, b.t - a.t);
    v = std::max(0.0, std::sqrt(a.x) + u * theta);
    tau += std::clamp(std::sqrt(a.x) * theta + 0.5 * u * theta * theta, 0.0, dtau);
  }
}

}  // namespace

BasePointTrajectory timed_base_points(const Trajectory& path, const FastestTiming& timing, double t_goal, double delta,
                                      double spacing) {
  const auto& pts = path.base_points().points;
  std::vector<BasePoint> inner;
  TrajectoryState state;
  if (spacing > 0 && timing.found && timing.timing.size() >= 2) {
    // The timed path every `spacing` of the new time.
    size_t j = 0;
    for (double t = timing.t_start + spacing; t < timing.t_arrival - 0.5 * spacing; t += spacing) {
      double tau = 0, v = 0, u = 0;
      timing_at(timing, t, j, tau, v, u);
      path.evaluate(tau, state);
      inner.push_back({state.q, t});
    }
  } else {
    for (size_t k = 1; k + 1 < pts.size(); ++k) inner.push_back({pts[k].q, timing.time_of(pts[k].t)});
  }
  // Each wait (a node repeated at rest): a base point at its start and one at its end.
  for (size_t j = 0; j + 1 < timing.timing.size();) {
    size_t e = j;
    while (e + 1 < timing.timing.size() && timing.timing[e + 1].node == timing.timing[j].node) ++e;
    if (e > j) {
      path.evaluate(timing.topp.tau[static_cast<size_t>(timing.timing[j].node)], state);
      inner.push_back({state.q, timing.timing[j].t});
      inner.push_back({state.q, timing.timing[e].t});
    }
    j = e + 1;
  }
  std::stable_sort(inner.begin(), inner.end(), [](const BasePoint& a, const BasePoint& b) { return a.t < b.t; });
  const double t0 = timing.t_start, f = (t_goal - t0) / std::max(1e-12, timing.t_arrival - t0);
  BasePointTrajectory out;
  out.points.push_back(pts.front());
  out.points.front().t = t0;
  for (BasePoint p : inner) {
    p.t = t0 + (p.t - t0) * f;
    if (spaced(out.points.back().t, p.t, delta) && spaced(p.t, t_goal, delta)) out.points.push_back(std::move(p));
  }
  out.points.push_back(pts.back());
  out.points.back().t = t_goal;
  return out;
}

SampledTrajectory timed_samples(const Trajectory& path, const FastestTiming& timing, double dt) {
  SampledTrajectory out;
  if (!timing.found || timing.timing.size() < 2 || !(dt > 0)) return out;
  const long long steps = static_cast<long long>(std::ceil((timing.t_arrival - timing.t_start) / dt - 1e-9));
  size_t j = 0;
  TrajectoryState at;
  for (long long k = 0; k <= steps; ++k) {
    const double t = k == steps ? timing.t_arrival : timing.t_start + static_cast<double>(k) * dt;
    double tau = 0, v = 0, u = 0;
    timing_at(timing, t, j, tau, v, u);
    path.evaluate(tau, at);
    TrajectoryState s;
    s.q = at.q;
    s.qd = at.qd * v;
    s.qdd = at.qd * u + at.qdd * (v * v);
    out.t.push_back(t);
    out.states.push_back(std::move(s));
  }
  return out;
}

}  // namespace tvplan
