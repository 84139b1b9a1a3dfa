// tvplan — explore_space_time() (see explore.h): a space-time tree whose edges are rated by the
// planner's own section rating.
#include "planner/explore.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tvplan {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Node {
  BasePoint point;
  int parent = -1;
};

/// The shortest time a rest-to-rest motion over |dq| takes with speed limit v and acceleration
/// limit a (a trapezoidal profile, 5.4.1; a triangle when the cruise speed is not reached).
/// Infinite limits add nothing.
double rest_to_rest_time(double dq, double v, double a) {
  dq = std::abs(dq);
  if (dq == 0) return 0;
  const bool v_finite = std::isfinite(v) && v > 0, a_finite = std::isfinite(a) && a > 0;
  if (!a_finite) return v_finite ? dq / v : 0;
  if (!v_finite || dq <= v * v / a) return 2 * std::sqrt(dq / a);
  return dq / v + v / a;
}

/// One edge to rate: the rest-to-rest motion from `from` to `to` (to.t ≥ from.t + δ). Rated
/// alone, so that a path of free edges is free with a stop at every node. (Rating an edge as
/// the last section of its whole branch, blended as the path motion blends it, was tried and
/// solved fewer tasks: cup_trap and rotating-cube-random 61 both failed with it.)
struct Edge {
  BasePoint from, to;
};

/// The two trees of the exploration: forward in time from the start, backward in time from
/// the goal (a node's parent is later than it), as ST-RRT grows them; a path is found where an
/// edge from a forward node to a later backward node is free.
class SpaceTimeTrees {
 public:
  SpaceTimeTrees(SearchContext& ctx, const Task& task, RandomStream& random)
      : ctx_(ctx), task_(task), random_(random), lo_(ctx.n), hi_(ctx.n), reach_(ctx.n) {
    for (int j = 0; j < ctx.n; ++j) {
      const Dof& dof = ctx.robot.dofs[j];
      // An unlimited dimension: half a turn either way of the start for revolute ones, ten
      // steps for others (as randomSection draws it, random_section.cpp).
      const double half = ctx.revolute[j] ? kPi : 10 * ctx.step[j];
      lo_[j] = std::isfinite(dof.lower) ? dof.lower : task.q_start[j] - half;
      hi_[j] = std::isfinite(dof.upper) ? dof.upper : task.q_start[j] + half;
      // An edge moves a dimension by at most a quarter of its range: long rest-to-rest edges
      // are rarely free and costly to rate.
      reach_[j] = std::max((hi_[j] - lo_[j]) / 4, ctx.step[j]);
    }
    trees_[0].push_back(Node{BasePoint{task.q_start, task.t_start, task.v_start}, -1});  // issue 17: end velocities
    trees_[1].push_back(Node{BasePoint{task.q_goal, task.t_goal, task.v_goal}, -1});
  }

  ExploreOutcome grow(const ExploreLimits& limits) {
    ExploreOutcome out;
    const long long max_draws = 20LL * limits.max_edges;
    long long draws = 0;
    while (out.edges_rated < limits.max_edges && draws < max_draws && !ctx_.evaluator.stopped()) {
      // A batch of candidate edges from the trees as they are now.
      std::vector<std::pair<int, Node>> candidates;  // tree, node
      while (static_cast<int>(candidates.size()) < limits.batch && draws < max_draws) {
        ++draws;
        const int tree = random_.uniform() < 0.5 ? 0 : 1;
        if (std::optional<Node> c = candidate(tree)) candidates.emplace_back(tree, *c);
      }
      if (candidates.empty()) break;
      std::vector<Edge> edges;
      for (const auto& [tree, c] : candidates) edges.push_back(edge_to_parent(tree, c));
      const std::vector<char> free = rate_edges(edges, out);
      std::vector<std::pair<int, int>> added;  // tree, index
      for (size_t i = 0; i < candidates.size(); ++i)
        if (free[i]) {
          auto& nodes = trees_[candidates[i].first];
          nodes.push_back(candidates[i].second);
          added.emplace_back(candidates[i].first, static_cast<int>(nodes.size()) - 1);
        }
      // Every new node tries the edge to the nearest node of the other tree it can reach; the
      // first free one (in the order the nodes were added) ends the exploration.
      std::vector<Edge> joins;
      std::vector<std::pair<int, int>> joined;  // forward index, backward index
      for (const auto& [tree, k] : added) {
        const BasePoint& p = trees_[tree][k].point;
        const int other = nearest(1 - tree, p, tree == 1);
        if (other < 0) continue;
        const int f = tree == 0 ? k : other, b = tree == 0 ? other : k;
        const Edge e{trees_[0][f].point, trees_[1][b].point};
        if (!feasible(e.from, e.to)) continue;
        joins.push_back(e);
        joined.emplace_back(f, b);
      }
      const std::vector<char> reached = rate_edges(joins, out);
      for (size_t i = 0; i < joins.size(); ++i)
        if (reached[i]) {
          out.path = path_through(joined[i].first, joined[i].second);
          break;
        }
      if (out.path) break;
    }
    out.nodes = static_cast<int>(trees_[0].size() + trees_[1].size());
    if (!out.path) out.proposal = proposal();
    return out;
  }

