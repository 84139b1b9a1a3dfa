// DKP's selection and propagation (seed 002, sections III-E, III-F, IV).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "collision/collision.h"
#include "dkp/detail/parameter_space.h"
#include "dkp/detail/wavefront.h"
#include "rating/collision_rating.h"

namespace tvplan {

DkpParameters dkp_parameters(DkpMode mode) {
  DkpParameters p;
  p.mode = mode;
  switch (mode) {
    case DkpMode::Optimal: p.bias = 1; break;
    case DkpMode::Greedy: p.bias = 10; break;
    case DkpMode::Backtracking:  // Table II: bias 1, subtrajectories of 0.5 s
      p.bias = 1;
      p.durations = {0.5};
      break;
  }
  return p;
}

const char* to_string(DkpMode mode) {
  switch (mode) {
    case DkpMode::Optimal: return "optimal";
    case DkpMode::Greedy: return "greedy";
    case DkpMode::Backtracking: return "backtracking";
  }
  return "";
}

const char* to_string(DkpStatus status) {
  switch (status) {
    case DkpStatus::Solved: return "solved";
    case DkpStatus::ProvenInfeasible: return "proven infeasible";
    case DkpStatus::Exhausted: return "exhausted";
    case DkpStatus::IterationLimit: return "iteration limit";
    case DkpStatus::Stopped: return "stopped";
  }
  return "";
}

namespace {

using namespace dkp_detail;

/// A lower bound of the time [s] to cover distance d ≥ 0 along a line, starting at speed u along
/// it (|u| ≤ S), with |acceleration| ≤ A and |speed| ≤ S, ending at rest (`stop`) or at any speed:
/// the time-optimal 1-D motion. The projection of a planar motion onto the line to the goal is
/// such a motion, so this bounds the planar time from below (an admissible A* heuristic).
double time_to_go(double d, double u, double A, double S, bool stop) {
  double t = 0;
  if (u < 0) t += -u / A, d += u * u / (2 * A), u = 0;  // stop first, having drifted back
  if (!stop) {
    const double t1 = (S - u) / A, d1 = (u + S) / 2 * t1;
    if (d1 >= d) return t + (-u + std::sqrt(u * u + 2 * A * d)) / A;
    return t + t1 + (d - d1) / S;
  }
  const double braking = u * u / (2 * A);
  if (braking > d) {  // overshoot: brake, then come back by e from rest to rest
    const double e = braking - d;
    const double back = std::sqrt(e * A) <= S ? 2 * std::sqrt(e / A) : e / S + S / A;
    return t + u / A + back;
  }
  const double peak = std::sqrt((2 * A * d + u * u) / 2);
  if (peak <= S) return t + (peak - u) / A + peak / A;
  return t + (S - u) / A + S / A + (d - (S * S - u * u) / (2 * A) - S * S / (2 * A)) / S;
}

/// The duplicate filter's cell (IV-A): quantised end position and velocity, and among moving
/// obstacles the quantised end time (DkpParameters::time_resolution; else 0).
using DuplicateKey = std::array<long long, 5>;

struct Node {
  int parent = -1;
  std::vector<QuadraticPiece> pieces;  ///< from the parent's end (a goal node may have two); root: none
  NodeState end;
  double g = 0;      ///< [s] since the task's start
  double f = 0;
  bool goal = false;
  bool checked = false, free = true;
  int backtracks = 0;
  std::vector<VirtualObstacle> virtual_obstacles;  ///< added at this node, inherited by its branch
  std::vector<int> children;
  size_t next_child = 0;
  bool propagated = false;
  DuplicateKey key{};
};

struct KeyHash {
  size_t operator()(const DuplicateKey& k) const {
    size_t h = 1469598103934665603ull;
    for (long long x : k) h = (h ^ static_cast<size_t>(x)) * 1099511628211ull;
    return h;
  }
};

class Search {
 public:
  Search(const Scene& scene, int task, const DkpOptions& options)
      : scene_(scene),
        task_(scene.tasks[static_cast<size_t>(task)]),
        robot_model_(scene.robots[static_cast<size_t>(task_.robot)]),
        o_(options),
        P_(options.parameters),
        planar_(planar_robot(scene, task)),
        world_(make_planar_world(scene, task, planar_, options.moving_bodies)),
        collision_(make_collision_world(scene, task_.robot, options.moving_bodies)),
        data_(make_collision_rating_data(collision_)) {
    auto planar_of = [&](const Eigen::VectorXd& v) {
      return v.size() == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(v[planar_.dof_x], v[planar_.dof_y]);
    };
    goal_ = planar_of(task_.q_goal);
    goal_velocity_ = planar_of(task_.v_goal);
    Node root;
    root.end = NodeState{task_.t_start, planar_of(task_.q_start), planar_of(task_.v_start)};
    root.checked = true;
    nodes_.push_back(root);
    if (P_.durations.empty()) throw InputError("DKP: no subtrajectory durations");
    durations_changed();
    iteration_limit_ = P_.max_iterations;
    time_varying_ = std::any_of(world_.obstacles.begin(), world_.obstacles.end(),
                                [](const Obstacle* o) { return !o->is_static(); });
  }

  DkpResult run() {
    const auto start = std::chrono::steady_clock::now();
    DkpResult r;
    r.robot = planar_;
    const NodeState& s0 = nodes_[0].end;
    if (s0.v0.norm() > planar_.max_speed * (1 + 1e-12))
      throw InputError(scene_.source_file, task_.source_line, "DKP: the start velocity exceeds the robot's speed bound");
    if (std::string proof = braking_proof(); !proof.empty()) {
      r.status = DkpStatus::ProvenInfeasible;
      r.message = proof;
    } else {
      int goal = P_.mode == DkpMode::Backtracking ? backtracking(r) : best_first(r);
      r.paper_status = goal >= 0 ? DkpStatus::Solved : r.status;
      r.pass = goal >= 0 ? 1 : 0;
      auto failed = [&] { return goal < 0 && (r.status == DkpStatus::Exhausted || r.status == DkpStatus::IterationLimit); };
      if (failed() && P_.fallback) {
        goal = fallback(r);
        if (goal >= 0) r.pass = 2;
      }
      if (failed() && P_.fallback && P_.escape) {
        goal = escape(r);
        if (goal >= 0) r.pass = 3;
      }
      if (failed() && time_varying_ && !P_.wait_durations.empty()) {
        goal = waiting(r);
        if (goal >= 0) r.pass = 4;
      }
      if (goal >= 0) {
        r.status = DkpStatus::Solved;
        for (int n = goal; n > 0; n = nodes_[static_cast<size_t>(n)].parent) {
          const auto& pieces = nodes_[static_cast<size_t>(n)].pieces;
          r.pieces.insert(r.pieces.begin(), pieces.begin(), pieces.end());
        }
        r.arrival = r.search_arrival = nodes_[static_cast<size_t>(goal)].end.t0;
        if (r.pass == 1) r.paper_arrival = r.arrival;
        if (P_.shortcut && task_.goal_velocity_free) shortcut(r);
        std::ostringstream m;
        m << "reached the goal at t = " << r.arrival << " s in " << r.pieces.size() << " subtrajectories";
        if (r.pass == 2) m << " (by the wavefront fallback: the paper's pass " << to_string(r.paper_status) << ")";
        if (r.pass == 4) m << " (by the waiting pass: the paper's pass " << to_string(r.paper_status) << ")";
        if (r.pass == 3)
          m << " (by the escape pass, " << stats_.escapes << " escapes free: the paper's pass and the fallback "
            << to_string(r.paper_status) << ")";
        if (r.arrival < r.search_arrival) m << " (shortcut from " << r.search_arrival << " s)";
        r.message = m.str();
      }
    }
    stats_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.statistics = stats_;
    return r;
  }

 private:
  // --- The braking check (issue 16; Table II's failures) ---
  // At τ every reachable position lies in the disk of radius A+·τ²/2 about p0 + v0·τ. The signed
  // distance to a convex polygon is 1-Lipschitz, so if it is below r_in − A+·τ²/2 at the centre,
  // the robot's inner disk overlaps the prism's footprint wherever it is: a collision whatever
  // the braking. Tested at instants 0.01 s apart (each instant is a proof on its own).
  std::string braking_proof() const {
    const double r_in = planar_.inner_radius, A = planar_.max_acceleration;
    if (r_in <= 0) return "";
    const NodeState& s = nodes_[0].end;
    double reach = 0;
    for (const PlanarShape& sh : world_.shapes) reach = std::max(reach, sh.reach);
    const double tau_end = std::min(std::sqrt(2 * (r_in + reach) / A), task_.t_goal - s.t0);
    ShapeAt at;
    for (int k = 1; k * 0.01 <= tau_end + 1e-12; ++k) {
      const double tau = k * 0.01, rho = 0.5 * A * tau * tau;
      const Eigen::Vector2d c = s.p0 + s.v0 * tau;
      for (const PlanarShape& sh : world_.shapes) {
        // Culled first: every vertex is within sh.reach of the centre, so the signed distance is
        // at least |centre − c| − reach (the polygon's hull is the costly part).
        const Pose X_WO = world_.obstacles[static_cast<size_t>(sh.obstacle)]->motion->pose(s.t0 + tau);
        if ((world_.to_planar(X_WO * sh.centre_O) - c).norm() - sh.reach + rho >= r_in) continue;
        shape_at(world_, sh, X_WO, at);
        if (!at.prism_at_centre || !at.meets) continue;
        if (signed_distance(at.polygon, c) + rho < r_in) {
          std::ostringstream m;
          m << "proven infeasible: moving at (" << s.v0.x() << ", " << s.v0.y() << ") m/s, the robot meets obstacle '"
            << world_.obstacles[static_cast<size_t>(sh.obstacle)]->name << "' by t = " << s.t0 + tau
            << " s however it brakes (|a| <= " << A << " m/s^2)";
          return m.str();
        }
      }
    }
    return "";
  }