 private:
  Edge edge_to_parent(int tree, const Node& c) const {
    const BasePoint& parent = trees_[tree][c.parent].point;
    return tree == 0 ? Edge{parent, c.point} : Edge{c.point, parent};
  }

  /// The branch of `tree` through node k in time order: start … k (forward tree) or k … goal
  /// (backward tree).
  BasePointTrajectory branch(int tree, int k) const {
    BasePointTrajectory bp;
    for (; k >= 0; k = trees_[tree][k].parent) bp.points.push_back(trees_[tree][k].point);
    if (tree == 0) std::reverse(bp.points.begin(), bp.points.end());
    return bp;
  }

  /// Whether a rest-to-rest edge a → b keeps δ and can be driven within the speed and
  /// acceleration limits of every dimension.
  bool feasible(const BasePoint& a, const BasePoint& b) const {
    const double dt = b.t - a.t;
    if (!spaced(a.t, b.t, ctx_.parameters.time_distance)) return false;
    for (int j = 0; j < ctx_.n; ++j) {
      const Dof& dof = ctx_.robot.dofs[j];
      if (rest_to_rest_time(b.q[j] - a.q[j], dof.max_velocity, dof.max_acceleration) > dt) return false;
    }
    return true;
  }

  /// Whether a node at time t leaves room (δ) before the goal (forward tree) or after the start
  /// (backward tree).
  bool room(int tree, double t) const {
    const double delta = ctx_.parameters.time_distance;
    return tree == 0 ? spaced(t, task_.t_goal, delta) : spaced(task_.t_start, t, delta);
  }

  /// One candidate node of `tree` with its parent: a wait at a random node (the robot stays
  /// where it is until a later time — earlier for the backward tree: what lets it give way to
  /// a moving obstacle), or the nearest node steered towards a random time configuration (the
  /// other end's configuration one time in ten).
  std::optional<Node> candidate(int tree) {
    const auto& nodes = trees_[tree];
    const double ts = task_.t_start, tg = task_.t_goal, delta = ctx_.parameters.time_distance;
    const double u = random_.uniform();
    if (u < 0.2) {
      const int k = std::min(static_cast<int>(random_.uniform() * nodes.size()), static_cast<int>(nodes.size()) - 1);
      const BasePoint& a = nodes[k].point;
      const double left = tree == 0 ? tg - a.t : a.t - ts;
      const double dt = delta + random_.uniform() * (left - 2 * delta) / 4;
      BasePoint b{a.q, tree == 0 ? a.t + dt : a.t - dt};
      if (!room(tree, b.t) || !spaced(std::min(a.t, b.t), std::max(a.t, b.t), delta)) return std::nullopt;
      return Node{b, k};
    }
    BasePoint r;
    r.t = ts + random_.uniform() * (tg - ts);
    if (u < 0.3) {
      r.q = tree == 0 ? task_.q_goal : task_.q_start;
    } else {
      r.q.resize(ctx_.n);
      for (int j = 0; j < ctx_.n; ++j) r.q[j] = lo_[j] + random_.uniform() * (hi_[j] - lo_[j]);
    }
    const int k = nearest(tree, r, tree == 0);
    if (k < 0) return std::nullopt;
    return steer(tree, k, r);
  }