  // --- The exact collision check of a subtrajectory taken (chapter 7's test, sound between instants) ---
  bool check(int n) {
    Node& node = nodes_[static_cast<size_t>(n)];
    if (node.checked) return node.free;
    node.checked = true;
    node.free = pieces_free(node.pieces) && (!node.goal || goal_rest_free(node.end.t0));
    return node.free;
  }

  /// Whether the exact trajectory through `pieces` is proven free by the collision test with
  /// exact safety distances, section by section (counted in collision_checks / _rejected).
  bool pieces_free(const std::vector<QuadraticPiece>& pieces) {
    ++stats_.collision_checks;
    const auto trajectory = make_dkp_trajectory(robot_model_, task_, planar_, pieces);
    bool free = true;
    for (int s = 0; s < trajectory->num_sections() && free; ++s)
      free = first_collision(collision_, data_, *trajectory, s, o_.precision).status == SectionCollision::Status::Free;
    if (!free) ++stats_.collision_rejected;
    return free;
  }

  /// Resting at the goal from `arrival` to DkpOptions::goal_rest_until is free (rest_collision:
  /// the clearance criterion the base-point planner's goal refusal uses); true without such a time.
  /// A rest found not free at t_c (a collision, or an approach not proven free) refuses every
  /// arrival up to t_c without another check: its rest would span t_c too (goal_rest_blocked_).
  bool goal_rest_free(double arrival) {
    if (!(o_.goal_rest_until > arrival)) return true;
    if (arrival <= goal_rest_blocked_) return false;
    const SectionCollision c = rest_collision(collision_, data_, task_.q_goal, arrival, o_.goal_rest_until, o_.precision);
    if (c.status == SectionCollision::Status::Free) return true;
    goal_rest_blocked_ = std::max(goal_rest_blocked_, c.t);
    return false;
  }

  std::vector<VirtualObstacle> inherited_virtual_obstacles(int n) const {
    std::vector<VirtualObstacle> v;
    for (; n >= 0; n = nodes_[static_cast<size_t>(n)].parent) {
      const auto& own = nodes_[static_cast<size_t>(n)].virtual_obstacles;
      v.insert(v.end(), own.begin(), own.end());
    }
    return v;
  }

  /// h of IV-A: the time-optimal 1-D motion along the line to the goal (time_to_go); in the
  /// fallback pass the larger of it and the same motion along the wavefront's path (its length
  /// /1.0824, the most an 8-connected path exceeds a straight one, the speed taken along the
  /// path's first 0.5 m): a lower bound where the grid is exact, tvplan's estimate elsewhere.
  double heuristic(const NodeState& s) const {
    const double h = euclidean_heuristic(s);
    if (!wavefront_) return h;
    const double d = wavefront_->distance_at(s.p0);
    if (!std::isfinite(d)) return 1e6 + h;  // no grid path: last
    const Eigen::Vector2d to = wavefront_->ahead(s.p0, 0.5) - s.p0;
    const double u = to.norm() > 0 ? s.v0.dot(to) / to.norm() : 0;
    const bool stop = !task_.goal_velocity_free && goal_velocity_.isZero(0);
    return std::max(h, time_to_go(d / 1.0824, u, planar_.max_acceleration, planar_.max_speed, stop));
  }

  double euclidean_heuristic(const NodeState& s) const {
    const Eigen::Vector2d to = goal_ - s.p0;
    const double d = to.norm();
    if (d == 0) return task_.goal_velocity_free ? 0 : time_to_go(0, 0, planar_.max_acceleration, planar_.max_speed, true) +
                                                         s.v0.norm() / planar_.max_acceleration;
    const double u = s.v0.dot(to) / d;
    const bool stop = !task_.goal_velocity_free && goal_velocity_.isZero(0);
    return time_to_go(d, u, planar_.max_acceleration, planar_.max_speed, stop);
  }

  DuplicateKey key_of(const NodeState& s) const {
    auto q = [](double x, double r) { return static_cast<long long>(std::floor(x / r)); };
    return {q(s.p0.x(), P_.position_resolution), q(s.p0.y(), P_.position_resolution),
            q(s.v0.x(), P_.speed_resolution), q(s.v0.y(), P_.speed_resolution),
            waits_ ? q(s.t0, P_.time_resolution) : 0};
  }

  /// Adds a child of n made of `pieces`; returns its index or −1 if the duplicate filter drops it
  /// (a goal, or with `filter` false: never).
  int add_child(int n, std::vector<QuadraticPiece> pieces, bool goal, bool filter = true) {
    Node c;
    c.parent = n;
    const QuadraticPiece& last = pieces.back();
    c.end = NodeState{last.t0 + last.duration, last.position(last.duration), last.velocity(last.duration)};
    c.g = c.end.t0 - task_.t_start;
    c.goal = goal;
    c.f = c.g + (goal ? 0.0 : P_.bias * heuristic(c.end));
    c.pieces = std::move(pieces);
    c.key = key_of(c.end);
    if (!goal && filter) {
      auto [it, fresh] = seen_.emplace(c.key, c.end.t0);
      if (!fresh) {
        if (it->second <= c.end.t0 + 1e-12) {
          ++stats_.duplicates;
          return -1;
        }
        it->second = c.end.t0;
      }
    }
    nodes_.push_back(std::move(c));
    ++stats_.nodes;
    return static_cast<int>(nodes_.size()) - 1;
  }

  /// The propagation (III-E, III-F): per duration T the point of E(T) nearest the goal's
  /// acceleration a* = 2(g − p0 − v0·T)/T² (the goal itself when a* ∈ E(T) and the goal velocity
  /// is free), and the points nearest A+·(cos θ, sin θ); then, for a goal velocity, the
  /// two-subtrajectory arrivals. Returns the children.
  std::vector<int> propagate(int n) {
    ++stats_.iterations;
    const NodeState s = nodes_[static_cast<size_t>(n)].end;
    const std::vector<VirtualObstacle> virtuals = inherited_virtual_obstacles(n);
    const Constraints c = make_constraints(world_, s, max_duration_, P_, virtuals);
    std::vector<int> children;
    const double A = planar_.max_acceleration;
    auto piece = [&](const NodeState& from, double T, const Eigen::Vector2d& a) {
      return QuadraticPiece{from.t0, T, from.p0, from.v0, a};
    };
    if (task_.goal_velocity_free) {
      // The goal reached by one subtrajectory of any duration k·step up to the longest: an arrival
      // as early as the instants allow (the durations of III-F diversify the tree; the goal
      // needs no such coarse grid).
      for (int k = 1; k * P_.step <= max_duration_ + 1e-9; ++k) {
        const double T = k * P_.step;
        if (s.t0 + T > task_.t_goal + 1e-9) break;
        const Eigen::Vector2d a_goal = 2 * (goal_ - s.p0 - s.v0 * T) / (T * T);
        if (a_goal.norm() > A * (1 + 1e-12) || !admissible(c, T, a_goal)) continue;
        if (int child = add_child(n, {piece(s, T, a_goal)}, true); child >= 0) children.push_back(child);
        break;  // the earliest
      }
    }
    for (double T : P_.durations) {
      if (s.t0 + T > task_.t_goal + 1e-9) continue;  // the task's goal time is the latest arrival
      const Eigen::Vector2d a_goal = 2 * (goal_ - s.p0 - s.v0 * T) / (T * T);
      std::vector<Eigen::Vector2d> taken;
      auto take = [&](const std::optional<Eigen::Vector2d>& a, bool goal) {
        if (!a) return;
        for (const auto& t : taken)
          if ((t - *a).norm() < 1e-9) return;
        taken.push_back(*a);
        if (int k = add_child(n, {piece(s, T, *a)}, goal); k >= 0) children.push_back(k);
      };
      take(nearest_admissible(c, T, a_goal, P_.quadtree_depth), false);
      if (wavefront_) {  // the fallback: also aim at the point S+·T along the wavefront's path
        const Eigen::Vector2d aim = wavefront_->ahead(s.p0, planar_.max_speed * T);
        take(nearest_admissible(c, T, 2 * (aim - s.p0 - s.v0 * T) / (T * T), P_.quadtree_depth), false);
      }
      for (int i = 0; i < P_.directions; ++i) {
        const double theta = 2 * M_PI * i / P_.directions;
        take(nearest_admissible(c, T, A * Eigen::Vector2d(std::cos(theta), std::sin(theta)), P_.quadtree_depth), false);
      }
    }
    if (!task_.goal_velocity_free) arrivals(n, s, c, virtuals, children);
    if (waits_) stop_and_stay(n, s, c, children);
    stats_.point_tests += c.point_tests;
    return children;
  }