  /// The node of `tree` nearest to r among those at least δ earlier than r (`earlier`) or at
  /// least δ later, in the metric of configurations scaled by their ranges and time scaled by
  /// the task's duration; −1 if there is none.
  int nearest(int tree, const BasePoint& r, bool earlier) const {
    const double span = task_.t_goal - task_.t_start, delta = ctx_.parameters.time_distance;
    int best = -1;
    double best_d = kInfinity;
    const auto& nodes = trees_[tree];
    for (size_t k = 0; k < nodes.size(); ++k) {
      const BasePoint& a = nodes[k].point;
      if (earlier ? !spaced(a.t, r.t, delta) : !spaced(r.t, a.t, delta)) continue;
      double d = std::pow((r.t - a.t) / span, 2);
      for (int j = 0; j < ctx_.n; ++j) d += std::pow((r.q[j] - a.q[j]) / (hi_[j] - lo_[j]), 2);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(k);
      }
    }
    return best;
  }

  /// From node k of `tree` towards r, shortened to the reach in every dimension (time
  /// shortened alike, but never below δ); none if that edge is
  /// infeasible or leaves no room before the goal (after the start).
  std::optional<Node> steer(int tree, int k, const BasePoint& r) const {
    const BasePoint& a = trees_[tree][k].point;
    double f = 1;
    for (int j = 0; j < ctx_.n; ++j) {
      const double d = std::abs(r.q[j] - a.q[j]);
      if (d > reach_[j]) f = std::min(f, reach_[j] / d);
    }
    BasePoint b;
    b.q = a.q + f * (r.q - a.q);
    for (int j = 0; j < ctx_.n; ++j) b.q[j] = std::clamp(b.q[j], lo_[j], hi_[j]);
    const double dt = std::max(ctx_.parameters.time_distance, f * std::abs(r.t - a.t));
    b.t = tree == 0 ? a.t + dt : a.t - dt;
    if (!room(tree, b.t)) return std::nullopt;
    if (tree == 0 ? !feasible(a, b) : !feasible(b, a)) return std::nullopt;
    return Node{b, k};
  }

  /// Rates the rest-to-rest motion of every edge (all threads, results in input order); 1
  /// where it is free: every mandatory rating zero.
  std::vector<char> rate_edges(const std::vector<Edge>& edges, ExploreOutcome& out) {
    std::vector<BasePointTrajectory> bps;
    for (const Edge& e : edges) {
      BasePointTrajectory bp;
      bp.points = {e.from, e.to};
      bps.push_back(std::move(bp));
    }
    out.edges_rated += static_cast<int>(edges.size());
    // An edge is dropped as soon as any rating is above zero (a monotone ceiling).
    auto ceiling = [this](size_t) {
      Ceiling c;
      if (ctx_.order.bounds_allowed())
        c.possible = [](const std::vector<double>& m) {
          return std::all_of(m.begin(), m.end(), [](double v) { return v <= 0; });
        };
      return c;
    };
    std::vector<char> free(edges.size(), 0);
    const std::vector<RatedTrajectory> rated = ctx_.evaluator.rate_all(std::move(bps), ceiling);
    for (size_t i = 0; i < rated.size(); ++i) {
      const RatedTrajectory& r = rated[i];
      free[i] = !r.partial && std::all_of(r.mandatory.begin(), r.mandatory.end(), [](double v) { return v <= 0; });
    }
    return free;
  }

  /// The forward branch to the node nearest the goal configuration (scaled by the ranges) that
  /// leaves a feasible edge to the goal, then the goal; none if that is the start itself.
  std::optional<BasePointTrajectory> proposal() const {
    const BasePoint goal{task_.q_goal, task_.t_goal};
    int best = -1;
    double best_d = kInfinity;
    for (size_t k = 1; k < trees_[0].size(); ++k) {
      const BasePoint& a = trees_[0][k].point;
      if (!feasible(a, goal)) continue;
      double d = 0;
      for (int j = 0; j < ctx_.n; ++j) d += std::pow((goal.q[j] - a.q[j]) / (hi_[j] - lo_[j]), 2);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) return std::nullopt;
    BasePointTrajectory bp = branch(0, best);
    bp.points.push_back(goal);
    return bp;
  }

  /// start … forward node f, then backward node b … goal.
  BasePointTrajectory path_through(int f, int b) const {
    BasePointTrajectory bp = branch(0, f);
    const BasePointTrajectory rest = branch(1, b);
    bp.points.insert(bp.points.end(), rest.points.begin(), rest.points.end());
    return bp;
  }

  SearchContext& ctx_;
  const Task& task_;
  RandomStream& random_;
  Eigen::VectorXd lo_, hi_;  ///< where configurations are drawn [rad | m]
  Eigen::VectorXd reach_;    ///< the most an edge moves each dimension [rad | m]
  std::vector<Node> trees_[2];  ///< forward from the start, backward from the goal
};

}  // namespace

ExploreOutcome explore_space_time(SearchContext& ctx, const Task& task, RandomStream& random,
                                  const ExploreLimits& limits) {
  SpaceTimeTrees trees(ctx, task, random);
  return trees.grow(limits);
}

}  // namespace tvplan