  /// The "stop and stay" pieces among moving obstacles (DkpParameters::wait_durations, issue
  /// 15): the paper's propagation always aims at the goal and its filter keeps one node per
  /// cell, so a robot that must let another pass (seed 001, section 2.2: in a room, or where it
  /// is) had no motion that does. From a node at rest: a = 0 for each wait duration; from a
  /// moving node: a = −A+·v0/|v0| for |v0|/A+, to rest. Admissible in E (the moving polygons at
  /// the instants) and, like every child, proven free by the exact test before it grows (check).
  void stop_and_stay(int n, const NodeState& s, const Constraints& c, std::vector<int>& children) {
    const double A = planar_.max_acceleration, speed = s.v0.norm();
    auto add = [&](double T, const Eigen::Vector2d& a) {
      if (!(T > 0) || T > max_duration_ + 1e-9 || s.t0 + T > task_.t_goal + 1e-9 || !admissible(c, T, a)) return;
      if (int k = add_child(n, {QuadraticPiece{s.t0, T, s.p0, s.v0, a}}, false); k >= 0) {
        children.push_back(k);
        ++stats_.waits;
      }
    };
    if (speed <= 1e-9) {  // at rest (a stop piece ends within rounding of v = 0)
      for (double T : P_.wait_durations) add(T, Eigen::Vector2d::Zero());
    } else if (!P_.wait_durations.empty() && std::isfinite(A) && A > 0) {
      add(speed / A, -A / speed * s.v0);
    }
  }

  /// Two subtrajectories T1, T2 from s that end at the goal with the goal velocity: linear in
  /// (a1, a2) for given durations, a1 = 2(g − p0 − v0(T1 + T2/2) − vg·T2/2) / (T1(T1 + T2)),
  /// a2 = (vg − v0 − a1·T1)/T2 (tvplan's addition: the paper's goal is a position only).
  void arrivals(int n, const NodeState& s, const Constraints& c, const std::vector<VirtualObstacle>& virtuals,
                std::vector<int>& children) {
    const double A = planar_.max_acceleration;
    // Durations k·step up to the longest, so that the arrival is as early as the instants allow.
    const int K = static_cast<int>(std::floor(max_duration_ / P_.step + 1e-9));
    for (int k1 = 1; k1 <= K; ++k1)
      for (int k2 = 1; k2 <= K; ++k2) {
        const double T1 = k1 * P_.step, T2 = k2 * P_.step;
        if (s.t0 + T1 + T2 > task_.t_goal + 1e-9) continue;
        const Eigen::Vector2d a1 =
            2 * (goal_ - s.p0 - s.v0 * (T1 + T2 / 2) - goal_velocity_ * T2 / 2) / (T1 * (T1 + T2));
        const Eigen::Vector2d a2 = (goal_velocity_ - s.v0 - a1 * T1) / T2;
        if (a1.norm() > A * (1 + 1e-12) || a2.norm() > A * (1 + 1e-12)) continue;
        if (!admissible(c, T1, a1)) continue;
        const QuadraticPiece first{s.t0, T1, s.p0, s.v0, a1};
        const NodeState mid{s.t0 + T1, first.position(T1), first.velocity(T1)};
        const Constraints c2 = make_constraints(world_, mid, T2, P_, virtuals);
        const bool ok = admissible(c2, T2, a2);
        stats_.point_tests += c2.point_tests;
        if (!ok) continue;
        QuadraticPiece second{mid.t0, T2, mid.p0, mid.v0, a2};
        if (int k = add_child(n, {first, second}, true); k >= 0) children.push_back(k);
      }
  }

  /// Optimal and greedy modes: A* on f = g + bias·h (IV-A), the earliest f first (ties: the
  /// older node). Returns the goal node reached, or −1 with r.status set.
  int best_first(DkpResult& r, const std::vector<int>& seeds = {0}) {
    auto later = [&](int a, int b) {
      const Node &x = nodes_[static_cast<size_t>(a)], &y = nodes_[static_cast<size_t>(b)];
      if (x.f != y.f) return x.f > y.f;
      return x.g != y.g ? x.g < y.g : a > b;  // ties: the deeper node, then the older
    };
    std::priority_queue<int, std::vector<int>, decltype(later)> open(later);
    for (int n : seeds) open.push(n);
    while (!open.empty()) {
      if (o_.termination()) return fail(r, DkpStatus::Stopped, "stopped");
      const int n = open.top();
      open.pop();
      if (!check(n)) continue;
      if (nodes_[static_cast<size_t>(n)].goal) return n;
      if (stats_.iterations >= iteration_limit_) return fail(r, DkpStatus::IterationLimit, "no goal within the propagations allowed");
      for (int k : propagate(n)) open.push(k);
    }
    return fail(r, DkpStatus::Exhausted, "the exploration tree cannot grow any more");
  }

  /// Backtracking mode (IV-D): one branch, its best child first; a node with no child left is
  /// removed and its parent propagated again with a virtual obstacle at the removed end of
  /// radius T·S+/size, doubled at every further backtrack there; once a node has backtracked
  /// `trigger` times it is removed too and its own parent gets the next, bigger, obstacle.
  /// (The OCR does not say how much bigger: doubling is tvplan's reconstruction.)
  int backtracking(DkpResult& r) {
    int cur = 0;
    for (;;) {
      if (o_.termination()) return fail(r, DkpStatus::Stopped, "stopped");
      bool dead = !check(cur);
      if (!dead) {
        Node& n = nodes_[static_cast<size_t>(cur)];
        if (n.goal) return cur;
        if (!n.propagated) {
          for (int k : n.children) seen_.erase(nodes_[static_cast<size_t>(k)].key);  // the discarded branch
          if (stats_.iterations >= iteration_limit_) return fail(r, DkpStatus::IterationLimit, "no goal within the propagations allowed");
          std::vector<int> children = propagate(cur);
          std::stable_sort(children.begin(), children.end(), [&](int a, int b) {
            return nodes_[static_cast<size_t>(a)].f < nodes_[static_cast<size_t>(b)].f;
          });
          Node& m = nodes_[static_cast<size_t>(cur)];
          m.children = std::move(children);
          m.next_child = 0;
          m.propagated = true;
        }
        Node& m = nodes_[static_cast<size_t>(cur)];
        if (m.next_child < m.children.size()) {
          cur = m.children[m.next_child++];
          continue;
        }
      }
      // cur cannot be pursued: remove it and back up.
      for (;;) {
        Node& n = nodes_[static_cast<size_t>(cur)];
        const int parent = n.parent;
        if (parent < 0) return fail(r, DkpStatus::Exhausted, "the exploration tree cannot grow any more");
        seen_.erase(n.key);
        Node& p = nodes_[static_cast<size_t>(parent)];
        const double duration = n.pieces.empty() ? P_.durations.front() : n.pieces.back().duration;
        const double radius = duration * planar_.max_speed / P_.size * std::ldexp(1.0, p.backtracks);
        p.virtual_obstacles.push_back({n.end.p0, radius});
        ++p.backtracks;
        ++stats_.backtracks;
        cur = parent;
        if (p.backtracks < P_.trigger) {
          p.propagated = false;  // propagate again with the virtual obstacle
          break;
        }
      }
    }
  }

  /// The fallback pass (tvplan's, see DkpParameters::fallback): the tree again from the root,
  /// best-first with the wavefront. Returns the goal node or −1 with r.status set.
  int fallback(DkpResult& r) {
    const Eigen::Vector2d start = nodes_[0].end.p0;
    P_.clearance = P_.fallback_clearance;
    P_.quadtree_depth = std::max(P_.quadtree_depth, 8);  // thin parameter spaces near obstacles
    wavefront_ = make_wavefront(world_, start, goal_, planar_.radius + P_.clearance, P_.wavefront_cell);
    restart_tree(P_.fallback_iterations);
    const DkpParameters paper = dkp_parameters(DkpMode::Optimal);
    P_.durations = paper.durations;
    P_.durations.insert(P_.durations.begin(), {0.2, 0.3});
    durations_changed();
    P_.bias = std::max(P_.bias, P_.fallback_bias);
    return best_first(r);
  }

  /// The tree cut back to its root, for a pass that searches again from the start, with
  /// `propagations` more propagations.
  void restart_tree(int propagations) {
    nodes_.resize(1);
    nodes_[0].children.clear(), nodes_[0].virtual_obstacles.clear(), nodes_[0].backtracks = 0;
    nodes_[0].propagated = false, nodes_[0].next_child = 0;
    seen_.clear();
    iteration_limit_ = stats_.iterations + propagations;
  }

  /// The longest subtrajectory duration, after every change of P_.durations.
  void durations_changed() { max_duration_ = *std::max_element(P_.durations.begin(), P_.durations.end()); }

  /// The escape pass (tvplan's, see DkpParameters::escape), after the fallback (its parameters
  /// and wavefront kept): the fallback's search seeded with the start and with each of its
  /// escapes that the exact test proves free. An escape is one piece of constant acceleration of
  /// norm A+ (in E(T)'s model a braking start may have no admissible piece at all, so these are
  /// taken outside E and rest on the exact test alone); its end velocity within S+ (|v| is
  /// convex along a piece, so the ends suffice), its extent within the position limits.
  int escape(DkpResult& r) {
    restart_tree(P_.fallback_iterations);
    const NodeState s = nodes_[0].end;
    const double A = planar_.max_acceleration, S = planar_.max_speed;
    if (!std::isfinite(A) || !(A > 0) || P_.escape_directions <= 0) return fail(r, r.status, r.message);
    std::vector<int> seeds{0};
    for (int i = 0; i < P_.escape_directions; ++i) {
      const double theta = 2 * M_PI * i / P_.escape_directions;
      const Eigen::Vector2d a = A * Eigen::Vector2d(std::cos(theta), std::sin(theta));
      for (int k = 1; k * P_.step <= max_duration_ + 1e-9; ++k) {
        const QuadraticPiece piece{s.t0, k * P_.step, s.p0, s.v0, a};
        if (s.t0 + piece.duration > task_.t_goal + 1e-9 || piece.velocity(piece.duration).norm() > S * (1 + 1e-12)) break;
        bool inside = true;
        for (int axis = 0; axis < 2; ++axis) {
          const auto [lo, hi] = piece.extent(axis);
          inside = inside && lo >= world_.lower[axis] - 1e-12 && hi <= world_.upper[axis] + 1e-12;
        }
        if (!inside) break;
        if (!pieces_free({piece})) break;  // a longer one passes through the same collision
        ++stats_.escapes;
        const int child = add_child(0, {piece}, false, false);  // each escape its own: no duplicate filter
        nodes_[static_cast<size_t>(child)].checked = true;
        seeds.push_back(child);
      }
    }
    return best_first(r, seeds);
  }

  /// The waiting pass (tvplan's, issue 15; DkpParameters::time_resolution, wait_durations), last,
  /// among moving obstacles only: the paper's pass again from the start, with its own parameters
  /// and max_iterations more propagations, time in the duplicate key and the stop-and-stay
  /// pieces. Last, so that every plan the other passes find is found as before; waiting widens
  /// the tree by the time axis, which the earlier passes cannot afford (measured on rooms-4:
  /// with waits in every pass, single orders solved fewer teams).
  int waiting(DkpResult& r) {
    P_ = o_.parameters;
    durations_changed();
    wavefront_.reset();
    restart_tree(P_.max_iterations);
    waits_ = true;
    return P_.mode == DkpMode::Backtracking ? backtracking(r) : best_first(r);
  }

  /// One "accelerate, then coast" motion from a state to a target position (see shortcut()).
  struct Direct {
    double arrival = kInfinity;
    QuadraticPiece accelerate, coast;
  };

  /// The accelerate-then-coast motions from s to `target` arriving before `before`, earliest
  /// first: for T1 = m·step up to 2S+/A+ (time enough to reverse any velocity), the velocity w
  /// aimed at the target with |w − v| ≤ A+·T1 and |w| ≤ S+ that arrives earliest. The end of
  /// the first piece, p1 = p + (v + w)·T1/2, must see the target along w: target − p1 = w·T2,
  /// which for c = target − p − v·T1/2 gives w = c/(T1/2 + T2), so w = s·ĉ with the largest
  /// s ≤ S+ in |s·ĉ − v| ≤ A+·T1 (a quadratic in s), and T2 = |c|/s − T1/2 > 0.
  std::vector<Direct> direct_motions(const NodeState& s, const Eigen::Vector2d& target, double before) const {
    const double A = planar_.max_acceleration, S = planar_.max_speed;
    std::vector<Direct> out;
    const int M = static_cast<int>(std::ceil(2 * S / A / P_.step - 1e-9));
    for (int m = 1; m <= M; ++m) {
      const double T1 = m * P_.step;
      const Eigen::Vector2d c = target - s.p0 - s.v0 * T1 / 2;
      const double cn = c.norm();
      if (cn < 1e-9) continue;
      const Eigen::Vector2d u = c / cn;
      const double b = u.dot(s.v0), D = b * b - s.v0.squaredNorm() + A * T1 * A * T1;
      if (D < 0) continue;
      const double speed = std::min(S, b + std::sqrt(D));
      if (speed <= 0 || speed < b - std::sqrt(D)) continue;
      const double T2 = cn / speed - T1 / 2;
      const double arrival = s.t0 + T1 + T2;
      if (T2 <= 0 || arrival >= before - 1e-9 || arrival > task_.t_goal + 1e-9) continue;
      const Eigen::Vector2d w = speed * u;
      Direct d;
      d.arrival = arrival;
      d.accelerate = QuadraticPiece{s.t0, T1, s.p0, s.v0, (w - s.v0) / T1};
      d.coast = QuadraticPiece{s.t0 + T1, T2, d.accelerate.position(T1), w, Eigen::Vector2d::Zero()};
      out.push_back(d);
    }
    std::stable_sort(out.begin(), out.end(), [](const Direct& a, const Direct& b) { return a.arrival < b.arrival; });
    return out;
  }

  /// Whether both pieces are in E (bounds, obstacles at the instants k·step, the coast's a = 0)
  /// and proven free by the exact collision test with safety distances.
  bool direct_is_free(const Direct& d) {
    const NodeState s{d.accelerate.t0, d.accelerate.p0, d.accelerate.v0};
    const Constraints c1 = make_constraints(world_, s, d.accelerate.duration, P_, {});
    bool ok = admissible(c1, d.accelerate.duration, d.accelerate.a);
    stats_.point_tests += c1.point_tests;
    if (ok) {
      const NodeState mid{d.coast.t0, d.coast.p0, d.coast.v0};
      const Constraints c2 = make_constraints(world_, mid, d.coast.duration, P_, {}, 0);
      ok = admissible(c2, d.coast.duration, Eigen::Vector2d::Zero());
      stats_.point_tests += c2.point_tests;
    }
    return ok && pieces_free({d.accelerate, d.coast});
  }

  /// The earliest free direct motion from s to target before `before` (arrival kInfinity: none).
  Direct earliest_direct(const NodeState& s, const Eigen::Vector2d& target, double before) {
    for (const Direct& d : direct_motions(s, target, before))
      if (direct_is_free(d)) return d;
    return Direct{};
  }

  /// The shortcut (tvplan's, see DkpParameters::shortcut), on a solution whose goal velocity is
  /// free. The states s of the solution at the instants k·step of its pieces; from each, the
  /// direct motion to the goal (direct_motions), and, from every fifth, a direct motion to the
  /// solution's position at a later instant (every 1 s from every 0.5 s) followed by a direct
  /// motion from there to the goal. The earliest arrival that is free replaces the solution from
  /// s on; repeated on the new solution while it gains (at most 2 rounds). Never later.
  void shortcut(DkpResult& r) {
    const double A = planar_.max_acceleration, S = planar_.max_speed;
    if (!std::isfinite(A) || !std::isfinite(S) || A <= 0 || S <= 0) return;
    for (int round = 0; round < 2; ++round) {
      struct Instant {
        size_t piece;
        double tau;
        NodeState s;
      };
      std::vector<Instant> instants;
      for (size_t i = 0; i < r.pieces.size(); ++i) {
        const QuadraticPiece& piece = r.pieces[i];
        for (int k = 0; k * P_.step < piece.duration - 1e-9; ++k) {
          const double tau = k * P_.step;
          instants.push_back({i, tau, NodeState{piece.t0 + tau, piece.position(tau), piece.velocity(tau)}});
        }
      }
      double best = r.arrival;
      size_t best_from = instants.size();
      std::vector<QuadraticPiece> best_tail;
      // Direct to the goal: every instant's motions in one list, the earliest first.
      std::vector<std::pair<Direct, size_t>> all;
      for (size_t k = 0; k < instants.size(); ++k)
        for (const Direct& d : direct_motions(instants[k].s, goal_, best)) all.push_back({d, k});
      std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first.arrival < b.first.arrival; });
      for (const auto& [d, k] : all)
        if (direct_is_free(d)) {
          best = d.arrival, best_from = k, best_tail = {d.accelerate, d.coast};
          break;
        }
      // Through one of the solution's later positions.
      const size_t every = static_cast<size_t>(std::max(1.0, std::round(0.5 / P_.step)));
      for (size_t i = 0; i < instants.size(); i += 2 * every)
        for (size_t j = i + every; j < instants.size(); j += every) {
          const NodeState& s = instants[i].s;
          const Eigen::Vector2d via = instants[j].s.p0;
          const double rest = (goal_ - via).norm() / S;
          if (s.t0 + ((via - s.p0).norm()) / S + rest >= best - 1e-9) continue;
          const Direct first = earliest_direct(s, via, best - rest);
          if (!std::isfinite(first.arrival)) continue;
          const NodeState at{first.arrival, via, first.coast.v0};
          const Direct second = earliest_direct(at, goal_, best);
          if (!std::isfinite(second.arrival)) continue;
          best = second.arrival, best_from = i;
          best_tail = {first.accelerate, first.coast, second.accelerate, second.coast};
        }
      if (best_from == instants.size()) return;
      const Instant& from = instants[best_from];
      r.pieces.resize(from.piece + 1);
      if (from.tau > 0) r.pieces.back().duration = from.tau;
      else r.pieces.pop_back();
      r.pieces.insert(r.pieces.end(), best_tail.begin(), best_tail.end());
      r.arrival = best;
      ++stats_.shortcuts;
    }
  }

  int fail(DkpResult& r, DkpStatus status, const std::string& message) {
    r.status = status;
    r.message = message;
    return -1;
  }

  const Scene& scene_;
  const Task& task_;
  const RobotModel& robot_model_;
  const DkpOptions& o_;
  DkpParameters P_;  ///< a copy: the fallback pass changes the durations
  PlanarRobot planar_;
  PlanarWorld world_;
  CollisionWorld collision_;
  CollisionRatingData data_;
  std::vector<Node> nodes_;
  std::unordered_map<DuplicateKey, double, KeyHash> seen_;
  Eigen::Vector2d goal_, goal_velocity_;
  double goal_rest_blocked_ = -kInfinity;  ///< [s] arrivals up to this cannot rest at the goal (goal_rest_free)
  double max_duration_ = 0;
  int iteration_limit_ = 0;
  bool time_varying_ = false;  ///< an obstacle or moving body moves (the waiting pass may run)
  bool waits_ = false;         ///< the waiting pass: time in the duplicate key, stop-and-stay pieces
  std::optional<Wavefront> wavefront_;  ///< the fallback pass only
  DkpStatistics stats_;
};

}  // namespace

DkpResult plan_dkp(const Scene& scene, int task, const DkpOptions& options) {
  if (task < 0 || task >= static_cast<int>(scene.tasks.size())) throw InputError("DKP: no task " + std::to_string(task));
  Search search(scene, task, options);
  return search.run();
}

}  // namespace tvplan
